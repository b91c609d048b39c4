"""evaluate, primitive_wrenches, epsilon and q_distance against cograsp-quality."""

import copy
import inspect
import json
import math
import sys
import threading
import time

import numpy as np
import pytest

import cograsp
from conftest import ROOT, tool_error, tool_json

BOX_GRASP = ROOT / "config" / "examples" / "quality_box_grasp.json"


def wrenches_of(spec):
    positions = [c["position"] for c in spec["contacts"]]
    normals = [c["normal"] for c in spec["contacts"]]
    return cograsp.primitive_wrenches(positions, normals, friction=spec["friction"],
                                      cone_edges=spec["cone_edges"], center=spec["center"],
                                      max_radius=spec["max_radius"])


def test_evaluate_matches_the_tool(box_grasp_spec):
    expected = tool_json("cograsp-quality", BOX_GRASP)
    assert cograsp.evaluate(box_grasp_spec) == expected
    assert expected["force_closure"] is True
    assert set(expected["tasks"]) == {"T1", "T2", "T3", "T4", "T5", "T6"}


def test_evaluate_accepts_numpy_arrays(box_grasp_spec):
    spec = copy.deepcopy(box_grasp_spec)
    spec["center"] = np.array(spec["center"])
    spec["cone_edges"] = np.int64(8)
    for contact in spec["contacts"]:
        contact["position"] = np.array(contact["position"])
        contact["normal"] = np.array(contact["normal"], dtype=np.int32)
    assert cograsp.evaluate(spec) == cograsp.evaluate(box_grasp_spec)


@pytest.mark.parametrize("tasks", [
    ["T3", "T1"],
    {"lift": {"background": 0.2, "wrenches": [[0, 1, 0, 0, 0, 0.5], [0, 1, 0, 0, 0, -0.5]]}},
])
def test_evaluate_tasks_match_the_tool(box_grasp_spec, tasks):
    spec = dict(box_grasp_spec, tasks=tasks)
    assert cograsp.evaluate(spec) == tool_json("cograsp-quality", "-", stdin=json.dumps(spec))


def bad(spec, **changes):
    spec = copy.deepcopy(spec)
    for key, value in changes.items():
        if value is None:
            del spec[key]
        else:
            spec[key] = value
    return spec


def contact0(spec, **changes):
    """spec with its first contact changed (a value None deletes the key)."""
    spec = copy.deepcopy(spec)
    for key, value in changes.items():
        if value is None:
            spec["contacts"][0].pop(key, None)
        else:
            spec["contacts"][0][key] = value
    return spec


LIFT = {"background": 0.2, "wrenches": [[0, 1, 0, 0, 0, 0.5], [0, 1, 0, 0, 0, -0.5]]}

