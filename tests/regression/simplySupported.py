#!/usr/bin/env python3
"""Simply supported beam under a uniform dead line load (partial supports).

Case: tutorials/beams/simplySupported (L = 1 m, R = 0.05 m, E = 1e7 Pa,
nu = 0, 21 cells): pinned at x = 0 with the twist held (fixedDisplacement,
fixedTwist), on a roller along the axis at x = L (roller (1 0 0), free),
line load q = 0.37699 N/m along -y in one step, so that the bending part of
the mid-span deflection is 1e-4 L (linear regime). From beamSection:
EI = E pi R^4/4, and the shear stiffness is k G A with the default shear
coefficient k = 1 (C_N = diag(EA, kGA, kGA)), G = E/(2(1 + nu)). Closed
form (Timoshenko beam): w(L/2) = 5 q L^4/(384 EI) + q L^2/(8 kGA); the
shear part is 48 EI/(5 kGA L^2) = 1.2 % of the bending part. With an odd
number of cells the middle cell centre is at L/2; its W is the mid-span
deflection.

Where the tolerances come from (h = L/nCells):

* Discretisation, from a mesh study of this case (odd nCells, residual
  tolerance 2e-8, measured 2026-12-17): relative error of w(L/2)
      nCells     5        11       21       41       81       161
      error  -1.63e-2 -3.21e-3 -8.72e-4 -2.28e-4 -5.85e-5 -1.48e-5
      C = error/(h/L)^2: -0.407, -0.388, -0.3848, -0.3838, -0.3838, -0.385
  i.e. error = C (h/L)^2 + D (h/L)^4 with C = -0.3838 and D = -0.55 (from 11
  cells); at 161 cells the error is 1.5e-11 m from the round-off floor of
  the displacements. Limits: at the tutorial's 21 cells |error| below
  0.42 (h/L)^2 (the measured constant plus 10 %); the observed order 21 ->
  41 cells >= 1.9; Richardson extrapolation of 21 and 41 cells, whose
  error is -D/(21^2 41^2) = 7.4e-7, within 2e-6 of the closed form (twice
  that; it resolves the shear term 6000 times over).
* Reactions: statics are exact in the scheme (the cell balances sum to
  q L), so each end force is q L/2 up to the Newton residual: sqrt(N) |R|
  over q L/2, plus the print precision of beamEnds.dat (5e-12).
* The roller carries no axial force and the pinned ends no bending moment
  (the end nodes are reconstructed so that the end face carries exactly
  these loads): limits sqrt(N) |R| (N, and N m times (1 + L)).
* Geometric nonlinearity: (w/L)^2 = 1e-8 relative, below every limit.
* The twist held at the roller end instead of the pinned end is the same
  linear problem: equal mid-span deflection within 1e-9 relative (Newton)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("simplySupported")

# constant/beamProperties of the tutorial
L, R, E, nu = 1.0, 0.05, 1e7, 0.0
q = 0.376991118431
G = E/(2*(1 + nu))
EI, kGA = E*math.pi*R**4/4, 1.0*G*math.pi*R**2
wBend, wShear = 5*q*L**4/(384*EI), q*L**2/(8*kGA)
wEx = wBend + wShear
PRINT = 5e-12
C, D = -0.3838, -0.55


def run(name, nCells=21, res=None, twistAtRoller=False):
    entries = [("constant/beamProperties", "nCells", str(nCells))]
    if res is not None:
        entries.append(("system/fvSolution", "residualTolerance", repr(res)))
    c = bc.prepare("beams/simplySupported", "simplySupported_" + name,
                   entries)
    if twistAtRoller:
        bc.replace_patch(c, "Theta", "beam_start", "type free;")
        bc.replace_patch(c, "Theta", "beam_end", "type fixedTwist;")
    bc.run(c)
    cells = bc.read_field(os.path.join(c, bc.times(c)[-1], "W"))[
        "internalField"]
    return -cells[(nCells - 1)//2][1], bc.ends(c)


def rel(a, b):
    return abs(a - b)/abs(b)


# The tutorial as shipped: 21 cells, residualTolerance 1e-9
N, RES = 21, 1e-9
w21, e = run("21")
err21 = (w21 - wEx)/wEx
lim = 0.42/N**2
check(abs(err21) < lim,
      "21 cells: mid-span deflection %.9e m, 5qL^4/(384EI) + qL^2/(8kGA) ="
      " %.9e m: rel. error %.3e (limit 0.42 (h/L)^2 = %.2e from the mesh"
      " study, C = %.4f)" % (w21, wEx, err21, lim, C))
check(rel(w21, wBend) > 10*lim,
      "21 cells: the shear term is resolved: error against 5qL^4/(384EI)"
      " alone %.2e (> 10 x limit)" % rel(w21, wBend))

tolF = math.sqrt(N)*RES/(q*L/2) + PRINT
n0, n1 = e["beam_start_ny"][-1], e["beam_end_ny"][-1]
check(rel(-n0, q*L/2) < tolF and rel(n1, q*L/2) < tolF,
      "21 cells: end forces %.9e, %.9e N, qL/2 = %.9e N: rel. errors %.1e,"
      " %.1e (limit %.1e = sqrt(N) |R|/(qL/2) + print)"
      % (-n0, n1, q*L/2, rel(-n0, q*L/2), rel(n1, q*L/2), tolF))

axial = abs(e["beam_end_nx"][-1])
moments = max(abs(e["beam_%s_m%s" % (end, k)][-1])
              for end in ("start", "end") for k in "yz")
torque = max(abs(e["beam_%s_mx" % end][-1]) for end in ("start", "end"))
check(axial < math.sqrt(N)*RES and max(moments, torque)
      < math.sqrt(N)*(1 + L)*RES,
      "21 cells: roller axial force %.1e N (limit %.1e), end bending "
      "moments %.1e N m, torques %.1e N m (limit %.1e)"
      % (axial, math.sqrt(N)*RES, moments, torque,
         math.sqrt(N)*(1 + L)*RES))

# 41 cells (residual floor about 1.5e-9 N there: tolerance 2e-8)
w41, e41 = run("41", nCells=41, res=2e-8)
err41 = (w41 - wEx)/wEx
order = math.log(err21/err41)/math.log(41.0/21.0)
check(order > 1.9,
      "mid-span error 21 -> 41 cells %.3e -> %.3e, order %.3f (>= 1.9)"
      % (err21, err41, order))
rich = (41**2*w41 - 21**2*w21)/(41**2 - 21**2)
check(rel(rich, wEx) < 2e-6,
      "Richardson (21, 41 cells) %.9e m against %.9e m: rel. error %.1e "
      "(limit 2e-6 = 2 |D|/(21^2 41^2))" % (rich, wEx, rel(rich, wEx)))

# The twist held at the roller end, the start a plain pin
wT, eT = run("twistAtRoller", twistAtRoller=True)
check(rel(wT, w21) < 1e-9,
      "twist held at the roller end (start: fixedDisplacement, free): "
      "mid-span deflection %.9e m, rel. difference %.1e (limit 1e-9)"
      % (wT, rel(wT, w21)))

check.done()
