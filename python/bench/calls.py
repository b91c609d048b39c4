"""Runs one call N times, for an instruction count under callgrind (load-independent).

    PYTHONHASHSEED=0 valgrind --tool=callgrind --toggle-collect='*EvaluateFunction*' \
        --callgrind-out-file=cg.N.out /usr/bin/python3 python/bench/calls.py evaluate N
    callgrind_annotate --inclusive=yes --threshold=100 cg.N.out   # for N = 50 and 250

Per call: the difference of the two runs' inclusive counts over 200 (the first call's
reading of the tasks file drops out); over the C++ call: EvaluateFunction less
EvaluateGrasp and PrimitiveWrenches (docs/python.md, *Overhead of evaluate*).

CALL is evaluate (cograsp.evaluate of quality_box_grasp.json with cone_edges = 1, as
bench_evaluate.py's first input), json (_core._evaluate_json) or cpp (_core._evaluate_seconds,
the C++ call alone). Run it from the source tree (the default tasks file is found there).
"""

import json
import pathlib
import sys

import cograsp
from cograsp import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    call, count = sys.argv[1], int(sys.argv[2])
    with open(ROOT / "config" / "examples" / "quality_box_grasp.json", encoding="utf-8") as f:
        spec = dict(json.load(f), cone_edges=1)
    cograsp.evaluate(spec)  # the tasks file read, the caches filled
    if call == "cpp":
        _core._evaluate_seconds(spec, count)
        return
    function = {"evaluate": cograsp.evaluate, "json": _core._evaluate_json}[call]
    for _ in range(count):
        function(spec)


if __name__ == "__main__":
    main()