# One case per kind of bad input; the message must be the tool's. evaluate() converts a
# spec straight into the C++ input and hands every spec it declines to the JSON route,
# whose parser words the message: each case checks a refusal of the direct converter.
BAD_SPECS = {
    "friction a bool": lambda s: bad(s, friction=True),
    "friction a string": lambda s: bad(s, friction="0.4"),
    "missing cone edges": lambda s: bad(s, cone_edges=None),
    "cone edges a bool": lambda s: bad(s, cone_edges=True),
    "cone edges too many": lambda s: bad(s, cone_edges=1001),
    "missing max radius": lambda s: bad(s, max_radius=None),
    "negative max radius": lambda s: bad(s, max_radius=-1),
    "short center": lambda s: bad(s, center=[0, 0]),
    "center not a list": lambda s: bad(s, center=0),
    "center with a string": lambda s: bad(s, center=[0, "0", 0]),
    "missing contacts": lambda s: bad(s, contacts=None),
    "contacts an object": lambda s: bad(s, contacts={"a": 1}),
    "contact not an object": lambda s: bad(s, contacts=[[0, 0, 0]]),
    "missing position": lambda s: contact0(s, position=None),
    "missing normal": lambda s: contact0(s, normal=None),
    "long normal": lambda s: contact0(s, normal=[0, 1, 0, 0]),
    "contact friction negative": lambda s: contact0(s, friction=-1),
    "contact cone edges a float": lambda s: contact0(s, cone_edges=4.0),
    "tangent parallel": lambda s: contact0(s, tangent=[0, 2, 0]),
    "tangent short": lambda s: contact0(s, tangent=[1, 0]),
    "bad contact after good ones": lambda s: bad(s, contacts=s["contacts"] + [{"position": [0, 0, 0]}]),
    "task not a name": lambda s: bad(s, tasks=["T1", 3]),
    "tasks a string": lambda s: bad(s, tasks="T1"),
    "empty custom tasks": lambda s: bad(s, tasks={}),
    "custom task not an object": lambda s: bad(s, tasks={"lift": [1]}),
    "custom task short wrench": lambda s: bad(s, tasks={"lift": dict(LIFT, wrenches=[[0, 1, 0]])}),
    "custom task missing wrenches": lambda s: bad(s, tasks={"lift": {"background": 0.2}}),
    "custom tasks, the second bad": lambda s: bad(s, tasks={"b": dict(LIFT, background=0),
                                                            "a": LIFT}),
    "missing friction": lambda s: bad(s, friction=None),
    "negative friction": lambda s: bad(s, friction=-0.1),
    "cone edges zero": lambda s: bad(s, cone_edges=0),
    "cone edges not an integer": lambda s: bad(s, cone_edges=8.5),
    "max radius zero": lambda s: bad(s, max_radius=0),
    "no contacts": lambda s: bad(s, contacts=[]),
    "zero normal": lambda s: bad(s, contacts=[{"position": [0, 0, 0], "normal": [0, 0, 0]}]),
    "short position": lambda s: bad(s, contacts=[{"position": [0, 0], "normal": [0, 0, 1]}]),
    "unknown task": lambda s: bad(s, tasks=["T9"]),
    "empty task list": lambda s: bad(s, tasks=[]),
    "bad custom task": lambda s: bad(s, tasks={"x": {"background": -1, "wrenches": []}}),
    "not an object": lambda s: [1, 2, 3],
}


@pytest.mark.parametrize("case", sorted(BAD_SPECS))
def test_bad_spec_raises_the_tools_message(box_grasp_spec, case):
    spec = BAD_SPECS[case](box_grasp_spec)
    message = tool_error("cograsp-quality", "-", stdin=json.dumps(spec))
    assert message.startswith("<stdin>: ")
    with pytest.raises(ValueError) as raised:
        cograsp.evaluate(spec)
    assert str(raised.value) == message[len("<stdin>: "):]


def both_routes(spec):
    """evaluate(spec) and the JSON route's result, or each one's ValueError message."""
    results = []
    for call in (cograsp.evaluate, cograsp._core._evaluate_json):
        try:
            results.append(call(spec))
        except ValueError as error:
            results.append(("ValueError", str(error)))
    return results


def plain_spec(spec):
    """The spec as the JSON route reads it (numpy arrays and scalars by their tolist())."""
    if isinstance(spec, dict):
        return {key: plain_spec(value) for key, value in spec.items()}
    if isinstance(spec, (list, tuple)):
        return [plain_spec(value) for value in spec]
    return spec.tolist() if hasattr(spec, "tolist") else spec


def numpy_contacts(spec, make):
    spec = copy.deepcopy(spec)
    for contact in spec["contacts"]:
        contact["position"] = make(contact["position"])
        contact["normal"] = make(contact["normal"])
    return spec


