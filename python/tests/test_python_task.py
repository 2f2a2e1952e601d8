"""A Python callable as a task, learned through the C++ bookkeeping: logs, robots, checkpoints,
resume, reports; and the GIL released around C++ work."""
import threading
import time

import numpy as np
import pytest

import laylearn

CALLS = {"threads": set()}


def throw(policy, trials, seed):
    """A ball thrown at 8 m with release noise: value = minus the miss in metres."""
    CALLS["threads"].add(threading.get_ident())
    out = []
    for k in range(trials):
        rng = np.random.default_rng(laylearn.Seed(seed).child(k).value)
        distance = policy["speed"] ** 2 * np.sin(2 * np.radians(policy["angle"])) / 9.81
        miss = abs(distance + rng.normal(0, 0.2) - 8.0)
        out.append((-miss, 1.5, {"distance": distance}))
    return out


def noisy(policy, trials, seed, settings):
    rng = np.random.default_rng(seed)
    return [{"value": -(policy["speed"] - settings["target"]) ** 2 + rng.normal(0, settings["sd"]),
             "robot_seconds": 0.5} for _ in range(trials)]


laylearn.register_task("py_throw", throw, score_unit="minus metres")
laylearn.register_task("py_noisy", noisy, settings={"target": 5.0, "sd": 0.1})
laylearn.register_task("py_broken", lambda policy, trials, seed: [(1.0,)] * trials)
laylearn.register_task("py_raises", lambda policy, trials, seed: 1 / 0)

CONFIG = """\
layer: throw
seed: 4
robots: {robots}
task: {task}
space:
  - {{name: speed, unit: m/s, initial: 7, increment: 0.3, lower: 3, upper: 15}}
  - {{name: angle, unit: deg, initial: 30, increment: 2, lower: 5, upper: 80}}
learner: {{name: policy_gradient, policies_per_iteration: 8, step_size: 1}}
trials_per_policy: 3
budget: {{iterations: 12}}
final_trials: 10
"""


def config(tmp_path, robots=1, task="{name: py_throw}", name="learn.yaml", backend=""):
    f = tmp_path / name
    f.write_text(CONFIG.format(robots=robots, task=task) + backend)
    return f


def test_a_python_task_is_learned_like_a_cpp_task(tmp_path):
    assert "py_throw" in laylearn.task_names() and "py_throw" in laylearn.python_task_names()
    CALLS["threads"].clear()
    one = laylearn.learn(config(tmp_path, 1), tmp_path / "one")
    assert len(CALLS["threads"]) == 1
    CALLS["threads"].clear()
    three = laylearn.learn(config(tmp_path, 3, name="three.yaml"), tmp_path / "three")
    # Three robots are three C++ threads, each calling into Python under the GIL.
    assert len(CALLS["threads"]) == 3
    assert one.score_unit == "minus metres" and one.score > -1.0
    assert one.score == three.score
    assert (tmp_path / "one" / "iterations.jsonl").read_bytes() == \
        (tmp_path / "three" / "iterations.jsonl").read_bytes()
    first = one.run.iterations()[0]["policies"][0]["trials"][0]
    assert first["robot_seconds"] == 1.5 and "distance" in first["detail"]
    assert one.robot_seconds == pytest.approx(1.5 * one.trials)
    r = laylearn.report(tmp_path / "one")
    assert r["markdown"].is_file() and "throw" in r["markdown"].read_text()


def test_an_interrupted_python_run_resumes_to_the_same_bytes(tmp_path):
    whole = laylearn.learn(config(tmp_path), tmp_path / "whole")

    def stop_after_five(progress):
        if progress["iteration"] == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        laylearn.learn(config(tmp_path), tmp_path / "cut", on_iteration=stop_after_five)
    assert laylearn.Run(tmp_path / "cut").checkpoint()["iterations"] == 5
    assert not laylearn.Run(tmp_path / "cut").finished
    resumed = laylearn.learn(config(tmp_path), tmp_path / "cut", resume=True)
    assert resumed.score == whole.score
    for f in ("iterations.jsonl", "result.yaml"):
        assert (tmp_path / "cut" / f).read_bytes() == (tmp_path / "whole" / f).read_bytes()


