"""Three disc robots grasping, caging and manipulating a polygon (thesis ch. 5)."""

from ._inescapable import robots_grasp as grasp
from ._inescapable import robots_plan as plan

__all__ = ["grasp", "plan"]
