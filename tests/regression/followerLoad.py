#!/usr/bin/env python3
"""Simo & Vu-Quoc follower-load cantilever (A4_simo_follower_load_reference_
digitized.csv): 1000 load steps to 134 kN as in the authors' case, on 80
cells (the 40-cell tip path differs from the 160-cell one by at most
0.26 m; the deviation from the reference is the reference's own: 1.36 m
for w_z at 160 cells, near 126 kN).
Both digitized curves (transverse w_z and axial shortening w_x against the
load) must be matched at every digitized point: its distance to our curve
in the plane of the figure (load in kN and displacement in m, axes of
similar range, so 1 kN counts as 1 m) must be below 1.5 m. The digitization
accuracy is about +-1 m; the distance to the curve rather than the
difference at equal load is used because the curves are steep near zero
load, where a small error along the load axis is a large one in w."""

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
check(max(its) <= 10, "Newton iterations per step: mean %.2f, max %d"
      % (sum(its)/len(its), max(its)))
check.done()
