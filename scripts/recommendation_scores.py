#!/usr/bin/env python3
"""Scores learners' recommendations part-way through an acquisition comparison on fresh trials.

Usage: scripts/recommendation_scores.py COMPARISON_DIR --learners A,B --at 192,384,768
           [--trials 120] [--seed-base 5000] [--reference policy_gradient] [--robots 2]
           [--gait FILE] [--perception FILE] [--laylearn BIN] [--out DIR]

A comparison's curve scores every recommendation on few trials (24 in docs/results/learners.md),
too few to say whether a learner has reached another's final level at a given budget. This
script takes, for every run seed-k of each learner in COMPARISON_DIR/runs/, the recommendation
the run had made after T learning trials (the last iteration's `next_base` with at most T trials
spent, iterations.jsonl) and scores it with `laylearn acquisition evaluate --trials N --seed
SEED_BASE + k` (evaluations of 12 trials, each placing robot and ball anew). Every policy of
seed k meets the same trials, so differences between learners on a seed are paired. The
reference learner's recommendation at its last iteration (its final policy) is always scored.

Writes DIR/scores.json and DIR/scores.md (default DIR: COMPARISON_DIR/recommendation-scores) and
keeps each evaluation's result in DIR/evaluations/ so that an interrupted run continues where
it stopped.
"""
import argparse
import hashlib
import json
import math
import os
import statistics
import subprocess
import sys

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
       10: 2.228, 14: 2.145, 19: 2.093, 29: 2.045}


def t95(df):
    keys = sorted(k for k in T95 if k <= df)
    return T95[keys[-1]] if keys else T95[1]


def interval(xs):
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, [m, m]
    half = t95(len(xs) - 1) * statistics.stdev(xs) / math.sqrt(len(xs))
    return m, [m - half, m + half]


def shown(path, root):
    """A file under the project's folder as a path relative to it; others as given."""
    rel = os.path.relpath(os.path.abspath(path), os.path.abspath(root))
    return path if rel.startswith("..") else rel


def fail(msg):
    print(f"recommendation_scores: {msg}", file=sys.stderr)
    sys.exit(2)


def recommendations(run_dir):
    """[(learning trials spent, policy)] in order: the initial policy, then each iteration's next_base."""
    path = os.path.join(run_dir, "iterations.jsonl")
    if not os.path.isfile(path):
        fail(f"{path}: no such file (is the run finished?)")
    out = []
    spent = 0
    with open(path) as f:
        for n, line in enumerate(f, 1):
            try:
                it = json.loads(line)
                if not out:
                    out.append((0, it["base"]))
                spent += sum(len(p["trials"]) for p in it["policies"])
                out.append((spent, it["next_base"]))
            except (ValueError, KeyError, TypeError) as e:
                fail(f"{path} line {n}: expected an iteration record, found {e!r}")
    return out


def at_budget(recs, t):
    chosen = [p for spent, p in recs if spent <= t]
    return chosen[-1]


