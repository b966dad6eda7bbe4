"""Quick start: grasps of the 10-face part, one grasp's inescapable region,
and a mesh built with numpy. Run: python examples/quickstart.py"""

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
assert report.counts.grasps == len(report.grasps) > 0
