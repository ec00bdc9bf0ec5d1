#!/usr/bin/env python3
"""Plots model 1's contact forces around the collision in the paper's Case A
and Case B (the paper's Fig. 9 and Fig. 11), in both contact formulations.

Usage: docs/plot_cases.py OUT_DIR
  where OUT_DIR holds the runs of scenarios case-a, case-a-paper, case-b and
  case-b-paper made at a 1 kHz output rate, e.g.
    for c in case-a case-a-paper case-b case-b-paper; do
      sed 's/^)$/    output_rate_hz: 1000.0,\\n)/' scenarios/$c.ron > scenarios/.$c-1khz.ron
      cargo run --release -- run scenarios/.$c-1khz.ron -q --out OUT_DIR/$c
    done
Needs matplotlib. Writes docs/case-a-forces.png and docs/case-b-forces.png.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = [
    ("model-1.head_force_fb_n", "head, forward-backward"),
    ("model-1.head_force_lr_n", "head, left-right"),
    ("model-1.hip_force_fb_n", "hip, forward-backward"),
    ("model-1.hip_force_lr_n", "hip, left-right"),
]


def read(path, t0, t1):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if t0 <= float(r["t_s"]) <= t1]
    t = [float(r["t_s"]) for r in rows]
    return t, {c: [float(r[c]) for r in rows] for c, _ in COLUMNS}


def plot(out, case, window, paper, target):
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for ax, run, title in zip(axes, [case, case + "-paper"], ["virtual work (default)", "paper formulation"]):
        t, series = read(os.path.join(out, run, "timeseries.csv"), *window)
        for column, label in COLUMNS:
            ax.plot(t, series[column], label=label, lw=1.0)
        ax.set_title(f"{case}: contact force on model 1, {title}")
        ax.set_ylabel("force (N), body frame")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("time (s)")
    fig.text(0.01, 0.005, paper, fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(target, dpi=110)


if __name__ == "__main__":
    out = sys.argv[1]
    here = os.path.dirname(os.path.abspath(__file__))
    plot(out, "case-a", (37.8, 40.5), "Paper (Fig. 9): peak forward-backward head 1672 N, hip 1296 N, contact at 38.3 s.",
         os.path.join(here, "case-a-forces.png"))
    plot(out, "case-b", (36.5, 44.5), "Paper (Fig. 11): peak forward-backward head 383 N, hip 222 N, contact about 37-44 s.",
         os.path.join(here, "case-b-forces.png"))
