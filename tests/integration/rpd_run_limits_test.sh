#!/usr/bin/env bash
# rpd run --max-trial-seconds / --max-trial-memory end to end (issue 19, item 3): with limits that
# are not hit the table is the one of a run without limits (1 job or 2); a trial that sleeps past
# its time and one that allocates past its memory (the test-only hook RPD_TEST_TRIAL_HOOK,
# framework/experiment/runner.h) are recorded crashed (timeout / memory), the other trials run
# and are stored as without limits, and rpd run exits 3.
#   rpd_run_limits_test.sh RPD SOURCE_DIR WORK_DIR
set -euo pipefail
rpd="$1"
config="$2/tests/data/experiment/tiny_sweep.yaml"
work="$3"
rm -rf "${work}"
mkdir -p "${work}"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
table() { "${rpd}" table "$1/tiny_sweep" --format csv; }
query() { sqlite3 "$1/tiny_sweep/results.sqlite" "$2"; }

"${rpd}" run "${config}" --results "${work}/reference" --jobs 1 >/dev/null 2>&1 || fail "reference run"
for jobs in 1 2; do
  "${rpd}" run "${config}" --results "${work}/limits${jobs}" --jobs ${jobs} \
    --max-trial-seconds 600 --max-trial-memory 16G >/dev/null 2>"${work}/limits${jobs}.err" ||
    fail "limits not hit, ${jobs} jobs: $(cat "${work}/limits${jobs}.err")"
  [ "$(table "${work}/limits${jobs}")" = "$(table "${work}/reference")" ] ||
    fail "limits not hit changed the table (${jobs} jobs)"
done

# trial (0, 1) sleeps past 10 s, trial (1, 0) touches 4 GiB past 300 MiB (a loaded machine takes
# seconds to fault that much in: the time limit leaves it room)
rc=0
RPD_TEST_TRIAL_HOOK='0/1:sleep=600,1/0:allocate=4096' "${rpd}" run "${config}" \
  --results "${work}/hit" --jobs 2 --max-trial-seconds 10 --max-trial-memory 300M \
  >/dev/null 2>"${work}/hit.err" || rc=$?
[ ${rc} -eq 3 ] || fail "limits hit: exit ${rc}, expected 3: $(cat "${work}/hit.err")"
grep -q "cell 0 (oracle.error_rate=0.0) trial 1 crashed: timeout: the trial ran longer than --max-trial-seconds 10" \
  "${work}/hit.err" || fail "no timeout: $(cat "${work}/hit.err")"
grep -q "cell 1 (oracle.error_rate=0.2) trial 0 crashed: memory: the trial's process grew past --max-trial-memory 300M" \
  "${work}/hit.err" || fail "no memory stop: $(cat "${work}/hit.err")"
grep -q "4 trials ran, 0 already stored, 2 crashed (1 timeout, 1 memory)" "${work}/hit.err" ||
  fail "summary: $(cat "${work}/hit.err")"
# the two other trials are stored exactly as in the run without limits
metrics="select cell, trial, system, name, value from metrics where (cell, trial) in ((0, 0), (1, 1)) order by 1, 2, 3, 4"
[ "$(query "${work}/hit" "${metrics}")" = "$(query "${work}/reference" "${metrics}")" ] ||
  fail "the trials that ran differ from the run without limits"
[ "$(query "${work}/hit" "select count(*) from trials where status = 'crashed'")" -eq 2 ] ||
  fail "crashed trials not stored"
echo "1 passed, 0 failed: limits not hit (1 and 2 jobs), timeout and memory recorded"
