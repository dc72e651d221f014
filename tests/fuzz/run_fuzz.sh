#!/usr/bin/env bash
# Builds the planning-language parser fuzzer with clang-14 (libFuzzer + ASan + UBSan) and runs it
# for a bounded time on tests/fuzz/corpus. Exits non-zero when the fuzzer finds a crash, a
# sanitizer report, a non-ParseError exception or a round-trip violation.
#
#   tests/fuzz/run_fuzz.sh [SECONDS] [BUILD_DIR] [SEED]   (defaults: 60, build-fuzz, 1)
#
# The libFuzzer seed is fixed (and printed) so that a CI failure reproduces with the same command;
# pass another seed to explore further.
#
# The main build uses gcc and cannot build libFuzzer targets, so this script compiles the few
# sources it needs (rpd_core's error.cc, rpd_language) directly in one clang command line.
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${2:-${root}/build-fuzz}"
seed="${3:-1}"
mkdir -p "${out}/work-corpus" "${out}/artifacts"

sources=(
  "${root}/framework/core/error.cc"
  "${root}/framework/trace/bo_kind.cc"
  "${root}/framework/language/term.cc"
  "${root}/framework/language/condition.cc"
  "${root}/framework/language/symbolic_state.cc"
  "${root}/framework/language/operator.cc"
  "${root}/framework/language/text_format.cc"
  "${root}/framework/language/json_format.cc"
  "${root}/tests/fuzz/plan_parser_fuzz.cc"
)

echo "run_fuzz: building ${out}/plan_parser_fuzz" >&2
clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"${root}" -isystem /usr/include/eigen3 -DFMT_SHARED \
  "${sources[@]}" -lfmt -o "${out}/plan_parser_fuzz"

# the seed corpus is copied so that new inputs found by the run do not land in the repository
cp -f "${root}/tests/fuzz/corpus/"* "${root}/tests/data/language/"*.cond \
  "${root}/tests/data/language/"*.plan "${out}/work-corpus/"

echo "run_fuzz: fuzzing for ${seconds} s with -seed=${seed}" >&2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"${out}/plan_parser_fuzz" -seed="${seed}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=4096 -artifact_prefix="${out}/artifacts/" -print_final_stats=1 \
  "${out}/work-corpus"
