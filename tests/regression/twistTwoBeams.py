#!/usr/bin/env python3
"""Twisting two beams by 2 pi and by 8 pi, line contact (paper Sects. 6.2.1
and 6.2.3, tutorials/lineContact/twistTwoBeams2pi and twistTwoBeams8pi).

2 pi, 32 CVs, 20 steps, quadratic penalty 1000 N/m^2, g-bar = 0.1 R,
two-half-pass, against Meier et al.'s FE line force
(B2_meier_twisting_two_beams_FEM_line_contact_force.csv, digitized to
+-0.03 N/m):
- the line force along beam1 at the end is symmetric about mid-length
  within 1 % of its peak (the set-up is);
- its two peaks, the trough between them and its integral within 10 % of
  the reference, and the ends of the contact zone (first and last cell with
  a force) within one cell length of the reference's;
- penalty: largest penetration 5-20 % of R (the paper: 8-15 %);
- augmented Lagrangian (nested, gapTolerance 5e-6 m): largest |g| of an
  active contact below 1e-5 m at every step;
- 64 CVs, augmented Lagrangian (gapTolerance 1e-6 m) under adjustTimeStep
  with the 20 steps as the largest: reaches t = 1, its steps cut back at
  the divergence at t = 0.55 and grown back to 0.05 by the end, |g| below
  1e-5 m;
- a restart of the augmented Lagrangian run at t = 0.5 reproduces the
  straight run at t = 1: W within 1e-8 m, the line force within 1e-8 of
  its peak, the same multiplier updates in every step. (The nested update
  stops at the first update with every |g| below gapTolerance, dozens of
  updates per step: a difference in the last bits moves that stop and the
  state by a fraction of gapTolerance. So the restart continues from the
  state to the last bit, uniform/beamState, and the times of both runs are
  the same decimals, 0.55 and not 0.54999999999999993; before, it agreed
  only to 6.6e-6 m.)
8 pi, 100 CVs (the paper's finest mesh is 200), 400 steps, quadratic
penalty 3e4 N/m^2, initial surface gap 0.5 mm:
- the penalty run reaches t = 4 with the largest penetration 25-45 % of R
  there (the paper: 30-42 % at 200 CVs);
- the augmented Lagrangian run (nested, gapTolerance 5e-6 m, at most 50
  updates per step) reaches t = 4 with |g| < 1e-5 m at every step."""

import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

R = 0.01
check = bc.Check("twistTwoBeams")


def law(case, text):
    path = os.path.join(case, "constant", "beamProperties")
    new = re.sub(r"(lineToLine\s*\{)[^}]*\}", r"\1 maxAngle 10; %s }" % text,
                 open(path).read())
    open(path, "w").write(new)


def line_force(case, time, beam="beam1"):
    """s, f (N/m), gap of postProcessing/lineForce/<time>/<beam>.dat"""
    path = os.path.join(case, "postProcessing", "lineForce", time,
                        beam + ".dat")
    rows = [[float(x) for x in l.split()] for l in open(path)
            if not l.startswith("#")]
    return [r[0] for r in rows], [r[4] for r in rows], [r[5] for r in rows]


def features(s, f):
    """peaks left and right of the middle, trough between, integral, zone"""
    mid = 0.5*(s[0] + s[-1]) if s[0] > 0 else 2.5
    left = [x for x, y in zip(s, f) if x < mid]
    iL = max(range(len(left)), key=lambda i: f[i])
    iR = max(range(len(left), len(s)), key=lambda i: f[i])
    trough = min(f[iL:iR + 1])
    integral = sum(0.5*(f[i] + f[i + 1])*(s[i + 1] - s[i])
                   for i in range(len(s) - 1))
    on = [x for x, y in zip(s, f) if y > 1e-9]
    return f[iL], f[iR], trough, integral, on[0], on[-1]


# 2 pi: penalty against Meier
case = bc.prepare("lineContact/twistTwoBeams2pi", "twist2pi")
bc.run(case)
last = bc.times(case)[-1]
s, f, g = line_force(case, last)
h = s[1] - s[0]
fmax = max(f)
asym = max(abs(a - b) for a, b in zip(f, reversed(f)))/fmax
check(asym < 0.01, "2 pi: line force symmetric about mid-length within"
      " %.2e of its peak (limit 1e-2)" % asym)

