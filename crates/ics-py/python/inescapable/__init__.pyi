"""Type stubs of the inescapable module (docs/json.md names the attributes)."""

from os import PathLike
from typing import Any, Callable, Iterator, Optional, Protocol, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import robots as robots

__version__: str
SCHEMA_VERSION: int
DEFAULTS: dict[str, Any]

Progress = Callable[[int, int], Any]
"""progress(done, total): called at most ten times a second with the GIL held."""

class IcsError(Exception):
    """A failure that is not bad input (bad input raises ValueError)."""

class NoPlanError(IcsError):
    """Valid input, but the planner found nothing (the CLI's exit code 3)."""
    report: Optional[Any]

class _Mesh(Protocol):
    vertices: Any
    faces: Any

PartLike = Union["Part", str, PathLike[str], _Mesh]
PolygonLike = Union["Polygon", str, PathLike[str], npt.ArrayLike]

class Record:
    """A nested result object; attributes are its JSON keys."""
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def keys(self) -> list[str]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def to_json(self) -> str: ...

class _Result:
    def __getattr__(self, name: str) -> Any: ...
    def keys(self) -> list[str]: ...
    def to_dict(self) -> dict[str, Any]: ...

class _Document(_Result):
    """A typed result of the library; `to_json()` is exactly what `ics COMMAND --json` prints."""
    command: str
    schema_version: int
    def to_json(self) -> str: ...

class Part(_Result):
    name: str
    kind: str
    vertices: npt.NDArray[np.float64]
    faces: list[list[int]]
    normals: npt.NDArray[np.float64]
    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> "Part": ...
    @staticmethod
    def builtin(name: str) -> "Part": ...
    @staticmethod
    def from_arrays(vertices: npt.ArrayLike, faces: Any, name: str = "mesh") -> "Part": ...
    def to_json(self) -> str: ...
    def diameter(self) -> float: ...
    def __len__(self) -> int: ...

class Polygon(Part):
    @staticmethod
    def from_array(vertices: npt.ArrayLike, name: str = "polygon") -> "Polygon": ...
    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> "Polygon": ...
    @staticmethod
    def builtin(name: str) -> "Polygon": ...

class PartList(_Document):
    parts: list[Record]
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[Record]: ...
    def __getitem__(self, i: int) -> Record: ...

def builtins() -> PartList: ...

class GraspIcs(_Result):
    delta0: float
    delta_star: float
    theta0: float
    theta_range: npt.NDArray[np.float64]
    def range_at(self, delta: float) -> Optional[Tuple[float, float]]: ...
    def contains(self, x: float, y: float, theta: float, delta: float) -> bool: ...
    def to_json(self) -> str: ...

class Grasp(_Result):
    bottom_face: int
    pin_faces: list[int]
    pins: list[list[int]]
    pin_tips: npt.NDArray[np.float64]
    jaw_separation: float
    pose: Record
    theta: float
    object_xy: npt.NDArray[np.float64]
    contacts: npt.NDArray[np.float64]
    equilibrium_weights: npt.NDArray[np.float64]
    immobility_margin: float
    def ics(self) -> Optional[GraspIcs]: ...
    def to_json(self) -> str: ...

class GraspReport(_Result):
    part: Record
    gripper: Record
    pruning: str
    grasps: list[Grasp]
    counts: Record
    seconds: float
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Grasp: ...
    def __iter__(self) -> Iterator[Grasp]: ...
    def to_json(self) -> str: ...

def grasps(
    part: PartLike,
    *,
    grid: int = 5,
    heights: int = 10,
    pitch: float = 1.0,
    height_step: float = 1.0,
    pin_radius: float = 0.25,
    pruning: str = "full",
    with_ics: bool = False,
    count_only: bool = False,
    progress: Optional[Progress] = None,
) -> GraspReport: ...

Config = Union[int, Tuple[float, float, float]]
"""An endpoint: a node id (`--from node:ID`) or an (x, y, θ) configuration (`--from x,y,θ`)."""

class ManipulationReport(_Document):
    """`ics manipulate --json` (docs/json.md): the library's ManipulationReport."""
    part: Record
    gripper: Record
    model: Record
    from_: Record
    """`from` of the JSON (`getattr(report, "from")` works too)."""
    to: Record
    steps: list[Record]
    counts: Record
    seconds: float
    path: list[int]
    """The nodes of the steps, start first."""
    moves: int
    """`counts.moves`."""

