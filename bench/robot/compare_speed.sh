#!/usr/bin/env bash
# Teleoperation speed before and after issue 17, side by side in one run: BM_Teleop/100Hz with
# the former default integrator (RungeKuttaMerson, accuracy 1e-3) and the new one
# (ExponentialEuler at the set-point period). ROUNDS rounds, each one invocation of bench_robot
# running both variants REPS times back to back; per variant the median of each round, then the
# median of the rounds, of: sim_x (simulated s per wall s), sim_x_cpu (per CPU s: what an idle
# core gives; the shared machine's wall time can be 3x worse), err_mm (largest tool distance from
# a RungeKuttaMerson 1e-9 run). Prints the ratios new / old.
#
#   bench/robot/compare_speed.sh [BENCH_ROBOT] [ROUNDS] [REPS]
#   (defaults: build/release/bench/robot/bench_robot, 3, 9)
set -euo pipefail
bench="${1:-build/release/bench/robot/bench_robot}"
rounds="${2:-3}"
reps="${3:-9}"
old="BM_Teleop/100Hz/RKMerson_acc1e-3"
new="BM_Teleop/100Hz/ExponentialEuler_tick"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for ((r = 1; r <= rounds; r++)); do
  "$bench" --benchmark_filter="^($old|$new)/" --benchmark_repetitions="$reps" \
    --benchmark_report_aggregates_only=true --benchmark_format=json > "$scratch/round$r.json"
done
python3 - "$old" "$new" "$scratch"/round*.json <<'PY'
import json, statistics, sys
old, new, files = sys.argv[1], sys.argv[2], sys.argv[3:]
runs = {old: [], new: []}
for f in files:
    for b in json.load(open(f))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        for name in runs:
            if b["run_name"].startswith(name + "/"):
                runs[name].append(b)
def med(name, key):
    return statistics.median(b[key] for b in runs[name])
print(f"{len(files)} rounds, each the median of the round's repetitions; medians of the rounds:")
for name in (old, new):
    print(f"  {name}: sim_x {med(name, 'sim_x'):.0f}, sim_x_cpu {med(name, 'sim_x_cpu'):.0f}, "
          f"err {med(name, 'err_mm'):.3g} mm  (rounds: sim_x_cpu "
          + ", ".join(f"{b['sim_x_cpu']:.0f}" for b in runs[name]) + ")")
print(f"  ratio new/old: sim_x {med(new, 'sim_x') / med(old, 'sim_x'):.2f}x, "
      f"sim_x_cpu {med(new, 'sim_x_cpu') / med(old, 'sim_x_cpu'):.2f}x")
PY
