#!/bin/sh
# Every notebook of notebooks_data/ executed headless by Debian's nbconvert on the outputs it
# reads, made here on a smoke scale: a smoke curriculum, a failure study and a learned-versus-
# optimal study at two locations, and a dynamics study of the reach stage. Each must run
# without error and draw at least one figure.
set -e
causact=$1
notebooks=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$causact" curriculum --config smoke --seed 2 --threads 2 --trials 1 --out run > run.log 2>&1 ||
  { cat run.log; exit 1; }
printf 'name,x,y,set\nnear,0.32,0.05,seen\nfar,0.42,-0.1,unseen\n' > two.csv
"$causact" study failures --models run/models --locations two.csv --trials 1 --threads 2 \
  --out failures > failures.log 2>&1 || { cat failures.log; exit 1; }
"$causact" study dynamics --models run/models --stages reach --trials 2 --frames 2 \
  --out dynamics > dynamics.log 2>&1 || { cat dynamics.log; exit 1; }
"$causact" study learned-vs-optimal --models run/models --locations two.csv --intervals 20 \
  --threads 2 --out optimal > optimal.log 2>&1 || { cat optimal.log; exit 1; }
for pair in curriculum:run failure_study:failures dynamics_study:dynamics learned_vs_optimal:optimal; do
  name=${pair%%:*}
  CAUSACT_DIR="$dir/${pair#*:}" jupyter nbconvert --to notebook --execute \
    "$notebooks/$name.ipynb" --output-dir "$dir/executed" --output "$name" > "$name.log" 2>&1 ||
    { cat "$name.log"; echo "notebook $name failed"; exit 1; }
  figures=$(/usr/bin/python3 -c "
import json, sys
cells = json.load(open(sys.argv[1]))['cells']
print(sum('image/png' in o.get('data', {}) for c in cells for o in c.get('outputs', [])))
" "$dir/executed/$name.ipynb")
  [ "$figures" -ge 1 ] || { echo "notebook $name drew no figure"; exit 1; }
  echo "$name.ipynb: $figures figures"
done
