#!/bin/sh
# map-transfer.py on three maps of four cells whose fractions are counted by hand:
#   cell   a     b      c      d
#   s1     slap  slap   punch  touch    (0, 0)      seen
#   s2     slap  touch  punch  punch    (0.1, 0)    seen, 10 cm from s1
#   u1     slap  slap   touch  punch    (0.05, 0)   unseen; its two nearest seen: s1, s2
# slap:  unseen <- seen: s1 {a,b} -> 2 of 2, s2 {a} -> 1 of 1: 3/3; seen <-> seen: s1 -> s2
#        1 of 2, s2 -> s1 1 of 1: 2/3; at both seen: a, which slaps at u1: 1/1.
#        Cells 2 + 1 + 2 = 5.
# punch: unseen <- seen: s1 {c} -> 0, s2 {c,d} -> 1: 1/3; seen <-> seen: s1 -> s2 1 of 1,
#        s2 -> s1 1 of 2: 2/3; at both seen: c, which does not punch at u1: 0/1.
#        Cells 1 + 2 + 1 = 4. No grasp anywhere.
# By seen count: slap a (2 seen) and b (1) slap at u1, c and d (0) do not; punch c (2 seen)
# does not punch at u1, d (1) does, a and b (0) do not; no Δ grasps.
set -e
script=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf 'name,x,y,set\ns1,0,0,seen\ns2,0.1,0,seen\nu1,0.05,0,unseen\n' > "$dir/locations.csv"
map() {  # map NAME X LABEL_a LABEL_b LABEL_c LABEL_d
  mkdir -p "$dir/maps/$1"
  printf '{"base_trial": {"at_m": [%s, 0]}}\n' "$2" > "$dir/maps/$1/map.json"
  {
    echo d_az,d_pitch,d_elbow,label
    echo "0,0,0,$3"; echo "0,0,1,$4"; echo "0,1,0,$5"; echo "0,1,1,$6"
  } > "$dir/maps/$1/map.csv"
}
map s1 0 slap slap punch touch
map s2 0.1 slap touch punch punch
map u1 0.05 slap slap touch punch
/usr/bin/python3 "$script" "$dir/locations.csv" "$dir/maps" > "$dir/out.txt"
cat > "$dir/expected.txt" <<'END'
3 maps of 4 cells; 2 seen, 1 unseen locations
grasp  cells 0; unseen <- nearest seen none; <- both nearest none; seen <-> seen none; at every seen location 0
       by seen count: 0: 4, 0.00
slap   cells 5; unseen <- nearest seen 3/3 = 1.00; <- both nearest 1/1 = 1.00; seen <-> seen 2/3 = 0.67; at every seen location 1
       by seen count: 0: 2, 0.00; 1: 1, 1.00; 2: 1, 1.00
punch  cells 4; unseen <- nearest seen 1/3 = 0.33; <- both nearest 0/1 = 0.00; seen <-> seen 2/3 = 0.67; at every seen location 1
       by seen count: 0: 2, 0.00; 1: 1, 1.00; 2: 1, 0.00
END
diff "$dir/expected.txt" "$dir/out.txt"
# maps over different grids: refused with exit code 2
printf 'd_az,d_pitch,d_elbow,label\n0,0,0,slap\n' > "$dir/maps/u1/map.csv"
if /usr/bin/python3 "$script" "$dir/locations.csv" "$dir/maps" 2> "$dir/err.txt"; then
  echo "different grids were accepted"; exit 1
else
  rc=$?; [ "$rc" -eq 2 ] || { echo "exit code $rc, expected 2"; exit 1; }
fi
grep -q "not over the same grid" "$dir/err.txt"
echo ok
