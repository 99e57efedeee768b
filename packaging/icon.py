"""Draws snakesim's icon (packaging/snakesim.svg and packaging/snakesim.png, 256 px): ten links of the snake
robot along a serpenoid curve, a failed joint red, the head orange. Run with Debian's python3 and matplotlib:
    /usr/bin/python3 packaging/icon.py
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
n, link = 10, 0.19
# Joint angles of a serpenoid shape phi_i = alpha sin(2 pi T i / n), heading theta_i summed from the tail.
alpha, T = 0.55, 1.2
theta, pts = -0.25, [(-0.85, -0.05)]
for i in range(n):
    x, y = pts[-1]
    pts.append((x + link * math.cos(theta), y + link * math.sin(theta)))
    theta += alpha * math.sin(2 * math.pi * T * (i + 0.5) / n) * 0.9
fig = plt.figure(figsize=(2.56, 2.56), dpi=100)
ax = fig.add_axes([0, 0, 1, 1])
ax.set_xlim(-1, 1)
ax.set_ylim(-1, 1)
ax.set_aspect("equal")
ax.axis("off")
ax.add_patch(FancyBboxPatch((-0.92, -0.92), 1.84, 1.84, boxstyle="round,pad=0,rounding_size=0.3", fc="#1f2430",
                            ec="none"))
cx = sum(p[0] for p in pts) / len(pts)
cy = sum(p[1] for p in pts) / len(pts)
pts = [(x - cx, y - cy) for x, y in pts]
for i in range(n):
    (x0, y0), (x1, y1) = pts[i], pts[i + 1]
    ax.plot([x0, x1], [y0, y1], color="#d08770" if i == n - 1 else "#88c0d0", lw=11, solid_capstyle="round")
for i in range(1, n):
    ax.plot(*pts[i], "o", ms=5.5, color="#bf616a" if i == 5 else "#eceff4", mec="none")
for ext in ("svg", "png"):
    fig.savefig(os.path.join(here, "snakesim." + ext), transparent=True, metadata={"Date": None} if ext == "svg" else {})
print("wrote", os.path.join(here, "snakesim.svg"), "and snakesim.png")
