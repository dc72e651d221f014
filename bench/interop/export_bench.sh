#!/usr/bin/env bash
# Exporting demonstrations to robomimic's HDF5 layout (issue 18: 100 demonstrations in under 2 s).
#
#   bench/interop/export_bench.sh [WORK_DIR] [RPD]     (defaults: /tmp/rpd_export_bench,
#                                                       build/release/framework/cli/rpd)
#
# Generates 10 novice paper_case demonstrations once (rpd generate, with state columns), copies
# them to 100 trace files (10 copies of each, renamed), then measures side by side, 3 runs each:
#   rpd export --format robomimic (100 traces -> demos.hdf5),
#   rpd import (demos.hdf5 -> 100 traces),
#   h5py reading every dataset of the file (/usr/bin/python3, for scale).
# Prints the medians and the file's size.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="${1:-/tmp/rpd_export_bench}"
rpd="${2:-${root}/build/release/framework/cli/rpd}"
export RPD_DATA_DIR="${RPD_DATA_DIR:-${root}}"
mkdir -p "${work}"
if [ ! -f "${work}/ten/paper_case_0009.csv" ]; then
  "${rpd}" generate --scenario paper_case --count 10 --seed 18 --profile novice \
    --out "${work}/ten" > /dev/null
fi
rm -rf "${work}/hundred"
mkdir -p "${work}/hundred"
cp "${work}/ten/demonstrator.yaml" "${work}/hundred/"
for i in $(seq 0 99); do
  src=$(printf "paper_case_%04d" $((i % 10)))
  dst=$(printf "demo_%04d" "${i}")
  cp "${work}/ten/${src}.csv" "${work}/hundred/${dst}.csv"
  cp "${work}/ten/${src}.json" "${work}/hundred/${dst}.json"
done
samples=$(cat "${work}"/hundred/*.csv | grep -vc '^t,')

# "wall cpu" seconds of a command (cpu = user + sys): the machine is shared, so the CPU time is
# quoted beside the wall time
measure() {
  /usr/bin/time -f "%e %U %S" -o "${work}/time.txt" "$@" > /dev/null
  awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }' "${work}/time.txt"
}
median() { printf "%s\n" "$@" | sort -g | sed -n 2p; }

declare -A wall cpu
for run in 1 2 3; do
  rm -rf "${work}/back"
  for what in export import h5py; do
    case "${what}" in
      export) cmd=("${rpd}" export --format robomimic "${work}/hundred" -o "${work}/demos.hdf5") ;;
      import) cmd=("${rpd}" import "${work}/demos.hdf5" -o "${work}/back") ;;
      h5py) cmd=(/usr/bin/python3 -c "
import h5py
f = h5py.File('${work}/demos.hdf5', 'r')
f.visititems(lambda name, obj: obj[()] if isinstance(obj, h5py.Dataset) else None)") ;;
    esac
    read -r w c <<< "$(measure "${cmd[@]}")"
    wall[${what}]+="${w} "
    cpu[${what}]+="${c} "
  done
done
size=$(du -m "${work}/demos.hdf5" | cut -f1)
echo "100 demonstrations, ${samples} samples, demos.hdf5 ${size} MB; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "medians of 3 (wall / CPU = user + sys, seconds), ratio of CPU to export's CPU:"
e=$(median ${cpu[export]})
for what in export import h5py; do
  wm=$(median ${wall[${what}]})
  cm=$(median ${cpu[${what}]})
  printf "  %-7s wall %6.3f  cpu %6.3f  (%.2f x export)   runs: wall %s\n" "${what}" "${wm}" "${cm}" \
    "$(echo "${cm} / ${e}" | bc -l)" "${wall[${what}]}"
done
