#!/usr/bin/env python3
"""A minimal robot driver for laylearn's robot protocol (docs/physical-robot.md), standard
library only.

Start it as the command backend's robot command, one process per robot:

    laylearn learn CONFIG --out DIR --backend command \
        --robot-command "python3 scripts/physical_robot_driver.py --name aibo-1"

The host writes one `evaluate` request per line on standard input; this driver answers on
standard output with one `trial` line per finished trial and then a `done` line (or one `error`
line). Everything else it wants to say goes to standard error.

As shipped it really serves laylearn's two benchmark tasks (`noisy_quadratic`, `bernoulli`) in
pure Python, bit for bit as laylearn's own tasks compute them (same seeds, same Mersenne Twister,
same distributions), so the test suite drives it end to end as a robot command. The functions a
physical robot's code goes into are marked ROBOT CODE below: `walk_traversal` (the gait task)
and `acquisition_trial` (the ball-acquisition task). Until they are written, the robot tasks are
not offered in the hello (pass --physical to offer them once they are).
"""
import argparse
import json
import math
import sys
import time

PROTOCOL = 1
MASK64 = (1 << 64) - 1


# --- Seeds and random numbers: the same as laylearn's core/seed.hpp and core/rng.cpp --------

def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & MASK64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK64
    return x ^ (x >> 31)


def seed_child(seed, k):
    """Seed(seed).child(k) for a numeric label k: trial k's seed within an evaluation."""
    return splitmix64(seed ^ splitmix64(k ^ 0x6E756D6265720000))


class Rng:
    """std::mt19937_64 with laylearn's own uniform, normal (polar method) and bernoulli."""

    def __init__(self, seed):
        self.mt = [0] * 312
        self.mt[0] = seed & MASK64
        for i in range(1, 312):
            prev = self.mt[i - 1]
            self.mt[i] = (6364136223846793005 * (prev ^ (prev >> 62)) + i) & MASK64
        self.index = 312
        self.spare = None

    def _twist(self):
        mt = self.mt
        for i in range(312):
            x = (mt[i] & 0xFFFFFFFF80000000) | (mt[(i + 1) % 312] & 0x7FFFFFFF)
            xa = x >> 1
            if x & 1:
                xa ^= 0xB5026F5AA96619E9
            mt[i] = mt[(i + 156) % 312] ^ xa
        self.index = 0

    def next64(self):
        if self.index >= 312:
            self._twist()
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & MASK64

    def uniform01(self):
        return (self.next64() >> 11) * 2.0 ** -53

    def normal(self, mean, sd):
        if self.spare is not None:
            z, self.spare = self.spare, None
            return mean + sd * z
        while True:
            u = 2.0 * self.uniform01() - 1.0
            v = 2.0 * self.uniform01() - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        m = math.sqrt(-2.0 * math.log(s) / s)
        self.spare = v * m
        return mean + sd * (u * m)

    def bernoulli(self, p):
        return self.uniform01() < p


# --- Task settings -----------------------------------------------------------------------------

class BadRequest(Exception):
    pass


def per_dimension(settings, key, names, fallback):
    v = settings.get(key, fallback)
    if isinstance(v, dict):
        if set(v) != set(names):
            raise BadRequest(f"task.{key} must name every parameter {names}")
        return [float(v[n]) for n in names]
    return [float(v)] * len(names)


def scaled_sq_distance(x, centre, scale):
    # Summed in order: laylearn's (vectorised) sum agrees to the bit for up to 3 dimensions.
    total = 0.0
    for xi, ci, si in zip(x, centre, scale):
        d = (xi - ci) / si
        total += d * d
    return total


def check_keys(settings, allowed):
    unknown = set(settings) - set(allowed)
    if unknown:
        raise BadRequest(f"unknown task settings {sorted(unknown)}")


# --- The benchmark tasks, in pure Python -------------------------------------------------------

def noisy_quadratic(settings, names):
    check_keys(settings, ["name", "optimum", "scale", "noise_sd", "seconds_per_trial",
                          "trial_wall_ms"])
    optimum = per_dimension(settings, "optimum", names, None)
    scale = per_dimension(settings, "scale", names, 1.0)
    noise_sd = float(settings.get("noise_sd", 0.0))

    def trial(policy, trial_seed, k):
        mean = -scaled_sq_distance(policy, optimum, scale)
        value = Rng(trial_seed).normal(mean, noise_sd) if noise_sd > 0 else mean
        return value, {}
    return trial


def bernoulli(settings, names):
    check_keys(settings, ["name", "optimum", "width", "p_min", "p_max", "seconds_per_trial",
                          "trial_wall_ms"])
    optimum = per_dimension(settings, "optimum", names, None)
    width = per_dimension(settings, "width", names, 1.0)
    p_min = float(settings.get("p_min", 0.1))
    p_max = float(settings.get("p_max", 0.9))

    def trial(policy, trial_seed, k):
        p = p_min + (p_max - p_min) * math.exp(-0.5 * scaled_sq_distance(policy, optimum, width))
        return (1.0 if Rng(trial_seed).bernoulli(p) else 0.0), {}
    return trial


# --- ROBOT CODE: what a physical robot's driver must do ----------------------------------------