def test_settings_reach_the_callable_and_are_checked(tmp_path):
    r = laylearn.learn(config(tmp_path, task="{name: py_noisy, target: 9}"), tmp_path / "s")
    assert r.policy["speed"] == pytest.approx(9, abs=1)
    with pytest.raises(laylearn.InputError, match=r"task\.sd.*number"):
        laylearn.learn(config(tmp_path, task="{name: py_noisy, sd: fast}"), tmp_path / "b1")
    with pytest.raises(laylearn.InputError, match=r"task\.other"):
        laylearn.learn(config(tmp_path, task="{name: py_noisy, other: 1}"), tmp_path / "b2")


def test_a_broken_python_task_stops_the_run_with_its_message(tmp_path):
    with pytest.raises(RuntimeError, match=r"py_broken.*trial 0.*1 items"):
        laylearn.learn(config(tmp_path, task="{name: py_broken}"), tmp_path / "b")
    with pytest.raises(RuntimeError, match=r"py_raises.*ZeroDivisionError"):
        laylearn.learn(config(tmp_path, task="{name: py_raises}"), tmp_path / "c")


def test_python_tasks_need_the_threads_backend(tmp_path):
    with pytest.raises(laylearn.InputError, match=r"threads backend.*py_throw.*command"):
        laylearn.learn(config(tmp_path, backend="backend: command\n"), tmp_path / "x")
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="exists"):
        laylearn.register_task("py_throw", throw)
    with pytest.raises(ValueError, match="exists"):
        laylearn.register_task("noisy_quadratic", throw)


def test_a_python_task_through_make_task():
    space = laylearn.ParameterSpace([
        {"name": "speed", "initial": 9, "increment": 0.3, "lower": 3, "upper": 15},
        {"name": "angle", "initial": 45, "increment": 2, "lower": 5, "upper": 80}])
    task = laylearn.make_task({"name": "py_throw"}, space)
    a = task.evaluate(space.initial, 4, 11)
    assert a == task.evaluate(space.initial, 4, laylearn.Seed(11))
    assert len(a) == 4 and a[0].detail["distance"] == pytest.approx(81 / 9.81)
    assert task.score(a) == pytest.approx(np.mean([t.value for t in a]))
    summary = task.summarise(a)
    assert list(summary)[:3] == ["trials", "score", "score_unit"] and summary["trials"] == 4
    assert summary["score"] == task.score(a) and summary["ci95"]["method"] == "t"
    assert summary["ci95"]["lo"] < summary["mean_value"] < summary["ci95"]["hi"]


def test_the_gil_is_released_while_cpp_trials_run(tmp_path):
    # 40 trials sleeping 25 ms each on one robot: a second of C++ work during which a Python
    # thread runs only if learn() let go of the GIL.
    f = tmp_path / "slow.yaml"
    f.write_text("""\
task: {name: noisy_quadratic, optimum: {x: 1}, trial_wall_ms: 25}
space: [{name: x, initial: 0, increment: 0.5, lower: -5, upper: 5}]
learner: {name: policy_gradient, policies_per_iteration: 4}
trials_per_policy: 2
budget: {iterations: 4}
final_trials: 8
""")
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    try:
        laylearn.learn(f, tmp_path / "slow")
    finally:
        end = time.monotonic()
        done.set()
        t.join()
    during = [x for x in ticks if start < x < end]
    assert end - start > 0.9
    assert len(during) > 50, f"{len(during)} ticks in {end - start:.2f} s"


