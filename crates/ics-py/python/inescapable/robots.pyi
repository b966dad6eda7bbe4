from typing import Any, Optional, Sequence, Tuple

import numpy.typing as npt

from . import Polygon, PolygonLike, Progress, Record

def grasp(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    edges: Tuple[int, int, int] = (0, 1, 2),
    pose: Tuple[float, float, float] = (0.0, 0.0, 0.0),
    direction: Optional[float] = None,
) -> Record: ...
def plan(
    polygon: PolygonLike,
    *,
    robot_radius: float,
    start: Tuple[float, float, float],
    goal: Tuple[float, float, float],
    edges: Optional[Tuple[int, int, int]] = None,
    obstacles: Optional[Sequence[Any]] = None,
    safety: float = 0.8,
    clearance: float = 1.0,
    progress: Optional[Progress] = None,
) -> Record: ...
