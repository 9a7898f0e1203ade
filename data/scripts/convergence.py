"""sfrc-post `convergence` plot: one panel per quantity against the swept parameter, error bars
over seeds, reference lines dashed. Reads convergence.csv, reference_lines.csv and plot.json
({"quantities": [...], "x": "voxels", "title": "..."}) from the working folder."""
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

args = json.load(open("plot.json"))
quantities = args["quantities"]
rows = list(csv.DictReader(open("convergence.csv")))
lines = list(csv.DictReader(open("reference_lines.csv")))
group_key = list(rows[0].keys())[0] if rows else "group"
x_key = args["x"]
fig, axes = plt.subplots(1, len(quantities), figsize=(5 * len(quantities), 4), squeeze=False)
for ax, q in zip(axes[0], quantities):
    dimensionless = q.startswith("nu") or q.startswith("@")
    scale = 1.0 if dimensionless else 1e-9
    for g in sorted(set(r[group_key] for r in rows)):
        pts = [r for r in rows if r[group_key] == g]
        xs = [float(r[x_key]) for r in pts]
        ys = [float(r[q + "_mean"]) * scale for r in pts]
        es = [float(r[q + "_sd"]) * scale if r[q + "_sd"] else 0.0 for r in pts]
        ax.errorbar(xs, ys, yerr=es, marker="o", capsize=3, label=(g or "sfrc"))
    for i, line in enumerate(lines):
        if line[q]:
            ax.axhline(float(line[q]) * scale, linestyle="--", color="C%d" % (i + 3), label=line["label"])
    ax.set_xlabel(x_key)
    ax.set_ylabel(q.lstrip("@") if dimensionless else q + " (GPa)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle(args["title"])
fig.tight_layout()
fig.savefig("convergence.png", dpi=120)