class Planning(_Result):
    """A built in-hand manipulation planner (ICSU or discrete); `gripper`, `model`, `counts`,
    `grasp_seconds`, `graph_seconds`."""
    node_count: int
    edge_count: int
    part_name: str
    def __len__(self) -> int: ...
    def plan(self, start: Config, goal: Config, *, bottom_face: Optional[int] = None) -> ManipulationReport: ...
    def resolve(self, endpoint: Config, *, bottom_face: Optional[int] = None) -> int: ...
    def is_configuration(self, n: int) -> bool: ...
    def config(self, n: int) -> Record: ...
    def successors(self, n: int) -> list[int]: ...
    def distances(self, n: int) -> list[Optional[int]]: ...
    def shortest_path(self, start: int, goal: int) -> Optional[list[int]]: ...
    def pins(self, n: int) -> list[list[int]]:
        """Discrete planner only."""
    def delta0(self, n: int) -> float:
        """Discrete planner only."""
    def delta_star(self, n: int) -> float:
        """Discrete planner only."""

def capture_graph(
    part: PartLike,
    *,
    planner: str = "icsu",
    ics: str = "exact",
    margin: float = 0.1,
    cages: bool = True,
    grid: int = 5,
    heights: int = 10,
    pitch: float = 1.0,
    height_step: float = 1.0,
    pin_radius: float = 0.25,
    progress: Optional[Progress] = None,
) -> Planning: ...

def plan(
    part: PartLike,
    start: Config,
    goal: Config,
    *,
    planner: str = "icsu",
    ics: str = "exact",
    margin: float = 0.1,
    cages: bool = True,
    bottom_face: Optional[int] = None,
    grid: int = 5,
    heights: int = 10,
    pitch: float = 1.0,
    height_step: float = 1.0,
    pin_radius: float = 0.25,
    progress: Optional[Progress] = None,
) -> ManipulationReport:
    """`ics manipulate --json`; raises NoPlanError when there is no plan (exit code 3)."""

class Fixture(_Result):
    """One line of `ics fixture --jsonl` (docs/json.md, "Each fixture"); `to_json()` is that line."""
    type: str
    faces: list[int]
    locators: list[Record]
    physical_heights: list[int]
    locator_centers: npt.NDArray[np.float64]
    plate_separation: float
    plate_gap: float
    plate_levels: npt.NDArray[np.float64]
    pose: Record
    contacts: npt.NDArray[np.float64]
    equilibrium_weights: npt.NDArray[np.float64]
    immobility_margin: float
    stable: bool
    residual: float
    def to_json(self) -> str: ...

class FixtureReport(_Document):
    """`ics fixture --json` (from FixtureStream.collect()) or `--count-only --json` (count_fixtures)."""
    part: Record
    fixture: Record
    pruning: str
    listed: str
    fixtures: list[Record]
    """Absent from count_fixtures(...)."""
    search: Record
    counts: Record
    seconds: float

class FixtureStream(Iterator[Fixture]):
    search: Optional[Record]
    counts: Optional[Record]
    seconds: Optional[float]
    yielded: int
    work: Tuple[int, int]
    part: Record
    fixture: Record
    pruning: str
    reductions: bool
    listed: str
    def __iter__(self) -> "FixtureStream": ...
    def __next__(self) -> Fixture: ...
    def close(self) -> None: ...
    def collect(self) -> FixtureReport:
        """All fixtures in memory: `.to_json()` is `ics fixture --json`. Only on a fresh stream."""
    def write_json(self, file: Any) -> int:
        """Stream `ics fixture --json`'s document into a text file (`write(str)`); only on a fresh stream."""
    def __enter__(self) -> "FixtureStream": ...
    def __exit__(self, *args: Any) -> bool: ...

def fixtures(
    part: PartLike,
    *,
    grid: int = 4,
    heights: int = 10,
    pitch: float = 1.0,
    height_step: float = 1.0,
    locator_radius: float = 0.25,
    type: str = "both",
    pruning: str = "full",
    reductions: bool = True,
    table_counts: bool = False,
    time_limit: Optional[float] = None,
    progress: Optional[Progress] = None,
    buffer: int = 256,
) -> FixtureStream: ...

def count_fixtures(
    part: PartLike,
    *,
    grid: int = 4,
    heights: int = 10,
    pitch: float = 1.0,
    height_step: float = 1.0,
    locator_radius: float = 0.25,
    type: str = "both",
    pruning: str = "full",
    reductions: bool = True,
    table_counts: bool = False,
    time_limit: Optional[float] = None,
    progress: Optional[Progress] = None,
) -> FixtureReport: ...

