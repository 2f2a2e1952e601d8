"""The numbers of Python-driven runs are the C++ program's (issue 21's measure): a policy
gradient driven from Python by ask/tell over the C++ noisy quadratic writes the bytes of the
iterations.jsonl that `laylearn learn` writes with the same config and seed, and learn() and
run() write the program's directories."""
import json

import numpy as np
import pytest

import laylearn
from conftest import run_program


def named(space, p):
    return {n: float(v) for n, v in zip(space.names, p)}


def in_space_order(space, value):
    if not isinstance(value, dict):
        return value
    out = {n: value[n] for n in space.names if n in value}
    out.update({k: v for k, v in value.items() if k not in out})
    return out


def python_driven_iterations(config_file):
    """The run of config_file (a policy gradient over a C++ task) as a loop in Python: the
    learner's ask/tell, the task's trials, the seeds of docs/seeding.md; the records of
    iterations.jsonl (docs/run-directory.md) as dicts in the log's key order."""
    config = laylearn.read_yaml(config_file)
    space = laylearn.ParameterSpace(config["space"])
    settings = {k: v for k, v in config["learner"].items() if k != "name"}
    layer = laylearn.Seed(config["seed"]).child(config["layer"])
    learner = laylearn.make_learner(config["learner"]["name"], space, settings,
                                    layer.child("learner"))
    task = laylearn.make_task(config["task"], space)
    lines = []
    for i in range(config["budget"]["iterations"]):
        base = learner.recommend()
        batch = learner.ask()
        annotations = learner.annotations
        record = {"iteration": i, "learner": learner.name, "base": named(space, base),
                  "increments": named(space, space.increments),
                  "bounds": {d["name"]: [d["lower"], d["upper"]] for d in space.dimensions}}
        record.update(learner.settings)
        policies, scores = [], []
        for p, (policy, note) in enumerate(zip(batch, annotations)):
            trials = task.evaluate(policy, config["trials_per_policy"], layer.child(i).child(p))
            entry = {"values": named(space, policy)}
            entry.update({k: in_space_order(space, v) for k, v in note.items()})
            entry["score"] = task.score(trials)
            entry["trials"] = [{"value": t.value, "robot_seconds": t.robot_seconds,
                                "detail": t.detail} for t in trials]
            policies.append(entry)
            scores.append(entry["score"])
        learner.tell(scores)
        record["policies"] = policies
        record["next_base"] = named(space, learner.recommend())
        lines.append(record)
    return lines


def test_python_ask_tell_writes_the_programs_iterations_jsonl(source, tmp_path):
    config = source / "configs" / "quadratic.yaml"
    run_program("learn", config, "--out", tmp_path / "cli")
    expected = (tmp_path / "cli" / "iterations.jsonl").read_text(encoding="utf-8")
    assert expected.count("\n") == 30
    records = python_driven_iterations(config)
    # The same bytes, written with the program's JSON writer (laylearn.dumps, nlohmann::json)...
    assert "".join(laylearn.dumps(r) + "\n" for r in records) == expected
    # ...and the same numbers, bit for bit, read back by Python's json: Python writes a float's
    # shortest repr where nlohmann's Grisu2 now and then writes one digit more of the same double
    # (-32.29859825913395 and -32.298598259133954), so json.dumps lines differ in such digits only.
    assert records == [json.loads(line) for line in expected.splitlines()]


def test_python_ask_tell_gives_the_programs_candidates(source, tmp_path):
    config = source / "configs" / "quadratic.yaml"
    run_program("learn", config, "--out", tmp_path / "cli", "--seed", "5")
    logged = laylearn.Run(tmp_path / "cli").iterations()
    space = laylearn.ParameterSpace(laylearn.read_yaml(config)["space"])
    learner = laylearn.make_learner(
        "policy_gradient", space,
        {"policies_per_iteration": 15, "step_size": 2, "include_base": False,
         "step_convention": "per_increment"},
        laylearn.Seed(5).child("quadratic").child("learner"))
    for record in logged:
        batch = learner.ask()
        assert len(batch) == len(record["policies"])
        for p, entry in zip(batch, record["policies"]):
            np.testing.assert_array_equal(p, space.from_dict(entry["values"]))
        learner.tell([entry["score"] for entry in record["policies"]])
        np.testing.assert_array_equal(learner.recommend(), space.from_dict(record["next_base"]))


