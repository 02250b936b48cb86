#!/usr/bin/env python3
"""Two perpendicular cantilevers in large sliding contact (paper Sect.
6.1.2, tutorials/pointContact/slidingCantilevers): beam2's free end pushed
down by a dead force growing to 8 N, beam1's end free, linear penalty
1e5 N/m, 20 CVs each, 100 steps.

- The contact point slides: its position along each beam (cell + (xi +
  1)/2, in cells) moves monotonically across at least 2 cells on each beam
  from t = 0.05 on. (In the first three steps the point on beam2 first
  drifts 0.004 cells towards beam2's tip, while both beams only start to
  tilt, before it slides 3.5 cells back; the drift is printed.)
- Equilibrium of beam1, loaded only by the contact: the reaction at its
  clamp equals the contact force, |n_start| = |f| within 1e-6 relative at
  every step (forces and moments transfer exactly from the contact point
  to the cells, also where the point lies between cells).
- Newton: at most 8 iterations per step (printed; the paper reports that
  they grow with sliding)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("slidingCantilevers")
case = bc.prepare("pointContact/slidingCantilevers", "slidingCantilevers")
bc.run(case)
rows = bc.contacts(case)
e = bc.ends(case)

check(len(rows) == 100 and len(set(r["time"] for r in rows)) == 100,
      "one active contact in each of the 100 steps: %d rows" % len(rows))
for side in ("A", "B"):
    pos = [r["cell" + side] + 0.5*(r["xi" + side] + 1) for r in rows]
    print("beam%s: contact point at t = 0.01 ... 0.05: %s cells"
          % ("1" if side == "A" else "2",
             ", ".join("%.4f" % p for p in pos[:5])))
    pos = [p for p, r in zip(pos, rows) if r["time"] > 0.05 - 1e-9]
    steps = [b - a for a, b in zip(pos, pos[1:])]
    monotone = all(d >= -1e-12 for d in steps) or all(d <= 1e-12 for d in steps)
    span = abs(pos[-1] - pos[0])
    check(monotone and span >= 2, "beam%s: contact point moves monotonically"
          " from t = 0.05 on, from %.3f to %.3f cells (%.2f cells, at least"
          " 2)"
          % ("1" if side == "A" else "2", pos[0], pos[-1], span))

times = e["time"]
worst = 0
for r in rows:
    i = min(range(len(times)), key=lambda j: abs(times[j] - r["time"]))
    n = math.sqrt(sum(e["beam1_start_n" + c][i]**2 for c in "xyz"))
    f = math.sqrt(r["fx"]**2 + r["fy"]**2 + r["fz"]**2)
    worst = max(worst, abs(n - f)/f)
check(worst < 1e-6, "beam1's clamp reaction = contact force at every step:"
      " largest relative difference %.2e (limit 1e-6); at t = 1 %.6g N"
      % (worst, rows[-1]["force"]))

its = [int(i) for i in bc.newton(case)["iterations"]]
check(max(its) <= 8, "Newton iterations per step: min %d, max %d, mean %.2f"
      " (at most 8)" % (min(its), max(its), sum(its)/len(its)))
check.done()
