#!/usr/bin/env python3
"""Cantilever under a dead tip load against the Mattiasson elastica
(A2_mattiasson_elastica_exact.csv): tip displacements within 0.5 % at
lambda = 1, 2, 5, 10 with 40 cells; and the order of convergence of the
tip displacement at lambda = 2 from 10/20/40/80 cells (>= 1.9, errors
against an 640-cell solution)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("tipLoad")
_, rows = bc.reference("A2_mattiasson_elastica_exact.csv")
ref = {r[0]: r for r in rows}

case = bc.prepare("beams/tipLoad", "tipLoad40")
bc.run(case)
e = bc.ends(case)
for lam in (1, 2, 5, 10):
    i = min(range(len(e["time"])), key=lambda j: abs(e["time"][j] - lam))
    u, w = -e["cantilever_end_Wx"][i], e["cantilever_end_Wy"][i]
    _, uRef, wRef, thRef = ref[lam]
    eu, ew = abs(u - uRef)/uRef, abs(w - wRef)/wRef
    check(eu < 5e-3 and ew < 5e-3,
          "lambda = %g: u/L = %.6f (ref %.6f, %.3f %%), w/L = %.6f (ref"
          " %.6f, %.3f %%), limit 0.5 %%"
          % (lam, u, uRef, 100*eu, w, wRef, 100*ew))


def tip(nCells):
    c = bc.prepare("beams/tipLoad", "tipLoadOrder%d" % nCells,
                   [("constant/beamProperties", "nCells", str(nCells)),
                    ("system/controlDict", "endTime", "2"),
                    ("system/controlDict", "writeInterval", "1000"),
                    ("system/fvSolution", "residualTolerance", "1e-4"),
                    ("system/fvSolution", "correctionTolerance", "1e-5")])
    bc.run(c)
    e = bc.ends(c)
    return e["cantilever_end_Wx"][-1], e["cantilever_end_Wy"][-1]


fine = tip(640)
errs = []
for n in (10, 20, 40, 80):
    t = tip(n)
    errs.append(math.hypot(t[0] - fine[0], t[1] - fine[1]))
orders = bc.orders(errs)
check(min(orders) >= 1.9, "lambda = 2: tip errors %s (10..80 cells vs 640),"
      " orders %s (>= 1.9)" % (["%.3e" % x for x in errs],
                               ["%.3f" % o for o in orders]))
check.done()
