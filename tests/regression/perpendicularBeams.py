#!/usr/bin/env python3
"""Two perpendicular beams in point contact (paper Sect. 6.1.1,
tutorials/pointContact/perpendicularBeams): beam2 pushed down onto beam1
by w_y = -0.12 m in 60 steps, linear penalty 1e8 N/m.

- Quadratic convergence with contact active: at most 6 Newton iterations
  per step at 27 CVs (the paper: 4-6; the authors' code 8-18 because its
  tangent leaves out the variation of the closest points), and in every
  step the digit ratio log(e_k)/log(e_(k-1)), e_k = |R_k|/|R_1|, >= 1.8 at
  the last iteration k whose |R| is still 100 times above the step's
  final |R| (the last one is at the round-off floor, about 1e-7 N here,
  which caps its ratio).
- search everyIteration gives the force of everyStep within 1e-9.
- Linear check (reference B1_zavarise_perpendicular_beams_linear_analytic):
  w_y = -0.01 m; the initial slope extrapolated to t = 6 gives
  n_c = 24 E I Delta / l^3 = 168.00 N within 1 % (the paper: +0.42 %); the
  discretisation error at 27 CVs is a few tenths of a percent.
- Mesh study: the final contact force from 13, 39, 117 CVs against 351
  CVs converges with observed order >= 1.8 (the scheme is second order).
- The fewest cells a beam in contact may have (13, contactKind::minCells,
  the rule: the contact force within 5 % of the converged one) give the
  final force within 5 % of 351 CVs' (measured +4.8 %; 11 CVs give +6.7 %,
  9 CVs +10.7 %, 5 CVs +76 %).
- A contact point exactly on a cell face (28 CVs: the crossing at the
  midpoint is a face) is counted once: one contact row per step, and its
  force at t = 6 within 1 % of both odd neighbours (27 and 29 CVs), whose
  points lie at cell centres. (The three differ by the O(h^2) error,
  about 0.1 %.)"""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("perpendicularBeams")
TUTORIAL = "pointContact/perpendicularBeams"


def run(name, cells=27, entries=(), w_table=None):
    """The tutorial with nCells and the round-off-scaled residual
    tolerance (1e-5 N at 27 cells, growing like N^1.5: see its
    fvSolution)."""
    case = bc.prepare(TUTORIAL, name, entries)
    bc.set_entry(os.path.join(case, "constant/beamProperties"), "_nCells",
                 cells)
    bc.set_entry(os.path.join(case, "system/fvSolution"),
                 "residualTolerance", "%g" % (1e-5*(cells/27.0)**1.5))
    if w_table:
        path = os.path.join(case, "0", "W")
        text = open(path).read().replace(
            "table ((0 (0 0 0)) (6 (0 -0.12 0)))", w_table)
        open(path, "w").write(text)
    bc.run(case)
    return case


def final_force(case):
    rows = bc.contacts(case)
    last = max(r["time"] for r in rows)
    return [r["force"] for r in rows if r["time"] == last]


# Base case: iterations and quadratic convergence
case = run("perpendicularBeams")
its = [int(i) for i in bc.newton(case)["iterations"]]
check(max(its) <= 6, "Newton iterations per step at 27 CVs: min %d, max %d,"
      " mean %.2f (at most 6)" % (min(its), max(its), sum(its)/len(its)))
steps = [[R for R, _, _ in s] for s in
         bc.newton_steps(os.path.join(case, "log.beamContactFoam"))]


def digit_ratio(r):
    k = max(i for i in range(1, len(r)) if r[i] > 100*r[-1])
    return math.log(r[k]/r[0])/math.log(r[k - 1]/r[0])


ratios = [digit_ratio(r) for r in steps]
check(min(ratios) >= 1.8, "quadratic convergence with contact active: digit"
      " ratio of the last iteration above the round-off floor min %.2f,"
      " mean %.2f over %d steps"
      " (>= 1.8)" % (min(ratios), sum(ratios)/len(ratios), len(ratios)))
