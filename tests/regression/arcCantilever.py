#!/usr/bin/env python3
"""45-degree bend (Simo & Vu-Quoc 1986, Ex. 7.5; Bathe & Bolourchi 1979):
curved reference centreline, tip at (70.711, 29.289, 0) m before loading,
J = I2 + I3 = 1/6 m^4 as in the published solutions (GJ = EI = 8.333e5).
Order of convergence of the tip displacement at the full load from
10/20/40/80 cells against a 640-cell solution (>= 1.9); and the tip
position at P = 300, 450 and 600 N within 0.3 m of Simo & Vu-Quoc's Table
(8 elements): (58.84, 22.33, 40.08), (52.32, 18.62, 48.39), (47.23, 15.79,
53.37) m. Our converged solution lies 0.15-0.18 m from those values (40
cells: 0.149, 0.174, 0.164 m; 160 cells: 0.153, 0.178, 0.168 m), the error
of their 8-element solution; 0.3 m is that with a margin."""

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
# Tip positions: the unloaded tip plus the displacement at P = 600 t
x0 = (100*math.cos(math.radians(-45)), 100 + 100*math.sin(math.radians(-45)),
      0.0)
literature = {0.5: (58.84, 22.33, 40.08), 0.75: (52.32, 18.62, 48.39),
              1.0: (47.23, 15.79, 53.37)}
c40 = bc.prepare("beams/arcCantilever", "arcLiterature",
                 [("system/controlDict", "writeInterval", "1000")])
bc.run(c40)
e = bc.ends(c40)
for t, ref in literature.items():
    i = min(range(len(e["time"])), key=lambda j: abs(e["time"][j] - t))
    tip = [x0[k] + e["cantilever_end_W" + "xyz"[k]][i] for k in range(3)]
    d = math.dist(tip, ref)
    check(abs(e["time"][i] - t) < 1e-9 and d < 0.3,
          "40 cells, P = %.0f N: tip (%.2f, %.2f, %.2f) m, %.3f m from Simo &"
          " Vu-Quoc's (%.2f, %.2f, %.2f) m (limit 0.3 m)"
          % (600*t, *tip, d, *ref))
check.done()
