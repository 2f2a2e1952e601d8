"""ParameterSpace, Seed, the readers and the conversions' errors."""
import numpy as np
import pytest

import laylearn

DIMS = [
    {"name": "x", "unit": "mm", "initial": 0, "increment": 0.5, "lower": -10, "upper": 10},
    {"name": "y", "initial": 1.5, "increment": 0.25, "lower": 0, "upper": 2},
]


def test_space_from_dicts():
    s = laylearn.ParameterSpace(DIMS)
    assert len(s) == 2 and s.names == ["x", "y"]
    assert s.initial.dtype == np.float64
    np.testing.assert_array_equal(s.initial, [0, 1.5])
    np.testing.assert_array_equal(s.increments, [0.5, 0.25])
    np.testing.assert_array_equal(s.lower, [-10, 0])
    np.testing.assert_array_equal(s.upper, [10, 2])
    assert s.dimensions[1] == {"name": "y", "unit": "", "initial": 1.5, "increment": 0.25,
                               "lower": 0.0, "upper": 2.0}
    np.testing.assert_array_equal(s.clamp(np.array([20.0, -1.0])), [10, 0])
    assert s.contains([1, 1]) and not s.contains([1, 3])
    assert s.to_dict(np.array([1.0, 2.0])) == {"x": 1.0, "y": 2.0}
    np.testing.assert_array_equal(s.from_dict({"y": 2.0, "x": 1.0}), [1, 2])
    assert s.index("y") == 1


def test_space_from_file(source):
    s = laylearn.ParameterSpace.from_file(source / "configs" / "gait-space.yaml")
    assert len(s) == 12 and s.names[0] == "front_locus_height"


def test_bad_space_names_the_key():
    bad = [dict(DIMS[0], increment=0)]
    with pytest.raises(laylearn.InputError, match=r"space\[0\]\.increment") as e:
        laylearn.ParameterSpace(bad)
    assert isinstance(e.value, ValueError)
    with pytest.raises(laylearn.InputError, match="missing.yaml"):
        laylearn.ParameterSpace.from_file("missing.yaml")


def test_policy_arguments_are_checked():
    s = laylearn.ParameterSpace(DIMS)
    with pytest.raises(ValueError, match=r"shape \(2,\), not \(3,\)"):
        s.clamp([1, 2, 3])
    with pytest.raises(ValueError, match="'y' is missing"):
        s.clamp({"x": 1})
    with pytest.raises(ValueError, match="'z' is not one"):
        s.clamp({"x": 1, "y": 1, "z": 0})
    with pytest.raises(laylearn.InputError, match="y"):
        s.from_dict({"x": 1, "y": 5})  # outside the bounds


def test_seed_tree():
    s = laylearn.Seed(1)
    assert s.child("a") == laylearn.Seed(1).child("a")
    assert s.child("a") != s.child("b") and s.child(0) != s.child(1)
    assert s.child(3).value == int(s.child(3))
    with pytest.raises(TypeError):
        s.child(1.5)
    with pytest.raises(ValueError):
        laylearn.make_learner("random_search", laylearn.ParameterSpace(DIMS), seed=-1)


def test_readers(tmp_path):
    log = tmp_path / "log.jsonl"
    log.write_bytes(b'{"b": 1, "a": [1.5, null, true]}\n{"c": "x"}\n{"torn": ')
    assert laylearn.read_jsonl(log) == [{"b": 1, "a": [1.5, None, True]}, {"c": "x"}]
    assert list(laylearn.read_jsonl(log)[0]) == ["b", "a"]  # the file's key order
    log.write_bytes(b'{"a": 1}\n[1]\n')
    with pytest.raises(laylearn.InputError, match=r"log.jsonl:2"):
        laylearn.read_jsonl(log)
    y = tmp_path / "f.yaml"
    y.write_text("a: 1\nb: 2.5\nc: [true, ~, text, '3']\nd: {e: -1e-3}\n")
    assert laylearn.read_yaml(y) == {"a": 1, "b": 2.5, "c": [True, None, "text", "3"],
                                     "d": {"e": -0.001}}


def test_dumps_writes_what_the_logs_write():
    assert laylearn.dumps({"b": 1, "a": [0.1, 2.0, None]}) == '{"b":1,"a":[0.1,2.0,null]}'
    with pytest.raises(TypeError, match="set"):
        laylearn.dumps({"a": {1, 2}})
    with pytest.raises(ValueError, match="non-finite"):
        laylearn.dumps([float("nan")])
