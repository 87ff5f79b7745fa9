#!/bin/sh
# `cmake --install` into a fresh prefix, then the installed binary run from an unrelated
# directory: a one-stage smoke curriculum must draw its figure with the installed plot
# script.
set -e
build=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cmake --install "$build" --prefix "$dir/prefix" > "$dir/install.log"
bin="$dir/prefix/bin/causact"
share="$dir/prefix/share/causact"
for f in figure7.py failure_attribution.py plot_trial.py filmstrip.py map-transfer.py draw-validation-locations.py configs/quick.json \
         configs/reach_six_hidden.json; do
  [ -f "$share/$f" ] || { echo "not installed: share/causact/$f"; exit 1; }
done
[ -f "$dir/prefix/share/doc/causact/README.md" ] || { echo "README not installed"; exit 1; }
mkdir "$dir/elsewhere"
cd "$dir/elsewhere"
"$bin" --version | grep -q '^0\.1\.0+' || { echo "version lacks the commit"; exit 1; }
"$bin" curriculum --config smoke --stages reach --trials 1 --out run > run.log 2>&1 ||
  { cat run.log; exit 1; }
[ -s run/figure7.png ] || { cat run.log; echo "figure7.png not drawn"; exit 1; }
grep -q '"figure": "figure7.png"' run/run.json || { echo "run.json names no figure"; exit 1; }
echo "installed and ran from $dir/elsewhere"
