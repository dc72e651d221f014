#!/usr/bin/env bash
# The headline segmenter table (issue 6): every variant trained on 10 novice demonstrations of a
# scenario (as the seed did) and evaluated on 20 held-out novice demonstrations of it.
#
#   experiments/segmenter_table.sh [OUT_DIR] [RPD]     (defaults: results/reference/segmenter_table,
#                                                       build/release/framework/cli/rpd)
#
# Writes OUT_DIR/table.md (one row per scenario and variant) and OUT_DIR/train_seconds.txt; the
# traces and models go to OUT_DIR/work (not committed). Training and test batches use different
# batch seeds (101, 202), so no held-out trace is a training trace.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-${root}/results/reference/segmenter_table}"
rpd="${2:-${root}/build/release/framework/cli/rpd}"
work="${out}/work"
mkdir -p "${work}"
export RPD_DATA_DIR="${RPD_DATA_DIR:-${root}}"
table="${out}/table.md.partial"
: > "${out}/train_seconds.txt"
{
  echo "| scenario | segmenter | traces | frame acc % | edit | F1@10 % | F1@25 % | F1@50 % | exact % | boundary err (samples) |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
} > "${table}"
for scenario in paper_case sorting; do
  # a demonstration the simulated novice fails (rpd generate exits 1 and names it) is left out;
  # the table's traces column counts the held-out traces used
  for batch in "train 10 101" "test 20 202"; do
    read -r part count seed <<< "${batch}"
    rc=0
    "${rpd}" generate --scenario "${scenario}" --count "${count}" --seed "${seed}" \
      --profile novice --out "${work}/${scenario}-${part}" > /dev/null || rc=$?
    if [ "${rc}" -eq 1 ]; then
      echo "segmenter_table: ${scenario} ${part}: failed demonstrations left out (above)" >&2
    elif [ "${rc}" -ne 0 ]; then
      exit "${rc}"
    fi
  done
  # VARIANT = KIND or KIND:WINDOW (the TDNNs' input window, centred by default; causal: the
  # seed's delayed inputs), shown as "KIND (WINDOW)"
  for variant in tdnn tdnn_viterbi tdnn_multiclass tdnn:causal tdnn_viterbi:causal \
                 tdnn_multiclass:causal foa rules ground_truth; do
    kind="${variant%%:*}"
    window=""
    set_window=()
    if [ "${variant}" != "${kind}" ]; then
      window="${variant#*:}"
      set_window=(--set "window=${window}")
    fi
    label="${kind}${window:+ (${window})}"
    model="${work}/${scenario}-${kind}${window:+-${window}}.json"
    start=$(date +%s.%N)
    "${rpd}" train --data "${work}/${scenario}-train" --segmenter "${kind}" "${set_window[@]}" \
      -o "${model}" > /dev/null
    end=$(date +%s.%N)
    echo "${scenario} ${label// /} $(echo "${end} - ${start}" | bc)" >> "${out}/train_seconds.txt"
    "${rpd}" evaluate-segmenter --model "${model}" --data "${work}/${scenario}-test" |
      awk -v s="${scenario}" -v k="${kind}" -v l="${label}" \
        'NR > 2 { sub("\\| " k " ", "| " l " "); print "| " s " " $0 }' >> "${table}"
  done
done
mv "${table}" "${out}/table.md"
cat "${out}/table.md"
