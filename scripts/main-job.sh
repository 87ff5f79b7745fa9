#!/bin/sh
# The main job: describe the model, render the scene, and run the whole developmental
# curriculum (reach -> simple -> causative, evaluated at seen and unseen locations, Figure 7)
# on the built-in default configuration. Results go to out/curriculum (or out/curriculum-N
# when earlier results are there: nothing is overwritten).
set -eu
cd "$(dirname "$0")/.."
mkdir -p out
./build/studies/causact describe --json > out/model.json
./build/studies/causact scene --out out/scene_eye.png --overwrite
./build/studies/causact scene --out out/scene_side.png --view side --at 0.4,0 --arm -0.15,1.39,1.33 --overwrite
dir=out/curriculum
n=1
while [ -e "$dir" ]; do
  n=$((n + 1))
  dir=out/curriculum-$n
done
./build/studies/causact curriculum --config default --seed 1 --threads 2 --out "$dir"
echo "results in $dir (figure7.png, summary.json, evaluation.csv, learning_*.csv, models/)"
