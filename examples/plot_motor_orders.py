#!/usr/bin/env python3
"""Draw the firmware motor orders printed by examples/motor_orders (from the library's own
layout tables, models/rotor_layouts.hpp): each vehicle seen from above, nose up, with its motor
numbers and spins as the firmware writes them.

Usage: python3 examples/plot_motor_orders.py [motor_orders.csv] [docs/images/motor_orders.png]
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch  # noqa: E402

TITLES = {
    "kPx4QuadX": "PX4 quad X",
    "kPx4QuadPlus": "PX4 quad +",
    "kPx4HexaX": "PX4 hexa X",
    "kPx4OctoX": "PX4 octo X",
    "kArduPilotQuadX": "ArduPilot quad X",
    "kBetaflightQuadX": "Betaflight quad X (props in)",
    "kCrazyflieQuadX": "Crazyflie 2.x (M1..M4)",
}


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "motor_orders.csv"
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/images/motor_orders.png"
    layouts = {}
    with open(src, newline="") as f:
        for r in csv.DictReader(f):
            layouts.setdefault(r["layout"], []).append(
                (int(r["motor"]), float(r["azimuth_deg"]), r["spin"]))
    fig, axes = plt.subplots(2, 4, figsize=(13, 6.8))
    for ax, (name, motors) in zip(axes.flat, layouts.items()):
        ax.set_aspect("equal")
        ax.set_xlim(-1.5, 1.5)
        ax.set_ylim(-1.5, 1.5)
        ax.axis("off")
        ax.set_title(TITLES.get(name, name), fontsize=10)
        # Seen from above, nose up: FRD x (forward) is up the page, y (right) to the right.
        ax.add_patch(FancyArrowPatch((0, -0.05), (0, 0.5), arrowstyle="-|>", mutation_scale=12,
                                     color="0.4", zorder=3))
        ax.text(0.06, 0.18, "front", ha="left", fontsize=7, color="0.4")
        for number, azimuth, spin in motors:
            a = math.radians(azimuth)
            x, y = math.sin(a), math.cos(a)  # page coordinates: right, up
            ax.plot([0, x], [0, y], color="0.75", lw=2, zorder=1)
            color = "tab:red" if spin == "CW" else "tab:blue"
            ax.add_patch(plt.Circle((x, y), 0.3, fill=False, color=color, lw=1.5))
            # A spin arrow on the rotor disc: clockwise or counter-clockwise seen from above.
            t0, t1 = (100, 20) if spin == "CW" else (20, 100)
            ax.add_patch(FancyArrowPatch(
                (x + 0.3 * math.cos(math.radians(t0)), y + 0.3 * math.sin(math.radians(t0))),
                (x + 0.3 * math.cos(math.radians(t1)), y + 0.3 * math.sin(math.radians(t1))),
                connectionstyle="arc3,rad=%.2f" % (-0.4 if spin == "CW" else 0.4),
                arrowstyle="-|>", mutation_scale=9, color=color))
            ax.text(x, y, str(number), ha="center", va="center", fontsize=11, weight="bold")
            ax.text(x, y - 0.42, spin, ha="center", va="center", fontsize=7, color=color)
    for ax in list(axes.flat)[len(layouts):]:
        ax.axis("off")
    fig.suptitle("Firmware motor numbers and spins, seen from above (nose up); "
                 "red CW, blue CCW", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