class MobilityReport(_Document):
    file: str
    dimension: int
    contacts: int
    mobility: str
    weights: npt.NDArray[np.float64]
    curvature: npt.NDArray[np.float64]
    immobility_margin: float
    stable: bool
    escape_twist: npt.NDArray[np.float64]
    order: str
    reason: str

def mobility(
    contacts: Union[str, PathLike[str], npt.ArrayLike],
    normals: Optional[npt.ArrayLike] = None,
    radii: Union[None, float, Sequence[float], npt.ArrayLike] = None,
) -> MobilityReport: ...

class RobotsGraspReport(_Document):
    part: Record
    robots: Record
    edges: list[int]
    immobilizing: npt.NDArray[np.float64]
    equilibrium_weights: npt.NDArray[np.float64]
    concurrency_point: npt.NDArray[np.float64]
    pose: Record
    direction: npt.NDArray[np.float64]
    delta_star: float
    critical: Record
    theta_range: npt.NDArray[np.float64]
    capture_delta: float
    capture_triangle: npt.NDArray[np.float64]
    capture_gamma: float
    execution: Record
    counts: Record
    seconds: float

class RobotsPlanReport(_Document):
    part: Record
    robots: Record
    edges: list[int]
    start: Record
    robots_start: npt.NDArray[np.float64]
    roles: list[Record]
    path: list[Record]
    steps: list[Record]
    final_pose: Record
    robots_final: npt.NDArray[np.float64]
    counts: Record
    seconds: float

class MicadReport(_Document):
    part: Record
    robots: Record
    edges: list[int]
    radius: float
    case: str
    immobilizing: npt.NDArray[np.float64]
    centers: npt.NDArray[np.float64]
    concurrency_point: npt.NDArray[np.float64]
    capture_distances: npt.NDArray[np.float64]
    lemma5_root: bool
    triples: list[Record]
    counts: Record
    seconds: float

class NavigationReport(_Document):
    part: Record
    robots: Record
    micad: Record
    grown_by: float
    path: list[Record]
    robots_start: npt.NDArray[np.float64]
    steps: list[Record]
    final_pose: Record
    robots_final: npt.NDArray[np.float64]
    counts: Record
    seconds: float

class JammingReport(_Document):
    part: Record
    friction: Record
    edges: list[int]
    robots: npt.NDArray[np.float64]
    direction: float
    theta_cw: float
    theta_ccw: float
    method: str
    ics_range: Optional[npt.NDArray[np.float64]]
    saturated: Record
    cone_edges: list[Optional[str]]
    rule_bounds: npt.NDArray[np.float64]
    rule: Record
    bracket: Optional[Record]
    sweep_parameter: Optional[str]
    sweep: list[Record]
    counts: Record
    seconds: float

class FourRobotReport(_Document):
    part: Record
    friction: Record
    edges: list[int]
    robots: npt.NDArray[np.float64]
    direction: float
    foot_fraction: float
    check: Optional[Record]
    search: Record
    plan: Optional[Record]
    counts: Record
    seconds: float

Edges = Tuple[int, int, int]

def jamming(
    polygon: PolygonLike,
    *,
    friction_angle: float,
    edges: Edges = (0, 1, 2),
    direction: Optional[float] = None,
    robot_radius: float = 0.0,
    force_ratio: Optional[float] = None,
    polygon_sides: Optional[int] = None,
) -> JammingReport:
    """`ics jamming POLYGON --friction-angle DEG ...`; angles given in degrees."""

def jamming_sweep(
    polygon: PolygonLike,
    parameter: str,
    *,
    friction_angle: float,
    edges: Edges = (0, 1, 2),
    direction: Optional[float] = None,
    robot_radius: float = 0.0,
    force_ratio: Optional[float] = None,
    polygon_sides: Optional[int] = None,
    from_: Optional[float] = None,
    to: Optional[float] = None,
    steps: int = 200,
    progress: Optional[Progress] = None,
) -> JammingReport:
    """`ics jamming ... --sweep PARAMETER --from A --to B --steps N`; `progress(done, total)` counts rows."""

def four_robots(
    polygon: PolygonLike,
    *,
    friction_angle: float,
    edges: Edges = (0, 1, 2),
    direction: Optional[float] = None,
    robot_radius: float = 0.0,
    pushers: Optional[Tuple[float, float]] = None,
    grid: int = 8,
    start_fraction: float = 1.0,
    pose: Tuple[float, float, float] = (0.0, 0.0, 0.0),
    progress: Optional[Progress] = None,
) -> FourRobotReport:
    """`ics jamming four-robots ...`; raises NoPlanError (with `.report`) when no placement is jam-free."""
