"""sfrc-post `bending` plot: force and the interface links' broken (solid) and damaged (dashed)
ratios against the loading line's deflection, one colour per run, the Timoshenko line k d of the
run's section up to the onset (never past the run's largest deflection, dotted), the Timoshenko
lines of the effective inputs' moduli up to the largest deflection (dash-dotted and dashed), the
paper's points in black; and one debonding map per run on the cut plane, the links coloured by
their final damage. Reads plot.json
({"runs": [{"name", "curve": CSV, "slope_timoshenko", "line_end", "largest_deflection",
"effective": [{"label", "slope"}]}], "maps": [{"name", "csv",
"png", "u_label", "v_label", "title"}], "reference": {"label", "force", "force_levels", "ratio",
"ratio_levels"} or null, "title"}) and the CSV files it names. Deflection in mm."""
import csv
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(name):
    return list(csv.DictReader(open(name)))


def col(rows, key, scale=1.0):
    return [float(r[key]) * scale if r[key] else float("nan") for r in rows]


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


STYLES = ["-.", (0, (5, 2)), (0, (1, 1, 4, 1)), (0, (8, 2, 1, 2)), (0, (3, 3))]

args = json.load(open("plot.json"))
ref = args.get("reference") or {}

fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
for i, run in enumerate(args["runs"]):
    rows = load(run["curve"])
    d = col(rows, "deflection_m", 1e3)
    colour = "C%d" % i
    marks = dict(marker="o", markersize=3, markevery=max(1, len(rows) // 40))
    left.plot(d, col(rows, "force_N"), color=colour, lw=1, label=run["name"], **marks)
    right.plot(d, col(rows, "broken_ratio", 100), color=colour, lw=1, label=run["name"] + " broken", **marks)
    right.plot(d, col(rows, "damaged_ratio", 100), color=colour, lw=1, ls="--", label=run["name"] + " damaged")
    k, end = run.get("slope_timoshenko"), run.get("line_end")
    if finite(k) and finite(end) and end > 0:
        left.plot([0, end * 1e3], [0, k * end], color=colour, ls=":", lw=1.2, label=run["name"] + " Timoshenko k d")
    end = run.get("largest_deflection")
    for j, line in enumerate(run.get("effective", [])):
        k = line.get("slope")
        if finite(k) and finite(end) and end > 0:
            left.plot([0, end * 1e3], [0, k * end], color=colour, ls=STYLES[j % len(STYLES)], lw=1.2,
                      label=run["name"] + " k d, " + line["label"])


def paper(ax, points, levels, scale):
    for p in points:
        ax.plot(p["d"] * 1e3, p["y"] * scale, "ks", markersize=6, zorder=4)
        ax.annotate(p["label"], (p["d"] * 1e3, p["y"] * scale), textcoords="offset points", xytext=(5, 5), fontsize=8)
    for p in levels:
        ax.axhline(p["y"] * scale, color="k", ls="-.", lw=0.8)
        ax.annotate(p["label"], (0, p["y"] * scale), xycoords=("axes fraction", "data"), textcoords="offset points",
                    xytext=(5, 3), fontsize=8)


if ref:
    paper(left, ref.get("force", []), ref.get("force_levels", []), 1.0)
    paper(right, ref.get("ratio", []), ref.get("ratio_levels", []), 100.0)
    left.plot([], [], "ks", label=ref.get("label", "paper"))
    right.plot([], [], "ks", label=ref.get("label", "paper"))
left.set_xlabel("deflection of the loading line (mm)")
left.set_ylabel("force on the loading line (N)")
right.set_xlabel("deflection of the loading line (mm)")
right.set_ylabel("interface links (%)")
for ax in (left, right):
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
if args.get("title"):
    fig.suptitle(args["title"])
fig.tight_layout()
fig.savefig("bending.png", dpi=120)
plt.close(fig)

for m in args.get("maps", []):
    rows = load(m["csv"])
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    s = ax.scatter(col(rows, "u_m", 1e3), col(rows, "v_m", 1e3), c=col(rows, "damage"), cmap="viridis_r",
                   vmin=0, vmax=1, s=25, edgecolors="k", linewidths=0.3)
    fig.colorbar(s, ax=ax, label="damage at the end (1: broken)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(m["u_label"])
    ax.set_ylabel(m["v_label"])
    ax.set_title(m["title"], fontsize=9)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(m["png"], dpi=120)
    plt.close(fig)
