"""pushcert.plan against `pushcert plan --json` on every bundled scene."""

import json
import os

import numpy as np
import pytest

import pushcert
from conftest import CASES_DIR, SCENES, case_id, cli_json, run_cli


def without_time(doc):
    # time_ms is the search's wall time: the one field that differs between runs.
    return {k: v for k, v in doc.items() if k != "time_ms"}


@pytest.mark.parametrize("path", SCENES, ids=case_id)
@pytest.mark.parametrize("search,exact_goal", [("astar", False), ("paper", False), ("astar", True)])
def test_plan_equals_the_command_lines_json(path, search, exact_goal):
    flags = ["--search", search] + (["--exact-goal"] if exact_goal else [])
    cli = cli_json("plan", path, "--json", *flags)
    result = pushcert.plan(path, search=search, exact_goal=exact_goal)
    poses = result.pop("poses")
    assert without_time(pushcert.to_json(result)) == without_time(cli)
    segments = cli.get("segments", [])
    assert poses.shape == ((len(segments) + 1 if segments else 0), 3)
    if segments:
        assert np.array_equal(poses[0], segments[0]["start"]) and np.array_equal(poses[-1], segments[-1]["end"])


def test_a_scene_dict_plans_as_its_file():
    path = os.path.join(CASES_DIR, "scenes", "fig13.json")
    with open(path) as f:
        scene = json.load(f)
    from_dict = pushcert.plan(scene, base_dir=os.path.dirname(path))
    from_file = pushcert.plan(path)
    assert without_time(pushcert.to_json({k: v for k, v in from_dict.items() if k != "poses"})) == \
        without_time(pushcert.to_json({k: v for k, v in from_file.items() if k != "poses"}))


def test_a_bad_scene_raises_input_error_with_the_command_lines_message(tmp_path):
    path = os.path.join(CASES_DIR, "scenes", "fig13.json")
    with open(path) as f:
        scene = json.load(f)
    scene["start"] = [1, 2]
    bad = tmp_path / "bad.json"
    scene["case"] = os.path.join(CASES_DIR, "scenes", scene["case"])
    bad.write_text(json.dumps(scene))
    with pytest.raises(pushcert.InputError) as e:
        pushcert.plan(bad)
    assert e.value.path == "start"
    code, _, err = run_cli("plan", str(bad))
    assert code == 2 and err == f"pushcert: error: {bad}: {e.value}\n"
    with pytest.raises(pushcert.InputError) as e:
        pushcert.plan(path, search="dfs")
    assert e.value.path == "search"


def test_an_invalid_start_raises_input_error_with_the_plans_document(tmp_path):
    # fig16's first obstacle is the box [13, 17] x [0, 10]: a start at its middle
    # collides, which the planner reports as invalid_start (exit 2 on the command line).
    path = os.path.join(CASES_DIR, "scenes", "fig16.json")
    with open(path) as f:
        scene = json.load(f)
    scene["start"] = [15, 5, 0]
    scene["case"] = os.path.join(CASES_DIR, "scenes", scene["case"])
    bad = tmp_path / "inside.json"
    bad.write_text(json.dumps(scene))
    with pytest.raises(pushcert.InputError) as e:
        pushcert.plan(bad)
    assert e.value.path == "start" and e.value.document["status"] == "invalid_start"
    code, out, err = run_cli("plan", str(bad), "--json")
    assert code == 2 and err == f"pushcert plan: {bad}: start: {e.value.reason}\n"
    document = {k: v for k, v in e.value.document.items() if k != "poses"}
    assert without_time(pushcert.to_json(document)) == without_time(json.loads(out))
