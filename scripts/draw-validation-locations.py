#!/usr/bin/python3
"""Draws the validation locations used to choose learner settings (learning/learner_config.h).

40 cylinder locations uniform in radius 0.30-0.47 m and azimuth -0.5...0.5 rad from the
shoulder (frame W, metres), each at least 3 cm from every `unseen` location of LOCATIONS.csv
(the locations CSV a `causact train` or `curriculum` run writes, name,x,y,set), so that
settings are never chosen on the evaluation's unseen locations. Prints a locations CSV for
`causact evaluate --locations`.

    /usr/bin/python3 scripts/draw-validation-locations.py OUT/locations.csv > validation.csv
"""
import csv
import math
import random
import sys

SEED = 20261215
COUNT = 40
MIN_GAP_M = 0.03


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: draw-validation-locations.py LOCATIONS.csv")
    with open(sys.argv[1], newline="") as f:
        unseen = [(float(r["x"]), float(r["y"])) for r in csv.DictReader(f) if r["set"] == "unseen"]
    if not unseen:
        sys.exit(f"{sys.argv[1]}: no unseen locations")
    rng = random.Random(SEED)
    chosen = []
    while len(chosen) < COUNT:
        r, a = rng.uniform(0.30, 0.47), rng.uniform(-0.5, 0.5)
        x, y = r * math.cos(a), r * math.sin(a)
        if all(math.hypot(x - ux, y - uy) >= MIN_GAP_M for ux, uy in unseen):
            chosen.append((x, y))
    print("name,x,y,set")
    for i, (x, y) in enumerate(chosen, 1):
        print(f"val{i},{x:.4f},{y:.4f},validation")


if __name__ == "__main__":
    main()
