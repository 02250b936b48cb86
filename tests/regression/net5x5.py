#!/usr/bin/env python3
"""Building a 5 x 5 net (paper Sect. 6.1.3, our reconstruction in
tutorials/pointContact/net5x5): five weaving beams pulled 1 m through five
clamped beams, their leading ends moved alternately up and down by 4R;
51 CVs per beam, 100 steps, linear penalty 5e7 N/m.

- The run reaches t = 1 (no pass-through, no failed step) with 25 active
  contacts.
- Each weaving beam lies alternately over and under the fixed beams, and
  neighbouring weaving beams in opposite phase: the sign of the vertical
  contact force on fixed beam k from weaving beam j is s (-1)^(j+k) for all
  25 crossings.
- No contact is lost once made: every crossing active at some step is
  active at every later step.
- Largest penetration at t = 1 below 6 % of R (our reconstruction weaves
  harder than the paper's 2 %; a prototype found 4.7 %).
- Equilibrium of the whole net, loaded only through its supports: the sum
  of all end-face forces (end minus start of every beam) vanishes within
  1e-6 of the largest of them at every step (the contact forces are equal
  and opposite on the two beams and reach the cells without loss)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

R = 0.005
check = bc.Check("net5x5")
case = bc.prepare("pointContact/net5x5", "net5x5")
bc.run(case)
rows = bc.contacts(case)
summary = bc.table(case, "contactSummary.dat")
last = summary["time"][-1]
final = [r for r in rows if abs(r["time"] - last) < 1e-9]
check(abs(last - 1) < 1e-9 and len(final) == 25, "reached t = %g with %d"
      " active contacts (t = 1, 25)" % (last, len(final)))

number = lambda name: int(name.replace("beam", ""))
signs = {}
for r in final:
    k, j = sorted((number(r["beamA"]), number(r["beamB"])))
    fz = r["fz"] if number(r["beamA"]) == k else -r["fz"]
    signs[(k, j)] = (1 if fz > 0 else -1)*(-1)**(j + k)
check(len(signs) == 25 and len(set(signs.values())) == 1, "weaving: the"
      " vertical force on fixed beam k from weaving beam j has the sign"
      " s(-1)^(j+k) at all %d crossings" % len(signs))

first = {}
present = {}
for r in rows:
    key = tuple(sorted((r["beamA"], r["beamB"])))
    first.setdefault(key, r["time"])
    present.setdefault(r["time"], set()).add(key)
lost = [(key, t) for key, t0 in first.items() for t in present
        if t > t0 and key not in present[t]]
check(not lost, "no contact lost once made: %d crossings, %d losses"
      % (len(first), len(lost)))
print("contacts appear at t = %s" % ", ".join(
    "%g" % t for t in sorted(set(first.values()))))

pen = -min(r["gap"] for r in final)
check(pen < 0.06*R, "largest penetration at t = 1: %.3g m = %.2f %% of R"
      " (limit 6 %%); largest force %.4g N" % (pen, 100*pen/R,
                                             max(r["force"] for r in final)))

e = bc.ends(case)
beams = sorted(set(h.split("_")[0] for h in e if h != "time"), key=number)
worst = 0
for i in range(len(e["time"])):
    total = [0.0, 0.0, 0.0]
    largest = 0
    for b in beams:
        for end, sign in (("end", 1), ("start", -1)):
            v = [e["%s_%s_n%s" % (b, end, c)][i] for c in "xyz"]
            total = [t + sign*x for t, x in zip(total, v)]
            largest = max(largest, math.sqrt(sum(x*x for x in v)))
    worst = max(worst, math.sqrt(sum(t*t for t in total))/largest)
check(worst < 1e-6, "equilibrium of the net: |sum of end forces| / largest"
      " end force at most %.2e over %d steps (limit 1e-6)"
      % (worst, len(e["time"])))

its = [int(i) for i in bc.newton(case)["iterations"]]
print("Newton iterations per step: mean %.2f, max %d"
      % (sum(its)/len(its), max(its)))
check.done()
