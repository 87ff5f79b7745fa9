#!/usr/bin/python3
"""Where a trial's time goes: the profile of docs/performance.md, "Where the time goes".

For each standard trial of `causact bench` (free reach, reach into contact, perturbed strike,
causative pair) it runs the trial --repeats times under CVODE alone, sampled by `perf record`
(the cpu-clock event, which works where hardware counters are not available), and then a smoke
curriculum (`causact curriculum --config smoke`, every stage and the evaluation) the same way.
It prints, per run, the share of the samples by owner of the code that was running:

  simbody   libSimTK* (Simbody's equations of motion, its state cache and matrix helpers)
  c++ rt    libstdc++ (mostly __dynamic_cast, called from Simbody's subsystem and state lookups)
  cvode     SUNDIALS, linked into causact (the BDF steps, Newton iteration, dense LU)
  causact   our code (force elements, controller, sensing, learner, integrator glue)
  eigen     Eigen's out-of-line templates (the networks)
  libc/libm malloc, memcpy, hypot, sin/cos
  retina    OSMesa / llvmpipe (the retina's rendering)
  other     the kernel, the loader and the rest

and the integrators' counts per simulated second from the bench's JSON: steps, right-hand-side
evaluations (and how many of those formed difference-quotient Jacobian columns), Jacobians and
Newton-matrix setups, under CVODE and Simbody's CPodes.

Shares are self time (the function running when sampled), not inclusive time. Needs perf
(Debian: linux-perf). Writes perf data and JSON under OUT (a new directory).

Usage: profile-trials.py OUT [--causact build/studies/causact] [--repeats 30] [--seed 4]
"""
import argparse
import json
import os
import re
import subprocess
import sys

OWNERS = ["simbody", "c++ rt", "cvode", "causact", "eigen", "libc/libm", "retina", "other"]

CVODE_SYMBOL = re.compile(r"^(CVode|cv[A-Z]|cvLs|cvNls|SUN|N_V|Vaxpy|Vlin|Vsum|Vdiff|Vscale|VScaleSum|"
                          r"VLin|VCopy|VScaleBy|denseGETR|densePOTR|SUNDlsMat)")


def owner(dso, symbol):
    """The owner of one sample's code, from its shared object and symbol."""
    if dso.startswith("libSimTK"):
        return "simbody"
    if dso.startswith("libstdc++"):
        return "c++ rt"
    if dso.startswith(("libc.so", "libm.so", "libc-")):
        return "libc/libm"
    if dso.startswith(("libOSMesa", "libgallium", "libLLVM", "libglapi", "libGL")) or "llvmpipe" in dso:
        return "retina"
    if dso == "causact":
        if CVODE_SYMBOL.match(symbol):
            return "cvode"
        if symbol.startswith("Eigen::") or "Eigen::" in symbol.split("(")[0]:
            return "eigen"
        if symbol.startswith("SimTK::"):
            return "simbody"  # Simbody's header templates instantiated in our code
        return "causact"
    return "other"


def shares(perf_data):
    """Self-time shares [%] by owner, and the five hottest symbols, from a perf.data file."""
    report = subprocess.run(
        ["perf", "report", "-i", perf_data, "--stdio", "--no-children", "--sort", "dso,sym",
         "--percent-limit", "0", "-F", "overhead,dso,sym"],
        check=True, capture_output=True, text=True).stdout
    by_owner = {o: 0.0 for o in OWNERS}
    hottest = []
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[[.k]\]\s+(.*)$", line)
        if not m:
            continue
        pct, dso, symbol = float(m.group(1)), m.group(2), m.group(3).strip()
        by_owner[owner(dso, symbol)] += pct
        hottest.append((pct, symbol, dso))
    hottest.sort(reverse=True)
    return by_owner, hottest[:5]


def record(out, name, command):
    data = os.path.join(out, name + ".perf.data")
    subprocess.run(["perf", "record", "-q", "-F", "999", "-o", data, "--"] + command,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return shares(data)


def main():
    p = argparse.ArgumentParser(description="Profile the standard trials and a smoke curriculum.")
    p.add_argument("out", help="directory to create for perf data and JSON")
    p.add_argument("--causact", default="build/studies/causact", help="the causact binary")
    p.add_argument("--repeats", type=int, default=30, help="runs of each trial under perf")
    p.add_argument("--seed", type=int, default=4, help="seed of the smoke curriculum")
    a = p.parse_args()
    if os.path.exists(a.out):
        sys.exit(f"profile-trials.py: OUT '{a.out}' exists; choose a new directory")
    if subprocess.run(["which", "perf"], capture_output=True).returncode != 0:
        sys.exit("profile-trials.py: perf not found (Debian: apt-get install linux-perf)")
    os.makedirs(a.out)

    bench_json = os.path.join(a.out, "bench.json")
    subprocess.run([a.causact, "bench", "--repeats", "1", "--integrators", "cvode,cpodes",
                    "--json", bench_json], check=True, stdout=subprocess.DEVNULL)
    bench = json.load(open(bench_json))

    rows = {}
    for trial in bench["counters"]:
        rows[trial] = record(a.out, trial, [a.causact, "bench", "--trials", trial, "--integrators",
                                            "cvode", "--repeats", str(a.repeats)])
    rows["smoke curriculum"] = record(
        a.out, "smoke_curriculum",
        [a.causact, "curriculum", "--config", "smoke", "--seed", str(a.seed), "--threads", "1",
         "--out", os.path.join(a.out, "smoke_run")])

    print("share of samples [%]  " + "".join(f"{o:>10}" for o in OWNERS))
    for name, (by_owner, _) in rows.items():
        print(f"{name:<21}" + "".join(f"{by_owner[o]:>10.1f}" for o in OWNERS))
    print()
    for name, (_, hottest) in rows.items():
        print(f"{name}: " + "; ".join(f"{s[:60]} {pct:.1f}%" for pct, s, _ in hottest))
    print()
    print("per simulated second     integrator  steps  rhs evals  of them Jacobian  Jacobians  Newton setups")
    for trial, by_kind in bench["counters"].items():
        for kind, c in by_kind.items():
            seconds = bench["outcomes"][trial][kind]["end_time_s"]
            cell = lambda k: "-" if c[k] is None else f"{c[k] / seconds:.0f}"
            print(f"{trial:<25}{kind:<10}{cell('steps'):>7}{cell('rhs_evaluations'):>11}"
                  f"{cell('jacobian_rhs_evaluations'):>18}{cell('jacobian_evaluations'):>11}"
                  f"{cell('newton_setups'):>15}")
    json.dump({"bench": bench, "shares": {n: r[0] for n, r in rows.items()},
               "hottest": {n: r[1] for n, r in rows.items()}},
              open(os.path.join(a.out, "profile.json"), "w"), indent=2)
    print(f"\nwrote {a.out}/profile.json")


if __name__ == "__main__":
    main()
