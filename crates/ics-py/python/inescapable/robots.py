"""Three disc robots grasping, caging and manipulating a polygon (thesis ch. 5-6)."""

from ._inescapable import MicadReport, NavigationReport
from ._inescapable import RobotsGraspReport as GraspReport
from ._inescapable import RobotsPlanReport as PlanReport
from ._inescapable import robots_follow as follow
from ._inescapable import robots_grasp as grasp
from ._inescapable import robots_micad as micad
from ._inescapable import robots_navigate as navigate
from ._inescapable import robots_plan as plan

__all__ = ["GraspReport", "MicadReport", "NavigationReport", "PlanReport", "follow", "grasp", "micad", "navigate", "plan"]
