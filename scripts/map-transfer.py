#!/usr/bin/python3
"""How often a perturbation keeps its outcome from one location to another.

Usage: map-transfer.py LOCATIONS.csv MAPS_DIR

LOCATIONS.csv is a locations file (name,x,y,set); MAPS_DIR holds one `causact map`
output directory per location, named by the location, all over the same grid of Δ.
For each tactile class it prints:
  - cells: grid cells (Δs) with that outcome, over all locations;
  - unseen <- nearest seen: of the Δs with that outcome at one of an unseen location's
    two nearest seen locations, the fraction with it at the unseen location too;
  - <- both nearest: of the Δs with that outcome at both of those nearest seen locations,
    the fraction with it at the unseen location too (what a learner that took only Δs
    shared by neighbouring seen locations could expect);
  - seen <-> seen: the same between seen locations less than SEEN_NEIGHBOUR_M apart;
  - at every seen location: Δs with that outcome at all the seen locations;
  - by seen count: the Δs grouped by how many seen locations they have the outcome at
    (n: how many Δs, the mean share of the unseen locations where they have it too).
Locations are placed where each map's trial put the object (map.json, base_trial.at_m).
"""
import csv
import json
import math
import os
import sys

CLASSES = ("grasp", "slap", "punch")
SEEN_NEIGHBOUR_M = 0.12  # seen locations closer than this are neighbours [m]


def fail(message):
    print(f"map-transfer.py: {message}", file=sys.stderr)
    sys.exit(2)


def fraction(hit, total):
    return f"{hit}/{total} = {hit / total:.2f}" if total else "none"


def main():
    if len(sys.argv) != 3:
        fail(__doc__.strip().splitlines()[2])
    locations, maps_dir = sys.argv[1], sys.argv[2]
    sets = {}
    with open(locations) as f:
        for row in csv.DictReader(f):
            sets[row["name"]] = row["set"]
    labels, where = {}, {}
    for name in sets:
        d = os.path.join(maps_dir, name)
        if not os.path.isdir(d):
            continue
        with open(os.path.join(d, "map.json")) as f:
            where[name] = tuple(json.load(f)["base_trial"]["at_m"])
        with open(os.path.join(d, "map.csv")) as f:
            labels[name] = {(r["d_az"], r["d_pitch"], r["d_elbow"]): r["label"]
                            for r in csv.DictReader(f)}
    seen = sorted(n for n in labels if sets[n] == "seen")
    unseen = sorted(n for n in labels if sets[n] == "unseen")
    if not seen or not unseen:
        fail(f"{maps_dir}: need maps at seen and at unseen locations of {locations}")
    grids = {frozenset(g) for g in labels.values()}
    if len(grids) != 1:
        fail(f"{maps_dir}: the maps are not over the same grid of perturbations")
    cells = len(next(iter(labels.values())))

    def carried(pairs, cls):
        hit = total = 0
        for a, b in pairs:
            have = [k for k, v in labels[a].items() if v == cls]
            total += len(have)
            hit += sum(labels[b][k] == cls for k in have)
        return hit, total

    nearest = {u: sorted(seen, key=lambda s: math.dist(where[s], where[u]))[:2] for u in unseen}
    to_unseen = [(s, u) for u in unseen for s in nearest[u]]

    def carried_from_both(cls):
        hit = total = 0
        for u in unseen:
            have = [k for k in labels[u] if all(labels[s][k] == cls for s in nearest[u])]
            total += len(have)
            hit += sum(labels[u][k] == cls for k in have)
        return hit, total

    seen_pairs = [(a, b) for a in seen for b in seen
                  if a != b and math.dist(where[a], where[b]) < SEEN_NEIGHBOUR_M]
    print(f"{len(labels)} maps of {cells} cells; {len(seen)} seen, {len(unseen)} unseen locations")
    for cls in CLASSES:
        n = sum(v == cls for g in labels.values() for v in g.values())
        # Δs grouped by how many seen locations have the class: the unseen share of each
        groups = {}
        for k in labels[seen[0]]:
            at_seen = sum(labels[x][k] == cls for x in seen)
            share = sum(labels[u][k] == cls for u in unseen) / len(unseen)
            groups.setdefault(at_seen, []).append(share)
        everywhere = len(groups.get(len(seen), []))
        print(f"{cls:6s} cells {n}; unseen <- nearest seen {fraction(*carried(to_unseen, cls))}; "
              f"<- both nearest {fraction(*carried_from_both(cls))}; "
              f"seen <-> seen {fraction(*carried(seen_pairs, cls))}; "
              f"at every seen location {everywhere}")
        print(f"{'':6s} by seen count: " + "; ".join(
            f"{c}: {len(v)}, {sum(v) / len(v):.2f}" for c, v in sorted(groups.items())))


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError, json.JSONDecodeError) as e:
        fail(f"cannot read the input: {e}")
