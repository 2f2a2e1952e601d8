"""laylearn.robot: the simulated ERS-7 stepped from Python."""
import numpy as np
import pytest

import laylearn
from laylearn import robot as R


def test_joints_and_limits():
    assert len(R.JOINTS) == 16 and R.JOINTS[0] == "LF_rotator" and R.JOINTS[-1] == "mouth"
    assert np.all(R.JOINT_LOWER_DEG < R.JOINT_UPPER_DEG) and R.FRAME_SECONDS == 0.008
    assert R.default_stance().shape == (16,)


def test_reset_step_and_read():
    r = R.Robot()
    assert r.has_ball and r.scene.endswith("scene.xml")
    r.reset(x_mm=-1000, y_mm=200, heading_deg=90, ball=(-600, 0))
    pose = r.torso_pose
    assert pose["x_mm"] == pytest.approx(-1000, abs=5) and pose["y_mm"] == pytest.approx(200, abs=5)
    assert pose["heading_deg"] == pytest.approx(90, abs=1) and 100 < pose["z_mm"] < 150
    assert r.time_s == 0 and not r.fallen and r.ball["x_mm"] == pytest.approx(-600)
    np.testing.assert_allclose(r.joint_angles, R.default_stance(), atol=3)
    # A knee target 30 degrees further: the servo reaches it within half a second.
    knee = R.JOINTS.index("LF_knee")
    targets = R.default_stance()
    targets[knee] += 30
    r.step(targets, frames=60)
    assert r.frames == 60 and r.time_s == pytest.approx(0.48)
    assert r.joint_angles[knee] == pytest.approx(targets[knee], abs=3)
    # Targets beyond a joint's limit are clamped to it.
    targets[knee] = 1000
    r.step(targets)
    assert r.targets[knee] == R.JOINT_UPPER_DEG[knee]
    with pytest.raises(ValueError, match="16 joint angles"):
        r.step(np.zeros(15))


def test_the_same_frames_give_the_same_robot():
    def run():
        r = R.Robot("flat")
        r.reset()
        t = R.default_stance()
        for k in range(40):
            t[R.JOINTS.index("RF_elevator")] = 20 * np.sin(k / 5)
            r.step(t, frames=2)
        return r.joint_angles, r.torso_pose
    a, b = run(), run()
    np.testing.assert_array_equal(a[0], b[0])
    assert a[1] == b[1]


def test_the_walk_engine_walks_and_the_camera_sees_the_ball():
    r = R.Robot("flat")
    assert not r.has_ball
    r.reset()
    w = R.Walk()  # the hand-tuned initial gait
    w.command(forward=1)
    w.step(r, frames=250)  # 2 s
    assert r.torso_pose["x_mm"] > 200 and not r.fallen
    assert r.torso_velocity["forward_mm_s"] > 0
    with pytest.raises(ValueError, match="ball"):
        r.camera()
    field = R.Robot()
    stance = R.default_stance()
    stance[R.JOINTS.index("neck_tilt")] = -20
    field.reset(x_mm=-1000, ball=(-600, 0), stance=stance)
    cam = field.camera(seed=1)
    field.step(frames=5)
    assert cam.visibility() == "visible"
    p = cam.observe()
    assert p["seen"] and p["distance_mm"] == pytest.approx(cam.true_ball()["distance_mm"], rel=0.2)
    assert abs(p["angle_deg"]) < 5
    learned = R.Walk(laylearn.data_dir() / "configs" / "gait-learned.yaml")
    assert learned.nominal_speed_mm_s > w.nominal_speed_mm_s


def test_the_acquisition_behaviour_runs_a_trial_on_a_robot():
    def trial(seed):
        r = R.Robot()
        r.reset(x_mm=-1000, y_mm=0, heading_deg=0, ball=(-400, 100))
        a = R.Acquisition(r, gait=laylearn.data_dir() / "configs" / "gait-learned.yaml",
                          policy={"capture_dist": 110}, seed=seed)
        assert a.state == "search" and not a.attempted
        out = a.step(frames=5000)
        return out, a.attempted, a.captured, r.torso_pose
    out, attempted, captured, pose = trial(1)
    assert out["trial_over"] and out["frames"] < 5000 and out["camera_frames"] > 0
    assert attempted and "capture_attempt" in out["events"]
    assert ("success" in out["events"]) == captured
    assert pose["x_mm"] > -900  # it walked to the ball
    assert trial(1) == (out, attempted, captured, pose)  # the same seed, the same trial
    with pytest.raises(ValueError, match="not an acquisition parameter"):
        R.Acquisition(R.Robot(), policy={"speed": 1})


def orange_pixels(rgb):
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return (r > 150) & (g > 40) & (g < 150) & (b < 60)


def test_pictures_of_the_scene():
    robot = R.Robot("field")
    robot.reset(x_mm=-1000, y_mm=0, heading_deg=0, ball=(-300, 0))
    view = robot.render(width=208, height=160, camera="head")
    assert view.shape == (160, 208, 3) and view.dtype == np.uint8
    ys, xs = np.nonzero(orange_pixels(view))
    # The ball 0.7 m ahead, on the midline, below the horizon (tests/robot/scene_render_test.cpp)
    assert 250 < len(xs) < 1000 and abs(xs.mean() - 104) < 4 and ys.mean() > 80
    np.testing.assert_array_equal(robot.render(width=208, height=160, camera="head"), view)
    follow = robot.render(width=320, height=240)
    assert follow.shape == (240, 320, 3) and orange_pixels(follow).sum() > 50
    # Rendering leaves the simulation as it was.
    other = R.Robot("field")
    other.reset(x_mm=-1000, y_mm=0, heading_deg=0, ball=(-300, 0))
    walk_a, walk_b = R.Walk(), R.Walk()
    for walk in (walk_a, walk_b):
        walk.command(forward=1)
    for _ in range(20):
        walk_a.step(robot, frames=2)
        robot.render(width=64, height=48)
        walk_b.step(other, frames=2)
    np.testing.assert_array_equal(robot.joint_angles, other.joint_angles)
    assert robot.torso_pose == other.torso_pose and robot.ball == other.ball
    with pytest.raises(laylearn.InputError, match="follow or head"):
        robot.render(camera="top")
    with pytest.raises(laylearn.InputError, match="1281 x 960"):
        robot.render(width=1281, height=960)
    with pytest.raises(ValueError, match="distance_m"):
        robot.render(distance_m=0)
