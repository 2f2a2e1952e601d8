"""laylearn.reproduce: `laylearn reproduce` from Python, on a tiny plan of gait A alone (the real
robot tasks, one iteration of each layer, one or two trials an evaluation: tests/cli's plan)."""
import json

import pytest

import laylearn

STACK = """\
seed: 3
robots: 2
layers:
  - name: gait
    task: {{name: gait_traversal}}
    space_file: {configs}/gait-space.yaml
    learner: {{name: policy_gradient, policies_per_iteration: 2, include_base: false}}
    trials_per_policy: 1
    budget: {{iterations: 1}}
    final_trials: 1
  - name: acquisition
    uses: [gait]
    task: {{name: ball_acquisition, time_limit_s: 12, perception: {configs}/perception.yaml}}
    space_file: {configs}/acquisition-space.yaml
    learner: {{name: policy_gradient, policies_per_iteration: 3, include_base: true}}
    trials_per_policy: 1
    budget: {{iterations: 1}}
    final_trials: 1
"""

PLAN = """\
stack: {stack}
gaits: [A]
evaluations:
  speed_traversals: 1
  curve_trials: 2
  repeats: 2
  repeat_trials: 2
  table_trials: 1
  cross_trials: 1
  trace_trials: 1
"""


def test_reproduce_a_tiny_plan(source, tmp_path):
    stack = tmp_path / "stack.yaml"
    stack.write_text(STACK.format(configs=source / "configs"))
    plan = tmp_path / "plan.yaml"
    plan.write_text(PLAN.format(stack=stack))
    lines = []
    r = laylearn.reproduce(tmp_path / "out", plan=plan, progress=lines.append)
    assert r["report"] == tmp_path / "out" / "report.md" and r["report"].is_file()
    assert any("for gaits A (2 layers)" in line for line in lines)
    report = json.loads((tmp_path / "out" / "report.json").read_text())
    assert list(report["gaits"]) == ["A"] and len(report["layers"]) == 2
    assert list(laylearn.Stack(tmp_path / "out").layers) == ["gait_A", "acquisition_A"]
    assert laylearn.read_jsonl(tmp_path / "out" / "evaluations.jsonl")


def test_reproduce_refuses_bad_input(tmp_path):
    with pytest.raises(laylearn.InputError, match="missing.yaml"):
        laylearn.reproduce(tmp_path / "out", plan=tmp_path / "missing.yaml")
    with pytest.raises(ValueError, match="not both"):
        laylearn.reproduce(tmp_path / "out", plan=tmp_path / "p.yaml", quick=True)
    assert not (tmp_path / "out").exists()
