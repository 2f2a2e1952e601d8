"""The simulated ERS-7 stepped from Python (docs/python.md, "The robot"): stand on the field
looking at the ball, then trot on the learned gait for two seconds."""
import laylearn
from laylearn import robot as R

r = R.Robot()                                   # "field" (models/scene.xml), "flat" or a path
stance = R.default_stance()                     # 16 angles (deg) in R.JOINTS order
stance[R.JOINTS.index("neck_tilt")] = -20       # look down a little
r.reset(x_mm=-1000, y_mm=0, heading_deg=0, stance=stance, ball=(-600, 0))
cam = r.camera(seed=1)                          # the ball detector (configs/perception.yaml's
r.step(frames=5)                                #  defaults, or camera(perception=FILE))
print(cam.visibility(), cam.observe())          # visible, {'seen': True, 'distance_mm': 327.4, ...}
walk = R.Walk(laylearn.data_dir() / "configs" / "gait-learned.yaml")
walk.command(forward=1)
walk.step(r, frames=250)                        # 2 s of the trot: legs from the walk, then a frame
print(r.torso_pose, r.torso_velocity, r.joint_angles, r.ball, r.fallen)