# Valid specs in the forms evaluate() converts directly: the result must be the JSON
# route's, in the same key order; `direct` says whether the direct converter takes it.
VALID_SPECS = {
    "as shipped": (lambda s: s, True),
    "tuples": (lambda s: dict(s, center=tuple(s["center"]),
                              contacts=tuple(dict(c, position=tuple(c["position"]))
                                             for c in s["contacts"])), True),
    "float64 arrays": (lambda s: numpy_contacts(dict(s, center=np.array(s["center"])),
                                                np.array), True),
    "float32 arrays": (lambda s: numpy_contacts(s, lambda v: np.array(v, dtype=np.float32)),
                       True),
    "int32 arrays": (lambda s: numpy_contacts(s, lambda v: np.array(v, dtype=np.int32) * 0 +
                                              np.array([1, 2, 3], dtype=np.int32)), True),
    "strided arrays": (lambda s: numpy_contacts(s, lambda v: np.repeat(np.array(v), 2)[::2]),
                       True),
    "numpy float scalars": (lambda s: dict(s, friction=np.float64(0.4),
                                           max_radius=np.float32(0.25)), True),
    "numpy int scalar": (lambda s: dict(s, cone_edges=np.int64(4)), True),
    "per-contact friction, edges, tangent": (
        lambda s: contact0(s, friction=0.9, cone_edges=3, tangent=[1, 0, 1]), True),
    "no center": (lambda s: bad(s, center=None), True),
    "tasks by name, repeated": (lambda s: bad(s, tasks=["T3", "T1", "T3"]), True),
    "tasks as a tuple of numpy strings": (lambda s: bad(s, tasks=(np.str_("T2"),)), True),
    "custom tasks out of name order": (
        lambda s: bad(s, tasks={"z": LIFT, "a": dict(LIFT, wrenches=np.array(LIFT["wrenches"])),
                                "m": dict(LIFT, wrenches=[])}), True),
    "extra keys": (lambda s: dict(contact0(s, link="finger1"), note=[1, {"a": None}],
                                  count=3, flag=False), True),
    # Left to the JSON route, which takes them: the converter only declines.
    "byte-swapped array": (lambda s: bad(s, center=np.array(s["center"], dtype=">f8")), False),
    "float16 array": (lambda s: bad(s, center=np.array(s["center"], dtype=np.float16)), False),
    "uint64 array": (lambda s: bad(s, center=np.array([0, 0, 1], dtype=np.uint64)), False),
    "object array of contacts": (lambda s: dict(s, contacts=np.array(s["contacts"])), True),
}


@pytest.mark.parametrize("case", sorted(VALID_SPECS))
def test_direct_conversion_equals_the_json_route(box_grasp_spec, case):
    make, direct = VALID_SPECS[case]
    spec = make(dict(box_grasp_spec, cone_edges=2))  # small LPs: quick
    assert cograsp._core._direct_accepts(spec) is direct
    result, reference = both_routes(spec)
    assert result == reference
    assert list(result) == list(reference)
    assert list(result["tasks"]) == list(reference["tasks"])


class Text(str):
    """A str subclass, as a key: both routes read it by its text."""


@pytest.mark.parametrize("make_key", [
    lambda name: "".join(list(name)),  # an exact str that is not the interned one
    sys.intern,
    Text,
])
def test_keys_are_matched_by_their_text(box_grasp_spec, make_key):
    def rekey(value):
        if isinstance(value, dict):
            return {make_key(key): rekey(item) for key, item in value.items()}
        if isinstance(value, list):
            return [rekey(item) for item in value]
        return value

    spec = rekey(dict(contact0(box_grasp_spec, friction=0.9, cone_edges=3, tangent=[1, 0, 1]),
                      cone_edges=2, tasks={"z": LIFT, "a": LIFT}))
    assert cograsp._core._direct_accepts(spec)
    result, reference = both_routes(spec)
    assert result == reference
    assert list(result["tasks"]) == list(reference["tasks"]) == ["a", "z"]


def test_key_order_follows_each_calls_tasks(box_grasp_spec):
    # The report's key order is kept from call to call; a change of tasks must change it.
    base = dict(box_grasp_spec, cone_edges=2)
    for tasks in [["T3", "T1"], None, ["T3", "T1", "T3"], ["T2"], ["T3", "T1"],
                  {"b": LIFT, "a": LIFT}, None]:
        spec = base if tasks is None else dict(base, tasks=tasks)
        result, reference = both_routes(spec)
        assert result == reference
        assert list(result["tasks"]) == list(reference["tasks"])
        assert list(result["tasks"]) == sorted(set(tasks or [f"T{i}" for i in range(1, 7)]))