_, ref = bc.reference("B2_meier_twisting_two_beams_FEM_line_contact_force.csv")
rs = [r[0] for r in ref]
rf = [r[1] for r in ref]
# the reference is zero outside its listed zone
ours = features(s, f)
theirs = features([0] + rs + [5], [0] + rf + [0])
theirs = theirs[:4] + (rs[0], rs[-1])
names = ("left peak", "right peak", "trough", "integral")
for name, a, b in zip(names, ours[:4], theirs[:4]):
    check(abs(a - b) < 0.1*b, "2 pi: %s %.4g against Meier's %.4g (%+.1f %%,"
          " limit 10 %%)" % (name, a, b, 100*(a - b)/b))
for name, a, b in (("start", ours[4], theirs[4]), ("end", ours[5], theirs[5])):
    check(abs(a - b) < h, "2 pi: contact zone %s: first cell with force at"
          " s = %.4g m, Meier's %.4g m (limit one cell, %.4g m)"
          % (name, a, b, h))
rows = bc.contacts(case)
pen = -min(r["gap"] for r in rows)
check(0.05*R <= pen <= 0.2*R, "2 pi, penalty: largest penetration %.4g m ="
      " %.1f %% of R (limits 5-20 %%)" % (pen, 100*pen/R))
its = [int(i) for i in bc.newton(case)["iterations"]]
print("2 pi, penalty: Newton iterations per step mean %.2f, max %d"
      % (sum(its)/len(its), max(its)))

# 2 pi: augmented Lagrangian, straight and restarted
ALM = ("law augmentedLagrangian; penalty 1000; gapTolerance 5e-6;"
       " update nested; maxUpdates 300;")
alm = bc.prepare("lineContact/twistTwoBeams2pi", "twist2pi_alm",
                 [("system/fvSolution", "maxIterations", 500),
                  ("system/controlDict", "writeInterval", 10),
                  ("system/controlDict", "writePrecision", 17)])
law(alm, ALM)
bc.run(alm)
rows = bc.contacts(alm)
gmax = max(abs(r["gap"]) for r in rows)
check(gmax < 1e-5, "2 pi, augmented Lagrangian: largest |g| of an active"
      " contact %.3g m over %d rows (limit 1e-5 m)" % (gmax, len(rows)))
its = [int(i) for i in bc.newton(alm)["iterations"]]
print("2 pi, augmented Lagrangian: Newton iterations per step mean %.1f,"
      " max %d" % (sum(its)/len(its), max(its)))

restart = bc.prepare("lineContact/twistTwoBeams2pi", "twist2pi_restart",
                     [("system/fvSolution", "maxIterations", 500),
                      ("system/controlDict", "writeInterval", 10),
                      ("system/controlDict", "writePrecision", 17),
                      ("system/controlDict", "endTime", 0.5)])
law(restart, ALM)
bc.run(restart)
bc.set_entry(os.path.join(restart, "system/controlDict"), "endTime", 1)
bc.set_entry(os.path.join(restart, "system/controlDict"), "startFrom",
             "latestTime")
bc.run(restart, apps=("beamContactFoam",))
t = bc.times(alm)[-1]
a = bc.read_field(os.path.join(alm, t, "W"))["internalField"]
b = bc.read_field(os.path.join(restart, t, "W"))["internalField"]
dW = max(math.dist(p, q) for p, q in zip(a, b))
fa, fb = line_force(alm, t)[1], line_force(restart, t)[1]
dF = max(abs(x - y) for x, y in zip(fa, fb))/max(fa)
ua = bc.table(alm, "contactSummary.dat")["updates"]
ub = bc.table(restart, "contactSummary.dat", "0.5")["updates"]
check(dW < 1e-8 and dF < 1e-8 and list(ua[10:]) == list(ub),
      "2 pi, augmented Lagrangian restarted at t = 0.5: W at t = %s within"
      " %.2e m (limit 1e-8 m), line force within %.2e of its peak (limit"
      " 1e-8); multiplier updates per step after 0.5: straight %s,"
      " restarted %s" % (t, dW, dF, [int(x) for x in ua[10:]],
                          [int(x) for x in ub]))

# 2 pi, 64 CVs, augmented Lagrangian under adjustTimeStep (20 steps as the
# largest, as bench/lineContact runs it): Newton diverges in the 20-step
# step at t = 0.55, the step is cut back, and the steps grow back to 0.05
# (a step is easy by its first Newton convergence, before the iterations
# of the multiplier updates)
adj = bc.prepare("lineContact/twistTwoBeams2pi", "twist2pi_alm64",
                 [("constant/beamProperties", "_nCells", 64),
                  ("system/fvSolution", "maxIterations", 1000),
                  ("system/controlDict", "writeControl", "adjustableRunTime"),
                  ("system/controlDict", "writeInterval", 0.25)])
