"""The examples docs/python.md quotes run and do what it says they do."""
import subprocess
import sys

import pytest


@pytest.mark.parametrize("name", ["own_function", "custom_layer", "two_layers", "bandit_env",
                                  "robot_walk", "pictures"])
def test_example_runs(source, tmp_path, name):
    args = [sys.executable, str(source / "examples" / "python" / f"{name}.py")]
    if name in ("custom_layer", "two_layers", "pictures"):
        args.append(str(tmp_path))
    p = subprocess.run(args, capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert p.returncode == 0, p.stderr
    out = p.stdout
    if name == "own_function":
        assert out.startswith("cmaes: {'x': ") and "policy_gradient: {'x': " in out
    elif name == "custom_layer":
        learned = next(line for line in out.splitlines() if line.startswith("learned "))
        score = float(learned.split(": score ")[1].split()[0])
        assert score > -0.5, out  # within half a metre on average
        assert (tmp_path / "run" / "report.md").is_file()
    elif name == "two_layers":
        lines = dict(line.split(": ", 1) for line in out.splitlines() if ": " in line)
        near, far = (float(lines[k].split("; score ")[1].split()[0]) for k in ("near", "far"))
        assert near > -0.2 and far > -0.5, out  # metres missed on average, 50 fresh throws
        assert (tmp_path / "stack" / "report.md").is_file()
        assert (tmp_path / "stack" / "layers" / "far" / "iterations.jsonl").is_file()
    elif name == "pictures":
        assert out.startswith("t = 0.800 s")
        for file, (w, h) in (("follow.ppm", (480, 360)), ("head.ppm", (208, 160))):
            data = (tmp_path / file).read_bytes()
            header = b"P6 %d %d 255\n" % (w, h)
            assert data.startswith(header) and len(data) == len(header) + 3 * w * h
            assert len(set(data[len(header):])) > 50  # a picture, not a blank
    elif name == "bandit_env":
        assert "best of 200 episodes" in out and "noisy_quadratic" in out
    else:
        assert out.startswith("visible {'time_s'") and "'seen': True" in out
