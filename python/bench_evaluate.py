"""Per-call overhead of cograsp.evaluate over the C++ call it wraps.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_evaluate.py [SPEC.json] [--repeats N]

Alternates, N times, one Python evaluate(spec) timed with perf_counter_ns and one C++
evaluation of the same (already converted) input timed inside C++ (_core._evaluate_seconds:
parse, wrenches, epsilon, task LPs, output JSON). Prints both medians, their difference,
and the median of the per-pair differences (the overhead: dict -> JSON -> dict, the
call, the GIL release).
"""

import argparse
import json
import pathlib
import statistics
import time

import cograsp
from cograsp import _core

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", nargs="?",
                        default=str(ROOT / "config" / "examples" / "quality_box_grasp.json"))
    parser.add_argument("--repeats", type=int, default=2000)
    args = parser.parse_args()
    with open(args.spec, encoding="utf-8") as f:
        spec = json.load(f)
    for _ in range(50):  # warm up: task library cache, allocators
        cograsp.evaluate(spec)
    python_us, cpp_us = [], []
    for _ in range(args.repeats):
        start = time.perf_counter_ns()
        cograsp.evaluate(spec)
        python_us.append((time.perf_counter_ns() - start) / 1e3)
        cpp_us.append(_core._evaluate_seconds(spec, 1)[0] * 1e6)
    overhead = [p - c for p, c in zip(python_us, cpp_us)]
    python_median, cpp_median = statistics.median(python_us), statistics.median(cpp_us)
    print(f"spec: {args.spec} ({len(spec['contacts'])} contacts), {args.repeats} pairs")
    print(f"python evaluate   median {python_median:9.2f} us")
    print(f"C++ call          median {cpp_median:9.2f} us")
    print(f"difference of medians  {python_median - cpp_median:9.2f} us")
    print(f"overhead (median of per-pair differences) {statistics.median(overhead):6.2f} us")


if __name__ == "__main__":
    main()