def test_direct_conversion_matches_the_tool(box_grasp_spec):
    spec = dict(contact0(box_grasp_spec, friction=0.9, cone_edges=3, tangent=[1, 0, 1]),
                tasks={"z": LIFT, "a": LIFT})
    assert cograsp._core._direct_accepts(spec)
    assert cograsp.evaluate(spec) == tool_json("cograsp-quality", "-", stdin=json.dumps(spec))


# Bad specs outside JSON text (numpy, Python objects): the message must be the JSON
# route's, which the direct converter hands them to.
BAD_PYTHON_SPECS = {
    "masked array": lambda s: bad(s, center=np.ma.masked_array([0, 0, 1], mask=[0, 1, 0])),
    "bool array": lambda s: bad(s, center=np.array([True, False, True])),
    "complex array": lambda s: bad(s, center=np.array([0, 0, 1j])),
    "2-d position": lambda s: contact0(s, position=np.zeros((1, 3))),
    "nan in an array": lambda s: contact0(s, normal=np.array([0, np.nan, 1])),
    "nan friction": lambda s: bad(s, friction=float("nan")),
    "infinite max radius": lambda s: bad(s, max_radius=float("inf")),
    "huge integer": lambda s: bad(s, max_radius=2**70),
    "huge integer in an extra key": lambda s: dict(s, note=2**70),
    "object in an extra key": lambda s: dict(s, note=object()),
    "object in a contact's extra key": lambda s: contact0(s, link=object()),
    "non-string key": lambda s: dict(s, **{"x": 1}) | {3: "x"},
    "custom task wrenches (2, 3)": lambda s: bad(s, tasks={"t": dict(LIFT,
                                                                   wrenches=np.ones((2, 3)))}),
    "numpy int cone edges out of range": lambda s: bad(s, cone_edges=np.int64(0)),
    "unknown task among known": lambda s: bad(s, tasks=["T1", "T9"]),
    "set of tasks": lambda s: bad(s, tasks={"T1"}),
}


@pytest.mark.parametrize("case", sorted(BAD_PYTHON_SPECS))
def test_bad_python_spec_raises_the_json_routes_message(box_grasp_spec, case):
    spec = BAD_PYTHON_SPECS[case](box_grasp_spec)
    assert not cograsp._core._direct_accepts(spec) or case == "unknown task among known"
    result, reference = both_routes(spec)
    assert isinstance(reference, tuple), reference
    assert result == reference


def test_bad_python_spec_messages_are_the_tools_where_json_can_say_it(box_grasp_spec):
    # The same content as JSON text gives the tool's message for the numpy forms too.
    spec = contact0(box_grasp_spec, normal=np.zeros(3, dtype=np.float32))
    message = tool_error("cograsp-quality", "-", stdin=json.dumps(plain_spec(spec)))
    with pytest.raises(ValueError) as raised:
        cograsp.evaluate(spec)
    assert str(raised.value) == message[len("<stdin>: "):] == "contacts[0].normal: zero vector"


def test_bad_tasks_file_raises_the_tools_message(box_grasp_spec, tmp_path):
    tasks = tmp_path / "tasks.yaml"
    tasks.write_text("tasks:\n  - {name: T1, force: [0, 1, 0, 0, 0, 0], torque_axes: [q]}\n")
    message = tool_error("cograsp-quality", "--tasks", tasks, BOX_GRASP)
    with pytest.raises(ValueError) as raised:
        cograsp.evaluate(box_grasp_spec, tasks_file=str(tasks))
    assert str(raised.value) == message


