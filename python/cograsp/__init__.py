"""cograsp from Python: grasp quality, simulated grasps and whole trials.

Every function is a thin view of the C++ code the command-line tools run, so it gives
the tools' numbers and, on bad input, raises ValueError with the tools' messages.

- evaluate(spec)                 cograsp-quality: its JSON input as a dict in, its output out
- primitive_wrenches(...)        (n*cone_edges, 6) contact wrenches, one per row
- epsilon(W), q_distance(W, t)   quality of a wrench set
- load_object, load_hand, grasp  cograsp-grasp
- plan(trial_yaml_path)          cograsp-plan's result.json record
- read_results(path)             a results.jsonl as a pandas DataFrame (needs pandas)
- reload_tasks()                 read the tasks files afresh on the next call
"""

import json as _json
import warnings as _warnings

from ._core import (  # noqa: F401  (re-exported)
    Hand,
    Object,
    epsilon,
    evaluate,
    grasp,
    load_hand,
    load_object,
    plan,
    primitive_wrenches,
    q_distance,
    reload_tasks,
)

__all__ = [
    "Hand", "Object", "epsilon", "evaluate", "grasp", "load_hand", "load_object", "plan",
    "primitive_wrenches", "q_distance", "read_records", "read_results", "reload_tasks",
]


def read_records(path):
    """The records of a results.jsonl, in file order, as dicts.

    A line that is not a JSON object (a torn last line of an interrupted run) is dropped
    with a warning, as the experiment runner does.
    """
    records = []
    with open(path, encoding="utf-8") as lines:
        for number, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            try:
                record = _json.loads(line)
            except ValueError:
                record = None
            if not isinstance(record, dict):
                _warnings.warn(f"{path}:{number}: not a JSON object, dropped", stacklevel=2)
                continue
            records.append(record)
    return records


try:
    import pandas as _pandas
except ImportError:  # read_results needs pandas; read_records does not
    _pandas = None

if _pandas is not None:

    def read_results(path):
        """A results.jsonl as a pandas DataFrame, one row per trial record.

        Nested objects become dotted columns (choices.a1, go.a2); the per-agent list
        stays one column, "agents", of lists of dicts.
        """
        return _pandas.json_normalize(read_records(path), sep=".")

else:

    def read_results(path):
        """Needs pandas (Debian: python3-pandas); read_records(path) gives plain dicts."""
        raise ImportError("cograsp.read_results needs pandas; use cograsp.read_records")
