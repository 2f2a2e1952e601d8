"""A layer as a Gymnasium-style bandit (docs/python.md): random search over the noisy
quadratic's Box action with reset/step, as any black-box or RL library would drive it."""
import numpy as np

import laylearn
from laylearn import envs

env = envs.LayerEnv(laylearn.data_dir() / "configs" / "quadratic.yaml", render_mode="ansi")
obs, info = env.reset(seed=0)
env.action_space.seed(0)
best = (-np.inf, None)
for episode in range(200):
    action = env.action_space.sample()
    obs, reward, terminated, truncated, info = env.step(action)
    if reward > best[0]:
        best = (reward, obs)
    obs, info = env.reset()
print(f"best of 200 episodes: {best[0]:.2f} at {np.round(best[1], 2)}")
env.step(best[1])
print(env.render(), end="")
env.close()
