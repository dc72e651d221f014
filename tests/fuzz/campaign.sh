#!/usr/bin/env bash
# The long fuzzing campaign: every target in turn (one at a time), MINUTES minutes each (default
# 10), under `nice -n 10`, with the corpus kept between targets and runs in BUILD_DIR/work-corpus.
# Prints a summary line per target (runs, coverage, findings) and exits non-zero when any target
# found something; each finding's input is in BUILD_DIR/artifacts/TARGET/ and becomes a
# regression input (tests/fuzz/regressions/TARGET/, replayed by CTest) once fixed.
#
#   tests/fuzz/campaign.sh [MINUTES] [BUILD_DIR] [SEED] [TARGET...]   (defaults: 10, build/fuzz, 1)
set -uo pipefail
minutes="${1:-10}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${2:-${root}/build/fuzz}"
seed="${3:-1}"
shift $(($# < 3 ? $# : 3))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(plan_parser plan_json trace experiment_config scenario world_file oracle_answers
           kb_index segmenter_model urdf)
fi
mkdir -p "${out}"
status=0
lines=()
for target in "${targets[@]}"; do
  if ! summary=$(nice -n 10 "${root}/tests/fuzz/run_fuzz.sh" $((minutes * 60)) "${out}" "${seed}" \
                   "${target}" 2>"${out}/campaign-${target}.err"); then
    status=1
  fi
  lines+=("$(echo "${summary}" | grep "^  ${target}:")")
  echo "${lines[-1]}"
done
echo "campaign: ${minutes} min per target, seed ${seed}"
for line in "${lines[@]}"; do echo "${line}"; done
exit ${status}
