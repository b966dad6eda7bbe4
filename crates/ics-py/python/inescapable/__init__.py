"""inescapable: fixtures, grasps, cages and manipulation plans with guarantees.

A native module (Rust, PyO3) over the same library crates as the ``ics``
command-line tool (A. Sudsang's thesis, chapters 2-7). Results are Python
objects whose attributes are the keys documented in docs/json.md, with float
arrays as numpy arrays; ``to_json()`` gives exactly what the CLI prints.

>>> import inescapable as ics
>>> report = ics.grasps(ics.Part.builtin("tetrahedron"), grid=4, heights=6)
>>> report.counts.grasps == len(report.grasps) > 0
True
"""

from . import robots
from ._inescapable import (
    DEFAULTS,
    SCHEMA_VERSION,
    Fixture,
    FixtureReport,
    FixtureStream,
    FourRobotReport,
    Grasp,
    GraspIcs,
    GraspReport,
    IcsError,
    JammingReport,
    ManipulationReport,
    MicadReport,
    MobilityReport,
    NavigationReport,
    NoPlanError,
    Part,
    PartList,
    Planning,
    Polygon,
    Record,
    RobotsGraspReport,
    RobotsPlanReport,
    __version__,
    builtins,
    capture_graph,
    count_fixtures,
    fixtures,
    four_robots,
    grasps,
    jamming,
    jamming_sweep,
    mobility,
    plan,
)

__all__ = [
    "DEFAULTS",
    "SCHEMA_VERSION",
    "Fixture",
    "FixtureReport",
    "FixtureStream",
    "FourRobotReport",
    "Grasp",
    "GraspIcs",
    "GraspReport",
    "IcsError",
    "JammingReport",
    "ManipulationReport",
    "MicadReport",
    "MobilityReport",
    "NavigationReport",
    "NoPlanError",
    "Part",
    "PartList",
    "Planning",
    "Polygon",
    "Record",
    "RobotsGraspReport",
    "RobotsPlanReport",
    "__version__",
    "builtins",
    "capture_graph",
    "count_fixtures",
    "fixtures",
    "four_robots",
    "grasps",
    "jamming",
    "jamming_sweep",
    "mobility",
    "plan",
    "robots",
]
