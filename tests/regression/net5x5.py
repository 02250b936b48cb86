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
  and opposite on the two beams and reach the cells without loss).
- The same checks on the 10 x 10 net of makeNet (its smoother weave for
  n > 5: 2.5R, cosine path, leading ends turned with it, fixed beams
  prestretched; 51 CVs, 175 steps as the largest under adjustTimeStep, as
  bench/netScaling runs it): t = 1 with 100 active contacts, the weave's
  signs, no contact lost, largest penetration at t = 1 below 6 % of R
  (measured 5.67 %), equilibrium within 1e-6."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

R = 0.005
check = bc.Check("net5x5")
number = lambda name: int(name.replace("beam", ""))


def net10(name):
    """The 10 x 10 net of makeNet as bench/netScaling runs it: 175 steps
    (the motion per step of the 5 x 5 net) as the first and largest under
    adjustTimeStep, fields every 5 such steps."""
    case = os.path.join(bc.RUN, name)
    subprocess.check_call([sys.executable, os.path.join(
        bc.TOP, "tutorials", "pointContact", "net5x5", "makeNet"), case,
        "--n", "10", "--steps", "175"], stdout=subprocess.DEVNULL)
    path = os.path.join(case, "system", "controlDict")
    dt = 1.0/175
    text = open(path).read()
    text = re.sub(r"\nwriteControl\s+\w+;",
                  "\nwriteControl    adjustableRunTime;", text)
    text = re.sub(r"\nwriteInterval\s+[^;]+;",
                  "\nwriteInterval   %.12g;" % (5*dt), text)
    text += "\nadjustTimeStep  yes;\nmaxDeltaT       %.12g;\n" % dt
    open(path, "w").write(text)
    return case


def check_net(case, n):
    label = "%dx%d" % (n, n)
    rows = bc.contacts(case)
    summary = bc.table(case, "contactSummary.dat")
    last = summary["time"][-1]
    final = [r for r in rows if abs(r["time"] - last) < 1e-9]
    check(abs(last - 1) < 1e-9 and len(final) == n*n, "%s: reached t = %g"
          " with %d active contacts (t = 1, %d)"
          % (label, last, len(final), n*n))

    signs = {}
    for r in final:
        k, j = sorted((number(r["beamA"]), number(r["beamB"])))
        fz = r["fz"] if number(r["beamA"]) == k else -r["fz"]
        signs[(k, j)] = (1 if fz > 0 else -1)*(-1)**(j + k)
    check(len(signs) == n*n and len(set(signs.values())) == 1, "%s:"
          " weaving: the vertical force on fixed beam k from weaving beam j"
          " has the sign s(-1)^(j+k) at all %d crossings"
          % (label, len(signs)))

    first = {}
    present = {}
    for r in rows:
        key = tuple(sorted((r["beamA"], r["beamB"])))
        first.setdefault(key, r["time"])
        present.setdefault(r["time"], set()).add(key)
    lost = [(key, t) for key, t0 in first.items() for t in present
            if t > t0 and key not in present[t]]
    check(not lost, "%s: no contact lost once made: %d crossings, %d losses"
          % (label, len(first), len(lost)))
    print("%s: contacts appear at t = %s" % (label, ", ".join(
        "%g" % t for t in sorted(set(first.values())))))

    pen = -min(r["gap"] for r in final)
    check(pen < 0.06*R, "%s: largest penetration at t = 1: %.3g m = %.2f %%"
          " of R (limit 6 %%); largest force %.4g N"
          % (label, pen, 100*pen/R, max(r["force"] for r in final)))

    e = bc.ends(case)
    beams = sorted(set(h.split("_")[0] for h in e if h != "time"),
                   key=number)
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
    check(worst < 1e-6, "%s: equilibrium of the net: |sum of end forces| /"
          " largest end force at most %.2e over %d steps (limit 1e-6)"
          % (label, worst, len(e["time"])))

    its = [int(i) for i in bc.newton(case)["iterations"]]
    print("%s: %d steps, Newton iterations per step: mean %.2f, max %d"
          % (label, len(its), sum(its)/len(its), max(its)))


case = bc.prepare("pointContact/net5x5", "net5x5")
bc.run(case)
check_net(case, 5)

case = net10("net10x10")
bc.run(case)
check_net(case, 10)
check.done()
