#!/usr/bin/env python3
"""Simo & Vu-Quoc follower-load cantilever (A4_simo_follower_load_reference_
digitized.csv): 1000 load steps to 134 kN as in the authors' case.

On 80 cells, both digitized curves (transverse w_z and axial shortening w_x
against the load) must be matched at every digitized point: its distance to
our curve in the plane of the figure (load in kN and displacement in m, axes
of similar range, so 1 kN counts as 1 m) must be below 1.5 m. The
digitization accuracy is about +-1 m; the distance to the curve rather than
the difference at equal load is used because the curves are steep near zero
load, where a small error along the load axis is a large one in w. (Our
converged 160-cell solution is itself 1.36 m from the w_z points near
126 kN, and the deviations change sign along the path: they are the
reference's.)

The tutorial as shipped (40 cells, its own Newton tolerances) is run too.
Its discretisation error, estimated at every step by Richardson
extrapolation from the 40- and 80-cell tip positions (second order:
4/3 of their distance), must be below the reference's accuracy of 1 m, and
every step must converge in at most 5 Newton iterations. (Measured once
with 160 cells as well: the 40-80 and 80-160 distances are 0.379 m and
0.095 m, ratio 4.0, so the second-order estimate applies.)"""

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

_, rows = bc.reference("A4_simo_follower_load_reference_digitized.csv")
for col, ours, label in ((0, wz, "w_z"), (2, wx, "w_x")):
    worst, at, n = 0.0, None, 0
    for r in rows:
        P, w = r[col], r[col + 1]
        if P is None:
            continue
        d = bc.curve_distance((P, w), [(0.0, 0.0)] + list(zip(load, ours)))
        n += 1
        if d > worst:
            worst, at = d, P
    check(worst < 1.5, "%s: max deviation %.2f m at %.1f kN over %d"
          " digitized points (limit 1.5 m)" % (label, worst, at, n))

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
check(max(its) <= 5, "40 cells (shipped case): Newton iterations per step:"
      " mean %.2f, max %d (limit 5)" % (sum(its)/len(its), max(its)))
check.done()
