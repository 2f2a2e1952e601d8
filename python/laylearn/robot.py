"""The simulated ERS-7 (src/robot/, docs/robot-model.md; docs/python.md, "The robot").

    r = laylearn.robot.Robot()                      # models/scene.xml: the field and the ball
    r.reset(x_mm=-1000, y_mm=0, heading_deg=0, ball=(-600, 0))
    r.step(targets, frames=125)                     # 16 joint targets (deg), 125 frames of 8 ms
    r.joint_angles, r.torso_pose, r.torso_velocity, r.ball, r.fallen
    cam = r.camera(seed=1); cam.observe()           # the ball percept of the current frame
    walk = laylearn.robot.Walk("configs/gait-learned.yaml"); walk.command(forward=1)
    walk.step(r, frames=250)                        # two seconds of the trot
    a = laylearn.robot.Acquisition(r, gait="configs/gait-learned.yaml", seed=1)
    a.step(frames=5000)                             # Fig. 4 until the trial is over

    picture = r.render(width=480, height=360)        # (360, 480, 3) uint8 RGB, off screen

The GIL is released while frames are simulated and pictures drawn.
"""
from ._laylearn import robot as _robot

Robot = _robot.Robot
Camera = _robot.Camera
Walk = _robot.Walk
Acquisition = _robot.Acquisition
JOINTS = _robot.JOINTS
JOINT_LOWER_DEG = _robot.JOINT_LOWER_DEG
JOINT_UPPER_DEG = _robot.JOINT_UPPER_DEG
JOINT_MAX_SPEED_DEG_S = _robot.JOINT_MAX_SPEED_DEG_S
FRAME_SECONDS = _robot.FRAME_SECONDS
default_stance = _robot.default_stance
# Ers7Joints-v0's step and observation (laylearn.envs), one robot or many on C++ threads.
joints_step = _robot.joints_step
JointsStepper = _robot.JointsStepper
joints_observation = _robot.joints_observation

__all__ = ["Robot", "Camera", "Walk", "Acquisition", "JOINTS", "JOINT_LOWER_DEG", "JOINT_UPPER_DEG",
           "JOINT_MAX_SPEED_DEG_S", "FRAME_SECONDS", "default_stance"]
