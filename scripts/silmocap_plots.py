"""Plots for silmocap sweeps and runs, called by scripts/plots.

Inputs are folders: a sweep folder (contains sweep.csv, made by `silmocap sweep`) or a run folder
(contains frames.csv and summary.json, made by `silmocap run`). Outputs (PNG, in --out):
  <sweep>_<metric>_vs_<key>.png   metric vs swept value, one line per sequence (mean over the
                                  other swept keys when the sweep is a grid)
  <sweep>_time_vs_<key>.png       solver time per frame vs a division count
  <name>_inputs_vs_mpjae.png      user inputs vs MPJAE for ours, ours_auto and the Taylor baseline
  <run>_mpjae_over_time.png       per-frame joint-angle error with the key frames marked
Only the standard library and matplotlib are used.
"""
import argparse
import csv
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SWEEP_METRICS = [
    ("methods.ours.mpjae_deg.mean", "MPJAE, ours (deg)"),
    ("methods.ours.joint2d_err_pct_height.median", "2D joint error, ours (% height)"),
    ("methods.ours.pa_mpjpe_pct_height.mean", "PA-MPJPE, ours (% height)"),
    ("methods.taylor.mpjae_deg.mean", "MPJAE, Taylor baseline (deg)"),
]
METHODS = [("ours_auto", "ours, automatic"), ("ours", "ours, simulated user"),
           ("taylor", "Taylor baseline")]



def save(fig, path, written):
    """Writes a figure atomically (temporary file, then rename) and closes it."""
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)
    plt.close(fig)
    written.append(path)

def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def safe(name):
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def swept_keys(header):
    """Columns between `sequence` and the first metric column (`frames`)."""
    start = header.index("sequence") + 1
    end = header.index("frames")
    return header[start:end]


def plot_sweep(folder, out, written):
    rows = read_csv(os.path.join(folder, "sweep.csv"))
    if not rows:
        print(f"plots: {folder}/sweep.csv has no finished runs", file=sys.stderr)
        return
    header = list(rows[0].keys())
    keys = swept_keys(header)
    tag = safe(os.path.basename(os.path.normpath(folder)))
    for key in keys:
        metrics = list(SWEEP_METRICS)
        if "divisions" in key:
            metrics.append(("methods.ours.time_ms_per_frame", "solver time per frame, ours (ms)"))
        for metric, label in metrics:
            series = defaultdict(lambda: defaultdict(list))
            for r in rows:
                x, y = number(r.get(key)), number(r.get(metric))
                if x is not None and y is not None:
                    series[r["sequence"]][x].append(y)
            if not series:
                continue
            fig, ax = plt.subplots(figsize=(6, 4))
            for seq in sorted(series):
                xs = sorted(series[seq])
                ax.plot(xs, [sum(series[seq][x]) / len(series[seq][x]) for x in xs], marker="o",
                        label=seq)
            ax.set_xlabel(key)
            ax.set_ylabel(label)
            others = [k for k in keys if k != key]
            title = f"{label} vs {key}"
            if others:
                title += "\n(mean over " + ", ".join(others) + ")"
            ax.set_title(title, fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend()
            kind = "time" if metric.endswith("time_ms_per_frame") else safe(metric)
            path = os.path.join(out, f"{tag}_{kind}_vs_{safe(key)}.png")
            save(fig, path, written)
    plot_tradeoff([(r["sequence"], {m: number(r.get(f"methods.{m}.inputs")) for m, _ in METHODS},
                    {m: number(r.get(f"methods.{m}.mpjae_deg.mean")) for m, _ in METHODS})
                   for r in rows], os.path.join(out, f"{tag}_inputs_vs_mpjae.png"), written)


def plot_tradeoff(points, path, written):
    """User inputs (x) against MPJAE (y): the trade-off the paper argues (Sec. 4)."""
    fig, ax = plt.subplots(figsize=(6, 4))
    any_point = False
    for method, label in METHODS:
        xs, ys = [], []
        for _, inputs, mpjae in points:
            if inputs.get(method) is not None and mpjae.get(method) is not None:
                xs.append(inputs[method])
                ys.append(mpjae[method])
        if xs:
            any_point = True
            ax.scatter(xs, ys, label=label, alpha=0.7)
    if not any_point:
        plt.close(fig)
        return
    ax.set_xlabel("user inputs")
    ax.set_ylabel("MPJAE (deg)")
    ax.set_title("User effort vs 3D accuracy")
    ax.grid(True, alpha=0.3)
    ax.legend()
    save(fig, path, written)


def plot_run(folder, out, written, tradeoff_points):
    rows = read_csv(os.path.join(folder, "frames.csv"))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    name = summary.get("name", os.path.basename(os.path.normpath(folder)))
    fig, ax = plt.subplots(figsize=(8, 4))
    keyframes = sorted({int(float(r["frame"])) for r in rows if r.get("keyframe") in ("1", "1.0")})
    for method, label in METHODS:
        pts = [(number(r["frame"]), number(r.get("mpjae_deg"))) for r in rows if r["method"] == method]
        pts = [(x, y) for x, y in pts if x is not None and y is not None]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], label=label, linewidth=1.2)
    for i, k in enumerate(keyframes):
        ax.axvline(k, color="grey", alpha=0.3, linewidth=0.8, label="key frame" if i == 0 else None)
    ax.set_xlabel("frame")
    ax.set_ylabel("MPJAE (deg)")
    ax.set_title(f"{name}: joint-angle error per frame")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    path = os.path.join(out, f"{safe(name)}_mpjae_over_time.png")
    save(fig, path, written)
    methods = summary.get("methods", {})
    tradeoff_points.append((name, {m: methods.get(m, {}).get("inputs") for m, _ in METHODS},
                            {m: methods.get(m, {}).get("mpjae_deg.mean") for m, _ in METHODS}))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folders", nargs="+", help="sweep folders and/or run folders")
    parser.add_argument("--out", required=True, help="output folder for the PNG files")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    written, run_points = [], []
    for folder in args.folders:
        if os.path.isfile(os.path.join(folder, "sweep.csv")):
            plot_sweep(folder, args.out, written)
        elif os.path.isfile(os.path.join(folder, "frames.csv")):
            plot_run(folder, args.out, written, run_points)
        else:
            print(f"plots: {folder}: neither a sweep folder (sweep.csv) nor a run folder "
                  f"(frames.csv)", file=sys.stderr)
            return 2
    if run_points:
        plot_tradeoff(run_points, os.path.join(args.out, "runs_inputs_vs_mpjae.png"), written)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
