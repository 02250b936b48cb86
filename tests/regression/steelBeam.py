#!/usr/bin/env python3
"""A steel cantilever with the documented Newton defaults (newton {}: the
relative criterion of newtonSolver.H), in SI and in N-mm-MPa units.

L = 1 m, r = 10 mm, E = 210 GPa, nu = 0.3 (tipLoad tutorial geometry), a
dead tip load P = 10 N in one step (tip deflection 0.2 % of L: linear to
about 1e-6). With the tutorials' absolute residualTolerance 1e-6 N this
beam stalls at the round-off floor of its strains (|R| fluctuates between
0.9e-6 and 1.7e-6 N from the 4th iteration on, about 100 eps EA with EA =
66 MN; when measured it dropped below 1e-6 by chance at iteration 8 for
P = 10 N and at 13 for P = 1 kN); the relative criterion must converge
it in at most 4 Newton iterations, in both unit systems, to the
same state: the tip deflections in m and mm agree to 1e-9 relative.

The tip deflection must agree with Timoshenko's PL^3/(3EI) + PL/(kGA)
(k = 1, the code's default shear coefficient) within the discretisation
error: at 40 cells measured -1.6e-4 relative, at 80 cells -4.3e-5 (order
1.9); asserted: |error| < 3e-4 at 40 cells and an observed order >= 1.8
from 40 to 80 cells."""

import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("steelBeam")
E, nu, r, L, P = 2.1e11, 0.3, 0.01, 1.0, 10.0
G = E/(2*(1 + nu))
A, I = math.pi*r*r, math.pi*r**4/4
exact = P*L**3/(3*E*I) + P*L/(G*A)


def steel(name, cells, mm):
    """The case in SI, or in N, mm and MPa (mm = True)."""
    s = 1000.0 if mm else 1.0
    case = bc.prepare("beams/tipLoad", name,
                      [("constant/beamProperties", "nCells", str(cells)),
                       ("constant/beamProperties", "length", repr(L*s)),
                       ("constant/beamProperties", "radius", repr(r*s)),
                       ("constant/beamProperties", "scaleA", "1"),
                       ("constant/beamProperties", "E", repr(E/s**2)),
                       ("constant/beamProperties", "nu", repr(nu)),
                       ("system/controlDict", "endTime", "1"),
                       ("system/controlDict", "deltaT", "1"),
                       ("system/controlDict", "writeInterval", "1")])
    bc.replace_patch(case, "W", "cantilever_end",
                     "type deadForce; force constant (0 %r 0);" % P)
    path = os.path.join(case, "system", "fvSolution")
    with open(path) as f:
        text = re.sub(r"newton\s*\{[^}]*\}", "newton\n{\n}", f.read())
    with open(path, "w") as f:
        f.write(text)
    bc.run(case)
    e = bc.ends(case)
    return e["cantilever_end_Wy"][-1]/s, bc.newton(case)["iterations"][-1]


w40, its40 = steel("steelBeamSI40", 40, False)
w80, its80 = steel("steelBeamSI80", 80, False)
wmm, itsmm = steel("steelBeamMM40", 40, True)

check(its40 <= 4 and its80 <= 4 and itsmm <= 4,
      "newton {} (relative criterion): converged in %d (40 cells, SI), %d"
      " (80 cells), %d (40 cells, mm) Newton iterations (limit 4)"
      % (its40, its80, itsmm))
check(abs(wmm - w40) < 1e-9*abs(w40),
      "SI and mm: tip deflections %.12e m and %.12e m (relative difference"
      " %.1e, limit 1e-9)" % (w40, wmm, abs(wmm - w40)/abs(w40)))
e40, e80 = (w40 - exact)/exact, (w80 - exact)/exact
order = math.log(abs(e40/e80), 2)
check(abs(e40) < 3e-4 and order >= 1.8,
      "tip deflection against PL^3/3EI + PL/kGA = %.6e m: %+.2e (40 cells,"
      " limit 3e-4), %+.2e (80 cells), order %.2f (>= 1.8)"
      % (exact, e40, e80, order))
check.done()
