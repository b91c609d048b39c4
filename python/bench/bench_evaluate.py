"""Per-call overhead of cograsp.evaluate over the C++ call it wraps.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_evaluate.py [SPEC.json]
        [--repeats N] [--full-repeats M] [--interleaved]

Each round of a pair alternates:
  - Python evaluate(spec), timed with perf_counter_ns: the direct route (dict ->
    QualityInput, C++ evaluation, QualityReport -> dict);
  - the C++ call alone on the same input converted once beforehand, timed inside C++
    (_core._evaluate_seconds(spec, 1): PrimitiveWrenches and EvaluateGrasp on the
    QualityInput, what a C++ caller holding the input runs);
and, for comparison, the JSON route that evaluate() took before (and still takes for
every spec the direct converter declines):
  - _core._evaluate_json(spec) (dict -> nlohmann::json, cograsp-quality's work, json ->
    dict), timed in Python;
  - cograsp-quality's work on the converted JSON document, timed in C++
    (_core._evaluate_seconds(spec, 1, "json"): ParseQualityInput, PrimitiveWrenches,
    EvaluateGrasp, ToJson): the "C++ call" of the earlier figures.
The median of the per-pair differences is the overhead of each route. Each route's pairs
run in a loop of their own (in blocks of 500, the routes' blocks alternated, so that the
load drifts alike for all): a JSON-route call between two evaluate() calls would evict
the caches evaluate() uses and count that against it (--interleaved runs that way, one
pair of each route per round, as the figures before 2026-12-16 17:00 were taken). Two
empty calls are timed the same way: id(spec), a C builtin (the floor any function call
timed this way pays here), and _core._noop, a pybind11 binding without arguments.

Two inputs: SPEC with cone_edges = 1 (N pairs; the same contacts, tasks and output
size, but six wrenches cannot be force closure, so the C++ call is a few small LPs and
the overhead stands out of the noise), and SPEC as given (M pairs; epsilon's 6-D hull
dominates).

Run against a build without the direct route (no _evaluate_json), it measures
evaluate() against _evaluate_seconds(spec, 1) as that build defines them.
"""

import argparse
import json
import pathlib
import statistics
import time

import cograsp
from cograsp import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]
HAS_JSON_ROUTE = hasattr(_core, "_evaluate_json")


def timed_us(call, *args):
    start = time.perf_counter_ns()
    call(*args)
    return (time.perf_counter_ns() - start) / 1e3


def pairs(rows, python_call, cpp_call, spec, count):
    python_us, cpp_us = rows
    for _ in range(count):
        python_us.append(timed_us(python_call, spec))
        cpp_us.append(cpp_call(spec))


def direct_cpp_us(spec):
    return _core._evaluate_seconds(spec, 1)[0] * 1e6


def json_cpp_us(spec):
    return _core._evaluate_seconds(spec, 1, "json")[0] * 1e6


def measure(spec, repeats, interleaved):
    for _ in range(min(repeats, 20)):  # warm up: task library cache, allocators
        cograsp.evaluate(spec)
        if HAS_JSON_ROUTE:
            _core._evaluate_json(spec)
    rows = {"direct": ([], []), "json": ([], [])}
    floors = {"id": [], "noop": []}
    block = 1 if interleaved else min(repeats, 500)
    done = 0
    while done < repeats:
        count = min(block, repeats - done)
        pairs(rows["direct"], cograsp.evaluate, direct_cpp_us, spec, count)
        if HAS_JSON_ROUTE:
            pairs(rows["json"], _core._evaluate_json, json_cpp_us, spec, count)
        for _ in range(count):
            floors["id"].append(timed_us(id, spec))
        if hasattr(_core, "_noop"):
            for _ in range(count):
                floors["noop"].append(timed_us(_core._noop))
        done += count
    result = {}
    for route, (python_us, cpp_us) in rows.items():
        if python_us:
            result[route] = (statistics.median(python_us), statistics.median(cpp_us),
                             statistics.median(p - c for p, c in zip(python_us, cpp_us)))
    return result, {name: statistics.median(us) for name, us in floors.items() if us}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", nargs="?",
                        default=str(ROOT / "config" / "examples" / "quality_box_grasp.json"))
    parser.add_argument("--repeats", type=int, default=5000)
    parser.add_argument("--full-repeats", type=int, default=100)
    parser.add_argument("--interleaved", action="store_true",
                        help="one pair of each route per round (the earlier method)")
    args = parser.parse_args()
    with open(args.spec, encoding="utf-8") as f:
        spec = json.load(f)
    print(f"spec: {args.spec} ({len(spec['contacts'])} contacts)")
    if not HAS_JSON_ROUTE:
        print("(a build without the direct route: evaluate is its JSON route)")
    print(f"{'input':<16} {'route':<7} {'pairs':>6} {'python':>12} {'C++':>12} {'overhead':>10}"
          "  (medians, us)")
    for label, variant, repeats in [("cone_edges = 1", dict(spec, cone_edges=1), args.repeats),
                                    ("as given", spec, args.full_repeats)]:
        if repeats <= 0:
            continue
        result, floors = measure(variant, repeats, args.interleaved)
        for route, (python_us, cpp_us, overhead) in result.items():
            route = route if HAS_JSON_ROUTE else "(json)"
            print(f"{label:<16} {route:<7} {repeats:>6} {python_us:>12.1f} {cpp_us:>12.1f} "
                  f"{overhead:>10.2f}")
        for name, what in [("id", "id(spec), an empty builtin call"),
                           ("noop", "_core._noop, an empty binding call")]:
            if name in floors:
                print(f"{label:<16} {name:<7} {repeats:>6} {floors[name]:>12.2f}  ({what})")


if __name__ == "__main__":
    main()