def shipped_specs():
    """cograsp-quality inputs from shipped files: config/examples/quality_box_grasp.json (as
    shipped and in the other forms of its schema) and the contacts of cograsp-grasp on
    shipped objects and hands (each contact with its extra "link" key)."""
    with open(BOX_GRASP, encoding="utf-8") as f:
        box = json.load(f)
    specs = {
        "box grasp file": box,
        "box grasp file, cone_edges 1": dict(box, cone_edges=1),
        "box grasp file, tasks by name": dict(box, tasks=["T6", "T2"]),
        "box grasp file, custom task": dict(box, tasks={"lift": LIFT}),
        "box grasp file, per-contact values": contact0(box, friction=0.7, cone_edges=5,
                                                       tangent=[1, 0, 0]),
    }
    for obj, hand, approach in [("box", "barrett_bh8_280", False),
                                ("box", "parallel_jaw", True),
                                ("beam", "barrett_bh8_280", False),
                                ("beam", "parallel_jaw", True)]:
        loaded_obj = cograsp.load_object(str(ROOT / "config" / "objects" / f"{obj}.yaml"))
        loaded_hand = cograsp.load_hand(str(ROOT / "config" / "hands" / f"{hand}.yaml"))
        grasp = cograsp.grasp(loaded_obj, loaded_hand, "0 0 0.15 0 1 0 0", approach=approach)
        assert grasp["status"] == "ok" and grasp["contacts"], (obj, hand, grasp["status"])
        specs[f"{obj} in {hand}"] = {"friction": loaded_hand.friction, "cone_edges": 8,
                                     "max_radius": loaded_obj.max_radius,
                                     "center": list(loaded_obj.center),
                                     "contacts": grasp["contacts"]}
    return specs


SHIPPED_SPECS = shipped_specs()


@pytest.mark.parametrize("case", sorted(SHIPPED_SPECS))
def test_evaluate_equals_the_json_route_and_the_tool_on_shipped_inputs(case):
    spec = SHIPPED_SPECS[case]
    assert cograsp._core._direct_accepts(spec)
    result = cograsp.evaluate(spec)
    assert result == tool_json("cograsp-quality", "-", stdin=json.dumps(spec))
    reference = cograsp._core._evaluate_json(spec)
    assert result == reference
    assert list(result) == list(reference) and list(result["tasks"]) == list(reference["tasks"])
    assert cograsp.evaluate(json.loads(json.dumps(spec))) == result  # fresh objects, same result


TASK_T1 = "tasks:\n  - {{name: T1, force: [0, 1, 0, 0, 0, 0], torque_axes: [{axes}], " \
          "torque: {torque}, background: 0.2}}\n"


def the_tools_tasks(spec, tasks):
    return tool_json("cograsp-quality", "--tasks", tasks, "-", stdin=json.dumps(spec))


@pytest.fixture
def fresh_tasks():
    """reload_tasks() before and after: no tasks file or default path cached across tests."""
    cograsp.reload_tasks()
    yield
    cograsp.reload_tasks()


def test_a_changed_tasks_file_is_read_again(box_grasp_spec, tmp_path, fresh_tasks):
    # The rule (python/README.md, Tasks): a tasks file is read on first use and checked
    # again (one stat) by the first call at least a second after its last check;
    # reload_tasks() makes the next call read it at once.
    spec = dict(box_grasp_spec, tasks=["T1"])
    tasks = tmp_path / "tasks.yaml"
    versions = [TASK_T1.format(axes="tau_x", torque=1.0), TASK_T1.format(axes="tau_z", torque=0.5),
                TASK_T1.format(axes="tau_y", torque=2.0)]
    expected = []
    for text in versions:
        tasks.write_text(text)
        expected.append(the_tools_tasks(spec, tasks))
    assert len({json.dumps(e, sort_keys=True) for e in expected}) == 3  # three different rho

    tasks.write_text(versions[0])
    assert cograsp.evaluate(spec, tasks_file=str(tasks)) == expected[0]
    tasks.write_text(versions[1])
    time.sleep(1.1)  # past the check interval: the next call stats the file, sees the change
    assert cograsp.evaluate(spec, tasks_file=str(tasks)) == expected[1]
    assert cograsp.q_distance(wrenches_of(spec), "T1", tasks_file=str(tasks)) == \
        expected[1]["tasks"]["T1"]
    tasks.write_text(versions[2])
    cograsp.reload_tasks()  # at once, whatever the time since the last check
    assert cograsp.evaluate(spec, tasks_file=str(tasks)) == expected[2]
    assert cograsp._core._evaluate_json(spec, tasks_file=str(tasks)) == expected[2]


