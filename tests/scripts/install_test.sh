#!/bin/sh
# `cmake --install` into a fresh prefix, then the installed binary run from an unrelated
# directory: a one-stage smoke curriculum must draw its figure with the installed plot
# script; then a copy of the bare binary draws with its compiled-in script.
set -e
build=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cmake --install "$build" --prefix "$dir/prefix" > "$dir/install.log"
bin="$dir/prefix/bin/causact"
share="$dir/prefix/share/causact"
for f in figure7.py failure_attribution.py plot_trial.py filmstrip.py learned_vs_optimal.py merged_figure7.py map-transfer.py draw-validation-locations.py configs/quick.json notebooks/curriculum.ipynb notebooks/failure_study.ipynb notebooks/dynamics_study.ipynb notebooks/learned_vs_optimal.ipynb \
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

# A binary copied on its own, with no share/ beside it and not from its build tree, still
# draws: it runs the plot scripts compiled into it.
mkdir "$dir/alone"
cp "$build/studies/causact" "$dir/alone/causact"
cd "$dir/alone"
./causact trial --object door --at 0.4,0.05 --goal 0.1,1.2,1.3 --duration 0.3 --out t > trial.log 2>&1 ||
  { cat trial.log; exit 1; }
./causact plot trial t --out t.png > plot.log 2>&1 || { cat plot.log; exit 1; }
[ -s t.png ] || { echo "a copied binary drew no figure"; exit 1; }
echo "a copied binary drew t.png"
