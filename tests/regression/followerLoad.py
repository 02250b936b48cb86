#!/usr/bin/env python3
"""Simo & Vu-Quoc follower-load cantilever (A4_simo_follower_load_reference_
digitized.csv): 1000 load steps to 134 kN as in the authors' case.

On 80 cells, both curves (transverse w_z and axial shortening w_x against
the load) are compared with two independent digitizations of the same
figure (A4, and A4b named in A4's header as cross-check). For each
digitized point the distance to our curve is taken in the plane of the
figure (load in kN and displacement in m, axes of similar range, so 1 kN
counts as 1 m); the distance to the curve rather than the difference at
equal load is used because the curves are steep near zero load, where a
small error along the load axis is a large one in w.

The digitizations are accurate to about +-1 m, so the rms distance over
all points of a curve must be below 1 m (a uniform +-1 m error alone gives
0.58 m). The largest single distance must be below 1.5 m: it is not below
1 m everywhere. For w_x between 100 and 112 kN both digitizations agree
within 0.4 m but lie 1.3-1.4 m from our curve; our 160-cell solution is
within 0.1 m of the 80-cell one there, so that gap lies in the published
solution itself, not in the digitization and not in our discretisation.

The tutorial as shipped (40 cells, its own Newton tolerances) is run too.
Its discretisation error, estimated at every step by Richardson
extrapolation from the 40- and 80-cell tip positions (second order:
4/3 of their distance), must be below the reference's accuracy of 1 m, and
every step must converge in at most 6 Newton iterations (3-6 as for the
roll-up: quadratic convergence from the previous step). (Measured once
with 160 cells as well: the 40-80 and 80-160 distances are 0.379 m and
0.095 m, ratio 4.0, so the second-order estimate applies.)"""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("followerLoad")
case = bc.prepare("beams/followerLoad", "followerLoad",
                  [("constant/beamProperties", "nCells", "80"),
                   ("system/controlDict", "writeInterval", "100000"),
                   ("system/fvSolution", "residualTolerance", "1e-1"),
                   ("system/fvSolution", "correctionTolerance", "1e-6")])
bc.run(case)
e = bc.ends(case)
load = [134*t for t in e["time"]]
wz = e["cantilever_end_Wz"]
wx = [-x for x in e["cantilever_end_Wx"]]

ourCurves = {0: [(0.0, 0.0)] + list(zip(load, wz)),
             2: [(0.0, 0.0)] + list(zip(load, wx))}
for ref in ("A4_simo_follower_load_reference_digitized.csv",
            "A4b_simo_follower_load_second_digitization.csv"):
    _, rows = bc.reference(ref)
    for col, label in ((0, "w_z"), (2, "w_x")):
        d = [(bc.curve_distance((r[col], r[col + 1]), ourCurves[col]), r[col])
             for r in rows if r[col] is not None]
        rms = math.sqrt(sum(x*x for x, _ in d)/len(d))
        worst, at = max(d)
        check(rms < 1.0 and worst < 1.5,
              "%s, %s: distance of the %d digitized points to our curve:"
              " rms %.2f m (limit 1 m), max %.2f m at %.1f kN (limit 1.5 m),"
              " %d points beyond 1 m" % (ref[:3].rstrip("_"), label, len(d),
                                         rms, worst, at,
                                         sum(x > 1 for x, _ in d)))

its = bc.newton(case)["iterations"]
check(max(its) <= 10, "80 cells: Newton iterations per step: mean %.2f,"
      " max %d (limit 10)" % (sum(its)/len(its), max(its)))

# The tutorial as shipped: 40 cells, its own tolerances
shipped = bc.prepare("beams/followerLoad", "followerLoad40",
                     [("system/controlDict", "writeInterval", "100000")])
bc.run(shipped)
e40 = bc.ends(shipped)
gap = max(((a - b)**2 + (c - d)**2)**0.5 for a, b, c, d in
          zip(e40["cantilever_end_Wx"], e["cantilever_end_Wx"],
              e40["cantilever_end_Wz"], e["cantilever_end_Wz"]))
check(len(e40["time"]) == len(e["time"]) and 4*gap/3 < 1.0,
      "40 cells (shipped case): discretisation error of the tip path %.3f m"
      " (4/3 of its largest distance to the 80-cell path; limit 1 m)"
      % (4*gap/3))
its = bc.newton(shipped)["iterations"]
check(max(its) <= 6, "40 cells (shipped case): Newton iterations per step:"
      " mean %.2f, max %d (limit 6, as for the roll-up)"
      % (sum(its)/len(its), max(its)))
check.done()
