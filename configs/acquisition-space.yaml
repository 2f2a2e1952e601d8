# The five parameters of ball acquisition (Fidelman & Stone, Table II; facts.md section 4), in the
# paper's units. `initial` is the hand-tuned policy of Table III; the increments are Table II's
# (slowdown_dist's 10 mm and slowdown_factor's 0.05 are illegible in the scan: unverified
# readings). The bounds are chosen here: wide enough for every learned value of Table III.
# Every acquisition policy file (--policy FILE) is checked against these bounds.
- {name: slowdown_dist,   unit: mm, initial: 200, increment: 10,   lower: 0, upper: 1000}
- {name: slowdown_factor, unit: "", initial: 0.8, increment: 0.05, lower: 0, upper: 1}
- {name: capture_angle,   unit: deg, initial: 15, increment: 5,    lower: 0, upper: 90}
- {name: capture_dist,    unit: mm, initial: 110, increment: 10,   lower: 0, upper: 500}
- {name: turn_cutoff,     unit: deg, initial: 90, increment: 10,   lower: 0, upper: 180}
