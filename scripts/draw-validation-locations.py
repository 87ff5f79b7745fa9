#!/usr/bin/python3
"""Draws the validation locations used to choose learner settings (learning/learner_config.h).

40 cylinder locations uniform in radius 0.30-0.47 m and azimuth -0.5...0.5 rad from the
shoulder (frame W, metres), each at least 3 cm from every unseen location of the built-in
locations (studies/locations.cpp), so that settings are never chosen on the evaluation's
unseen locations. Prints a locations CSV (name,x,y,set) for `causact evaluate --locations`.

    /usr/bin/python3 scripts/draw-validation-locations.py > validation.csv
"""
import math
import random

SEED = 20261215
COUNT = 40
MIN_GAP_M = 0.03
UNSEEN = [(r * math.cos(a), r * math.sin(a)) for r in (0.31, 0.39, 0.47) for a in (-0.22, 0.22)]


def main():
    rng = random.Random(SEED)
    chosen = []
    while len(chosen) < COUNT:
        r, a = rng.uniform(0.30, 0.47), rng.uniform(-0.5, 0.5)
        x, y = r * math.cos(a), r * math.sin(a)
        if all(math.hypot(x - ux, y - uy) >= MIN_GAP_M for ux, uy in UNSEEN):
            chosen.append((x, y))
    print("name,x,y,set")
    for i, (x, y) in enumerate(chosen, 1):
        print(f"val{i},{x:.4f},{y:.4f},validation")


if __name__ == "__main__":
    main()
