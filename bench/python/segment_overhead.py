#!/usr/bin/env python3
"""The Python binding's overhead per call of rpd.segment, side by side with the C++ call.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/segment_overhead.py [--repeats N]

For each segmenter (the seed's TDNN bank, and the cheap rules heuristic, where a fixed overhead
weighs most) the same model and filtered trace are segmented REPEATS times through the binding
(time.perf_counter around rpd.segment: argument conversion, the call, the result object) and
REPEATS times in C++ (rpd._core._time_segment_cpp: std::chrono around analysis::Segment in a loop,
same process), in alternating rounds; prints the medians, the overhead per call and its share.
"""

import argparse
import statistics
import time

import rpd
from rpd import _core


def measure(model, filtered, repeats, rounds):
    py_times, cpp_times = [], []
    for _ in range(rounds):
        for _ in range(repeats):
            start = time.perf_counter()
            rpd.segment(model, filtered)
            py_times.append(time.perf_counter() - start)
        cpp_times += _core._time_segment_cpp(model, filtered, repeats)
    return statistics.median(py_times), statistics.median(cpp_times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=50, help="calls per round (default 50)")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds (default 5)")
    args = parser.parse_args()
    demo = rpd.demonstrate("paper_case", 1, profile="novice")
    assert demo.ok, demo.reason
    filtered = rpd.filter_trace(demo.trace)
    print(f"trace: {len(demo.trace)} samples, {len(filtered)} filtered vectors; "
          f"{args.rounds} x {args.repeats} calls each")
    print(f"{'segmenter':<10} {'C++ median':>12} {'Python median':>14} {'overhead':>10} {'share':>7}")
    for kind, options in (("tdnn", {"epochs_scale": 0.001}), ("rules", {})):
        model = rpd.train_segmenter(rpd.SegmenterConfig(kind, **options), [filtered])
        py, cpp = measure(model, filtered, args.repeats, args.rounds)
        print(f"{kind:<10} {cpp * 1e6:>10.1f} us {py * 1e6:>12.1f} us {(py - cpp) * 1e6:>7.1f} us "
              f"{(py - cpp) / cpp * 100:>6.2f}%")


if __name__ == "__main__":
    main()