def test_learn_writes_the_programs_run_directory(source, tmp_path):
    config = source / "configs" / "quadratic.yaml"
    run_program("learn", config, "--out", tmp_path / "cli", "--seed", "3")
    lines = []
    r = laylearn.learn(config, tmp_path / "py", seed=3, progress=lines.append)
    assert r.iterations == 30 and r.trials == 30 * 15 * 3 + 30 and r.score_unit
    assert len(lines) == 30 and lines[0].startswith("iteration 1/30: base score")
    for f in ("config.yaml", "iterations.jsonl", "result.yaml"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    # trials.jsonl holds the same lines; with 2 robots they come in finishing order.
    assert sorted((tmp_path / "py" / "trials.jsonl").read_text().splitlines()) == \
        sorted((tmp_path / "cli" / "trials.jsonl").read_text().splitlines())
    assert r.result_file == tmp_path / "py" / "result.yaml"
    assert r.policy == laylearn.Run(tmp_path / "cli").policy
    assert r.score == laylearn.Run(tmp_path / "cli").result()["score"]
    assert r.run.config["seed"] == 3 and r.run.finished
    assert len(r.run.trials()) == r.trials and len(r.run.timings()) == 31


def test_run_writes_the_programs_stack(source, tmp_path):
    experiment = source / "configs" / "layered-quadratic.yaml"
    run_program("run", experiment, "--out", tmp_path / "cli")
    s = laylearn.run(experiment, tmp_path / "py")
    assert [l["name"] for l in s.layers] == ["bottom", "top"]
    assert s.report["markdown"].name == "report.md" and s.report["markdown"].is_file()
    layers = s.stack.layers
    assert list(layers) == ["bottom", "top"]
    for name, run in layers.items():
        for f in ("iterations.jsonl", "result.yaml"):
            assert (run.path / f).read_bytes() == \
                (tmp_path / "cli" / "layers" / name / f).read_bytes(), (name, f)
    assert s.stack.manifest()["layers"][1]["status"] == "finished"


def test_a_resumed_stack_with_a_changed_layer_relearns_it_or_refuses(source, tmp_path):
    experiment = tmp_path / "stack.yaml"
    text = (source / "configs" / "layered-quadratic.yaml").read_text()
    experiment.write_text(text)
    laylearn.run(experiment, tmp_path / "s", report=False)
    last = text.rindex("final_trials: 30")
    experiment.write_text(text[:last] + "final_trials: 31" + text[last + len("final_trials: 30"):])
    manifest = (tmp_path / "s" / "manifest.json").read_bytes()
    with pytest.raises(laylearn.InputError, match=r"layers\[1\]\.final_trials"):
        laylearn.run(experiment, tmp_path / "s", resume=True, relearn=False, report=False)
    assert (tmp_path / "s" / "manifest.json").read_bytes() == manifest
    lines = []
    s = laylearn.run(experiment, tmp_path / "s", resume=True, report=False, progress=lines.append)
    assert any(l.startswith("stale: 'top' (its config changed at layers[1].final_trials)")
               for l in lines), lines
    assert [l["learned_now"] for l in s.layers] == [False, True]
    assert (tmp_path / "s" / "stale" / "top-1" / "result.yaml").is_file()


def test_bad_input_is_the_programs_input_error(source, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((source / "configs" / "quadratic.yaml").read_text().replace(
        "step_size: 2", "step_size: -2"))
    with pytest.raises(laylearn.InputError, match=r"bad\.yaml.*learner\.step_size"):
        laylearn.learn(bad, tmp_path / "out")
    assert not (tmp_path / "out").exists()
    run_program("learn", source / "configs" / "quadratic.yaml", "--out", tmp_path / "done")
    before = (tmp_path / "done" / "iterations.jsonl").read_bytes()
    with pytest.raises(laylearn.InputError, match="done"):
        laylearn.learn(source / "configs" / "quadratic.yaml", tmp_path / "done")
    assert (tmp_path / "done" / "iterations.jsonl").read_bytes() == before


def test_the_command_backend_uses_the_packages_program(source, tmp_path):
    config = source / "configs" / "quadratic.yaml"
    laylearn.learn(config, tmp_path / "command", backend="command")
    laylearn.learn(config, tmp_path / "threads")
    run = laylearn.Run(tmp_path / "command")
    assert run.config["backend"]["command"] == f"'{laylearn.program()}' robot serve"
    assert (tmp_path / "command" / "iterations.jsonl").read_bytes() == \
        (tmp_path / "threads" / "iterations.jsonl").read_bytes()
