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
- Equilibrium of the pair: the forces and moments on the four end faces
  (the clamps' reactions and beam2's dead load) sum to zero at every step,
  within 1e-6 of the largest end force (moments: of it times the beam
  length L). The contact forces on the two beams are equal, opposite and
  along D = r_A - r_B, so they carry no net moment only if the node
  couples T_i t_i x F are there: without them (measured by zeroing them in
  pointContact::forces) the moment sum reaches 9.8e-3 N m, with end forces
  of at most 8 N on beams of 0.5 m (2.4e-3 of 8 N x 0.5 m).
- Newton: at most 8 iterations per step (printed; the paper reports that
  they grow with sliding)."""

import math
import os
import re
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


# Global equilibrium: sum over the end faces of n and of x x n + m (the
# force and moment of the start face with its sign, those of the end face
# with the opposite one, as beamEnds.dat gives the stress resultants)
def straight_line(case, beam):
    text = open(os.path.join(case, "constant", "beamProperties")).read()
    block = text[text.index("    " + beam + "\n"):]
    get = lambda key: re.search(key + r"\s+([^;]+);", block).group(1)
    start = [float(x) for x in get("start").strip("()").split()]
    d = [float(x) for x in get("direction").strip("()").split()]
    L = float(get("length"))
    norm = math.sqrt(sum(x*x for x in d))
    return start, [a + L*x/norm for a, x in zip(start, d)], L


def cross(a, b):
    return [a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2],
            a[0]*b[1] - a[1]*b[0]]


X0, L = {}, 0
for beam in ("beam1", "beam2"):
    X0[beam + "_start"], X0[beam + "_end"], Lb = straight_line(case, beam)
    L = max(L, Lb)
worstF = worstM = 0
for i in range(len(times)):
    F, M, nMax = [0, 0, 0], [0, 0, 0], 0
    for end, x0 in X0.items():
        sign = 1 if end.endswith("_start") else -1
        x = [a + e[end + "_W" + c][i] for a, c in zip(x0, "xyz")]
        n = [e[end + "_n" + c][i] for c in "xyz"]
        m = [e[end + "_m" + c][i] for c in "xyz"]
        xn = cross(x, n)
        F = [a + sign*b for a, b in zip(F, n)]
        M = [a + sign*(b + c) for a, b, c in zip(M, xn, m)]
        nMax = max(nMax, math.sqrt(sum(v*v for v in n)))
    if nMax > 0:
        worstF = max(worstF, max(abs(v) for v in F)/nMax)
        worstM = max(worstM, max(abs(v) for v in M)/(nMax*L))
check(worstF < 1e-6 and worstM < 1e-6, "equilibrium of the two beams at"
      " every step: forces within %.2e of the largest end force, moments"
      " within %.2e of it times L (limits 1e-6)" % (worstF, worstM))

its = [int(i) for i in bc.newton(case)["iterations"]]
check(max(its) <= 8, "Newton iterations per step: min %d, max %d, mean %.2f"
      " (at most 8)" % (min(its), max(its), sum(its)/len(its)))
check.done()
