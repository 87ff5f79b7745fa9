#!/bin/sh
# A hostile user's invocations, over every subcommand: bad numbers, paths, configurations,
# locations files, model directories and perturbations. Each must exit 2 with a message naming
# the culprit, and leave every file as it was (none new, none changed, none removed).
set -eu
causact=$1
dir=$(mktemp -d)
trap 'chmod -R u+w "$dir" 2>/dev/null; rm -rf "$dir"' EXIT
cd "$dir"
fail() { echo "FAIL: $*"; exit 1; }

# fixtures: a smoke reach model, a recorded trial, and damaged copies of the model
"$causact" train reach --config smoke --out m > /dev/null 2>&1 || fail "fixture: train reach"
"$causact" trial --goal 0.2,1.0,1.2 --duration 0.3 --out t > /dev/null 2>&1 || fail "fixture: trial"
cp -r m mc   # one weight changed by hand: the checksum refuses it
sed -i '0,/ w1 -\{0,1\}0\./s// w1 7./' mc/model.causact
cmp -s m/model.causact mc/model.causact && fail "fixture: the weight edit changed nothing"
cp -r m mt && head -c 2000 m/model.causact > mt/model.causact        # cut short
cp -r m mw && rm mw/world.json                                       # no world record
cp -r m mr && sed -i 's/"world_revision": [0-9]*/"world_revision": 3/' mr/world.json
cp -r m mj && printf '{"reach": ' > mj/config.json                    # malformed config
mkdir full && echo x > full/x
echo x > afile
mkdir stopped.incomplete && echo 1 > stopped.incomplete/learning_reach.csv
mkdir locked && chmod 555 locked
# root writes in a read-only directory anyway: there, the cases that need one are left out
if touch locked/probe 2> /dev/null; then rm locked/probe; locked=""; else locked=yes; fi
printf 'name,x,y\nseen1,0.35,0\n' > header.csv
printf 'name,x,y,set\nseen1,0.35,zero,seen\n' > number.csv
printf 'name,x,y,set\nseen1,0.35,0,seen\nfar,3.0,0,unseen\n' > far.csv
printf 'name,x,y,set\nseen1,0.35,0,seen\nseen1,0.40,0,unseen\n' > twice.csv
cfg() { printf '%s\n' "$2" > "$1.json"; }
cfg wrap '{"reach": {"trials": 4294967308}}'
cfg frac '{"reach": {"trials": 2.9}}'
cfg huge '{"reach": {"trials": 1e300}}'
cfg negstore '{"reach": {"replay": {"store_capacity": -1}}}'
cfg bigstore '{"reach": {"replay": {"store_capacity": 2000000}}}'
cfg hidden '{"simple": {"hidden": 2e9}}'
cfg preset '{"preset": "papers"}'
cfg typo '{"reach": {"trialz": 3}}'
cfg bigdelta '{"causative": {"delta2_rad": {"lo": [-0.8, -0.8, -0.8], "hi": [0.8, 2.0, 0.8]}}}'
cfg notjson '{"reach": '
cfg noise '{"causative": {"replay": {"noise": {"clock": "sometimes"}}}}'
echo 'not,a,run' > merge_me.csv

snapshot() { find . -printf '%p %y %s %m\n' | sort; find . -type f -exec md5sum {} + | sort; }
count=0
failures=0
miss() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect_refused PATTERN ARGS...: exit 2, PATTERN in the message, no file touched
expect_refused() {
  pattern=$1
  shift
  before=$(snapshot)
  set +e
  out=$("$causact" "$@" 2>&1)
  code=$?
  set -e
  after=$(snapshot)
  count=$((count + 1))
  if [ "$code" -ne 2 ]; then miss "causact $* exited $code, not 2: $out"; return; fi
  printf '%s' "$out" | grep -q -F -e "$pattern" || miss "causact $*: message does not name '$pattern': $out"
  [ "$before" = "$after" ] || miss "causact $* changed files: $(printf '%s\n%s' "$before" "$after" | sort | uniq -u)"
}

