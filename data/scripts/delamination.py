"""sfrc-post `delamination` plot: force and crack length against the reported displacement, the
DEM runs in colour, the LEFM reference in black, one row of panels per test. Reads plot.json
({"panels": [{"test", "x_label", "force_label", "reference": CSV, "runs": [names]}], "title",
optionally "trade": [{"name", "wall_seconds", error figures}]}) and the CSV files it names
(<run>-curve.csv per run). With "trade" (two runs or more with wall times) it also draws
trade.png: each run's errors against its wall time, the speed/accuracy trade."""
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(name):
    return list(csv.DictReader(open(name)))


def col(rows, key, scale=1.0):
    return [float(r[key]) * scale if r[key] else float("nan") for r in rows]


args = json.load(open("plot.json"))
panels = args["panels"]
fig, axes = plt.subplots(len(panels), 2, figsize=(11, 4 * len(panels)), squeeze=False)
for (left, right), p in zip(axes, panels):
    rows = load(p["reference"])
    x = col(rows, "displacement_m", 1e3)
    left.plot(x, col(rows, "force_N"), "k-", lw=1.5, zorder=3, label="LEFM reference")
    right.plot(x, col(rows, "crack_length_m", 1e3), "k-", lw=1.5, zorder=3, label="LEFM reference")
    for i, name in enumerate(p["runs"]):
        rows = load(name + "-curve.csv")
        x = col(rows, "displacement_m", 1e3)
        style = dict(color="C%d" % i, marker="o", markersize=3, lw=1, markevery=max(1, len(rows) // 40), label=name)
        left.plot(x, col(rows, "force_N"), **style)
        right.plot(x, col(rows, "crack_length_m", 1e3), **style)
    left.set_xlabel(p["x_label"])
    left.set_ylabel(p["force_label"])
    right.set_xlabel(p["x_label"])
    right.set_ylabel("crack length from the load line, a (mm)")
    for ax in (left, right):
        ax.set_title(p["test"])
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
if args.get("title"):
    fig.suptitle(args["title"])
fig.tight_layout()
fig.savefig("delamination.png", dpi=120)

trade = args.get("trade")
if trade:
    trade = sorted(trade, key=lambda p: p["wall_seconds"])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    t = [p["wall_seconds"] for p in trade]
    for key, label, marker in (("force_rms", "RMS F / F_peak", "o"), ("crack_length_rms", "RMS a / a0", "s"),
                               ("peak_force_error", "|peak F error|", "^"), ("growth_onset_error", "|growth onset error|", "v")):
        ax.plot(t, [100 * abs(p[key]) if p[key] is not None else float("nan") for p in trade], marker=marker, label=label)
    for p in trade:
        ax.annotate(p["name"], (p["wall_seconds"], 100 * abs(p["force_rms"])), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    ax.set_xscale("log")
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel("error against the reference (%)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    if args.get("title"):
        ax.set_title(args["title"] + ": error against time", fontsize=9)
    fig.tight_layout()
    fig.savefig("trade.png", dpi=120)
