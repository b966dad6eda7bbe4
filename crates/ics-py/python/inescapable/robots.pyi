from os import PathLike
from typing import Any, Optional, Sequence, Tuple, Union

import numpy.typing as npt

from . import MicadReport as MicadReport
from . import NavigationReport as NavigationReport
from . import PolygonLike, Progress
from . import RobotsGraspReport as GraspReport
from . import RobotsPlanReport as PlanReport

Pose = Tuple[float, float, float]
Edges = Tuple[int, int, int]
Obstacles = Union[str, PathLike[str], Sequence[Any]]
PathLikePoses = Union[str, PathLike[str], NavigationReport, Sequence[Any], npt.ArrayLike]

def grasp(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    edges: Edges = (0, 1, 2),
    pose: Pose = (0.0, 0.0, 0.0),
    direction: Optional[float] = None,
) -> GraspReport:
    """`ics robots grasp`; `direction` in degrees."""

def plan(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    start: Pose,
    goal: Pose,
    edges: Optional[Edges] = None,
    obstacles: Optional[Obstacles] = None,
    planner: str = "global",
    safety: float = 0.8,
    clearance: Optional[float] = None,
    progress: Optional[Progress] = None,
) -> PlanReport:
    """`ics robots plan`; raises NoPlanError when no plan is found."""

def micad(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    edges: Optional[Edges] = None,
) -> MicadReport:
    """`ics robots micad`; raises NoPlanError when no edge triple has capture discs."""

def follow(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    path: PathLikePoses,
    edges: Optional[Edges] = None,
    progress: Optional[Progress] = None,
) -> NavigationReport:
    """`ics robots follow`; `path` is a file, a NavigationReport, or poses (x, y, θ) / {theta, translation}."""

def navigate(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    obstacles: Obstacles,
    start: Pose,
    goal: Pose,
    edges: Optional[Edges] = None,
    epsilon: float = 0.02,
    seed: int = 100,
    max_samples: int = 20000,
    progress: Optional[Progress] = None,
) -> NavigationReport:
    """`ics robots navigate`; raises NoPlanError when no path is found."""
