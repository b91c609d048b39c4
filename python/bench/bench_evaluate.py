"""Per-call overhead of cograsp.evaluate over the C++ call it wraps.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_evaluate.py [SPEC.json]
        [--repeats N] [--full-repeats M]

Alternates one Python evaluate(spec), timed with perf_counter_ns, and one C++
evaluation of the same input already converted, timed inside C++ (_core._evaluate_seconds:
parse, wrenches, epsilon, task LPs, output JSON). The median of the per-pair
differences is the overhead: dict -> JSON -> dict, the call and the GIL release.

Two inputs: SPEC with cone_edges = 1 (N pairs; the same contacts, tasks and output
size, but six wrenches cannot be force closure, so the C++ call is a few small LPs and
the overhead stands out of the noise), and SPEC as given (M pairs; epsilon's 6-D hull
dominates).
"""

import argparse
import json
import pathlib
import statistics
import time

import cograsp
from cograsp import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]


def measure(spec, repeats):
    for _ in range(min(repeats, 20)):  # warm up: task library cache, allocators
        cograsp.evaluate(spec)
    python_us, cpp_us = [], []
    for _ in range(repeats):
        start = time.perf_counter_ns()
        cograsp.evaluate(spec)
        python_us.append((time.perf_counter_ns() - start) / 1e3)
        cpp_us.append(_core._evaluate_seconds(spec, 1)[0] * 1e6)
    overhead = statistics.median(p - c for p, c in zip(python_us, cpp_us))
    return statistics.median(python_us), statistics.median(cpp_us), overhead


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", nargs="?",
                        default=str(ROOT / "config" / "examples" / "quality_box_grasp.json"))
    parser.add_argument("--repeats", type=int, default=5000)
    parser.add_argument("--full-repeats", type=int, default=100)
    args = parser.parse_args()
    with open(args.spec, encoding="utf-8") as f:
        spec = json.load(f)
    print(f"spec: {args.spec} ({len(spec['contacts'])} contacts)")
    print(f"{'input':<24} {'pairs':>6} {'python':>12} {'C++':>12} {'overhead':>10}  (medians, us)")
    for label, variant, repeats in [("cone_edges = 1", dict(spec, cone_edges=1), args.repeats),
                                    ("as given", spec, args.full_repeats)]:
        if repeats <= 0:
            continue
        python_us, cpp_us, overhead = measure(variant, repeats)
        print(f"{label:<24} {repeats:>6} {python_us:>12.1f} {cpp_us:>12.1f} {overhead:>10.2f}")


if __name__ == "__main__":
    main()
