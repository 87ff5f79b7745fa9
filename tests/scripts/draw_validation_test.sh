#!/bin/sh
# draw-validation-locations.py on a two-location file: 40 locations, every one at least 3 cm
# from the unseen location and, with --min-seen-gap, that far from the seen one (distances
# checked independently here); with --mirrored, 20 locations and their mirror images; the
# same output on every run; bad input exits with code 2.
set -e
script=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf 'name,x,y,set\ns1,0.34,0,seen\nu1,0.40,0.05,unseen\n' > "$dir/locations.csv"
/usr/bin/python3 "$script" "$dir/locations.csv" > "$dir/default.csv"
/usr/bin/python3 "$script" "$dir/locations.csv" > "$dir/again.csv"
cmp "$dir/default.csv" "$dir/again.csv"
/usr/bin/python3 "$script" --min-seen-gap 0.07 "$dir/locations.csv" > "$dir/far.csv"
/usr/bin/python3 "$script" --min-seen-gap 0.07 --mirrored "$dir/locations.csv" > "$dir/mirrored.csv"
/usr/bin/python3 "$script" --min-seen-gap 0.07 --mirrored "$dir/locations.csv" > "$dir/again.csv"
cmp "$dir/mirrored.csv" "$dir/again.csv"
/usr/bin/python3 - "$dir" <<'END'
import csv, math, sys
d = sys.argv[1]
for name, seen_gap in (("default", 0.0), ("far", 0.07), ("mirrored", 0.07)):
    rows = list(csv.DictReader(open(f"{d}/{name}.csv")))
    assert len(rows) == 40, (name, len(rows))
    assert all(r["set"] == "validation" for r in rows), name
    near_seen = min(math.hypot(float(r["x"]) - 0.34, float(r["y"])) for r in rows)
    near_unseen = min(math.hypot(float(r["x"]) - 0.40, float(r["y"]) - 0.05) for r in rows)
    assert near_unseen >= 0.03 - 1e-4, (name, near_unseen)  # 4-decimal output
    assert near_seen >= seen_gap - 1e-4, (name, near_seen)
    if name == "default":
        assert near_seen < 0.07, "the default set comes closer to the seen location"
    for r in rows:
        radius = math.hypot(float(r["x"]), float(r["y"]))
        assert 0.30 - 1e-4 <= radius <= 0.47 + 1e-4, (name, radius)
# Mirrored: rows 2k-1 and 2k are one location and its image across y = 0, each keeping
# the gaps (checked above for every row), so the set is balanced between the sides.
rows = [(float(r["x"]), float(r["y"])) for r in csv.DictReader(open(f"{d}/mirrored.csv"))]
for (x1, y1), (x2, y2) in zip(rows[0::2], rows[1::2]):
    assert x1 == x2 and y1 == -y2, ((x1, y1), (x2, y2))
assert sum(y > 0 for _, y in rows) == sum(y < 0 for _, y in rows) == 20
assert open(f"{d}/far.csv").read() != open(f"{d}/mirrored.csv").read()
END
for args in "--min-seen-gap 0.5 $dir/locations.csv" "$dir/missing.csv" "--bogus $dir/locations.csv" ""; do
  if /usr/bin/python3 "$script" $args > /dev/null 2> "$dir/err.txt"; then
    echo "accepted: $args"; exit 1
  else
    rc=$?; [ "$rc" -eq 2 ] || { echo "exit code $rc for: $args"; exit 1; }
  fi
done
printf 'name,x,y,set\ns1,0.34,0,seen\n' > "$dir/no_unseen.csv"
if /usr/bin/python3 "$script" "$dir/no_unseen.csv" > /dev/null 2> "$dir/err.txt"; then
  echo "a file without unseen locations was accepted"; exit 1
fi
grep -q "no unseen locations" "$dir/err.txt"
echo ok
