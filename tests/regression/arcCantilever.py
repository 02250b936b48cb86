#!/usr/bin/env python3
"""45-degree bend (curved reference centreline, tip at (70.711, 29.289, 0)
m before loading): order of convergence of the tip displacement at the
full load from 10/20/40/80 cells against a 640-cell solution (>= 1.9); and
the tip near the literature values at P = 600 N: Bathe & Bolourchi (1979)
give the tip at (47.2, 15.9, 53.4) m, i.e. the displacement
(-23.5, -13.4, 53.4) m used here; Simo & Vu-Quoc (1986) give
(47.23, 15.79, 53.37) m. Both come from 8-element solutions, so the limit
is 1 m rather than our own discretisation error."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("arcCantilever")


def tip(nCells):
    c = bc.prepare("beams/arcCantilever", "arcOrder%d" % nCells,
                   [("constant/beamProperties", "nCells", str(nCells)),
                    ("system/controlDict", "writeInterval", "1000"),
                    ("system/fvSolution", "residualTolerance", "1e-3"),
                    ("system/fvSolution", "correctionTolerance", "1e-6")])
    bc.run(c)
    e = bc.ends(c)
    return [e["cantilever_end_W" + x][-1] for x in "xyz"]


fine = tip(640)
tips = {n: tip(n) for n in (10, 20, 40, 80)}
errs = [math.dist(tips[n], fine) for n in (10, 20, 40, 80)]
orders = bc.orders(errs)
check(min(orders) >= 1.9, "tip errors %s (10..80 cells vs 640), orders %s"
      " (>= 1.9)" % (["%.3e" % x for x in errs], ["%.3f" % o for o in orders]))
lit = (-23.5, -13.4, 53.4)
d = math.dist(tips[40], lit)
check(d < 1.0, "40 cells: tip displacement (%.2f, %.2f, %.2f) m, distance"
      " %.2f m to the literature value (limit 1 m)" % (*tips[40], d))
check.done()
