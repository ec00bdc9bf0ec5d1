"""Case B's hip force on model 1, at the fixed step and with step control.

    python3 docs/plot_step_control.py [QUAKESWAY_BINARY]

Runs scenarios/case-b.ron as shipped (step control, coarse_dt_secs 5e-3 s)
and with coarse_dt_secs None (the fixed 1e-4 s step), both written at 200 Hz,
and plots model 1's forward-backward hip force from both, and their
difference, to docs/step-control.png.
"""

import csv
import pathlib
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
BINARY = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target/release/quakesway")


def run(scenario: pathlib.Path, out: pathlib.Path) -> dict[float, float]:
    # Written at 200 Hz, once per coarse step.
    subprocess.run([BINARY, "run", str(scenario), "--out", str(out), "-q"], check=True)
    forces = {}
    with open(out / "timeseries.csv", newline="") as f:
        for row in csv.DictReader(f):
            forces[round(float(row["t_s"]), 4)] = float(row["model-1.hip_force_fb_n"])
    return forces


def main() -> None:
    text = (ROOT / "scenarios/case-b.ron").read_text()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        results = {}
        for name, coarse in [("step control (5e-3 s)", "Some(0.005)"), ("fixed step (1e-4 s)", "None")]:
            variant = re.sub(r"coarse_dt_secs: Some\(0\.005\)", f"coarse_dt_secs: {coarse}", text)
            variant = variant.replace("Scenario(", "Scenario(\n    output_rate_hz: 200.0,", 1)
            variant = variant.replace('File("../layouts/', f'File("{ROOT}/layouts/')
            path = tmp / f"{len(results)}.ron"
            path.write_text(variant)
            results[name] = run(path, tmp / f"out-{len(results)}")
    (a_name, a), (b_name, b) = results.items()
    times = sorted(t for t in a if 36.5 <= t <= 44.5 and t in b)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, height_ratios=[3, 1])
    top.plot(times, [b[t] for t in times], label=b_name, linewidth=2.5, color="#999999")
    top.plot(times, [a[t] for t in times], label=a_name, linewidth=1.0, color="#d62728")
    top.set_ylabel("model 1 hip force, forward-backward (N)")
    top.legend()
    top.set_title("Case B: the overtaking contact (scenarios/case-b.ron)")
    bottom.plot(times, [a[t] - b[t] for t in times], color="#1f77b4", linewidth=1.0)
    bottom.set_ylabel("difference (N)")
    bottom.set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(ROOT / "docs/step-control.png", dpi=100)
    print("docs/step-control.png")


if __name__ == "__main__":
    main()
