"""Draws the units' icon, assets/model.png (packaged as model.png in the FMI
2.0 FMUs and terminalsAndIcons/icon.png in the FMI 3.0 ones): a canard
rocket climbing along its commanded line. Run with the test venv's Python:

    fmu-test/.venv/bin/python scripts/icon.py
"""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon

OUT = Path(__file__).resolve().parent.parent / "assets" / "model.png"


def body(theta, length=1.0, radius=0.06):
    """The rocket's outline along the x axis (tail at 0), turned by theta."""
    nose = [(length, 0.0)]
    top = [(0.0, radius), (0.78 * length, radius), (0.93 * length, 0.45 * radius)]
    shape = top + nose + [(x, -y) for x, y in reversed(top)]
    fins = [[(0.0, radius), (0.0, 3.2 * radius), (0.16 * length, radius)]]
    fins.append([(x, -y) for x, y in fins[0]])
    canards = [[(0.66 * length, radius), (0.7 * length, 2.0 * radius), (0.74 * length, radius)]]
    canards.append([(x, -y) for x, y in canards[0]])
    c, s = np.cos(theta), np.sin(theta)
    turn = lambda pts: [(0.12 + x * c - y * s, 0.2 + x * s + y * c) for x, y in pts]
    return turn(shape), [turn(f) for f in fins], [turn(f) for f in canards]


def main():
    theta = np.radians(30.0)
    fig = plt.figure(figsize=(2.56, 2.56), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, 1.2)
    ax.set_ylim(0, 1.2)
    ax.axis("off")
    fig.patch.set_facecolor("#f4f6fb")
    xs = np.array([0.0, 1.2])
    ax.plot(xs, 0.2 + (xs - 0.12) * np.tan(theta), color="#2b6cb0", lw=3, ls=(0, (4, 2)))
    shape, fins, canards = body(theta, 0.95)
    ax.add_patch(Polygon(shape, closed=True, fc="#e2e8f0", ec="#1a202c", lw=2))
    for f in fins:
        ax.add_patch(Polygon(f, closed=True, fc="#4a5568", ec="#1a202c", lw=1.5))
    for f in canards:
        ax.add_patch(Polygon(f, closed=True, fc="#e53e3e", ec="#1a202c", lw=1.5))
    ax.text(0.06, 1.06, "β(t)", fontsize=26, color="#e53e3e", weight="bold", va="center")
    fig.savefig(OUT, dpi=100, facecolor=fig.get_facecolor())
    print(OUT)


if __name__ == "__main__":
    main()
