"""Shared helpers: the source tree, the build tree and the command-line tools."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("COGRASP_BUILD_DIR", ROOT / "build"))

TOOLS = {
    "cograsp-quality": BUILD / "quality" / "cograsp-quality",
    "cograsp-grasp": BUILD / "common" / "model" / "cograsp-grasp",
    "cograsp-plan": BUILD / "plan" / "cograsp-plan",
}


def run_tool(name, *args, stdin=None, expect=0):
    """Runs a command-line tool; returns (stdout, stderr) after checking its exit code."""
    tool = TOOLS[name]
    if not tool.exists():
        pytest.fail(f"{tool} is not built (cmake --build build --target {name})")
    done = subprocess.run([str(tool), *map(str, args)], input=stdin, capture_output=True,
                          text=True, cwd=ROOT, check=False)
    assert done.returncode == expect, done.stderr
    return done.stdout, done.stderr


def tool_json(name, *args, stdin=None):
    """A tool's JSON output (its last stdout line)."""
    stdout, _ = run_tool(name, *args, stdin=stdin)
    return json.loads(stdout)


def tool_error(name, *args, stdin=None, expect=2):
    """A tool's one-line error without its "NAME: " prefix."""
    _, stderr = run_tool(name, *args, stdin=stdin, expect=expect)
    line = stderr.strip().splitlines()[-1]
    assert line.startswith(name + ": "), stderr
    return line[len(name) + 2:]


@pytest.fixture
def box_grasp_spec():
    with open(ROOT / "config" / "examples" / "quality_box_grasp.json", encoding="utf-8") as f:
        return json.load(f)
