#!/usr/bin/env python3
"""A semicircular arch pressed onto a straight beam and slid along it,
line contact (paper Sect. 6.2.2 after Magliulo et al.; our reconstruction,
tutorials/lineContact/arcOnBeam): the arch's ends go down 0.1 m during
t = 0..1, then 0.1 m along x during t = 1..2, 400 steps; quadratic penalty
4e10 N/m^2, g-bar = 0.01 R, single pass with the arch as slave. Meshes
30 + 31, 60 + 63, 120 + 125 CVs (straight beam + arch). Sums of the
straight beam's end reactions, V = n_end - n_start (beamEnds.dat):

- pressing (t <= 1): |sum V_x| <= 1e-6 |sum V_y| at every step (the set-up
  and both meshes are symmetric about x = 0);
- sliding (1 < t <= 2): sum V_y changes by less than 2 % of its value at
  t = 1 (frictionless: the arch only slides);
- the step-to-step oscillation of sum V_x while sliding (the largest
  second difference over the steps) shrinks with each refinement when the
  straight beam is the slave (pairs ((beam1 beam2))): its cell centres
  then pass under the arch one after the other, the oscillation the
  paper's Fig. 24b shows. (With the shipped arch as slave sum V_x is
  smooth on every mesh: its second differences, 0.2-2 N against 2000 N,
  are printed, not asserted.)
(Magliulo's curves are not available here; the paper's statements are
what is checked.)"""

import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("arcOnBeam")
meshes = ((30, 31), (60, 63), (120, 125))
osc = {"beam2": [], "beam1": []}
for (n1, n2), slave in [(m, s) for s in ("beam2", "beam1") for m in meshes]:
    case = bc.prepare("lineContact/arcOnBeam",
                      "arcOnBeam_%d_%s" % (n1, slave), [
        ("constant/beamProperties", "_nCells1", n1),
        ("constant/beamProperties", "_nCells2", n2)])
    if slave == "beam1":
        bc.set_entry(os.path.join(case, "constant/beamProperties"), "pairs",
                     "((beam1 beam2))")
    bc.run(case)
    e = bc.ends(case)
    t = e["time"]
    V = {c: [b - a for a, b in zip(e["beam1_start_n" + c],
                                   e["beam1_end_n" + c])] for c in "xy"}
    press = [i for i in range(len(t)) if t[i] <= 1 + 1e-9]
    slide = [i for i in range(len(t)) if t[i] > 1 + 1e-9]
    ratio = max(abs(V["x"][i])/abs(V["y"][i]) for i in press
                if abs(V["y"][i]) > 0)
    if slave == "beam1":
        vx = [V["x"][i] for i in [press[-1]] + slide]
        osc[slave].append(max(abs(vx[k + 1] - 2*vx[k] + vx[k - 1])
                              for k in range(1, len(vx) - 1)))
        continue
    check(ratio <= 1e-6, "%d + %d CVs, pressing: |sum V_x|/|sum V_y| at most"
          " %.2e (limit 1e-6)" % (n1, n2, ratio))
    i1 = press[-1]
    vy = [V["y"][i] for i in slide]
    change = (max(vy) - min(vy + [V["y"][i1]]))/abs(V["y"][i1])
    check(change < 0.02, "%d + %d CVs, sliding: sum V_y %.6g N at t = 1, from"
          " %.6g to %.6g N while sliding, change %.2f %% (limit 2 %%)"
          % (n1, n2, V["y"][i1], min(vy), max(vy), 100*change))
    vx = [V["x"][i] for i in [i1] + slide]
    osc[slave].append(max(abs(vx[k + 1] - 2*vx[k] + vx[k - 1])
                          for k in range(1, len(vx) - 1)))
    print("%d + %d CVs: sum V_x at t = 2: %.6g N; largest second difference"
          " while sliding %.4g N" % (n1, n2, vx[-1], osc[slave][-1]))
o = osc["beam1"]
check(o[0] > o[1] > o[2], "straight beam as slave: the oscillation of sum"
      " V_x while sliding shrinks with refinement: %s N"
      % ", ".join("%.4g" % x for x in o))
check.done()
