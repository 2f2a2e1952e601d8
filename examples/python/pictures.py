"""Pictures of the simulated ERS-7 (docs/python.md, "Pictures"): the robot walks toward the ball
on the learned gait for 0.8 s, then the scene is drawn from behind it and through its own camera,
off screen. Writes follow.ppm (480 x 360) and head.ppm (208 x 160, the ERS-7 image's size) into
the folder given (default: the current one); docs/figures/render-follow.png and render-head.png
are these pictures, converted with `ffmpeg -i follow.ppm render-follow.png`."""
import sys
from pathlib import Path

import laylearn
from laylearn import robot as R


def write_ppm(path, rgb):
    """An RGB array (height, width, 3) as a binary PPM, which most image viewers open."""
    h, w, _ = rgb.shape
    path.write_bytes(b"P6 %d %d 255\n" % (w, h) + rgb.tobytes())


out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
robot = R.Robot("field")
stance = R.default_stance()
stance[R.JOINTS.index("neck_tilt")] = -20  # looking down a little, at the ball
robot.reset(x_mm=-1000, y_mm=0, heading_deg=0, stance=stance, ball=(-350, 40))
walk = R.Walk(laylearn.data_dir() / "configs" / "gait-learned.yaml")
walk.command(forward=1)
walk.step(robot, frames=100)  # 0.8 s of the trot
write_ppm(out / "follow.ppm", robot.render(width=480, height=360))
write_ppm(out / "head.ppm", robot.render(width=208, height=160, camera="head"))
print(f"t = {robot.time_s:.3f} s, torso at x = {robot.torso_pose['x_mm']:.0f} mm: "
      f"{out / 'follow.ppm'}, {out / 'head.ppm'}")
