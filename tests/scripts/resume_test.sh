#!/bin/sh
# Stopping and resuming a curriculum (smoke configuration): one killed with SIGKILL in the
# middle of training and one stopped by SIGINT, each resumed, end with the summary.json,
# evaluation.csv, learning curves and model of the run that was never stopped, byte for byte;
# SIGINT exits 3 after writing its checkpoints and says how to resume; bad resumes are refused.
# The same for `train` (SIGINT, then --resume).
set -eu
causact=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fail() { echo "FAIL: $*"; exit 1; }
run="curriculum --config smoke --seed 4 --trials 1 --checkpoint-every 1"

"$causact" $run --threads 2 --out straight > straight.log 2>&1 || { cat straight.log; fail "straight run"; }
[ ! -e straight/checkpoint_simple.json ] || fail "a finished run keeps its checkpoints"

same_as_straight() {
  for f in summary.json evaluation.csv learning_reach.csv learning_simple.csv \
           learning_causative.csv models/model.causact; do
    cmp -s "straight/$f" "$1/$f" || fail "$1/$f differs from the run never stopped"
  done
}

# wait_for FILE: until it exists (at most 120 s)
wait_for() {
  i=0
  while [ ! -e "$1" ]; do
    i=$((i + 1)); [ "$i" -le 2400 ] || fail "$1 never appeared"; sleep 0.05
  done
}

# SIGKILL at a random moment once the simple stage has checkpointed (the stages after reach
# train side by side), then resume with another thread count
"$causact" $run --threads 2 --out killed > killed.log 2>&1 &
pid=$!
wait_for killed.incomplete/checkpoint_simple.json
sleep "0.$(awk 'BEGIN { srand(); printf "%02d", int(rand() * 60) }')"
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
[ -d killed.incomplete ] && [ ! -e killed ] || fail "a killed run must leave only killed.incomplete"
where=$(for s in reach simple causative; do
  f=killed.incomplete/checkpoint_$s.json
  [ -f "$f" ] && printf '%s %s/12 ' "$s" "$(sed 's/.*"explored":\([0-9]*\).*/\1/' "$f")"
done)
echo "killed with checkpoints: $where"
"$causact" curriculum --resume killed --threads 1 > resumed.log 2>&1 || { cat resumed.log; fail "resume after SIGKILL"; }
[ -d killed ] && [ ! -e killed.incomplete ] || fail "the resumed run was not renamed when whole"
same_as_straight killed
grep -q '"resumed": true' killed/run.json || fail "run.json does not say it was resumed"

# SIGINT: finish the batch, checkpoint, exit 3, say how to resume
"$causact" $run --threads 2 --out stopped > stopped.log 2>&1 &
pid=$!
wait_for stopped.incomplete/checkpoint_simple.json
kill -INT "$pid"
set +e
wait "$pid"
code=$?
set -e
if [ "$code" -eq 0 ]; then
  echo "SIGINT came after training ended: the run finished (exit 0)"
  same_as_straight stopped
else
  [ "$code" -eq 3 ] || { cat stopped.log; fail "SIGINT exited $code, not 3"; }
  grep -q "resume it with: causact curriculum --resume stopped" stopped.log || { cat stopped.log; fail "no resume hint"; }
  [ -d stopped.incomplete ] && [ ! -e stopped ] || fail "a stopped run must leave only stopped.incomplete"
  # refused: another seed, another configuration, both --out and --resume; nothing changes
  before=$(find stopped.incomplete -type f -exec md5sum {} + | sort)
  for args in "--resume stopped --seed 5" "--resume stopped --config default" \
              "--resume stopped --out other" "--resume nothing"; do
    set +e
    "$causact" curriculum $args > bad.log 2>&1
    code=$?
    set -e
    [ "$code" -eq 2 ] || { cat bad.log; fail "curriculum $args exited $code, not 2"; }
  done
  [ "$before" = "$(find stopped.incomplete -type f -exec md5sum {} + | sort)" ] || fail "a refused resume changed the stopped run"
  "$causact" curriculum --resume stopped.incomplete --seed 4 --threads 2 > resumed2.log 2>&1 || { cat resumed2.log; fail "resume after SIGINT"; }
  same_as_straight stopped
fi
set +e
"$causact" curriculum --resume straight > bad.log 2>&1
code=$?
set -e
[ "$code" -eq 2 ] || fail "resuming a complete run exited $code, not 2"

# train: SIGINT after a checkpoint, exit 3, resume: the model and curve of the run never stopped
printf '{"preset": "smoke", "reach": {"trials": 150}}\n' > long_reach.json
train="train reach --config long_reach.json --seed 6 --checkpoint-every 5"
"$causact" $train --out trained > trained.log 2>&1 || { cat trained.log; fail "straight train"; }
"$causact" $train --out tstop > tstop.log 2>&1 &
pid=$!
wait_for tstop.incomplete/checkpoint_reach.json
kill -INT "$pid"
set +e
wait "$pid"
code=$?
set -e
if [ "$code" -ne 0 ]; then
  [ "$code" -eq 3 ] || { cat tstop.log; fail "train: SIGINT exited $code, not 3"; }
  grep -q "resume it with: causact train reach --resume tstop" tstop.log || { cat tstop.log; fail "train: no resume hint"; }
  set +e
  "$causact" train simple --resume tstop > bad.log 2>&1
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "resuming a reach run as simple exited $code, not 2"
  "$causact" train reach --resume tstop --threads 2 > tresumed.log 2>&1 || { cat tresumed.log; fail "train resume"; }
else
  echo "SIGINT came after training ended: the train run finished (exit 0)"
fi
for f in model.causact learning_reach.csv; do
  cmp -s "trained/$f" "tstop/$f" || fail "train: tstop/$f differs from the run never stopped"
done
echo "killed and stopped runs resumed byte for byte"
