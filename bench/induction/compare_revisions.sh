#!/usr/bin/env bash
# Runs a Google Benchmark of this tree and of an older revision side by side, in one invocation:
# builds TARGET for REV in a scratch copy of that revision (git archive, ccache when present) and
# in this tree's build, then runs the two binaries alternately REPS times and prints, for every
# benchmark, the median CPU time of each side and their ratio, and for every family of sizes
# (NAME/N) the exponent fitted by least squares over log N, and the local exponents between
# consecutive sizes.
#
# Usage: bench/induction/compare_revisions.sh REV [TARGET [FILTER [REPS]]]
#   REV     the old side: a git revision of this repository (e.g. the merge base with main)
#   TARGET  bench_induction (default) or bench_language, or any benchmark target both sides have
#   FILTER  a --benchmark_filter regex (default: BM_InduceSynthetic)
#   REPS    runs of each side (default 3); the medians are over these runs
# Environment: RPD_COMPARE_DIR (scratch directory, default /tmp/rpd_compare), RPD_BUILD_DIR (this
# tree's build directory, default build/release), RPD_COMPARE_JOBS (build jobs, default 2).
# Exit status: 2 on bad usage; non-zero when a build or a run fails.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 4 ]]; then
  echo "usage: $0 REV [TARGET [FILTER [REPS]]]" >&2
  exit 2
fi
rev=$1
target=${2:-bench_induction}
filter=${3:-BM_InduceSynthetic}
reps=${4:-3}
if ! [[ $reps =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: REPS: expected a positive integer; got '$reps'" >&2
  exit 2
fi

root=$(git rev-parse --show-toplevel)
sha=$(git -C "$root" rev-parse --verify --short "$rev^{commit}") || {
  echo "$0: REV: expected a revision of $root; got '$rev'" >&2
  exit 2
}
scratch=${RPD_COMPARE_DIR:-/tmp/rpd_compare}
build_new=${RPD_BUILD_DIR:-$root/build/release}
jobs=${RPD_COMPARE_JOBS:-2}
old_src=$scratch/$sha/src
old_build=$scratch/$sha/build
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

if [[ ! -f $old_src/CMakeLists.txt ]]; then
  mkdir -p "$old_src"
  git -C "$root" archive "$sha" | tar -x -C "$old_src"
fi
if [[ ! -f $old_build/CMakeCache.txt ]]; then
  cmake -S "$old_src" -B "$old_build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    > "$scratch/$sha/configure.log"
fi
echo "building $target at $sha and in $build_new" >&2
cmake --build "$old_build" --target "$target" -j "$jobs" > "$scratch/$sha/build.log"
cmake --build "$build_new" --target "$target" -j "$jobs" > "$scratch/$sha/build_new.log"
find_binary() { find "$1" -name "$target" -type f -perm -u+x | head -n 1; }
old_bin=$(find_binary "$old_build")
new_bin=$(find_binary "$build_new")

out=$scratch/$sha/runs
rm -rf "$out"
mkdir -p "$out"
for ((r = 1; r <= reps; ++r)); do
  for side in old new; do
    bin=$old_bin
    [[ $side == new ]] && bin=$new_bin
    echo "run $r/$reps: $side" >&2
    "$bin" --benchmark_filter="$filter" --benchmark_format=json > "$out/$side.$r.json"
  done
done

python3 - "$out" "$reps" "$sha" << 'EOF'
import json, math, re, statistics, sys
out, reps, sha = sys.argv[1], int(sys.argv[2]), sys.argv[3]
scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
times = {"old": {}, "new": {}}
order = []
for side in times:
    for r in range(1, reps + 1):
        with open(f"{out}/{side}.{r}.json") as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("run_type", "iteration") != "iteration" or "cpu_time" not in b:
                continue
            name = b["name"]
            if name not in order:
                order.append(name)
            times[side].setdefault(name, []).append(b["cpu_time"] * scale[b["time_unit"]])
med = {s: {n: statistics.median(v) for n, v in t.items()} for s, t in times.items()}
print(f"CPU time in ms, median of {reps} runs of each side, alternating ({sha} = old)")
print(f"{'benchmark':48} {'old':>12} {'new':>12} {'old/new':>8}")
def fmt(x):
    return f"{x:12.4g}" if x is not None else f"{'-':>12}"
for n in order:
    o, w = med["old"].get(n), med["new"].get(n)
    ratio = f"{o / w:8.1f}" if o and w else f"{'-':>8}"
    print(f"{n:48} {fmt(o)} {fmt(w)} {ratio}")
families = {}
for n in order:
    m = re.fullmatch(r"(.*)/(\d+)", n)
    if m:
        families.setdefault(m.group(1), []).append((int(m.group(2)), n))
for fam, members in families.items():
    if len(members) < 3:
        continue
    for side in ("old", "new"):
        pts = [(math.log(k), math.log(med[side][n])) for k, n in members if n in med[side]]
        if len(pts) < 3:
            continue
        mx = sum(p[0] for p in pts) / len(pts)
        my = sum(p[1] for p in pts) / len(pts)
        slope = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
        local = [
            (b[1] - a[1]) / (b[0] - a[0]) for a, b in zip(pts, pts[1:])
        ]
        print(f"{fam} {side}: exponent {slope:.2f} (least squares); local "
              + " ".join(f"{e:.2f}" for e in local))
EOF
