#!/bin/sh
# The main job: describe the model and render the scene pictures into ./out
# (it grows into the full curriculum as the learner lands).
set -eu
cd "$(dirname "$0")/.."
mkdir -p out
./build/studies/causact describe --json > out/model.json
./build/studies/causact describe
./build/studies/causact scene --out out/scene_eye.png --overwrite
./build/studies/causact scene --out out/scene_side.png --view side --at 0.4,0 --arm -0.15,1.39,1.33 --overwrite
rm -rf out/trial
./build/studies/causact trial --object cylinder --at 0.4,0 --goal -0.16,1.40,1.42 --perturb 0,-0.3,0 --out out/trial
echo "results in out/"