def evaluate(a, policy, seed, cache_dir):
    text = "policy:\n" + "".join(f"  {k}: {float(v)!r}\n" for k, v in policy.items())
    key = hashlib.sha256(f"{text}|{seed}|{a.trials}|{a.gait}|{a.perception}".encode()).hexdigest()[:16]
    result = os.path.join(cache_dir, f"{key}.json")
    if os.path.isfile(result):
        with open(result) as f:
            return json.load(f)
    policy_file = os.path.join(cache_dir, f"{key}.yaml")
    with open(policy_file, "w") as f:
        f.write(text)
    cmd = [a.laylearn, "acquisition", "evaluate", "--policy", policy_file, "--gait", a.gait,
           "--perception", a.perception, "--trials", str(a.trials), "--seed", str(seed),
           "--robots", str(a.robots), "--json"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        fail(f"{' '.join(cmd)} failed ({res.returncode}): {res.stderr.strip()}")
    r = json.loads(res.stdout)
    r["policy"] = policy
    r["seed"] = seed
    tmp = result + ".tmp"
    with open(tmp, "w") as f:
        json.dump(r, f, indent=1)
    os.replace(tmp, result)
    return r


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("comparison_dir")
    ap.add_argument("--learners", required=True)
    ap.add_argument("--at", required=True, help="learning-trial counts, comma-separated")
    ap.add_argument("--trials", type=int, default=120)
    ap.add_argument("--seed-base", type=int, default=5000)
    ap.add_argument("--reference", default="policy_gradient")
    ap.add_argument("--robots", type=int, default=2)
    ap.add_argument("--gait", default=os.path.join(root, "configs", "gait-learned.yaml"))
    ap.add_argument("--perception", default=os.path.join(root, "configs", "perception.yaml"))
    ap.add_argument("--laylearn", default=os.path.join(root, "build", "release", "src", "cli", "laylearn"))
    ap.add_argument("--out")
    a = ap.parse_args()
    try:
        budgets = [int(x) for x in a.at.split(",")]
    except ValueError:
        fail(f"--at: expected learning-trial counts such as 192,384; found '{a.at}'")
    learners = a.learners.split(",")
    if a.reference not in learners:
        learners.insert(0, a.reference)
    out = a.out or os.path.join(a.comparison_dir, "recommendation-scores")
    cache = os.path.join(out, "evaluations")
    os.makedirs(cache, exist_ok=True)

    runs_root = os.path.join(a.comparison_dir, "runs")
    seeds = {}
    for learner in learners:
        d = os.path.join(runs_root, learner)
        if not os.path.isdir(d):
            fail(f"{d}: no such learner's runs")
        seeds[learner] = sorted(int(s.split("-")[1]) for s in os.listdir(d)
                                if s.startswith("seed-") and os.path.isfile(os.path.join(d, s, "result.yaml")))
    common = sorted(set.intersection(*(set(v) for v in seeds.values())))
    if not common:
        fail("the learners have no finished seed in common")

    # Every run's log is read before anything is evaluated, so bad input costs no robot time.
    recs_of = {(learner, k): recommendations(os.path.join(runs_root, learner, f"seed-{k}"))
               for learner in learners for k in common}
    scores = {}  # learner -> budget -> seed -> success rate
    for learner in learners:
        scores[learner] = {}
        for k in common:
            recs = recs_of[(learner, k)]
            wanted = budgets + ([recs[-1][0]] if learner == a.reference else [])
            for t in wanted:
                r = evaluate(a, at_budget(recs, t), a.seed_base + k, cache)
                scores[learner].setdefault(t, {})[k] = r["success_rate"]
                print(f"{learner} seed {k} at {t} trials: {r['success_rate']:.3f}", file=sys.stderr)

    ref_final_t = max(scores[a.reference])
    ref = scores[a.reference][ref_final_t]
    summary = {"comparison": a.comparison_dir, "trials": a.trials, "seed_base": a.seed_base,
               "seeds": common, "reference": a.reference, "reference_final_trials": ref_final_t,
               "gait": shown(a.gait, root), "perception": shown(a.perception, root), "learners": {}}
    lines = [f"Each recommendation on {a.trials} fresh trials (evaluations of 12, `laylearn acquisition evaluate "
             f"--seed {a.seed_base}+k` for run seed k, the same trials for every policy of a seed); seeds "
             f"{', '.join(map(str, common))}. Difference: against {a.reference}'s final recommendation "
             f"({ref_final_t} trials) on the same trials, paired by seed; intervals are 95% t-intervals over seeds.",
             "",
             f"| learner | after trials | score | 95% interval | per seed | minus {a.reference} final | 95% interval |",
             "|---|---|---|---|---|---|---|"]
    for learner in learners:
        summary["learners"][learner] = {}
        for t in sorted(scores[learner]):
            xs = [scores[learner][t][k] for k in common]
            diff = [scores[learner][t][k] - ref[k] for k in common]
            m, ci = interval(xs)
            dm, dci = interval(diff)
            summary["learners"][learner][str(t)] = {"per_seed": xs, "mean": m, "ci95": ci,
                                                    "minus_reference_final": {"mean": dm, "ci95": dci}}
            lines.append(f"| {learner} | {t} | {m:.3f} | [{ci[0]:.3f}, {ci[1]:.3f}] | "
                         f"{' '.join(f'{x:.2f}' for x in xs)} | {dm:+.3f} | [{dci[0]:+.3f}, {dci[1]:+.3f}] |")
    tmp = os.path.join(out, "scores.json.tmp")
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(tmp, os.path.join(out, "scores.json"))
    text = "\n".join(lines) + "\n"
    tmp = os.path.join(out, "scores.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(out, "scores.md"))
    print(text)


if __name__ == "__main__":
    main()
