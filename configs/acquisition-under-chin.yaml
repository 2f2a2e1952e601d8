# configs/acquisition.yaml with the under-chin reward: a simulation study of what the paper's
# sensor rule costs. A trial scores only a capture whose ball lay under the chin when the tilt
# was read (ground truth no robot has), not every capture the tilt sensor reports; the robot still
# acts on its sensor (docs/acquisition.md, "Captures under the chin").
#   laylearn learn configs/acquisition-under-chin.yaml --out runs/acquisition-under-chin
# `task.gait` names the gait walked on: layer 1's learned gait (configs/gait-learned.yaml,
# docs/results/gait.md); --gait FILE replaces it (e.g. configs/gait-initial.yaml).
layer: acquisition
seed: 1
robots: 2
task:
  name: ball_acquisition
  gait: gait-learned.yaml        # relative to this folder
  mode: continuous               # trials follow on from where the last ended, as on the robot
  reward: under_chin             # a trial scores only a capture with the ball under the chin
  time_limit_s: 60               # no capture attempt within this robot time: a failed trial
  near_wall_mm: 200              # a trial starting with the ball this close to a wall is "near a wall"
  perception: perception.yaml
space_file: acquisition-space.yaml  # Table II increments, Table III initial policy
learner:
  name: policy_gradient
  policies_per_iteration: 8      # t (Table II)
  step_size: 2                   # eta (Table II)
  include_base: true             # Fidelman & Stone: the base policy and t - 1 perturbations
  step_convention: per_increment
trials_per_policy: 12            # n (Fig. 4)
budget: {iterations: 10}
final_trials: 100                # the recommendation's score (Fig. 5 used 100-trial evaluations)
