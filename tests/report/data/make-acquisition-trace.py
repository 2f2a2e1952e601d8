#!/usr/bin/env python3
"""Writes acquisition-trace.jsonl: three hand-made acquisition trials in the trace format of the
project brief (30 Hz frames), for the replay tests. Not a simulation: straight-line walking at
300 mm/s (240 after the slow-down), a head that points at the ball, a kick toward the side the
field centre is on, then the 180 deg turn. Trial 0 captures in the open, trial 1 fails (the ball
slips off), trial 2 captures near the +y wall."""
import json
import math

DT = 1 / 30


def wrap(a):
    while a > 180:
        a -= 360
    while a < -180:
        a += 360
    return a


def trial(k, t, robot, heading, ball, outcome, out):
    x, y = robot
    h = heading
    bx, by = ball

    def frame(state, events, pan=0.0, tilt=-10.0, nod=0.0):
        dist = math.hypot(bx - x, by - y)
        ang = wrap(math.degrees(math.atan2(by - y, bx - x)) - h)
        seen = abs(ang - pan) < 28.45 and dist > 60
        out.append({"t": round(t, 4), "trial": k,
                    "robot": {"x_mm": round(x, 1), "y_mm": round(y, 1), "heading_deg": round(h, 2)},
                    "ball": {"x_mm": round(bx, 1), "y_mm": round(by, 1)},
                    "head": {"tilt_deg": tilt, "pan_deg": round(pan, 1), "nod_deg": nod},
                    "percept": {"seen": seen, "angle_deg": round(ang, 1) if seen else None,
                                "distance_mm": round(dist, 1) if seen else None},
                    "state": state, "events": events})
        return dist, ang

    for i in range(12):  # search: the head sweeps
        frame("search", [], pan=-60 + 10 * i)
        t += DT
    while True:  # turn in place toward the ball
        dist, ang = frame("turn_in_place", [])
        if abs(ang) < 20:
            break
        h = wrap(h + math.copysign(min(abs(ang), 3.0), ang))
        t += DT
    slowed = False
    while True:
        dist, ang = frame("walk_slow" if slowed else "walk_fast", [], pan=ang * 0.8,
                          tilt=-25 if dist < 400 else -10)
        if not slowed and dist < 200:
            out[-1]["events"] = ["slowdown"]
            slowed = True
        if dist < 110 and abs(ang) < 15:
            out[-1]["state"] = "capture"
            out[-1]["events"] = ["capture_attempt"]
            break
        v = (0.8 * 300 if slowed else 300) * DT
        h = wrap(h + max(-2, min(2, ang * 0.2)))
        x += v * math.cos(math.radians(h))
        y += v * math.sin(math.radians(h))
        t += DT
    t += DT
    for i in range(10):  # the head comes down over the ball
        frame("capture", [], tilt=-25 - 5 * i, nod=-10)
        t += DT
        if outcome == "failure":
            bx += 12 * math.cos(math.radians(h + 40))
            by += 12 * math.sin(math.radians(h + 40))
    frame("sense", [outcome], tilt=-70, nod=-15)
    t += DT
    if outcome == "success":
        # Kick toward the side the field centre is on: left when the centre is left of the heading.
        left = (-x) * -math.sin(math.radians(h)) + (-y) * math.cos(math.radians(h)) > 0
        kick = math.radians(h + (90 if left else -90))
        frame("kick", ["kick"], tilt=-70)
        t += DT
        for i in range(12):
            bx += 45 * math.cos(kick) * (1 - i / 14)
            by += 45 * math.sin(kick) * (1 - i / 14)
            frame("kick", [], tilt=-40)
            t += DT
    for i in range(30):
        frame("turn_180", ["turn"] if i == 0 else [], tilt=-10)
        h = wrap(h + 6)
        t += DT
    return t


def main():
    out = []
    t = trial(0, 0.0, (-600, 250), 10, (150, -150), "success", out)
    t = trial(1, t, (900, -400), 150, (400, 100), "failure", out)
    trial(2, t, (-1500, 1150), -120, (-1900, 1300), "success", out)
    with open("acquisition-trace.jsonl", "w") as f:
        for frame in out:
            f.write(json.dumps(frame, separators=(",", ":")) + "\n")


main()
