#!/usr/bin/env bash
# Stress test of simulated execution (issue 14): for every suite scenario, one demonstration is
# generated, its plan induced once with the perfect oracle, WORLDS test worlds drawn, and each
# world executed on the simulated PUMA by its own `rpd execute --simulate` process under
# `timeout` and `/usr/bin/time -v`. Every world must end (no timeout) and none may crash.
# Prints, per scenario, the count of each outcome class, hangs and crashes, the slowest world's
# wall time and the largest peak resident memory of one world; exits 1 on a hang or a crash.
#
#   bench/execution/sim_stress.sh [RPD] [WORLDS] [JOBS] [SCENARIO ...]
#   (defaults: build/release/framework/cli/rpd, 200, 2, paper_case sorting stacking pallet kitting
#   clear_table)
#   SIM_STRESS_TIMEOUT: seconds one world may take (default 120); SIM_STRESS_KEEP=DIR keeps the
#   files (demonstrations, plans, worlds, one log per world) in DIR.
set -euo pipefail
rpd="$(realpath "${1:-build/release/framework/cli/rpd}")"
worlds="${2:-200}"
jobs="${3:-2}"
shift 3 2>/dev/null || shift $#
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(paper_case sorting stacking pallet kitting clear_table)
limit="${SIM_STRESS_TIMEOUT:-120}"
if [ -n "${SIM_STRESS_KEEP:-}" ]; then
  scratch="$SIM_STRESS_KEEP"
  mkdir -p "$scratch"
else
  scratch="$(mktemp -d)"
  trap 'rm -rf "$scratch"' EXIT
fi
cd "$(dirname "$0")/../.."  # scenario names and the robot resolve from the source tree

# one world: "<world> <rc> <class> <wall s> <max rss KB>"
run_world() {
  local rpd="$1" kb="$2" scenario="$3" world="$4" limit="$5" log="$6"
  local rc=0
  /usr/bin/time -v -o "$log.time" timeout "$limit" \
    "$rpd" execute --plan "$kb" --world "$world" --scenario "$scenario" --simulate \
    > "$log" 2>&1 || rc=$?
  local name cls wall rss
  name="$(basename "$world" .yaml)"
  cls="$(sed -n "s/^$name: \([a-z_]*\) .*/\1/p" "$log" | head -1)"
  [ -n "$cls" ] || cls="-"
  wall="$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$log.time" |
    awk -F: '{s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s}')"
  rss="$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$log.time")"
  echo "$name $rc $cls ${wall:-0} ${rss:-0}"
}
export -f run_world

status=0
for s in "${scenarios[@]}"; do
  dir="$scratch/$s"
  mkdir -p "$dir/logs"
  # a demonstration (the first seed whose demonstration succeeds), its plan, the worlds
  trace=""
  for seed in 3 4 5 6 7; do
    if "$rpd" generate --scenario "$s" --count 1 --seed "$seed" --out "$dir/demo-$seed" \
      > "$dir/generate.log" 2>&1; then
      trace="$(ls "$dir/demo-$seed"/*.csv | head -1)"
      break
    fi
  done
  if [ -z "$trace" ]; then
    echo "$s: no demonstration succeeded (seeds 3-7); see $dir/generate.log" >&2
    status=1
    continue
  fi
  "$rpd" induce --scenario "$s" --ground-truth "$trace" --oracle perfect -o "$dir/plan" \
    --kb "$dir/kb" > "$dir/induce.log" 2>&1
  "$rpd" worlds --scenario "$s" --count "$worlds" --seed 5 --out "$dir/worlds" > /dev/null
  start=$(date +%s.%N)
  ls "$dir/worlds"/world*.yaml |
    xargs -P "$jobs" -I{} bash -c \
      'run_world "$0" "$1" "$2" "$3" "$4" "$5/logs/$(basename "$3" .yaml)"' \
      "$rpd" "$dir/kb" "$s" {} "$limit" "$dir" > "$dir/results.txt"
  end=$(date +%s.%N)
  awk -v s="$s" -v trace="$(basename "$trace")" -v wall="$(echo "$end - $start" | bc -l)" '
    { n++; if ($2 == 124) hang++; else if ($2 != 0 || $3 == "-") crash++; else cls[$3]++
      if ($4 > slow) { slow = $4; slowest = $1 }
      if ($5 > rss) { rss = $5; fattest = $1 } }
    END {
      line = ""
      for (c in cls) line = line sprintf(" %s=%d", c, cls[c])
      printf "%s (plan from %s): %d worlds in %.1f s wall:%s; hangs=%d crashes=%d; slowest %s %.2f s; peak RSS %s %.1f MB\n",
        s, trace, n, wall, line, hang, crash, slowest, slow, fattest, rss / 1024
    }' "$dir/results.txt"
  if awk '$2 != 0 || $3 == "-" { bad = 1 } END { exit !bad }' "$dir/results.txt"; then
    status=1
    awk '$2 != 0 || $3 == "-" { print "  " $0 }' "$dir/results.txt" | head -20
  fi
done
exit "$status"
