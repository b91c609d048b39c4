"""plan and read_results against cograsp-plan (a short trial, N = 4)."""

import json
import warnings

import pytest

import cograsp
from conftest import ROOT, run_tool, tool_error

TRIAL = """\
trial:
  id: {id}
  object: {root}/config/objects/box.yaml
  metric: T3
  method: {method}
  ps: 0.5
  seed: 42
  hypotheses: 4
  preplanner: {{kind: primitive, density: 0.5}}
  observation: {{model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}}
  agents:
    - {{id: a1, hand: {root}/config/hands/barrett_bh8_280.yaml}}
    - {{id: a2, hand: {root}/config/hands/barrett_bh8_280.yaml}}
"""

TIMES = {"seconds", "preplan_seconds", "decide_seconds"}


def without_times(value):
    """The record without wall times, the only fields that differ between runs."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIMES}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def write_trial(directory, trial_id, method="DE"):
    path = directory / f"{trial_id}.yaml"
    path.write_text(TRIAL.format(id=trial_id, root=ROOT, method=method))
    return path


@pytest.fixture(scope="module")
def short_trials(tmp_path_factory):
    """Two short trials run by cograsp-plan, appended to one results.jsonl."""
    directory = tmp_path_factory.mktemp("plan")
    results = directory / "results.jsonl"
    records = {}
    for trial_id, method in [("short-DE", "DE"), ("short-DI", "DI")]:
        trial = write_trial(directory, trial_id, method)
        out = directory / trial_id
        run_tool("cograsp-plan", "--trial", trial, "--out", out, "--threads", 1,
                 "--append", results)
        records[trial_id] = (trial, json.loads((out / "result.json").read_text()))
    return results, records


def test_plan_matches_the_tool(short_trials):
    _, records = short_trials
    for trial, expected in records.values():
        record = cograsp.plan(str(trial), threads=1)
        assert without_times(record) == without_times(expected)
        assert set(record) == set(expected)
    assert expected["status"] == "ok" and len(expected["agents"]) == 2


def test_plan_with_all_threads_gives_the_same_record(short_trials):
    _, records = short_trials
    trial, expected = records["short-DE"]
    assert without_times(cograsp.plan(str(trial))) == without_times(expected)


def test_bad_trial_raises_the_tools_message(tmp_path):
    trial = tmp_path / "bad.yaml"
    trial.write_text(TRIAL.format(id="bad", root=ROOT, method="XX"))
    message = tool_error("cograsp-plan", "--trial", trial, "--out", tmp_path / "out")
    with pytest.raises(ValueError) as raised:
        cograsp.plan(str(trial))
    assert str(raised.value) == message
    with pytest.raises(ValueError, match="^threads: must be >= 0$"):
        cograsp.plan(str(trial), threads=-1)


def test_read_results(short_trials, tmp_path):
    results, records = short_trials
    frame = cograsp.read_results(str(results))
    assert list(frame["trial"]) == ["short-DE", "short-DI"]
    for _, row in frame.iterrows():
        expected = records[row["trial"]][1]
        assert row["method"] == expected["method"]
        assert row["achieved_quality"] == expected["achieved_quality"]
        assert row["choices.a1"] == expected["choices"]["a1"]
        assert row["agents"] == expected["agents"]
    torn = tmp_path / "torn.jsonl"
    torn.write_text(results.read_text() + '{"trial": "cut-o')
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert list(cograsp.read_results(str(torn))["trial"]) == ["short-DE", "short-DI"]
    assert len(caught) == 1 and "not a JSON object, dropped" in str(caught[0].message)
