#!/usr/bin/python3
"""Figure-7-style bar chart: success rates at seen and unseen locations, ours beside the paper's.

Usage: /usr/bin/python3 figure7.py SUMMARY_JSON OUT_PNG

Reads a causact summary.json (evaluate or curriculum) and draws, for each evaluated stage,
bars for the seen and unseen locations; for simple and causative actions the paper's values
(Lee-Hand & Knott 2015, Figure 7) stand beside ours. Rates are percentages over locations.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PAPER = {  # Figure 7 of the paper [%]
    "simple": {"seen": 86.25, "unseen": 81.2},
    "causative": {"seen": 86.7, "unseen": 83.8},
}
LABELS = {"reach": "reach (touch)", "simple": "simple actions", "causative": "causative actions"}


def main(summary_path, out_path):
    with open(summary_path) as f:
        summary = json.load(f)
    stages = [s for s in ("reach", "simple", "causative") if s in summary]
    if not stages:
        raise SystemExit(f"{summary_path}: no evaluated stage")
    fig, ax = plt.subplots(figsize=(2.6 + 2.2 * len(stages), 3.8), dpi=120)
    width = 0.2
    colours = {"ours seen": "#1f5fa8", "ours unseen": "#7fb0e6",
               "paper seen": "#7a7a7a", "paper unseen": "#c4c4c4"}
    for i, stage in enumerate(stages):
        bars = [("ours seen", summary[stage].get("seen")), ("ours unseen", summary[stage].get("unseen"))]
        if stage in PAPER:
            bars += [("paper seen", PAPER[stage]["seen"] / 100), ("paper unseen", PAPER[stage]["unseen"] / 100)]
        offset = -(len(bars) - 1) * width / 2
        for k, (name, value) in enumerate(bars):
            if value is None:
                continue
            x = i + offset + k * width
            ax.bar(x, 100 * value, width, color=colours[name], label=name)
            ax.text(x, 100 * value + 1, f"{100 * value:.4g}", ha="center", va="bottom", fontsize=7)
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=7, loc="upper center", ncol=4)
    ax.set_xticks(range(len(stages)))
    ax.set_xticklabels([LABELS[s] for s in stages])
    ax.set_ylim(0, 122)
    ax.set_ylabel("success rate over locations [%]")
    p = summary.get("p_values", {})
    notes = [f"{s}: seen>unseen p={p[s + '_seen_gt_unseen']:.3g}" for s in stages
             if p.get(s + "_seen_gt_unseen") is not None]
    if p.get("simple_vs_causative") is not None:
        notes.append(f"simple vs causative p={p['simple_vs_causative']:.3g}")
    ax.set_title("; ".join(notes), fontsize=7)
    fig.tight_layout()
    fig.savefig(out_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
