# The acquisition space of configs/acquisition-space.yaml with every increment three times Table
# II's (the initial policy and bounds unchanged). The policy gradient perturbs and steps in
# increments, so with these it explores three times as far per iteration; used to test whether
# the paper's increments are what keeps it near the initial policy here
# (docs/results/learners.md, "Wider increments").
- {name: slowdown_dist,   unit: mm, initial: 200, increment: 30,   lower: 0, upper: 1000}
- {name: slowdown_factor, unit: "", initial: 0.8, increment: 0.15, lower: 0, upper: 1}
- {name: capture_angle,   unit: deg, initial: 15, increment: 15,   lower: 0, upper: 90}
- {name: capture_dist,    unit: mm, initial: 110, increment: 30,   lower: 0, upper: 500}
- {name: turn_cutoff,     unit: deg, initial: 90, increment: 30,   lower: 0, upper: 180}
