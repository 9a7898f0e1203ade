"""sfrc-post `series` plot: every column of each series CSV against its first column. Reads
plot.json ({"x": "series/time", "files": [{"csv": "series_0.csv", "label": "run.h5"}, ...]})."""
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

args = json.load(open("plot.json"))
fig, ax = plt.subplots(figsize=(6, 4))
for f in args["files"]:
    rows = list(csv.reader(open(f["csv"])))
    head, rows = rows[0], rows[1:]
    for k in range(1, len(head)):
        ax.plot([float(r[0]) for r in rows], [float(r[k]) if r[k] else float("nan") for r in rows],
                label=f["label"] + " " + head[k])
ax.set_xlabel(args["x"])
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("series.png", dpi=120)