def walk_traversal(gait, trial_seed, k):
    """ROBOT CODE (gait task). Walk with the 12 gait parameters in `gait` (a dict by name, in
    the space's units: cm for the loci, s for the period) from one landmark to the other, timing
    the walk from the moment the robot crosses the start landmark's line to the moment it
    crosses the finish's; then turn to face the way back (the next trial walks back). Return
    (seconds, detail). The learner's value is speed: the timed distance between the two lines
    (task.timed_distance_mm) divided by the seconds. Report a fall or a lost landmark in detail, e.g. {"fell": True}."""
    raise NotImplementedError("walk_traversal: the physical robot's code goes here")


def acquisition_trial(policy, gait, trial_seed, k):
    """ROBOT CODE (ball-acquisition task). Run one trial of the paper's Fig. 4 procedure from
    wherever the robot and ball are now (the previous trial left them there): locate the ball,
    walk to it with the frozen gait `gait` at full speed until policy["slowdown_dist"] mm, then
    at slowdown_factor of it until within capture_dist mm and capture_angle deg; lower the head;
    read the head-tilt position sensor: captured when the tilt motor stalled before reaching the
    commanded chin-to-chest position (the ball is under the chin); if captured, kick the ball
    toward the field's centre; turn 180 deg in place. Return (captured: bool, detail)."""
    raise NotImplementedError("acquisition_trial: the physical robot's code goes here")


def gait_traversal(settings, names):
    # The timed stretch between the two lines, as laylearn's gait_traversal task names it
    # (configs/gait.yaml; 1600 mm when the config leaves it out).
    distance_mm = float(settings.get("timed_distance_mm", 1600))
    if not distance_mm > 0:
        raise BadRequest(f"task.timed_distance_mm must be > 0, not {distance_mm}")

    def trial(policy, trial_seed, k):
        seconds, detail = walk_traversal(dict(zip(names, policy)), trial_seed, k)
        return distance_mm / seconds, dict(detail, seconds=seconds)
    return trial


def ball_acquisition(settings, names):
    gait = settings.get("gait")
    if not isinstance(gait, dict):
        raise BadRequest("the robot needs the frozen gait inline: task.gait as {parameter: value}")

    def trial(policy, trial_seed, k):
        captured, detail = acquisition_trial(dict(zip(names, policy)), gait, trial_seed, k)
        return (1.0 if captured else 0.0), detail
    return trial


BENCHMARK_TASKS = {"noisy_quadratic": noisy_quadratic, "bernoulli": bernoulli}
ROBOT_TASKS = {"gait_traversal": gait_traversal, "ball_acquisition": ball_acquisition}


# --- The protocol ------------------------------------------------------------------------------

def send(message):
    sys.stdout.write(json.dumps(message, separators=(",", ":")) + "\n")
    sys.stdout.flush()


def log(text):
    print(f"driver: {text}", file=sys.stderr, flush=True)


def serve(name, tasks):
    send({"type": "hello", "protocol": PROTOCOL, "robot": name, "tasks": sorted(tasks)})
    built = {}  # one task per distinct (task, space): made once, as laylearn robot serve does
    for line in sys.stdin:
        if not line.strip():
            continue
        request_id = 0
        try:
            req = json.loads(line)
            request_id = int(req.get("id", 0))
            if req.get("type") != "evaluate" or req.get("protocol") != PROTOCOL:
                raise BadRequest("expected an 'evaluate' request of protocol 1")
            settings, space = req["task"], req["space"]
            names = [d["name"] for d in space]
            key = json.dumps([settings, space], sort_keys=True)
            if key not in built:
                if settings.get("name") not in tasks:
                    raise BadRequest(f"this robot does not run task {settings.get('name')!r}")
                built[key] = tasks[settings["name"]](settings, names)
            trial = built[key]
            policy = [float(req["policy"][n]) for n in names]
            seed, trials = int(req["seed"]), int(req["trials"])
            seconds_per_trial = float(settings.get("seconds_per_trial", 1))
            wall_ms = int(settings.get("trial_wall_ms", 0))
            for k in range(trials):
                started = time.monotonic()
                if wall_ms > 0:
                    time.sleep(wall_ms / 1000)
                value, detail = trial(policy, seed_child(seed, k), k)
                # A benchmark trial "takes" seconds_per_trial; a real one takes what it took.
                robot_seconds = (seconds_per_trial if settings["name"] in BENCHMARK_TASKS
                                 else time.monotonic() - started)
                send({"type": "trial", "id": request_id, "trial": k, "value": value,
                      "robot_seconds": robot_seconds, "detail": detail})
            send({"type": "done", "id": request_id})
        except Exception as e:  # every failure is the host's to hear about, never a crash
            log(f"request {request_id}: {e!r}")
            send({"type": "error", "id": request_id, "message": f"{type(e).__name__}: {e}"})


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--name", default="python-driver", help="the robot's name in its hello")
    parser.add_argument("--physical", action="store_true",
                        help="also offer the robot tasks (once the ROBOT CODE is written)")
    args = parser.parse_args()
    tasks = dict(BENCHMARK_TASKS)
    if args.physical:
        tasks.update(ROBOT_TASKS)
    serve(args.name, tasks)


if __name__ == "__main__":
    main()