rows = bc.contacts(case)
n60 = len(set(r["time"] for r in rows))
check(n60 == 60 and len(rows) == 60, "one active contact in each of the 60"
      " steps: %d rows in %d steps" % (len(rows), n60))
F27 = final_force(case)[0]
print("contact force at t = 6, 27 CVs: %.6g N" % F27)

# search everyIteration: the same solution
case = run("perpendicularBeams_everyIteration")
path = os.path.join(case, "constant", "beamProperties")
text = open(path).read().replace("search          everyStep;",
                                 "search          everyIteration;")
open(path, "w").write(text)
bc.run(case, apps=("beamContactFoam",))
Fe = final_force(case)[0]
check(abs(Fe - F27) < 1e-9*F27, "search everyIteration: force at t = 6"
      " %.10g N, everyStep %.10g N (relative difference %.1e, limit 1e-9)"
      % (Fe, F27, abs(Fe - F27)/F27))

# Linear check
E, I, l, delta = 210e9, 8.333333333333333e-10, 0.5, 0.005
analytic = 24*E*I*delta/l**3
case = run("perpendicularBeams_linear",
           w_table="table ((0 (0 0 0)) (6 (0 -0.01 0)))")
rows = bc.contacts(case)
first = min(rows, key=lambda r: r["time"])
slope = first["force"]/first["time"]*6
err = (slope - analytic)/analytic
check(abs(err) < 0.01, "linear check: initial slope extrapolated to t = 6:"
      " %.4f N against 24 E I Delta/l^3 = %.2f N: %+.3f %% (limit 1 %%)"
      % (slope, analytic, 100*err))

# Mesh study against 351 CVs, from the fewest cells a beam in contact may
# have (13, contactKind::minCells)
forces = {}
for n in (13, 39, 117, 351):
    forces[n] = final_force(run("perpendicularBeams_%d" % n, n))[0]
errs = [abs(forces[n] - forces[351]) for n in (13, 39, 117)]
orders = [math.log(errs[i]/errs[i + 1])/math.log(3) for i in range(2)]
check(min(orders) >= 1.8, "mesh study, final contact force against 351 CVs"
      " (%.6g N): 13/39/117 CVs %.6g, %.6g, %.6g N, observed orders %.2f,"
      " %.2f (>= 1.8)" % (forces[351], forces[13], forces[39], forces[117],
                          orders[0], orders[1]))
dev13 = forces[13]/forces[351] - 1
check(abs(dev13) < 0.05, "fewest cells allowed in contact (13 CVs): final"
      " contact force %.6g N, %+.2f %% of 351 CVs' (limit 5 %%, the rule of"
      " contactKind::minCells)" % (forces[13], 100*dev13))

# Contact point on a cell face: 28 CVs against 27 and 29
case28 = run("perpendicularBeams_28", 28)
rows28 = bc.contacts(case28)
times28 = set(r["time"] for r in rows28)
check(len(rows28) == 60 and len(times28) == 60, "28 CVs (contact point on"
      " a cell face): one contact row per step, %d rows in %d steps"
      % (len(rows28), len(times28)))
xi = max(abs(abs(r["xiA"]) - 1) for r in rows28)
print("28 CVs: |xi| of the contact points within %.2e of 1 (on a face)" % xi)
F28 = final_force(case28)
F29 = final_force(run("perpendicularBeams_29", 29))[0]
dev = max(abs(F28[0] - F27)/F27, abs(F28[0] - F29)/F29)
check(len(F28) == 1 and dev < 0.01, "28 CVs: force at t = 6 %.6g N against"
      " 27 CVs %.6g N and 29 CVs %.6g N: largest difference %.3f %% (limit"
      " 1 %%)" % (F28[0], F27, F29, 100*dev))

check.done()
