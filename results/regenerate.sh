#!/usr/bin/env bash
# Regenerates results/reference/ from the experiment suite: every named config (default: all of
# experiments/*.yaml) is run fresh and its tables and plots are copied to results/reference/NAME/.
#
#   results/regenerate.sh [NAME ...]          (RPD=path/to/rpd to use another build)
#
# The headline segmenter table on held-out demonstrations is experiments/segmenter_table.sh, and
# the suite's wall times are bench/experiment/suite_timing.sh (both write into results/reference).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rpd="${RPD:-${root}/build/release/framework/cli/rpd}"
export RPD_DATA_DIR="${RPD_DATA_DIR:-${root}}"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "${root}"/experiments/*.yaml; do names+=("$(basename "$f" .yaml)"); done
fi
scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT
for name in "${names[@]}"; do
  echo "regenerate: ${name}" >&2
  "${rpd}" run "${root}/experiments/${name}.yaml" --fresh --results "${scratch}" > /dev/null
  dest="${root}/results/reference/${name}"
  rm -rf "${dest}.new"
  mkdir -p "${dest}.new"
  cp "${scratch}/${name}"/table.* "${scratch}/${name}"/headline.* "${dest}.new/"
  if [ -d "${scratch}/${name}/plots" ]; then cp "${scratch}/${name}"/plots/* "${dest}.new/"; fi
  # keep hand-written notes (README.md, timing.txt) of the old reference
  for keep in README.md timing.txt; do
    if [ -f "${dest}/${keep}" ]; then cp "${dest}/${keep}" "${dest}.new/"; fi
  done
  rm -rf "${dest}"
  mv "${dest}.new" "${dest}"
done