law(adj, ALM.replace("5e-6", "1e-6"))
with open(os.path.join(adj, "system", "controlDict"), "a") as f:
    f.write("\nadjustTimeStep  yes;\nmaxDeltaT       0.05;\n")
bc.run(adj)
steps = bc.newton(adj)
dts = [float(x) for x in steps["deltaT"]]
cut = dts.index(min(dts))
rows = bc.contacts(adj)
gmax = max(abs(r["gap"]) for r in rows)
check(abs(float(steps["time"][-1]) - 1) < 1e-9 and min(dts) < 0.05
      and max(dts[cut:]) == 0.05 and gmax < 1e-5,
      "2 pi, 64 CVs, augmented Lagrangian, adjustTimeStep: t = 1 in %d"
      " steps, smallest %g (at t = %s), largest after it %g (limit: grown"
      " back to maxDeltaT 0.05); largest |g| %.3g m (limit 1e-5 m)"
      % (len(dts), min(dts), steps["time"][cut], max(dts[cut:]), gmax))

# 8 pi, penalty, 100 CVs
case = bc.prepare("lineContact/twistTwoBeams8pi", "twist8pi")
bc.run(case)
summary = bc.table(case, "contactSummary.dat")
tEnd = summary["time"][-1]
pen = -summary["minGap"][-1]
check(abs(tEnd - 4) < 1e-9 and 0.25*R <= pen <= 0.45*R, "8 pi, penalty,"
      " 100 CVs: reached t = %g; largest penetration there %.4g m = %.1f %%"
      " of R (limits t = 4, 25-45 %%)" % (tEnd, pen, 100*pen/R))

case = bc.prepare("lineContact/twistTwoBeams8pi", "twist8pi_alm",
                  [("system/fvSolution", "maxIterations", 500)])
law(case, "law augmentedLagrangian; penalty 3e4; gapTolerance 5e-6;"
    " update nested; maxUpdates 50;")
bc.run(case)
summary = bc.table(case, "contactSummary.dat")
gmax = max(abs(r["gap"]) for r in bc.contacts(case))
its = [int(i) for i in bc.newton(case)["iterations"]]
check(abs(summary["time"][-1] - 4) < 1e-9 and gmax < 1e-5, "8 pi,"
      " augmented Lagrangian, 100 CVs: reached t = %g; largest |g| of an"
      " active contact %.3g m (limit 1e-5 m); Newton iterations per step"
      " mean %.1f, max %d" % (summary["time"][-1], gmax,
                              sum(its)/len(its), max(its)))

# 2 pi with the augmented Lagrangian and otherwise the shipped settings
# (maxIterations 25, the 20 fixed steps; and adjustTimeStep with maxDeltaT
# the shipped step): each Newton solve has its 25 iterations, the
# multiplier updates of a step are not counted against them (before, the
# fixed-step run stopped at t = 0.55, the adaptive one after 28 cut-backs
# at 1.5e-6)
for mode in ("fixed", "adjustTimeStep"):
    shipped = bc.prepare("lineContact/twistTwoBeams2pi",
                         "twist2pi_almShipped_" + mode)
    law(shipped, "law augmentedLagrangian; penalty 1000; gapTolerance 1e-6;")
    if mode == "adjustTimeStep":
        path = os.path.join(shipped, "system", "controlDict")
        text = open(path).read()
        assert "\ndeltaT" in text
        open(path, "w").write(text.replace(
            "\ndeltaT", "\nadjustTimeStep yes;\nmaxDeltaT 0.05;\ndeltaT", 1))
    bc.run(shipped)
    summary = bc.table(shipped, "contactSummary.dat")
    newton = bc.newton(shipped)
    gmax = max(abs(r["gap"]) for r in bc.contacts(shipped))
    check(abs(summary["time"][-1] - 1) < 1e-9 and gmax < 1e-5,
          "2 pi, augmented Lagrangian, shipped newton settings, %s: reached"
          " t = %g in %d steps (%d cut-backs), %d Newton iterations, largest"
          " |g| %.3g m (limit 1e-5 m)"
          % (mode, summary["time"][-1], len(newton["iterations"]),
             int(sum(newton["cutBacks"])), int(sum(newton["iterations"])),
             gmax))
check.done()
