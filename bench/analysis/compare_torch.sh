#!/usr/bin/env bash
# Side-by-side: the TDNN bank (seed Table 1 epochs, 10 sequences, one thread) trained by rpd's
# kernels and by PyTorch (Debian python3-torch, CPU, one thread). Prints both medians and the ratio,
# then rpd's bank inference throughput (vectors per second). rpd uses the best instruction set the
# CPU runs; RPD_TDNN_ISA=generic|avx2|avx512 in the environment chooses another (printed).
#   bench/analysis/compare_torch.sh BUILD_DIR [REPETITIONS]
set -euo pipefail
build=${1:?usage: compare_torch.sh BUILD_DIR [REPETITIONS]}
reps=${2:-3}
bench="$build/bench/analysis/bench_analysis"
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bench" --export-training-set "$tmp/training_set.csv"
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
"$bench" --benchmark_filter='BM_TrainBankTable1' --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$tmp/ours.json"
"$bench" --benchmark_filter='BM_BankInference' --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$tmp/inference.json"
/usr/bin/python3 "$here/tdnn_torch.py" "$tmp/training_set.csv" --repetitions "$reps" | tee "$tmp/torch.txt"

/usr/bin/python3 - "$tmp/ours.json" "$tmp/inference.json" "$tmp/torch.txt" <<'PY'
import json, sys
ours = json.load(open(sys.argv[1]))
med = [b for b in ours["benchmarks"] if b["name"].endswith("_median")][0]
scale = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}[med["time_unit"]]
ours_s, ours_cpu = med["real_time"] * scale, med["cpu_time"] * scale
lines = open(sys.argv[3]).read().split("\n")
value = lambda key: [float(l.split()[1]) for l in lines if l.startswith(key + " ")][0]
torch_s, torch_cpu = value("torch_median_s"), value("torch_median_cpu_s")
isa = med.get("label", "?")
print(f"rpd ({isa}) bank training median: {ours_s:.3f} s wall, {ours_cpu:.3f} s CPU")
print(f"PyTorch bank training median: {torch_s:.3f} s wall, {torch_cpu:.3f} s CPU")
print(f"ratio PyTorch / rpd: {torch_cpu / ours_cpu:.1f}x CPU time, {torch_s / ours_s:.1f}x wall "
      f"(target >= 24x)")
inf = json.load(open(sys.argv[2]))
for b in inf["benchmarks"]:
    if b["name"].endswith("_median"):
        print(f"{b['name']} ({b.get('label', '?')}): {b['items_per_second']:.3g} vectors/s "
              f"(target >= 1e7)")
PY
