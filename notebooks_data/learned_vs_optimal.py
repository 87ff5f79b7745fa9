#!/usr/bin/python3
"""Figures of a learned-versus-optimal study (causact study learned-vs-optimal).

Usage:
  /usr/bin/python3 learned_vs_optimal.py STUDY_DIR action SLUG "ACTION" OUT_PNG
  /usr/bin/python3 learned_vs_optimal.py STUDY_DIR summary OUT_PNG

action: for one action, at every location where the learned trial touched its object, the joint
angles against time, the palm's path from above and its speed against time over the time to
contact, learned (solid) against effort-optimal (dashed) and torque-change-optimal (dotted), one
colour per location (trajectories/SLUG__*.csv). summary: per action, the learned movement's effort
and torque change over those of its optimal counterpart (comparison.csv), and the log
dimensionless jerk of learned and optimal palm paths.
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

SOURCES = (("learned", "-", "learned"), ("effort", "--", "effort-optimal"),
           ("torque_change", ":", "torque-change-optimal"))
JOINTS = ("shoulder azimuth", "shoulder pitch", "elbow")


def action_figure(study, slug, label, out):
    files = sorted(glob.glob(os.path.join(study, "trajectories", slug + "__*.csv")))
    if not files:
        raise SystemExit(f"{study}: no trajectories for {slug}")
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5), dpi=110)
    colours = plt.cm.tab20(np.linspace(0, 1, max(len(files), 2)))
    for colour, path in zip(colours, files):
        location = os.path.basename(path)[len(slug) + 2:-4].split("__")[0]
        ts = pd.read_csv(path)
        for who, style, _ in SOURCES:
            if who + "_q1" not in ts:
                continue
            for j in range(3):
                axes[0][j].plot(ts["t"], ts[f"{who}_q{j + 1}"], style, color=colour, lw=1.2)
            axes[1][0].plot(ts[who + "_x"], ts[who + "_y"], style, color=colour, lw=1.2)
            axes[1][1].plot(ts["t"] / ts["t"].iloc[-1], ts[who + "_speed"], style, color=colour, lw=1.2,
                            label=location if who == "learned" else None)
    for j in range(3):
        axes[0][j].set_title(JOINTS[j])
        axes[0][j].set_xlabel("time [s]")
        axes[0][j].set_ylabel("angle [rad]")
    axes[1][0].set_title("palm centre from above")
    axes[1][0].set_xlabel("x (forward) [m]")
    axes[1][0].set_ylabel("y (left) [m]")
    axes[1][0].set_aspect("equal", adjustable="datalim")
    axes[1][1].set_title("palm speed")
    axes[1][1].set_xlabel("time / time to contact [1]")
    axes[1][1].set_ylabel("speed [m/s]")
    axes[1][1].legend(fontsize=6, ncol=2, title="location", title_fontsize=7)
    # the line styles, and the medians of this action
    ax = axes[1][2]
    ax.axis("off")
    for k, (_, style, name) in enumerate(SOURCES):
        ax.plot([0.05, 0.25], [0.92 - 0.08 * k] * 2, style, color="k", transform=ax.transAxes)
        ax.text(0.3, 0.92 - 0.08 * k, name, va="center", transform=ax.transAxes, fontsize=9)
    comparison = pd.read_csv(os.path.join(study, "comparison.csv"))
    rows = comparison[(comparison["action"] == label) & (comparison["matched"] == 1)]
    lines = []
    for cost in ("effort", "torque-change"):
        c = rows[rows["cost"] == cost]
        if len(c):
            lines.append(f"{cost}-optimal, {len(c)} trials: learned/optimal effort "
                         f"{c['effort_ratio'].median():.2f}, torque change {c['torque_change_ratio'].median():.2f}")
            lines.append(f"   path ratio {c['learned_path_ratio'].median():.3f} vs {c['optimal_path_ratio'].median():.3f}; "
                         f"LDLJ {c['learned_ldlj'].median():.2f} vs {c['optimal_ldlj'].median():.2f}")
            lines.append(f"   replays give the learned outcome: open loop {100 * c['open_loop_same'].mean():.0f} %, "
                         f"tracking {100 * c['tracking_same'].mean():.0f} %")
    ax.text(0.0, 0.6, "medians\n" + "\n".join(lines), va="top", transform=ax.transAxes, fontsize=7.5,
            family="monospace")
    fig.suptitle(f"{label}: learned against optimal movements, rest to first contact")
    fig.tight_layout()
    fig.savefig(out)


def summary_figure(study, out):
    comparison = pd.read_csv(os.path.join(study, "comparison.csv"))
    rows = comparison[(comparison["matched"] == 1) & (comparison["converged"] == 1)]
    actions = list(dict.fromkeys(comparison["action"]))
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8), dpi=110)
    for ax, (cost, column, title) in zip(axes[:2], (("effort", "effort_ratio", "effort ∫Στ² dt"),
                                                    ("torque-change", "torque_change_ratio",
                                                     "torque change ∫Στ̇² dt"))):
        data = [rows[(rows["action"] == a) & (rows["cost"] == cost)][column].values for a in actions]
        positions = [i for i, d in enumerate(data) if len(d)]
        ax.boxplot([data[i] for i in positions], positions=positions, widths=0.6)
        ax.set_yscale("log")
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.set_xticks(range(len(actions)))
        ax.set_xticklabels(actions, rotation=30, ha="right", fontsize=8)
        ax.set_ylabel("learned / optimal [1]")
        ax.set_title(f"{title}: learned over {cost}-optimal")
    ax = axes[2]
    effort = rows[rows["cost"] == "effort"]
    for k, (column, colour, name) in enumerate((("learned_ldlj", "#c33", "learned"),
                                                ("optimal_ldlj", "#2a7", "effort-optimal"))):
        data = [effort[effort["action"] == a][column].values for a in actions]
        positions = [i + (k - 0.5) * 0.35 for i, d in enumerate(data) if len(d)]
        parts = ax.boxplot([d for d in data if len(d)], positions=positions, widths=0.3, patch_artist=True)
        for box in parts["boxes"]:
            box.set_facecolor(colour)
        ax.plot([], [], color=colour, lw=6, label=name)
    ax.set_xticks(range(len(actions)))
    ax.set_xticklabels(actions, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("log dimensionless jerk [1] (higher: smoother)")
    ax.set_title("smoothness of the palm path to contact")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[2] == "action":
        action_figure(sys.argv[1], sys.argv[3], sys.argv[4], sys.argv[5])
    elif len(sys.argv) == 4 and sys.argv[2] == "summary":
        summary_figure(sys.argv[1], sys.argv[3])
    else:
        raise SystemExit(__doc__)
