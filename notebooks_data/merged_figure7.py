#!/usr/bin/python3
"""Figure 7 over seeds: per configuration of a `causact merge` output, the mean success rate at
seen and unseen locations with its 95 % confidence interval over seeds, beside the paper's bars.

Usage: /usr/bin/python3 merged_figure7.py MERGED_JSON OUT_PNG
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGES = ("reach", "simple", "causative")


def main(merged_path, out_path):
    with open(merged_path) as f:
        merged = json.load(f)
    groups = merged["configurations"]
    paper = merged["paper_figure7"]
    bars = [(g["label"] + f" (n={g['runs']})", g["rates"]) for g in groups]
    stages = [s for s in STAGES if any(s + "/seen" in r for _, r in bars)]
    width = 0.8 / (2 * len(bars) + 2)
    fig, ax = plt.subplots(figsize=(3 + 2.6 * len(stages), 4.2), dpi=120)
    colours = plt.cm.tab10.colors
    for i, stage in enumerate(stages):
        k = 0
        for b, (label, rates) in enumerate(bars):
            for part, alpha in (("seen", 1.0), ("unseen", 0.55)):
                r = rates.get(f"{stage}/{part}")
                x = i - 0.4 + (k + 0.5) * width
                k += 1
                if r is None:
                    continue
                mean = 100 * r["mean"]
                err = [[mean - 100 * r["ci95"][0]], [100 * r["ci95"][1] - mean]]
                ax.bar(x, mean, width, color=colours[b % 10], alpha=alpha,
                       label=f"{label} {part}" if i == 0 or stage == stages[0] else None)
                ax.errorbar(x, mean, yerr=err, color="k", capsize=2, lw=0.8)
        for part, shade in (("seen", "#7a7a7a"), ("unseen", "#c4c4c4")):
            x = i - 0.4 + (k + 0.5) * width
            k += 1
            if stage in paper:
                ax.bar(x, 100 * paper[stage][part], width, color=shade,
                       label=f"paper {part}" if stage == "simple" else None)
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=7, loc="lower right")
    ax.set_xticks(range(len(stages)))
    ax.set_xticklabels(stages)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success rate [%]: mean, 95 % CI over seeds")
    fig.tight_layout()
    fig.savefig(out_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
