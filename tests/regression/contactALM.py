#!/usr/bin/env python3
"""Augmented Lagrangian load-unload of the perpendicular beams (paper Sect.
6.1.1, Fig. 9; tutorials/pointContact/perpendicularBeams/almLoadUnload):
penalty 5e4 N/m, gap tolerance 5.6e-6 m (1e-3 of the mean radius), beam2's
ends to w_y = -0.12 m at t = 6 and back to 0 at t = 12, 120 steps.

- Both multiplier updates (nested, the default; insideNewton, the paper's
  Eq. 35 at every iteration from the third, maxUpdates 500): |g| <= 6e-6 m
  at every converged step with an active contact (the paper's band), and
  the force at t = 12 below 1e-6 of its peak.
- Nested: each Newton solve after a multiplier update keeps Newton's
  quadratic convergence: it reaches the round-off floor (its last |R|
  within 10 times the smallest |R| of the step, about 2e-7 N) in at most 4
  iterations, where the linear rate of the update inside Newton takes
  hundreds of iterations per step (printed). The update moves the beams
  by their linear response to it: measured 2026-12-20, the median |R| at
  the start of such a solve is 8.7 N with that predictor and 54 N without,
  and the Newton iterations per step 8.4 and 10.3 (printed).
  (The first solve of a step is the penalty solve whose quadratic
  convergence perpendicularBeams.py checks.)
- The plain linear penalty 5e4 N/m on the same path stops with the
  pass-through error (exit 1), at t = 1 where the penetration exceeds the
  radius (the paper: passes through after t = 1.5, where the centrelines
  cross).
- Restart of the nested case from t = 6 reproduces the straight run at
  t = 12, multipliers included, to 1e-8 (m, and relative for lambda)."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("contactALM")
TUTORIAL = "pointContact/perpendicularBeams"
LAW = {
    "nested": "law augmentedLagrangian; penalty 5e4; gapTolerance 5.6e-6;"
              " update nested; maxUpdates 50;",
    "insideNewton": "law augmentedLagrangian; penalty 5e4;"
                    " gapTolerance 5.6e-6; update insideNewton;"
                    " maxUpdates 500;",
    "linearPenalty": "law linearPenalty; penalty 5e4;",
}


def prepare(name, law, endTime=12):
    case = bc.prepare(TUTORIAL, name, [
        ("system/controlDict", "endTime", endTime),
        ("system/controlDict", "writeInterval", 10),
        ("system/fvSolution", "maxIterations", 500)])
    path = os.path.join(case, "constant", "beamProperties")
    text = re.sub(r"pointToPoint\s*\{[^}]*\}",
                  "pointToPoint { minAngle 20; %s }" % LAW[law],
                  open(path).read())
    open(path, "w").write(text)
    path = os.path.join(case, "0", "W")
    text = open(path).read().replace(
        "table ((0 (0 0 0)) (6 (0 -0.12 0)))",
        "table ((0 (0 0 0)) (6 (0 -0.12 0)) (12 (0 0 0)))")
    open(path, "w").write(text)
    return case


for update in ("nested", "insideNewton"):
    case = prepare("contactALM_" + update, update)
    bc.run(case)
    rows = bc.contacts(case)
    gmax = max(abs(r["gap"]) for r in rows)
    check(gmax <= 6e-6, "%s: largest |g| of an active contact %.3g m over"
          " %d steps (limit 6e-6 m)" % (update, gmax, len(rows)))
    peak = max(r["force"] for r in rows)
    f12 = sum(r["force"] for r in rows if abs(r["time"] - 12) < 1e-9)
    check(f12 < 1e-6*peak, "%s: force at t = 12 %.3g N, peak %.6g N"
          " (ratio %.2g, limit 1e-6)" % (update, f12, peak, f12/peak))
    its = [int(i) for i in bc.newton(case)["iterations"]]
    print("%s: Newton iterations per step mean %.1f, max %d; at t = 6: %d"
          % (update, sum(its)/len(its), max(its), its[59]))
    if update == "nested":
        straight = case
        # Solves after a multiplier update: split a step's iterations
        # where |R| jumps up
        lengths, floors, firsts = [], [], []
        for step in bc.newton_steps(os.path.join(case, "log.beamContactFoam")):
            r = [R for R, _, _ in step]
            starts = [i for i in range(1, len(r)) if r[i] > 10*r[i - 1]]
            for a, b in zip(starts, starts[1:] + [len(r)]):
                lengths.append(b - a)
                floors.append(r[b - 1]/min(r))
                firsts.append(r[a])
        firsts.sort()
        print("nested: |R| at the start of a solve after an update: median"
              " %.2g N, largest %.2g N" % (firsts[len(firsts)//2], firsts[-1]))
        check(len(lengths) > 60 and max(lengths) <= 4 and max(floors) <= 10,
              "nested: each Newton solve after a multiplier update reaches"
              " the round-off floor in at most 4 iterations: %d solves, at"
              " most %d iterations, last |R| at most %.2g times the step's"
              " smallest (limits 4, 10)"
              % (len(lengths), max(lengths), max(floors)))

# Plain penalty: pass-through
case = prepare("contactALM_penalty", "linearPenalty")
bc.run(case, apps=("beamMesh",))
log = os.path.join(case, "log.beamContactFoam")
with open(log, "w") as f:
    rc = subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                         stderr=subprocess.STDOUT)
text = open(log).read()
m = re.search(r"pass-through\)? at time (\S+):", text)
check(rc == 1 and m is not None, "plain penalty 5e4 N/m: exit %d, %s" %
      (rc, ("'pass-through' at t = %s" % m.group(1)) if m else
       "no pass-through message"))

# Restart from t = 6
case = prepare("contactALM_restart", "nested", endTime=6)
bc.run(case)
bc.set_entry(os.path.join(case, "system/controlDict"), "endTime", 12)
bc.set_entry(os.path.join(case, "system/controlDict"), "startFrom",
             "latestTime")
bc.run(case, apps=("beamContactFoam",))
a = bc.read_field(os.path.join(straight, "12", "W"))["internalField"]
b = bc.read_field(os.path.join(case, "12", "W"))["internalField"]
dW = max(math.dist(p, q) for p, q in zip(a, b))


def multipliers(case, time):
    text = open(os.path.join(case, time, "uniform", "contactState")).read()
    m = re.search(r"\nlambda\s+\d+\s*\(([^)]*)\)", text)
    return [float(x) for x in m.group(1).split()]


la, lb = multipliers(straight, "6"), multipliers(case, "6")
l12a, l12b = multipliers(straight, "12"), multipliers(case, "12")
fa = [r["force"] for r in bc.contacts(straight) if r["time"] > 6]
fb = [r["force"] for r in bc.contacts(case, "6")]
dF = max(abs(x - y)/max(fa) for x, y in zip(fa, fb))
dl = max(abs(x - y)/max(abs(x), 1) for x, y in zip(la + l12a, lb + l12b))
check(dW < 1e-8 and dF < 1e-8 and dl < 1e-8 and len(fa) == len(fb),
      "restart at t = 6: W at t = 12 within %.2e m, contact forces of the"
      " %d steps after 6 within %.2e of the peak, multipliers within %.2e"
      " (limits 1e-8)" % (dW, len(fb), dF, dl))

check.done()
