#!/bin/bash
# The comparison in this folder (docs/results/learners.md, "Ball acquisition on the capture of
# 2026-12-24"), measured 2026-12-24 06:39-07:32 UTC with main at e372828 (a copy of its laylearn
# binary, configs/ and models/, so that the day's rebuilds could not change the program under the
# run); run from the source tree. Run k of each learner uses seed k.
build/release/src/cli/laylearn compare configs/acquisition.yaml \
  --learners policy_gradient,random_search --seeds 5 --budget-trials 768 --curve-trials 24 \
  --final-trials 100 --measure-blocks 12 --learners-config configs/learners-acquisition.yaml \
  --robots 2 --out runs/compare-acquisition-capture
# Each run's final evaluation (100 trials in one continuous block, learning's own final
# measure) is runs/LEARNER/seed-K/final-trials.jsonl; final_under_chin.py counts its captures
# with the ball under the chin.
