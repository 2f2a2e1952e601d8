#!/usr/bin/env python3
"""Scores learners' recommendations part-way through an acquisition comparison on fresh trials.

Usage: scripts/recommendation_scores.py COMPARISON_DIR --learners A,B --at 192,384,768
           [--trials 120] [--seed-base 5000] [--reference policy_gradient] [--robots 2]
           [--laylearn BIN] [--out DIR]

A comparison's curve scores every recommendation on few trials (24 in docs/results/learners.md),
too few to say whether a learner has reached another's final level at a given budget. This
script takes, for every run seed-k of each learner in COMPARISON_DIR/runs/, the recommendation
the run had made after T learning trials (the last iteration's `next_base` with at most T trials
spent, iterations.jsonl) and scores it with `laylearn acquisition evaluate --trials N --seed
SEED_BASE + k` (evaluations of 12 trials, each placing robot and ball anew), on the gait,
perception file, mode, capture settings and reward of the comparison's task (its runs'
config.yaml). Every policy of
seed k meets the same trials, so differences between learners on a seed are paired. The
reference learner's recommendation at its last iteration (its final policy) is always scored.

Writes DIR/scores.json and DIR/scores.md (default DIR: COMPARISON_DIR/recommendation-scores) and
keeps each evaluation's result in DIR/evaluations/, named by the policy, seed, trials, mode and
the gait and perception files' contents, so that an interrupted run continues where it stopped.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

import yaml

from policy_file import policy_text
from t_interval import mean_ci95, use_program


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


def acquisition_task(comparison_dir, run_dir, out):
    """(gait file, perception file, mode, capture file or None, reward) of the comparison's task, as
    `acquisition evaluate` takes them.

    The run's config.yaml holds the task; its relative paths are relative to the folder of the
    config the comparison was started with (comparison.json's `config`)."""
    summary = os.path.join(comparison_dir, "comparison.json")
    config = os.path.join(run_dir, "config.yaml")
    try:
        with open(summary) as f:
            config_dir = os.path.dirname(json.load(f)["config"])
        with open(config) as f:
            task = yaml.safe_load(f)["task"]
    except OSError as e:
        fail(f"{e.filename}: no such file (comparison.json is written when a learner has finished)")
    except (ValueError, KeyError, TypeError, yaml.YAMLError) as e:
        fail(f"{summary} or {config}: expected a comparison's summary and a run's config, found {e!r}")
    if task.get("name") != "ball_acquisition":
        fail(f"{config}: task.name: expected ball_acquisition, found {task.get('name')!r}")
    # The limit `acquisition evaluate` applies (BallAcquisitionSettings' default).
    if float(task.get("time_limit_s", 60)) != 60:
        fail(f"{config}: task.time_limit_s: expected 60 (what acquisition evaluate uses), "
             f"found {task['time_limit_s']!r}")
    if "perception" not in task:
        fail(f"{config}: task.perception: expected a perception file (acquisition evaluate needs one), found none")

    def resolved(p):
        return p if os.path.isabs(p) else os.path.join(config_dir, p)

    gait = task.get("gait")
    if isinstance(gait, dict):  # written inline: a gait file for `--gait`
        gait_file = os.path.join(out, "gait.yaml")
        with open(gait_file, "w") as f:
            f.write(policy_text(gait))
    elif isinstance(gait, str):
        gait_file = resolved(gait)
    else:
        fail(f"{config}: task.gait: expected a gait file or the gait inline, found {gait!r}")
    perception = resolved(str(task["perception"]))
    for key, path in (("gait", gait_file), ("perception", perception)):
        if not os.path.isfile(path):
            fail(f"{config}: task.{key}: expected an existing file, found '{path}', which does not exist")
    capture_file = None
    if "capture" in task:  # the capture motion's settings, inline in the task: a file for --capture
        if not isinstance(task["capture"], dict):
            fail(f"{config}: task.capture: expected a map of capture settings, found {task['capture']!r}")
        capture_file = os.path.join(out, "capture.yaml")
        with open(capture_file, "w") as f:
            yaml.safe_dump(task["capture"], f, sort_keys=True)
    return (gait_file, perception, str(task.get("mode", "continuous")), capture_file,
            str(task.get("reward", "sensor")))


def at_budget(recs, t):
    chosen = [p for spent, p in recs if spent <= t]
    return chosen[-1]


def evaluation_key(text, seed, trials, task):
    """Names a kept evaluation: the policy file's text, seed and trials, the gait's and perception's
    contents, the mode, and the capture settings and reward where they are not the defaults (so
    that evaluations kept before those existed keep their names)."""
    gait, perception, mode, capture, reward = task
    h = hashlib.sha256(f"{text}|{seed}|{trials}|{mode}|".encode())
    if reward != "sensor":
        h.update(f"reward={reward}|".encode())
    for path in (gait, perception) + ((capture,) if capture else ()):
        with open(path, "rb") as f:
            h.update(hashlib.sha256(f.read()).digest())
    return h.hexdigest()[:16]


def evaluate(a, task, policy, seed, cache_dir):
    gait, perception, mode, capture, reward = task
    text = policy_text(policy)
    key = evaluation_key(text, seed, a.trials, task)
    result = os.path.join(cache_dir, f"{key}.json")
    if os.path.isfile(result):
        with open(result) as f:
            return json.load(f)
    policy_file = os.path.join(cache_dir, f"{key}.yaml")
    with open(policy_file, "w") as f:
        f.write(text)
    cmd = [a.laylearn, "acquisition", "evaluate", "--policy", policy_file, "--gait", gait,
           "--perception", perception, "--mode", mode, "--trials", str(a.trials), "--seed", str(seed),
           "--robots", str(a.robots), "--json"]
    if capture:
        cmd += ["--capture", capture]
    if reward != "sensor":
        cmd += ["--reward", reward]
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
    ap.add_argument("--laylearn", default=os.path.join(root, "build", "release", "src", "cli", "laylearn"))
    ap.add_argument("--out")
    a = ap.parse_args()
    use_program(a.laylearn)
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
    task = acquisition_task(a.comparison_dir, os.path.join(runs_root, a.reference, f"seed-{common[0]}"), out)
    scores = {}  # learner -> budget -> seed -> success rate
    for learner in learners:
        scores[learner] = {}
        for k in common:
            recs = recs_of[(learner, k)]
            wanted = budgets + ([recs[-1][0]] if learner == a.reference else [])
            for t in wanted:
                r = evaluate(a, task, at_budget(recs, t), a.seed_base + k, cache)
                scores[learner].setdefault(t, {})[k] = r["success_rate"]
                print(f"{learner} seed {k} at {t} trials: {r['success_rate']:.3f}", file=sys.stderr)

    ref_final_t = max(scores[a.reference])
    ref = scores[a.reference][ref_final_t]
    summary = {"comparison": a.comparison_dir, "trials": a.trials, "seed_base": a.seed_base,
               "seeds": common, "reference": a.reference, "reference_final_trials": ref_final_t,
               "gait": shown(task[0], root), "perception": shown(task[1], root), "mode": task[2],
               "capture": shown(task[3], root) if task[3] else None, "reward": task[4],
               "learners": {}}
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
            m, ci = mean_ci95(xs)
            dm, dci = mean_ci95(diff)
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