# the command line itself
expect_refused "frobnicate" frobnicate
expect_refused "--bogus" describe --bogus
expect_refused "extra" describe extra
# scene, plot, filmstrip, bench: single files
expect_refused ".png" scene --out s.jpg
expect_refused "does not exist" scene --out nodir/s.png
expect_refused "--arm" scene --arm 1,2 --out s.png
[ -z "$locked" ] || expect_refused "no permission" scene --out locked/s.png
expect_refused "nodir" plot trial nodir --out p.png
expect_refused "--trial" filmstrip --trial nodir --out f.png
expect_refused "--frames" filmstrip --trial t --frames 1 --out f.png
expect_refused "--json" bench --json nodir/b.json
[ -z "$locked" ] || expect_refused "--json" bench --json locked/b.json
# trial and map: numbers, placements, perturbations, paths
expect_refused "--goal" trial --goal 0,nan,1 --out t2
expect_refused "--goal" trial --goal 0,1 --out t2
expect_refused "--at" trial --goal 0,1,1 --at 5,5 --out t2
expect_refused "--perturb" trial --goal 0,1,1 --perturb 0.1,0.2 --out t2
expect_refused "duration" trial --goal 0,1,1 --duration -1 --out t2
expect_refused "--out" trial --goal 0,1,1 --out full
expect_refused "--out" trial --goal 0,1,1 --out afile/t2
expect_refused "--out" trial --goal 0,1,1 --out ""
[ -z "$locked" ] || expect_refused "--out" trial --goal 0,1,1 --out locked/t2
expect_refused "--threads" map --goal 0,0.5,0.5 --values 0 --threads 300 --out mp
expect_refused "--values" map --goal 0,0.5,0.5 --values 0,inf --out mp
# goal + Δ far outside the joint ranges: refused before any trial, not simulated for nothing
expect_refused "--perturb" trial --goal 0,1,1 --perturb 1000000,0,0 --out t2
expect_refused "--perturb" trial --goal 0,1,1 --perturb "0,0,0;0,0,-3" --out t2
expect_refused "--values" map --goal 0,0.5,0.5 --values -0.5,4 --out mp
expect_refused "--out" map --goal 0,0.5,0.5 --values 0 --duration 0.2 --out t
# train: stages, model directories, configurations, seeds
expect_refused "stage" train bogus --out x
expect_refused "--models" train reach --config smoke --models m --out x
expect_refused "--models" train simple --config smoke --out x
expect_refused "checksum" train simple --config smoke --models mc --out x
expect_refused "world.json" train simple --config smoke --models mw --out x
expect_refused "--config" train reach --config nofile.json --out x
expect_refused "notjson.json" train reach --config notjson.json --out x
expect_refused "reach.trials" train reach --config wrap.json --out x
expect_refused "reach.trials" train reach --config frac.json --out x
expect_refused "reach.trials" train reach --config huge.json --out x
expect_refused "store_capacity" train reach --config negstore.json --out x
expect_refused "store_capacity" train reach --config bigstore.json --out x
expect_refused "simple.hidden" train reach --config hidden.json --out x
expect_refused "papers" train reach --config preset.json --out x
expect_refused "trialz" train reach --config typo.json --out x
expect_refused "causative.delta2_rad" train reach --config bigdelta.json --out x
expect_refused "clock" train reach --config noise.json --out x
expect_refused "--seed" train reach --config smoke --seed -1 --out x
expect_refused "--seed" train reach --config smoke --seed 1180591620717411303424 --out x
expect_refused "--threads" train reach --config smoke --threads 0 --out x
expect_refused "--locations" train simple --config smoke --models m --locations header.csv --out x
# evaluate: model directories, locations, numbers
expect_refused "model.causact" evaluate --models mt --out e
expect_refused "revision" evaluate --models mr --out e
expect_refused "config.json" evaluate --models mj --out e
expect_refused "checksum" evaluate --models mc --out e
expect_refused "--models" evaluate --models nodir --out e
expect_refused "number.csv" evaluate --models m --locations number.csv --out e
expect_refused "far" evaluate --models m --locations far.csv --out e
expect_refused "seen1" evaluate --models m --locations twice.csv --out e
expect_refused "--trials" evaluate --models m --trials 0 --out e
expect_refused "--stages" evaluate --models m --stages reach,foo --out e
expect_refused "--out" evaluate --models m --out full
# curriculum
expect_refused "--out" curriculum --config smoke --out full
expect_refused "stopped.incomplete" curriculum --config smoke --out stopped
expect_refused "--trials" curriculum --config smoke --trials 5000 --out c
expect_refused "--models" curriculum --config smoke --stages simple --out c
expect_refused "--out" curriculum --config smoke --out afile/c
# sweep and merge
expect_refused "--seeds" sweep --out sw --seeds 5-3
expect_refused "reach.bogus" sweep --out sw --seeds 1-2 --set reach.bogus=1,2
expect_refused "--jobs" sweep --out sw --seeds 1 --jobs 0
expect_refused "nodir" merge nodir --out mg
expect_refused "merge_me.csv" merge merge_me.csv --out mg
# the studies and optimal
expect_refused "checksum" study failures --models mc --out sf
expect_refused "nowhere" study dynamics --models m --location nowhere --out sd
expect_refused "--out" study learned-vs-optimal --models m --out full
expect_refused "--from" optimal --from nodir --out o
expect_refused "--cost" optimal --from t --cost speed --out o
expect_refused "--intervals" optimal --from t --intervals 3 --out o

[ "$failures" -eq 0 ] || fail "$failures of $count hostile invocations not refused as they should be"
[ "$count" -ge 40 ] || fail "only $count hostile invocations"
[ -n "$locked" ] || echo "(run as root: the 3 read-only-directory cases were left out)"
echo "$count hostile invocations refused, exit 2, culprit named, no file touched"
