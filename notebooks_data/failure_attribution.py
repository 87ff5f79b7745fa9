"""Failure study figure: for each stage, the share of failed trials each counterfactual
controller rescues (up) and the share of successful trials it breaks (down), from the
summary.json that `causact study failures` writes.

Usage: /usr/bin/python3 failure_attribution.py SUMMARY_JSON OUT_PNG
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(summary_path, out_path):
    with open(summary_path) as f:
        summary = json.load(f)
    names = summary["counterfactual_order"]
    stages = [s for s in ("reach", "simple", "causative") if s in summary["stages"]]
    fig, axes = plt.subplots(1, len(stages), figsize=(4.2 * len(stages), 4.2), sharey=True,
                             squeeze=False)
    colours = plt.cm.tab10.colors
    for ax, stage in zip(axes[0], stages):
        s = summary["stages"][stage]
        cf = s["counterfactuals"]
        rescued = [100 * (cf[n]["rescued_share"] or 0) for n in names]
        broken = [-100 * (cf[n]["broken_share"] or 0) for n in names]
        x = range(len(names))
        ax.bar(x, rescued, color=[colours[i % 10] for i in x], label="failures rescued")
        ax.bar(x, broken, color=[colours[i % 10] for i in x], alpha=0.45, hatch="//",
               label="successes broken")
        ax.axhline(0, color="black", linewidth=0.8)
        ax.set_xticks(list(x))
        ax.set_xticklabels(names, rotation=35, ha="right")
        ax.set_title(f"{stage}: {s['failures']} of {s['trials']} trials failed")
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("% of failures rescued (up)\n% of successes broken (down)")
    axes[0][0].legend(loc="lower left", fontsize=8)
    fig.suptitle("Failure study: counterfactual re-runs of every evaluation trial")
    fig.tight_layout()
    fig.savefig(out_path, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
