#!/usr/bin/env python3
"""postProcessing/<startTime>/reactions.dat: the force R and moment M that
each support exerts on its beam (R = -n, M = -m at a start, +n, +m at an
end, n and m the end face's resultants of beamEnds.dat).

- Columns: a row per converged step, '# time' then <beam>_<end>_Rx ... Mz
  for the ends that hold something only (the free tip has none).
- cantilever: the tipLoad tutorial made stubby (radius 0.1 m, L = 1 m, no
  scaleA, EI still 1 N m^2) under the tip load P = (0, t, 0) N in 10
  steps to t = 1 (lambda = P L^2/EI = 1), residualTolerance 1e-11 N.
  (P along +y: the reaction is (0, -P, 0), the moment (0, 0, -P L).)
  At every step the clamp's reaction is R = -P (all components within
  1e-9 |P|) and M = -(r_tip - r_clamp) x P (within 1e-9 |P| L): the
  signs of the convention. At the first step (tip deflection 0.033 L)
  M_z = -P L to 1e-3 (measured 0.99933 P L: the lever arm is shortened by
  the deflection by 6.7e-4 L, which the exact check above includes).
  Why stubby: the balance of the beam is exact up to the sum of the
  residuals of the final state, whose round-off floor grows with EA
  (about 1e-14 EA); in the shipped slender tutorial (scaleA 100) the
  balance error is 8e-8 of its load at lambda = 0.1, no test of 1e-9.
  Here EA = 400 N: measured 4.7e-12 of |P|.
- clamped beam pushed by another (tutorials/pointContact/perpendicularBeams
  as shipped, 60 steps, beam2 pushed onto beam1): at every step the two
  end reactions of beam1 plus the contact force on beam1 (contacts.dat;
  (fx fy fz) is the force on beamA, beam1 in this case, which the test
  checks) sum to the sum of beam1's cell force residuals, so to within
  sqrt(27) |R| (Cauchy-Schwarz over its 27 cells, |R| the step's
  converged residual norm of newton.dat, about 2e-7 N: the last Newton
  iteration takes it far below its tolerance 1e-5 N; measured at most
  0.8 |R|, 1.4e-7 N); so do beam2's reactions minus it (the force on
  beam2 is the opposite one). At the last step (contact force 43885 N)
  that is within 1e-9 of the contact force (measured 3e-12). (A limit of
  1e-9 of the contact force at every step is below the round-off floor
  at the first steps: 3.4e-8 N at t = 0.1, f = 34 N, against |R| =
  2e-7 N; whether it held decided the last iteration's round-off.)"""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("reactions")


def vec(table, name, i):
    return [table[name + c][i] for c in "xyz"]


def cross(a, b):
    return [a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2],
            a[0]*b[1] - a[1]*b[0]]


def norm(a):
    return math.sqrt(sum(x*x for x in a))


# * * * * * * * * * * * * * * * * cantilever * * * * * * * * * * * * * * * //

case = bc.prepare("beams/tipLoad", "reactionsCantilever",
                  [("system/controlDict", "endTime", "1"),
                   ("constant/beamProperties", "radius", "0.1"),
                   ("constant/beamProperties", "E", "12732.395447351628"),
                   ("system/fvSolution", "residualTolerance", "1e-11"),
                   ("system/fvSolution", "correctionTolerance", "1e-10")])
bc.set_entry(os.path.join(case, "constant/beamProperties"), "scaleA", "1")
bc.run(case)
header, rows = bc.per_step(case, "reactions.dat")
names = ["cantilever_start_" + q + c for q in "RM" for c in "xyz"]
check(header == ["time"] + names and len(rows) == 10,
      "cantilever: reactions.dat has %d rows, columns %s (the clamp only)"
      % (len(rows), " ".join(header)))

r = bc.table(case, "reactions.dat")
e = bc.ends(case)
L = 1.0
worstR = worstM = 0
for i, t in enumerate(r["time"]):
    P = [0.0, t, 0.0]
    R = vec(r, "cantilever_start_R", i)
    M = vec(r, "cantilever_start_M", i)
    arm = [L + e["cantilever_end_Wx"][i], e["cantilever_end_Wy"][i],
           e["cantilever_end_Wz"][i]]
    PM = cross(arm, P)
    worstR = max(worstR, max(abs(a + b) for a, b in zip(R, P))/norm(P))
    worstM = max(worstM, max(abs(a + b) for a, b in zip(M, PM))/(norm(P)*L))
check(worstR < 1e-9,
      "cantilever: clamp reaction R = -P at every step: largest difference"
      " %.1e of |P| (limit 1e-9); at t = 1 R = (%.6g %.12g %.6g) N for P ="
      " (0 1 0) N" % ((worstR,) + tuple(vec(r, "cantilever_start_R", -1))))
check(worstM < 1e-9,
      "cantilever: clamp moment M = -(r_tip - r_clamp) x P at every step:"
      " largest difference %.1e of |P| L (limit 1e-9)" % worstM)
ratio = r["cantilever_start_Mz"][0]/(-r["time"][0]*L)
check(abs(ratio - 1) < 1e-3,
      "cantilever: at t = 0.1 (P = 0.1 N) M_z = %.9g N m = -P L x %.6f"
      " (limit 1e-3 from 1: the deflected lever arm)"
      % (r["cantilever_start_Mz"][0], ratio))

# * * * * * * * * * * * * * * * perpendicular beams * * * * * * * * * * * * //

case = bc.prepare("pointContact/perpendicularBeams", "reactionsContact")
bc.run(case)
r = bc.table(case, "reactions.dat")
contacts = bc.contacts(case)
check(len(r["time"]) == 60 and len(contacts) == 60
      and all(c["beamA"] == "beam1" for c in contacts),
      "perpendicular beams: %d steps, %d contact rows, beamA %s"
      % (len(r["time"]), len(contacts),
         sorted(set(c["beamA"] for c in contacts))))
newton = bc.table(case, "newton.dat")
residual = dict(zip(newton["time"], newton["residual"]))
nCells = 27
worst = [0.0, 0.0]
last = [0.0, 0.0]
for i, t in enumerate(r["time"]):
    f = [0.0, 0.0, 0.0]
    for c in contacts:
        if abs(c["time"] - t) < 1e-12:
            sign = 1 if c["beamA"] == "beam1" else -1
            f = [a + sign*c["f" + x] for a, x in zip(f, "xyz")]
    R = [v for s, v in residual.items() if abs(s - t) < 1e-12][0]
    for k, (beam, sign) in enumerate((("beam1", 1), ("beam2", -1))):
        total = [a + b + sign*c for a, b, c in
                 zip(vec(r, beam + "_start_R", i), vec(r, beam + "_end_R", i),
                     f)]
        worst[k] = max(worst[k], norm(total)/(math.sqrt(nCells)*R))
        last[k] = norm(total)/norm(f)
check(max(worst) <= 1,
      "perpendicular beams: beam1's end reactions + contact force on beam1"
      " = 0 at every step within %.2f of sqrt(%d) |R| of the step, beam2's"
      " minus it within %.2f (limit 1: the sum of the cells' residuals)"
      % (worst[0], nCells, worst[1]))
check(max(last) < 1e-9,
      "perpendicular beams at t = 6 (contact force %.6g N): the sums within"
      " %.1e and %.1e of the contact force (limit 1e-9)"
      % (norm(f), last[0], last[1]))
check.done()
