#!/usr/bin/env python3
"""Roll-up into a full circle (reference A1_rollup_exact_circle.csv):
cantilever L = 10 m, EI = 100 N m^2, end moment M = 2 pi EI/L, 20 cells,
40 load steps. The end must come back to the clamp within 1e-4 L (the
end-face treatment of method.md section 2 closes the full circle to the
Newton tolerance) and every step must converge in 3-6 Newton iterations
with quadratic convergence. At intermediate loads the discrete arc differs
from the exact one by O(h^2) (the chord between cell centres has the
reference length), so there the order of the tip error is checked."""

import math
import sys
import os
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

L = 10.0
check = bc.Check("rollUp")
case = bc.prepare("beams/rollUp", "rollUp")
bc.run(case)
e = bc.ends(case)
n = bc.newton(case)

# Closure: tip position = clamp (0 0 0) at t = 1; tip = L e_x + W_end
gap = math.sqrt((L + e["cantilever_end_Wx"][-1])**2
                + e["cantilever_end_Wy"][-1]**2 + e["cantilever_end_Wz"][-1]**2)
check(gap < 1e-4*L, "full circle: end to clamp %.3e m (limit 1e-4 L = %g m)"
      % (gap, 1e-4*L))

its = [int(i) for i in n["iterations"]]
check(min(its) >= 3 and max(its) <= 6,
      "Newton iterations per step in [3, 6]: min %d, max %d, mean %.2f"
      % (min(its), max(its), sum(its)/len(its)))

# Quadratic convergence: the number of correct digits doubles in the last
# iteration of every step: with e_k = |R_k|/|R_1|, log(e_last)/log(e_prev)
# >= 1.8 (2 for exact quadratic convergence; round-off only lowers it)
steps = [[R for R, _, _ in s] for s in
         bc.newton_steps(os.path.join(case, "log.beamContactFoam"))]
orders = [math.log(r[-1]/r[0])/math.log(r[-2]/r[0]) for r in steps]
check(min(orders) >= 1.8,
      "quadratic convergence: digit ratio of the last iteration min %.2f,"
      " mean %.2f over %d steps (>= 1.8)"
      % (min(orders), sum(orders)/len(orders), len(orders)))

# Intermediate loads: the discrete circle differs from the exact one by
# O(h^2) (the chord of a cell is its reference length); check the order of
# the tip error at k = 0.25 and 0.5 from 20 and 40 cells (order >= 1.9)
_, rows = bc.reference("A1_rollup_exact_circle.csv")
exact = {r[0]: (r[5], r[6]) for r in rows}


def tip_error(case, k):
    e = bc.ends(case)
    i = min(range(len(e["time"])), key=lambda j: abs(e["time"][j] - k))
    ux, uy = exact[k]
    return math.hypot(e["cantilever_end_Wx"][i] - ux,
                      e["cantilever_end_Wy"][i] - uy)


fine = bc.prepare("beams/rollUp", "rollUp40",
                  [("constant/beamProperties", "nCells", "40")])
bc.run(fine)
for k in (0.25, 0.5):
    e20, e40 = tip_error(case, k), tip_error(fine, k)
    order = math.log(e20/e40)/math.log(2)
    check(order >= 1.9, "k = %g: tip error %.3e m (20 cells), %.3e m (40"
          " cells), order %.3f (>= 1.9)" % (k, e20, e40, order))
check.done()
