"""Dynamics figure of one recorded trial (a `causact trial` directory, or any directory holding
its timeseries.csv and trial.json): joint angles against the active goal and the set-point with
the perturbation phases shaded; joint velocities; the torque terms per joint (PID, gravity,
velocity-dependent); the hand's path from above with the target; hand speed; skin force per
region over time; the object's coordinate with its event threshold.

Usage: /usr/bin/python3 plot_trial.py TRIAL_DIR OUT_PNG
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

JOINTS = ["shoulder azimuth", "shoulder pitch", "elbow"]


PERTURBATIONS = 0  # set from trial.json: phases below it hold a perturbation


def shade_phases(ax, d):
    """Shades the samples whose phase holds a perturbation (phase < the perturbation count)."""
    phase = d["phase"].to_numpy()
    t = d["t"].to_numpy()
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or phase[i] != phase[start]:
            if phase[start] < PERTURBATIONS:
                ax.axvspan(t[start], t[i - 1], color="0.9" if phase[start] == 0 else "0.8",
                           zorder=0)
            start = i


def title_of(trial):
    spec, out = trial["spec"], trial["outcome"]
    n = len(spec["perturbations_rad"])
    kind = "plain reach" if n == 0 else ("perturbed reach (Δ)" if n == 1 else "Δ1 then Δ2")
    x, y = spec["at_m"]
    event = out["event"]["event"] or "no event"
    failure = f", failed: {out['failure']}" if out["failure"] else ""
    return (f"{spec['object']} at ({x:.3f}, {y:.3f}) m, {kind}: tactile {out['tactile']['class']} "
            f"(score {out['tactile']['score']:.2f}), {event}{failure}")


def main(trial_dir, out_path):
    d = pd.read_csv(os.path.join(trial_dir, "timeseries.csv"))
    with open(os.path.join(trial_dir, "trial.json")) as f:
        trial = json.load(f)
    global PERTURBATIONS
    PERTURBATIONS = len(trial["spec"]["perturbations_rad"])
    t = d["t"]
    fig = plt.figure(figsize=(16, 14))
    grid = fig.add_gridspec(4, 3)
    ax = [[fig.add_subplot(grid[r, c]) for c in range(3)] for r in range(3)]
    colours = plt.cm.tab10.colors
    # joint angles, goals and set-points
    for j in range(3):
        a = ax[0][j]
        shade_phases(a, d)
        a.plot(t, d[f"q{j + 1}"], color=colours[0], label="angle q")
        a.plot(t, d[f"goal{j + 1}"], color=colours[1], linestyle="--", label="active goal")
        a.plot(t, d[f"set_point{j + 1}"], color=colours[2], linestyle=":", label="set-point")
        a.set_title(JOINTS[j])
        a.set_xlabel("time [s]")
        a.set_ylabel("angle [rad]")
    ax[0][0].legend(fontsize=8)
    # torque terms per joint
    for j in range(3):
        a = ax[1][j]
        shade_phases(a, d)
        a.plot(t, d[f"tau_pid{j + 1}"], color=colours[3], label="PID")
        a.plot(t, d[f"tau_gravity{j + 1}"], color=colours[4], label="gravity")
        a.plot(t, d[f"tau_coriolis{j + 1}"], color=colours[5], label="velocity-dependent (−C)")
        a.axhline(0, color="black", linewidth=0.6)
        a.set_title(f"{JOINTS[j]}: torque terms")
        a.set_xlabel("time [s]")
        a.set_ylabel("torque [N·m]")
    ax[1][0].legend(fontsize=8)
    # joint velocities
    a = ax[2][0]
    shade_phases(a, d)
    for j in range(3):
        a.plot(t, d[f"u{j + 1}"], color=colours[j], label=f"{JOINTS[j]} rate")
    a.set_xlabel("time [s]")
    a.set_ylabel("joint rate [rad/s]")
    a.set_title("joint velocities")
    a.legend(fontsize=8)
    # hand speed
    a = ax[2][2]
    shade_phases(a, d)
    dt = np.gradient(t.to_numpy())
    speed = np.sqrt(sum(np.gradient(d[c].to_numpy()) ** 2 for c in ("hand_x", "hand_y", "hand_z")))
    a.plot(t, speed / np.where(dt > 0, dt, 1), color="black", linewidth=1.2)
    a.set_xlabel("time [s]")
    a.set_ylabel("palm speed [m/s]")
    a.set_title("hand speed")
    # hand path from above, with the target
    a = ax[2][1]
    sc = a.scatter(d["hand_x"], d["hand_y"], c=t, cmap="viridis", s=6)
    x, y = trial["spec"]["at_m"]
    radius = 0.03
    for o in trial["model"]["objects"]:
        if o["name"] == trial["spec"]["object"] and "radius" in o["parameters"]:
            radius = o["parameters"]["radius"]["value"]
    a.add_patch(plt.Circle((x, y), radius, color="tab:red", alpha=0.4, label="target"))
    a.plot([0], [0], marker="+", color="black", markersize=12, label="below the shoulder")
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x (forward) [m]")
    a.set_ylabel("y (left) [m]")
    a.set_title("palm centre from above (colour: time [s])")
    fig.colorbar(sc, ax=a, fraction=0.046)
    a.legend(fontsize=8, loc="lower left")
    # skin force per region over time
    a = fig.add_subplot(grid[3, 0:2])
    regions = [c for c in d.columns if c.startswith("object_force_")]
    forces = d[regions].to_numpy().T
    if forces.size and forces.max() > 0:
        im = a.imshow(forces, aspect="auto", origin="lower", cmap="magma",
                      extent=[t.iloc[0], t.iloc[-1], -0.5, len(regions) - 0.5])
        fig.colorbar(im, ax=a, fraction=0.046, label="force from the object [N]")
    a.set_yticks(range(len(regions)))
    a.set_yticklabels([r[len("object_force_"):] for r in regions], fontsize=6)
    a.set_xlabel("time [s]")
    a.set_title("skin force per region, from the object")
    # the object's coordinate and its event threshold
    a = fig.add_subplot(grid[3, 2])
    shade_phases(a, d)
    a.plot(t, d["object_displacement"], color=colours[0], label="event magnitude")
    a.set_xlabel("time [s]")
    a.set_ylabel("displacement [rad or m]")
    a.set_title(f"{trial['spec']['object']}: its coordinate")
    threshold = None
    for o in trial["model"]["objects"]:
        if o["name"] == trial["spec"]["object"] and o.get("event"):
            threshold = o["event_threshold"]
    if threshold is not None:
        a.axhline(threshold, color=colours[3], linestyle="--", linewidth=1, label="event threshold")
    a.legend(fontsize=8)
    fig.suptitle(title_of(trial) + "\n(shaded: a perturbation is on; darker: Δ2)")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