def test_a_changed_default_tasks_path_is_searched_again(box_grasp_spec, tmp_path, monkeypatch,
                                                        fresh_tasks):
    # $COGRASP_TASKS is read with the default path: on first use, again at least a second
    # after the last check, and after reload_tasks().
    spec = dict(box_grasp_spec, tasks=["T1"])
    shipped = cograsp.evaluate(spec)
    assert shipped == tool_json("cograsp-quality", "-", stdin=json.dumps(spec))
    tasks = tmp_path / "tasks.yaml"
    tasks.write_text(TASK_T1.format(axes="tau_z", torque=0.5))
    expected = the_tools_tasks(spec, tasks)
    assert expected != shipped
    monkeypatch.setenv("COGRASP_TASKS", str(tasks))
    time.sleep(1.1)
    assert cograsp.evaluate(spec) == expected
    monkeypatch.delenv("COGRASP_TASKS")
    cograsp.reload_tasks()
    assert cograsp.evaluate(spec) == shipped


def test_a_missing_tasks_file_is_tried_on_every_call(box_grasp_spec, tmp_path, fresh_tasks):
    spec = dict(box_grasp_spec, tasks=["T1"])
    tasks = tmp_path / "later.yaml"
    message = tool_error("cograsp-quality", "--tasks", tasks, BOX_GRASP)
    with pytest.raises(ValueError) as raised:
        cograsp.evaluate(spec, tasks_file=str(tasks))
    assert str(raised.value) == message
    tasks.write_text(TASK_T1.format(axes="tau_x", torque=1.0))
    assert cograsp.evaluate(spec, tasks_file=str(tasks)) == the_tools_tasks(spec, tasks)


def test_evaluate_arguments(box_grasp_spec):
    spec = dict(box_grasp_spec, cone_edges=2)
    expected = cograsp.evaluate(spec)
    assert cograsp.evaluate(spec=spec) == expected
    assert cograsp.evaluate(spec, tasks_file=None) == expected
    assert cograsp.evaluate(spec, tasks_file=str(ROOT / "config" / "tasks.yaml")) == expected
    assert str(inspect.signature(cograsp.evaluate)) == "(spec, *, tasks_file=None)"
    for call in (lambda: cograsp.evaluate(), lambda: cograsp.evaluate(spec, None),
                 lambda: cograsp.evaluate(spec, tasks=["T1"]),
                 lambda: cograsp.evaluate(spec, spec=spec),
                 lambda: cograsp.evaluate(spec, tasks_file=3)):
        with pytest.raises(TypeError):
            call()


