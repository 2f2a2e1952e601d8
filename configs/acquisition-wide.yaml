# Layer 2 as configs/acquisition.yaml, with every increment three times Table II's
# (configs/acquisition-space-wide.yaml): the policy gradient perturbs and steps three times as far.
#   laylearn learn configs/acquisition-wide.yaml --out runs/acquisition-wide
layer: acquisition
seed: 1
robots: 2
task:
  name: ball_acquisition
  gait: gait-learned.yaml        # relative to this folder
  mode: continuous               # trials follow on from where the last ended, as on the robot
  time_limit_s: 60               # no capture attempt within this robot time: a failed trial
  near_wall_mm: 200              # a trial starting with the ball this close to a wall is "near a wall"
  perception: perception.yaml
space_file: acquisition-space-wide.yaml  # Table II increments x 3 (the initial policy of Table III)
learner:
  name: policy_gradient
  policies_per_iteration: 8      # t (Table II)
  step_size: 2                   # eta (Table II)
  include_base: true             # Fidelman & Stone: the base policy and t - 1 perturbations
  step_convention: per_increment
trials_per_policy: 12            # n (Fig. 4)
budget: {iterations: 10}
final_trials: 100                # the recommendation's score (Fig. 5 used 100-trial evaluations)
