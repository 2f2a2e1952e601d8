# Layer 2 as configs/acquisition.yaml, walking on the hand-tuned initial gait instead of the
# learned one: the setting of the earlier acquisition comparison in docs/results/learners.md (under
# the earlier camera model the initial policy succeeded about 21% here; now 38%,
# docs/results/acquisition.md).
#   laylearn compare configs/acquisition-initial-gait.yaml --learners policy_gradient,bayes_opt \
#       --seeds 5 --budget-trials 768 --curve-trials 24 --final-trials 100 \
#       --learners-config configs/learners-acquisition.yaml --out runs/compare-acquisition
layer: acquisition
seed: 1
robots: 2
task:
  name: ball_acquisition
  gait: gait-initial.yaml        # relative to this folder
  mode: continuous               # trials follow on from where the last ended, as on the robot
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
