"""Quick start: grasps of the 10-face part, one grasp's inescapable region,
a mesh built with numpy, an in-hand manipulation plan, modular fixtures,
three disc robots and jamming under friction.
Run: python examples/quickstart.py"""

import json

import numpy as np

import inescapable as ics

part = ics.Part.builtin("decahedron")
report = ics.grasps(part, grid=7)  # every immobilizing grasp on a 7x7 pin grid
best = max(report.grasps, key=lambda g: g.immobility_margin)
print(f"{report.counts.grasps} grasps; best margin {best.immobility_margin:.4f}")
print("contacts (gripper frame):\n", best.contacts.round(4))
region = best.ics()  # maximum inescapable region (thesis §4.4)
print(f"jaws may open from {region.delta0:.4f} to δ* = {region.delta_star:.4f}")

# Any mesh with .vertices and .faces works (a trimesh.Trimesh, or arrays):
v = np.array([[x, y, z] for x in (0, 3) for y in (0, 3) for z in (0, 2)], dtype=float)
hull = [[0, 2, 6, 4], [1, 5, 7, 3], [0, 4, 5, 1], [2, 3, 7, 6], [0, 1, 3, 2], [4, 6, 7, 5]]
box = ics.Part.from_arrays(v, hull, name="box")
print(f"box: {ics.grasps(box, grid=5).counts.grasps} grasps")

# In-hand manipulation (ch. 4): the ICSU planner (§4.5), as `ics manipulate`;
# endpoints are node ids or (x, y, θ) configurations.
hand = ics.plan("tetrahedron", 0, 40, grid=4, heights=6)
print(f"in-hand plan: {hand.moves} moves, {hand.counts.nodes} nodes, first pins {hand.steps[0].pins}")

# Modular fixtures (ch. 3), streamed: each one is a line of `ics fixture --jsonl`.
with ics.fixtures("tetrahedron", grid=2, heights=3) as stream:
    first = next(stream)
    print(f"first fixture: faces {first.faces}, margin {first.immobility_margin:.4f}")
assert json.loads(first.to_json())["faces"] == list(first.faces)

# Three disc robots (ch. 5-6): a cage, a plan, capture discs.
cage = ics.robots.grasp("triangle", robot_radius=31)
plan = ics.robots.plan("triangle", robot_radius=31, start=(0, 0, 0), goal=(300, 100, 1.2))
discs = ics.robots.micad("triangle", robot_radius=31, edges=(0, 1, 2))
print(f"triangle: δ* = {cage.delta_star:.3f}, plan of {plan.counts.steps} steps, capture discs of radius {discs.radius:.3f}")

# Jamming under friction (ch. 7): the range of orientations where a push can jam.
jam = ics.jamming("triangle", friction_angle=20)
print(f"jamming range [{np.degrees(jam.theta_cw):.2f}°, {np.degrees(jam.theta_ccw):.2f}°] ({jam.method})")
try:
    ics.four_robots("triangle", friction_angle=29, grid=3)
except ics.NoPlanError as e:  # no jam-free placement: the CLI's exit code 3
    print(f"four robots: {e}")

# to_json() is exactly what `ics robots plan ... --json` (`ics manipulate ... --json`) prints.
assert json.loads(plan.to_json())["command"] == "robots plan"
assert json.loads(hand.to_json())["command"] == "manipulate"
assert report.counts.grasps == len(report.grasps) > 0