def test_evaluate_from_several_threads(box_grasp_spec):
    expected = cograsp.evaluate(box_grasp_spec)
    results = []
    errors = []

    def work():
        try:
            for _ in range(10):
                results.append(cograsp.evaluate(box_grasp_spec))
        except Exception as error:  # noqa: BLE001  (reported below)
            errors.append(error)

    threads = [threading.Thread(target=work) for _ in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    assert len(results) == 80
    assert all(result == expected for result in results)


def test_evaluate_both_routes_from_several_threads(box_grasp_spec):
    # Threads mixing the direct route, a spec it declines (a uint64 array: the JSON route
    # evaluates it), an unknown task (declined after the lookup) and a bad spec.
    base = dict(box_grasp_spec, cone_edges=2)
    cases = [
        (base, cograsp._core._evaluate_json(base)),
        (bad(base, center=np.array([0, 0, 0], dtype=np.uint64)),
         cograsp._core._evaluate_json(bad(base, center=[0, 0, 0]))),
        (bad(base, tasks=["T1", "T9"]), ("ValueError", "tasks[1]: unknown task 'T9'")),
        (bad(base, friction=-1), ("ValueError", "friction: must be >= 0")),
    ]
    failures = []

    def work(offset):
        for i in range(20):
            spec, expected = cases[(i + offset) % len(cases)]
            result, _ = both_routes(spec)
            if result != expected:
                failures.append((result, expected))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert failures == []


def test_epsilon_and_q_distance_match_the_tool(box_grasp_spec):
    expected = tool_json("cograsp-quality", BOX_GRASP)
    W = wrenches_of(box_grasp_spec)
    assert W.shape == (6 * 8, 6) and W.dtype == np.float64
    assert cograsp.epsilon(W) == {"force_closure": True, "epsilon": expected["epsilon"]}
    for name in expected["tasks"]:
        # The tool on this task alone: the LPs of several tasks share a warm-started
        # sequence, so rho can differ in the last bits with the set of tasks asked for.
        alone = tool_json("cograsp-quality", "-", stdin=json.dumps(dict(box_grasp_spec,
                                                                        tasks=[name])))
        quality = alone["tasks"][name]
        assert cograsp.q_distance(W, name) == {"rho": quality["rho"], "signed": quality["signed"]}
        assert quality["rho"] == pytest.approx(expected["tasks"][name]["rho"], rel=1e-12)
    assert cograsp.epsilon(W.tolist()) == cograsp.epsilon(W)  # lists too


def test_q_distance_custom_task_matches_the_tool(box_grasp_spec):
    lift = {"background": 0.2, "wrenches": [[0, 1, 0, 0, 0, 0.5], [0, 1, 0, 0, 0, -0.5]]}
    expected = tool_json("cograsp-quality", "-",
                         stdin=json.dumps(dict(box_grasp_spec, tasks={"lift": lift})))
    quality = cograsp.q_distance(wrenches_of(box_grasp_spec),
                                 {"background": 0.2, "wrenches": np.array(lift["wrenches"])})
    assert quality == {"rho": expected["tasks"]["lift"]["rho"],
                       "signed": expected["tasks"]["lift"]["signed"]}


def test_primitive_wrenches_follow_design_4_1():
    # An independent model of DESIGN 4.1 in numpy, on a contact with an oblique normal.
    p, n, c, mu, m, r = np.array([0.1, -0.2, 0.3]), np.array([1.0, 2.0, -2.0]), \
        np.array([0.0, 0.05, 0.1]), 0.3, 5, 0.25
    n = n / np.linalg.norm(n)
    a = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    t1 = a - a.dot(n) * n
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    expected = []
    for k in range(m):
        f = n + mu * (math.cos(2 * math.pi * k / m) * t1 + math.sin(2 * math.pi * k / m) * t2)
        expected.append(np.concatenate([f, np.cross(p - c, f) / r]))
    W = cograsp.primitive_wrenches([p], [n * 3.0], friction=mu, cone_edges=m, center=c,
                                   max_radius=r)
    np.testing.assert_allclose(W, np.array(expected), rtol=0, atol=1e-14)


def test_primitive_wrenches_defaults_and_per_contact_friction():
    W = cograsp.primitive_wrenches([[0, 0, 1]], [[0, 0, -1]])
    assert W.shape == (8, 6)
    np.testing.assert_allclose(np.linalg.norm(W[:, :2], axis=1), 0.5)  # mu = 0.5
    np.testing.assert_allclose(W[:, 3:], np.cross([0, 0, 1], W[:, :3]))  # c = 0, R_max = 1
    both = cograsp.primitive_wrenches(np.zeros((2, 3), dtype=np.int64), [[0, 0, 1]] * 2,
                                      friction=np.array([0.0, 1.0]), cone_edges=4)
    np.testing.assert_allclose(both[:4, :3], [[0, 0, 1]] * 4)
    np.testing.assert_allclose(np.linalg.norm(both[4:, :2], axis=1), 1.0)


def test_too_few_wrenches_are_not_force_closure():
    assert cograsp.epsilon(np.zeros((0, 6))) == {"force_closure": False, "epsilon": 0.0}
    assert cograsp.q_distance(np.eye(6), "T3")["rho"] == 0.0


W_OK = np.eye(6)
P_OK = [[0.0, 0.0, 0.0]]
N_OK = [[0.0, 0.0, 1.0]]

# (call, message) per dtype or shape error: ValueError naming the argument.
ARRAY_ERRORS = [
    (lambda: cograsp.epsilon(W_OK.astype(complex)),
     "W: expected real numbers, got dtype complex128"),
    (lambda: cograsp.epsilon(W_OK.astype(bool)), "W: expected real numbers, got dtype bool"),
    (lambda: cograsp.epsilon([["a"] * 6]), "W: expected real numbers, got dtype <U1"),
    (lambda: cograsp.epsilon(np.ones((4, 3))), "W: expected shape (n, 6), got (4, 3)"),
    (lambda: cograsp.epsilon(np.ones(6)), "W: expected shape (n, 6), got (6,)"),
    (lambda: cograsp.epsilon([[1, 2], [3]]), "W: expected an array of numbers"),
    (lambda: cograsp.epsilon(np.full((2, 6), np.nan)), "W[0, 0]: not a finite number"),
    (lambda: cograsp.q_distance(np.ones((7, 5)), "T3"), "W: expected shape (n, 6), got (7, 5)"),
    (lambda: cograsp.q_distance(W_OK, "T9"), "task: unknown task 'T9'"),
    (lambda: cograsp.q_distance(W_OK, {"background": 0.2, "wrenches": np.ones((2, 3))}),
     "task.wrenches: expected shape (n, 6), got (2, 3)"),
    (lambda: cograsp.q_distance(W_OK, {"background": 0, "wrenches": []}),
     "task.background: must be > 0"),
    (lambda: cograsp.q_distance(W_OK, 3), "task: expected a task name or "
     "{\"wrenches\": ..., \"background\": ...}"),
    (lambda: cograsp.primitive_wrenches(np.ones((1, 3), dtype=object), N_OK),
     "positions: expected real numbers, got dtype object"),
    (lambda: cograsp.primitive_wrenches([[0, 0, np.inf]], N_OK),
     "positions[0, 2]: not a finite number"),
    (lambda: cograsp.primitive_wrenches(np.zeros((0, 3)), np.zeros((0, 3))),
     "positions: no contacts"),
    (lambda: cograsp.primitive_wrenches(P_OK, [[0, 0, 1]] * 2),
     "normals: expected shape (1, 3) like positions, got (2, 3)"),
    (lambda: cograsp.primitive_wrenches(P_OK, [[0, 0, 0]]), "normals[0]: zero vector"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, friction=-1), "friction: must be >= 0"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, friction="x"),
     "friction: expected real numbers, got dtype <U1"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, friction=[0.1, 0.2]),
     "friction: expected shape (1,), got (2,)"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, cone_edges=2.0),
     "cone_edges: expected an integer"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, cone_edges=True),
     "cone_edges: expected an integer"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, cone_edges=0),
     "cone_edges: must be between 1 and 1000"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, center=[0, 0]),
     "center: expected shape (3,), got (2,)"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, max_radius=0.0), "max_radius: must be > 0"),
    (lambda: cograsp.primitive_wrenches(P_OK, N_OK, max_radius="1"),
     "max_radius: expected a number"),
    (lambda: cograsp.evaluate({"friction": object()}),
     "spec.friction: cannot be converted to JSON (object)"),
]


@pytest.mark.parametrize("index", range(len(ARRAY_ERRORS)))
def test_array_errors_name_the_argument(index):
    call, message = ARRAY_ERRORS[index]
    with pytest.raises(ValueError) as raised:
        call()
    assert str(raised.value) == message
