#!/usr/bin/env bash
# rpd run stopped by SIGTERM / SIGINT, end to end (issue 19, item 3): the first signal stops
# scheduling, the running trial finishes and is stored, the run exits 143 / 130 printing the
# command to rerun and writes no table; the rerun gives the same table as an uninterrupted run.
# Trials in threads (no limits) and in child processes (with a limit). A second signal abandons
# the running trials at once. Trials are slowed down by the test-only hook RPD_TEST_TRIAL_HOOK
# (framework/experiment/runner.h) so that the signal lands mid-run.
#   rpd_run_signals_test.sh RPD SOURCE_DIR WORK_DIR
set -euo pipefail
set -m  # background jobs in their own process group, not ignoring SIGINT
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
stored() { sqlite3 "$1/tiny_sweep/results.sqlite" "select count(*) from trials" 2>/dev/null || echo 0; }

"${rpd}" run "${config}" --results "${work}/reference" --jobs 1 >/dev/null 2>&1 || fail "reference run"
reference="$(table "${work}/reference")"

# interrupt DIR SIGNAL EXPECTED_EXIT [OPTIONS...]: run with every trial slowed to 1 s, send the
# signal once the first trial is stored, check the exit and the message, then rerun to the end
interrupt() {
  local dir="$1" sig="$2" expected="$3"
  shift 3
  RPD_TEST_TRIAL_HOOK='*/*:sleep=1' "${rpd}" run "${config}" --results "${dir}" --jobs 1 "$@" \
    >"${dir}.out" 2>"${dir}.err" &
  local pid=$! waited=0
  until [ "$(stored "${dir}")" -ge 1 ]; do
    sleep 0.1
    waited=$((waited + 1))
    [ ${waited} -lt 600 ] || fail "no trial stored after 60 s"
  done
  kill -"${sig}" ${pid}
  local rc=0
  wait ${pid} || rc=$?
  [ ${rc} -eq "${expected}" ] || fail "SIG${sig}: exit ${rc}, expected ${expected}: $(cat "${dir}.err")"
  grep -q "rpd run: stopped by SIG${sig}: " "${dir}.err" || fail "no stop message: $(cat "${dir}.err")"
  grep -qF "rpd run: rerun to finish: rpd run ${config} --results ${dir} --jobs 1" "${dir}.err" ||
    fail "no rerun command: $(cat "${dir}.err")"
  [ ! -e "${dir}/tiny_sweep/table.md" ] || fail "a stopped run wrote a table"
  local n
  n="$(stored "${dir}")"
  [ "${n}" -ge 1 ] && [ "${n}" -lt 4 ] || fail "SIG${sig}: ${n} trials stored, expected 1 to 3"
  "${rpd}" run "${config}" --results "${dir}" --jobs 1 "$@" >/dev/null 2>"${dir}.rerun" ||
    fail "the rerun failed: $(cat "${dir}.rerun")"
  grep -q "$((4 - n)) trials ran, ${n} already stored" "${dir}.rerun" ||
    fail "the rerun did not resume: $(cat "${dir}.rerun")"
  [ "$(table "${dir}")" = "${reference}" ] || fail "SIG${sig}: the resumed table differs"
}
interrupt "${work}/term" TERM 143
interrupt "${work}/int" INT 130
interrupt "${work}/term_children" TERM 143 --max-trial-seconds 300

# a second signal abandons the running trial at once
RPD_TEST_TRIAL_HOOK='*/*:sleep=30' "${rpd}" run "${config}" --results "${work}/twice" --jobs 1 \
  >/dev/null 2>"${work}/twice.err" &
pid=$!
# the cell files are written just before the trials start
until [ -e "${work}/twice/tiny_sweep/cells/1.yaml" ]; do sleep 0.1; done
sleep 0.5
start=$(date +%s)
kill -TERM ${pid}
sleep 0.3
kill -TERM ${pid}
rc=0
wait ${pid} || rc=$?
[ ${rc} -eq 143 ] || fail "second SIGTERM: exit ${rc}"
[ $(($(date +%s) - start)) -lt 10 ] || fail "the second SIGTERM did not abandon the trial"
grep -q "SIGTERM again: the running trials are abandoned" "${work}/twice.err" ||
  fail "no abandon message: $(cat "${work}/twice.err")"
grep -q "rerun to finish: rpd run" "${work}/twice.err" || fail "no rerun command after abandoning"
[ "$(stored "${work}/twice")" -eq 0 ] || fail "an abandoned trial was stored"
echo "1 passed, 0 failed: SIGTERM, SIGINT, SIGTERM with child processes, second SIGTERM"
