#!/bin/bash
# The comparison in this folder (docs/results/learners.md, "The same comparison with the
# under-chin reward"), measured 2026-12-24 with main at 544f87d; run from the source tree.
# Run k of each learner uses seed k.
build/release/src/cli/laylearn compare configs/acquisition-under-chin.yaml \
  --learners policy_gradient,random_search --seeds 5 --budget-trials 768 --curve-trials 24 \
  --final-trials 100 --measure-blocks 12 --learners-config configs/learners-acquisition.yaml \
  --robots 2 --out runs/compare-acquisition-under-chin
