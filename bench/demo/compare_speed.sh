#!/usr/bin/env bash
# One novice paper_case demonstration before and after issue 17, side by side in one run:
# BM_PaperCaseDemonstration/novice_before (SemiExplicitEuler2 at accuracy 1e-2, the operator ODE
# on CVODE), /novice_cvode (the new robot integrator, CVODE kept: what CVODE costs) and /novice
# (the defaults: ExponentialEuler, the operator ODE solved exactly). One invocation of bench_demo,
# each variant 3 repetitions of 5 demonstrations (new seeds each); prints the medians of 3 of the
# wall and CPU time per demonstration and the ratios.
#
#   bench/demo/compare_speed.sh [BENCH_DEMO]   (default build/release/bench/demo/bench_demo)
set -euo pipefail
bench="${1:-build/release/bench/demo/bench_demo}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
"$bench" --benchmark_filter='BM_PaperCaseDemonstration/novice' \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$scratch/demo.json"
python3 - "$scratch/demo.json" <<'PY'
import json, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") == "median":
        rows[b["run_name"].split("/")[1]] = b
print("medians of 3 repetitions x 5 demonstrations, per demonstration:")
for name in ("novice_before", "novice_cvode", "novice"):
    b = rows[name]
    print(f"  {name}: wall {b['real_time']:.0f} ms, CPU {b['cpu_time']:.0f} ms, "
          f"{b['sim_s_per_demo']:.0f} s simulated, {b['simbody_steps']:.0f} Simbody steps, "
          f"{b['cvode_steps']:.0f} operator steps")
o, n, c = rows["novice_before"], rows["novice"], rows["novice_cvode"]
print(f"  ratio before/after: wall {o['real_time'] / n['real_time']:.2f}x, "
      f"CPU {o['cpu_time'] / n['cpu_time']:.2f}x; CVODE's share with the new robot: "
      f"{c['cpu_time'] - n['cpu_time']:.0f} ms CPU per demonstration")
PY
