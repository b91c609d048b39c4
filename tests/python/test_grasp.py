"""load_object, load_hand and grasp against cograsp-grasp."""

import numpy as np
import pytest

import cograsp
from conftest import ROOT, tool_error, tool_json

BOX = str(ROOT / "config" / "objects" / "box.yaml")
BARRETT = str(ROOT / "config" / "hands" / "barrett_bh8_280.yaml")
ABOVE = "0 0 0.15 0 1 0 0"  # palm 15 cm above the box, approaching along -z


@pytest.fixture(scope="module")
def box():
    return cograsp.load_object(BOX)


@pytest.fixture(scope="module")
def barrett():
    return cograsp.load_hand(BARRETT)


def test_loaded_models(box, barrett):
    assert box.name == "box"
    assert box.center == pytest.approx((0, 0, 0), abs=1e-12)
    assert box.max_radius == pytest.approx(0.5 * np.sqrt(0.4**2 + 0.1**2 + 0.1**2))
    assert "open" in barrett.preshapes and len(barrett.joints) > 0


@pytest.mark.parametrize("approach, preshape, task", [
    (True, "open", None),
    (True, "spherical", "T3"),
    (False, "open", None),
    (False, "open", "T3"),
])
def test_grasp_matches_the_tool(box, barrett, approach, preshape, task):
    args = ["--object", BOX, "--hand", BARRETT, "--pose", ABOVE, "--preshape", preshape]
    args += ["--approach"] if approach else []
    args += ["--task", task] if task else []
    expected = tool_json("cograsp-grasp", *args)
    assert cograsp.grasp(box, barrett, ABOVE, approach=approach, preshape=preshape,
                         task=task) == expected


def test_the_grasp_from_above_holds(box, barrett):
    result = cograsp.grasp(box, barrett, ABOVE)
    assert result["status"] == "ok" and len(result["contacts"]) == 6
    assert result["quality"]["force_closure"] and result["quality"]["epsilon"] > 0.03


def test_no_contact_gives_null_signed_qualities(box, barrett):
    args = ["--object", BOX, "--hand", BARRETT, "--pose", "0 0 0.5 0 1 0 0"]
    expected = tool_json("cograsp-grasp", *args)
    assert expected["status"] == "no_contact"
    result = cograsp.grasp(box, barrett, "0 0 0.5 0 1 0 0")
    assert result == expected and result["quality"]["tasks"]["T3"]["signed"] is None


def test_pose_as_numbers(box, barrett):
    by_text = cograsp.grasp(box, barrett, ABOVE, approach=True)
    assert cograsp.grasp(box, barrett, np.array([0, 0, 0.15, 0, 1, 0, 0]), approach=True) == by_text
    assert cograsp.grasp(box, barrett, [0, 0, 0.15, 0, 1, 0, 0], approach=True) == by_text


@pytest.mark.parametrize("pose", ["0 0 0.15", "0 0 0.15 0 0 0 0", "0 0 x 1 0 0 0"])
def test_bad_pose_raises_the_tools_message(box, barrett, pose):
    message = tool_error("cograsp-grasp", "--object", BOX, "--hand", BARRETT, "--pose", pose)
    assert message.startswith("--pose: ")
    with pytest.raises(ValueError) as raised:
        cograsp.grasp(box, barrett, pose)
    assert str(raised.value) == "pose: " + message[len("--pose: "):]


def test_bad_pose_array(box, barrett):
    with pytest.raises(ValueError, match=r"^pose: expected shape \(7,\), got \(3,\)$"):
        cograsp.grasp(box, barrett, np.zeros(3))


def test_unknown_preshape_and_task_raise_the_tools_message(box, barrett):
    for option, value in [("--preshape", "fist"), ("--task", "T9")]:
        message = tool_error("cograsp-grasp", "--object", BOX, "--hand", BARRETT,
                             "--pose", ABOVE, option, value)
        keyword = {option[2:]: value}
        with pytest.raises(ValueError) as raised:
            cograsp.grasp(box, barrett, ABOVE, **keyword)
        assert str(raised.value) == message


@pytest.mark.parametrize("load, option", [(cograsp.load_object, "--object"),
                                          (cograsp.load_hand, "--hand")])
def test_missing_file_raises_the_tools_message(tmp_path, load, option):
    missing = str(tmp_path / "missing.yaml")
    args = {"--object": BOX, "--hand": BARRETT, option: missing}
    message = tool_error("cograsp-grasp", "--object", args["--object"], "--hand", args["--hand"],
                         "--pose", ABOVE)
    with pytest.raises(ValueError) as raised:
        load(missing)
    assert str(raised.value) == message
