#!/usr/bin/python3
"""Draws the validation locations used to choose learner settings (learning/learner_config.h).

40 cylinder locations uniform in radius 0.30-0.47 m and azimuth -0.5...0.5 rad from the
shoulder (frame W, metres), each at least 3 cm from every `unseen` location of LOCATIONS.csv
(the locations CSV a `causact train` or `curriculum` run writes, name,x,y,set), so that
settings are never chosen on the evaluation's unseen locations. Prints a locations CSV for
`causact evaluate --locations`.

With --min-seen-gap M, every location is also at least M metres from every `seen` location:
a set as far from the training locations as the unseen ones are: the default unseen locations
lie 7.7-10.4 cm from their nearest seen one, the default 40 validation locations 0.6-7.2 cm
(median 4.3 cm), so the default set flatters the unseen rates.

With --mirrored, 20 locations are drawn and each is followed by its mirror image across the
shoulder's vertical plane (x, -y), both keeping the gaps: a set balanced between the two
sides. The body is not mirror-symmetric about that plane (the hand has its thumb on one
side), and the sides differ: at the 40 far validation locations (--min-seen-gap 0.07, 25 of
them at y < 0) the six default seeds' simple stages grasp in 73.6 % of trials at y < 0 and 47.8 % at y > 0
(slap 61.6 and 89.6 %), and the paper's unseen locations lie three on each side.

    /usr/bin/python3 scripts/draw-validation-locations.py OUT/locations.csv > validation.csv
    /usr/bin/python3 scripts/draw-validation-locations.py --min-seen-gap 0.07 OUT/locations.csv
    /usr/bin/python3 scripts/draw-validation-locations.py --min-seen-gap 0.07 --mirrored OUT/locations.csv

Bad input (a missing or malformed file, no unseen locations, a gap outside 0-0.1 m, or an
unknown argument) prints a message and exits with code 2.
"""
import argparse
import csv
import math
import random
import sys

SEED = 20261215
COUNT = 40
MIN_GAP_M = 0.03
MAX_DRAWS = 1_000_000  # a gap no location can keep ends the search


def fail(message):
    print(f"draw-validation-locations.py: {message}", file=sys.stderr)
    sys.exit(2)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        fail(message)


def main():
    parser = Parser(description="Draws the validation locations (see the module docstring).")
    parser.add_argument("locations", help="locations CSV (name,x,y,set)")
    parser.add_argument("--min-seen-gap", type=float, default=0.0,
                        help="least distance from every seen location [m] (default 0)")
    parser.add_argument("--mirrored", action="store_true",
                        help="draw half as many and add each one's mirror image (x, -y)")
    args = parser.parse_args()
    if not 0.0 <= args.min_seen_gap <= 0.1:
        fail(f"--min-seen-gap {args.min_seen_gap}: must lie in [0, 0.1] m")
    try:
        with open(args.locations, newline="") as f:
            rows = [(r["set"], float(r["x"]), float(r["y"])) for r in csv.DictReader(f)]
    except (OSError, KeyError, ValueError, TypeError) as e:
        fail(f"{args.locations}: cannot read a locations CSV (name,x,y,set): {e}")
    unseen = [(x, y) for s, x, y in rows if s == "unseen"]
    seen = [(x, y) for s, x, y in rows if s == "seen"]
    if not unseen:
        fail(f"{args.locations}: no unseen locations")
    def keeps_gaps(x, y):
        return all(math.hypot(x - ux, y - uy) >= MIN_GAP_M for ux, uy in unseen) and all(
            math.hypot(x - sx, y - sy) >= args.min_seen_gap for sx, sy in seen)

    rng = random.Random(SEED)
    chosen = []
    for _ in range(MAX_DRAWS):
        if len(chosen) == COUNT:
            break
        r, a = rng.uniform(0.30, 0.47), rng.uniform(-0.5, 0.5)
        x, y = r * math.cos(a), r * math.sin(a)
        drawn = [(x, y), (x, -y)] if args.mirrored else [(x, y)]
        if all(keeps_gaps(*p) for p in drawn):
            chosen += drawn
    if len(chosen) < COUNT:
        fail(f"only {len(chosen)} of {COUNT} locations keep the gaps; lower --min-seen-gap")
    print("name,x,y,set")
    for i, (x, y) in enumerate(chosen, 1):
        print(f"val{i},{x:.4f},{y:.4f},validation")


if __name__ == "__main__":
    main()
