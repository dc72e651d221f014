#!/usr/bin/env bash
# The main job (scripts/main's run: experiments/paper_case.yaml, simulated execution) with
# --jobs 2, repeated: median wall time, the range, and the peak resident memory of each run
# (/usr/bin/time -v, the whole process tree's largest member).
#
#   bench/experiment/main_job.sh [RPD] [REPEATS] [CONFIG]
#   (defaults: build/release/framework/cli/rpd, 3, experiments/paper_case.yaml)
set -euo pipefail
rpd="${1:-build/release/framework/cli/rpd}"
repeats="${2:-3}"
config="${3:-experiments/paper_case.yaml}"
name="$(basename "$config" .yaml)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

: > "$scratch/wall"; : > "$scratch/rss"
for ((r = 0; r < repeats; r++)); do
  /usr/bin/time -v "$rpd" run "$config" --fresh --jobs 2 --results "$scratch/results" \
    > "$scratch/out" 2> "$scratch/time"
  # "Elapsed (wall clock) time (h:mm:ss or m:ss): 0:41.23"
  awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0;
              for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s}' "$scratch/time" >> "$scratch/wall"
  awk -F': ' '/Maximum resident set size/ {print $2}' "$scratch/time" >> "$scratch/rss"
done
trials=$(sqlite3 "$scratch/results/$name/results.sqlite" "select count(*) from trials")
worlds=$(sqlite3 "$scratch/results/$name/results.sqlite" \
  "select coalesce(sum(value), 0) from metrics where name = 'worlds' and system = 'full'")
printf '%s: %s trials, %s worlds of the full system, --jobs 2, %d runs\n' "$name" "$trials" "$worlds" \
  "$repeats"
printf '  wall: median %.1f s (min %.1f, max %.1f)\n' "$(median < "$scratch/wall")" \
  "$(sort -g "$scratch/wall" | head -1)" "$(sort -g "$scratch/wall" | tail -1)"
printf '  peak resident memory: median %.0f MB (max %.0f MB)\n' \
  "$(awk '{print $1 / 1024}' "$scratch/rss" | median)" "$(sort -g "$scratch/rss" | tail -1 | awk '{print $1 / 1024}')"
echo "  the table of the last run:"
sed 's/^/    /' "$scratch/out"
