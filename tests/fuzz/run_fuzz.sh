#!/usr/bin/env bash
# Builds every rpd fuzz target (tests/fuzz/NAME_fuzz.cc) with clang-14, libFuzzer + ASan + UBSan,
# and runs each in turn for a bounded time on its seed corpus (tests/fuzz/seeds.txt). Exits
# non-zero when a target finds a crash, a sanitizer report, an exception that is not an rpd
# error, a rejection without its position, a broken round trip, a hang (-timeout) or a memory
# blow-up (-rss_limit_mb); the input is saved under BUILD_DIR/artifacts/TARGET/.
#
#   tests/fuzz/run_fuzz.sh [SECONDS] [BUILD_DIR] [SEED] [TARGET...]
#     SECONDS    per target (default 10)          BUILD_DIR  default build/fuzz
#     SEED       libFuzzer's -seed (default 1), fixed and printed so that a failure reproduces
#     TARGET...  default: every target of tests/fuzz/clang/CMakeLists.txt
#   RPD_FUZZ_RELEASE_DIR  the release build whose libraries the targets link (build/release)
#   RPD_FUZZ_JOBS         build parallelism (default: the machine's cores)
#
# The release build (gcc) provides every library uninstrumented: it is installed into
# BUILD_DIR/rpd and only the readers under test are compiled with clang (tests/fuzz/clang).
set -euo pipefail

seconds="${1:-10}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${2:-${root}/build/fuzz}"
seed="${3:-1}"
shift $(($# < 3 ? $# : 3))
release="${RPD_FUZZ_RELEASE_DIR:-${root}/build/release}"
jobs="${RPD_FUZZ_JOBS:-$(nproc)}"
mkdir -p "${out}"
out="$(cd "${out}" && pwd)"

all_targets=(plan_parser plan_json trace experiment_config scenario world_file oracle_answers
             kb_index segmenter_model urdf)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=("${all_targets[@]}"); fi

start=$(date +%s)
if [ ! -f "${release}/build.ninja" ]; then
  cmake --preset release >/dev/null
fi
echo "run_fuzz: release libraries (${release})" >&2
cmake --build "${release}" --target rpd -j "${jobs}" >/dev/null
cmake --install "${release}" --prefix "${out}/rpd" >/dev/null
echo "run_fuzz: building ${#all_targets[@]} targets with clang-14 in ${out}/build" >&2
cmake -S "${root}/tests/fuzz/clang" -B "${out}/build" -G Ninja \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_PREFIX_PATH="${out}/rpd" -DRPD_SOURCE_DIR="${root}" >/dev/null
cmake --build "${out}/build" -j "${jobs}" >/dev/null
built=$(date +%s)
echo "run_fuzz: built in $((built - start)) s" >&2

# the seeds of TARGET, one path a line (seeds.txt globs, corpus/TARGET, regressions/TARGET)
seeds_of() {
  local target="$1"
  (
    cd "${root}"
    while read -r name pattern; do
      [ "${name}" = "${target}" ] || continue
      for f in ${pattern}; do [ -f "${f}" ] && echo "${root}/${f}"; done
    done < <(grep -v '^#' tests/fuzz/seeds.txt)
    for f in tests/fuzz/corpus/"${target}"/* tests/fuzz/regressions/"${target}"/*; do
      [ -f "${f}" ] && echo "${root}/${f}"
    done
  ) | sort -u
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
# leaks inside third-party libraries on malformed input (.ci/lsan.supp: urdfdom)
export LSAN_OPTIONS="suppressions=${root}/.ci/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# the experiment target resolves scenario and robot names like rpd run does
export RPD_DATA_DIR="${root}"
failed=()
summary=()
for target in "${targets[@]}"; do
  corpus="${out}/work-corpus/${target}"
  artifacts="${out}/artifacts/${target}"
  mkdir -p "${corpus}" "${artifacts}"
  # new inputs found by a run stay in the work corpus (and grow it run to run), not in the repo
  while read -r f; do cp -f "${f}" "${corpus}/"; done < <(seeds_of "${target}")
  echo "run_fuzz: ${target}: ${seconds} s, -seed=${seed}, $(ls "${corpus}" | wc -l) inputs" >&2
  log="${out}/${target}.log"
  set +e
  (cd "${root}" && "${out}/build/${target}_fuzz" -seed="${seed}" -max_total_time="${seconds}" \
    -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="${artifacts}/" "${corpus}") >"${log}" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "${log}" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "${log}" | tail -1 | cut -d' ' -f2)
  if [ ${rc} -ne 0 ]; then
    failed+=("${target}")
    tail -40 "${log}" >&2
    summary+=("${target}: FAILED (exit ${rc}): ${execs:-?} runs, coverage ${cov:-?}; see ${log}")
  else
    summary+=("${target}: ok: ${execs:-?} runs, coverage ${cov:-?} edges")
  fi
done
end=$(date +%s)
echo "run_fuzz: summary (seed ${seed}, ${seconds} s per target, build $((built - start)) s, runs $((end - built)) s)"
for line in "${summary[@]}"; do echo "  ${line}"; done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run_fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