def test_ctrl_c_stops_a_run_after_its_checkpoint_and_it_resumes(tmp_path):
    import signal
    import subprocess
    import sys
    f = tmp_path / "slow.yaml"
    f.write_text("""\
task: {name: noisy_quadratic, optimum: {x: 1}, trial_wall_ms: 10}
space: [{name: x, initial: 0, increment: 0.5, lower: -5, upper: 5}]
learner: {name: policy_gradient, policies_per_iteration: 4}
trials_per_policy: 2
budget: {iterations: 12}
final_trials: 4
""")
    script = ("import sys, laylearn\n"
              "try:\n"
              "    laylearn.learn(sys.argv[1], sys.argv[2], on_iteration=lambda p: print(p['iteration'], flush=True))\n"
              "except KeyboardInterrupt:\n"
              "    print('interrupted', flush=True)\n")
    p = subprocess.Popen([sys.executable, "-c", script, str(f), str(tmp_path / "run")],
                         stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "1"  # the first iteration is done
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 0 and out.splitlines()[-1] == "interrupted", out
    run = laylearn.Run(tmp_path / "run")
    done = run.checkpoint()["iterations"]
    assert 1 <= done < 12 and len(run.iterations()) == done and not run.finished
    laylearn.learn(f, tmp_path / "whole")
    laylearn.learn(f, tmp_path / "run", resume=True)
    assert (tmp_path / "run" / "iterations.jsonl").read_bytes() == \
        (tmp_path / "whole" / "iterations.jsonl").read_bytes()


def test_an_exception_from_progress_stops_the_run_resumably(tmp_path):
    lines = []

    def progress(line):
        lines.append(line)
        if len(lines) == 3:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        laylearn.learn(config(tmp_path), tmp_path / "p", progress=progress)
    assert laylearn.Run(tmp_path / "p").checkpoint()["iterations"] == 3
    laylearn.learn(config(tmp_path), tmp_path / "p", resume=True)
    laylearn.learn(config(tmp_path), tmp_path / "whole")
    assert (tmp_path / "p" / "iterations.jsonl").read_bytes() == \
        (tmp_path / "whole" / "iterations.jsonl").read_bytes()


def shifted(policy, trials, seed, settings):
    """The top layer: its optimum is the lower layer's learned (a, b) moved by (1, 1)."""
    lower = laylearn.read_yaml(settings["lower"])["policy"]
    rng = np.random.default_rng(seed)
    return [(-(policy["x"] - lower["a"] - 1) ** 2 - (policy["y"] - lower["b"] - 1) ** 2
             + rng.normal(0, 0.1), 1.0) for _ in range(trials)]


laylearn.register_task("py_shifted", shifted, settings={"lower": None},
                       inputs=[("lower", "the lower layer's (a, b), which this layer's optimum follows")])


def test_a_python_task_as_an_upper_layer_of_a_stack(source, tmp_path):
    f = tmp_path / "stack.yaml"
    f.write_text("""\
seed: 1
robots: 2
layers:
  - name: bottom
    task: {name: noisy_quadratic, optimum: {a: 3, b: -2}, noise_sd: 0.5}
    space:
      - {name: a, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: b, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2}
    trials_per_policy: 2
    budget: {iterations: 15}
    final_trials: 10
  - name: top
    uses: [bottom]
    task: {name: py_shifted}
    space:
      - {name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2}
    trials_per_policy: 2
    budget: {iterations: 15}
    final_trials: 10
""")
    s = laylearn.run(f, tmp_path / "stack", report=False)
    layers = s.stack.layers
    bottom, top = layers["bottom"].policy, layers["top"].policy
    assert top["x"] == pytest.approx(bottom["a"] + 1, abs=1)
    assert top["y"] == pytest.approx(bottom["b"] + 1, abs=1)
    assert layers["top"].config["task"]["lower"].endswith("bottom/result.yaml")
    with pytest.raises(ValueError, match="must be one of settings"):
        laylearn.register_task("py_bad_inputs", shifted, inputs=[("lower", "x")])


def test_evaluate_many_runs_a_batch_on_robot_threads():
    space = laylearn.ParameterSpace([
        {"name": "speed", "initial": 9, "increment": 0.3, "lower": 3, "upper": 15},
        {"name": "angle", "initial": 45, "increment": 2, "lower": 5, "upper": 80}])
    policies = [space.initial + [0.3 * i, -i] for i in range(6)]
    seeds = [laylearn.Seed(9).child(i) for i in range(6)]
    for task in (laylearn.make_task({"name": "py_throw"}, space),
                 laylearn.make_task({"name": "noisy_quadratic", "optimum": {"speed": 9, "angle": 40}},
                                    space)):
        CALLS["threads"].clear()
        one = task.evaluate_many(policies, 3, seeds, robots=1)
        three = task.evaluate_many(policies, 3, seeds, robots=3)
        assert one == three == [task.evaluate(p, 3, s) for p, s in zip(policies, seeds)]
    with pytest.raises(ValueError, match="one seed per policy"):
        task.evaluate_many(policies, 3, seeds[:2])
