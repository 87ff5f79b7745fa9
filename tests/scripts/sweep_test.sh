#!/bin/sh
# `causact sweep` on smoke curricula: two seeds two at a time, each run equal to the lone
# curriculum of its seed; a resumed sweep redoes only an incomplete run; the GNU parallel script
# runs the same lines; the Slurm script's lines run with SLURM_ARRAY_TASK_ID set; swept values
# become configuration files; bad sweeps are refused with exit 2.
set -eu
causact=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fail() { echo "FAIL: $*"; exit 1; }
# expect_refused COMMAND ARGS: the causact command must exit 2
expect_refused() {
  set +e
  "$causact" "$@" > bad.log 2>&1
  code=$?
  set -e
  [ "$code" -eq 2 ] || { cat bad.log; fail "$* exited $code, not 2"; }
}

"$causact" sweep --out s --seeds 1-2 --config smoke --trials 1 --jobs 2 > sweep.log 2>&1 || { cat sweep.log; fail "sweep"; }
[ "$(wc -l < s/runs.csv)" -eq 3 ] || fail "runs.csv should list two runs"
[ "$(grep -c done s/joblog.tsv)" -eq 2 ] || { cat s/joblog.tsv; fail "two runs done"; }
"$causact" curriculum --config smoke --trials 1 --seed 2 --threads 1 --out lone > lone.log 2>&1 || fail "lone curriculum"
cmp s/runs/smoke__seed2/summary.json lone/summary.json || fail "the sweep's seed-2 summary differs from the lone run's"
cmp s/runs/smoke__seed2/evaluation.csv lone/evaluation.csv || fail "evaluation.csv differs"

# resume: an interrupted run (no run.json) is redone, the complete one skipped
rm s/runs/smoke__seed1/run.json
"$causact" sweep --out s --seeds 1-2 --config smoke --trials 1 --jobs 2 > resume.log 2>&1 || { cat resume.log; fail "resume"; }
[ "$(grep -c 'skipped: complete' s/joblog.tsv)" -eq 1 ] || { cat s/joblog.tsv; fail "one run skipped"; }
[ "$(grep -c done s/joblog.tsv)" -eq 3 ] || { cat s/joblog.tsv; fail "the interrupted run redone"; }
[ -f s/runs/smoke__seed1/run.json ] || fail "seed 1 not complete after resuming"

# another sweep into the same directory, a bad seed list, a bad key: exit 2, nothing written
for args in "--out s --seeds 1-3 --config smoke --trials 1" "--out t --seeds 5-2 --config smoke --trials 1" \
            "--out t --seeds 1 --config smoke --trials 1 --set reach.bogus=1" "--out t --seeds 1 --config nothing"; do
  expect_refused sweep $args
done
[ ! -e t ] || fail "a refused sweep wrote t/"

# swept values become configuration files; the Slurm script's lines run as array tasks
"$causact" sweep --out v --seeds 3 --config smoke --trials 1 --set reach.trials=8,10 --emit slurm > v.log 2>&1 || { cat v.log; fail "emit slurm"; }
[ "$(wc -l < v/runs.csv)" -eq 3 ] || fail "two parameter values, one seed: two runs"
grep -q "\"trials\": 8" v/configs/smoke__reach.trials_8.json || fail "no derived configuration for trials 8"
grep -q -- '--array=0-1%1' v/sweep.sbatch || fail "sbatch array line"
for task in 0 1; do
  SLURM_ARRAY_TASK_ID=$task sh v/sweep.sbatch > "task$task.log" 2>&1 || { cat "task$task.log"; fail "array task $task"; }
done
[ -f v/runs/smoke__reach.trials_8__seed3/run.json ] || fail "array task 0 made no run"
[ "$(grep -c '^[0-9]' v/runs/smoke__reach.trials_10__seed3/learning_reach.csv)" -eq 10 ] || fail "trials=10 not applied"

# GNU parallel runs the same lines, two at a time, and resumes
"$causact" sweep --out p --seeds 4-5 --config smoke --trials 1 --jobs 2 --emit parallel > p.log 2>&1 || { cat p.log; fail "emit parallel"; }
sh p/sweep.parallel.sh > par.log 2>&1 || { cat par.log; fail "parallel"; }
[ -f p/runs/smoke__seed4/run.json ] && [ -f p/runs/smoke__seed5/run.json ] || fail "parallel runs incomplete"
[ "$(wc -l < p/parallel.joblog)" -eq 3 ] || { cat p/parallel.joblog; fail "parallel joblog"; }
# merge: the four smoke runs of s and p are one configuration, the two of v two others
"$causact" merge s p v --out m > merge.log 2>&1 || { cat merge.log; fail "merge"; }
/usr/bin/python3 - m/merged.json <<'PY' || fail "merged.json"
import json, sys
m = json.load(open(sys.argv[1]))
groups = {g["label"]: g for g in m["configurations"]}
assert set(groups) == {"smoke", "smoke__reach.trials_8", "smoke__reach.trials_10"}, groups.keys()
g = groups["smoke"]
assert g["seeds"] == [1, 2, 4, 5], g["seeds"]
r = g["rates"]["simple/seen"]
assert r["n"] == 4 and r["ci95"][0] <= r["mean"] <= r["ci95"][1]
# the worst seed: the lowest per-run rate, read from the runs themselves
per = [(json.load(open(d + "/summary.json"))["simple"]["seen"], s) for d, s in zip(g["dirs"], g["seeds"])]
low = min(v for v, _ in per)
assert r["worst"]["rate"] == low and r["worst"]["seed"] == min(s for v, s in per if v == low), (r, per)
assert "simple_seen_gt_unseen" in g["tests"] and g["tests"]["simple_seen_gt_unseen"]["paper_p"] == 0.016
PY
[ -s m/figure7.png ] || fail "merged figure7.png"
grep -q '^smoke,simple/seen,4,' m/merged.csv || fail "merged.csv row"
# refused: a directory that holds no run, runs of another world revision, an existing output
mkdir other && cp -r s/runs/smoke__seed1 other/run1
sed -i 's/"world_revision": \([0-9]*\)/"world_revision": 999/' other/run1/models/world.json
for args in "lone/models --out m2" "s other/run1 --out m2" "s --out m"; do
  expect_refused merge $args
done
[ ! -e m2 ] || fail "a refused merge wrote m2/"
echo "sweep, resume, slurm lines, GNU parallel and merge all ran in $dir"
