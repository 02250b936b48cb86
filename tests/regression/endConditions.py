#!/usr/bin/env python3
"""End conditions and the dead line load against closed-form results.

Base: the roll-up tutorial's straight cantilever (L = 10 m, R = 0.1 m,
E = 1.2732395447351628e6 Pa, nu = 0, 20 cells): from beamSection
(A = pi R^2, I = pi R^4/4, J = pi R^4/2, k = 1, G = E/(2(1 + nu)))
EI = 100 N m^2, EA = 4e4 N, kGA = 2e4 N, GJ = 100 N m^2. Stiffnesses are
computed below from the same numbers, not copied. Cases (end conditions of
cantilever_end replaced, the clamp kept):
 1. lineLoad q e_y, end free: q L^4/(8 EI) = 1e-3 L (linear; 20 and 40
    cells) and q L^3/EI = 10 (20 steps, large deformation);
 2. fixedRotation of the end to 2 pi about z (40 steps) and about the axis
    (20 steps, nu = 0.3 so that GJ = EI/1.3 differs from EI), end W free;
 3. fixedDisplacement with the end rotation held: axial pull to strain 0.5
    (5 steps); transverse delta = 1e-5 L of a clamped-guided beam with
    L = 1 m, where shear flexibility Phi = 12 EI/(kGA L^2) = 0.06 matters
    (20 and 40 cells).

Where the tolerances come from (h = L/nCells):

* Discretisation. For the linearised problems the discrete equations of the
  cell-centred scheme were solved exactly (rational arithmetic: face
  moments from statics, rotations from K = dtheta/Lf, displacements from
  Gamma = dw/Lf - theta_f, half-cell end faces). It gives
  - cantilever under a uniform load: tip deflection EXACT (bending and
    shear parts are trapezoidal sums that are exact for this load); tip
    rotation (end node = end cell, since m = 0 at a free end) too large by
    exactly qLh^2/(12 EI), i.e. relative +0.5 (h/L)^2; clamp force and
    moment exact (statics, midpoint rule of a linear integrand);
  - clamped-guided beam, transverse end displacement: compliance
    L^3 (1 - (h/L)^2)/(12 EI) + L/(kGA), i.e. force and moment too large by
    (h/L)^2/(1 + Phi - (h/L)^2) relative;
  - pure bending and pure twist by an end rotation: uniform curvature
    whose half-cell/cell/half-cell sum is the end rotation, so m = EI theta/L
    (GJ theta/L) exactly; the full circle closes exactly (the chord sum is
    the trapezoidal rule of a periodic function);
  - axial pull of a straight bar: Gamma = Lambda^T r' - Gamma0 is the
    engineering strain, r' = (1 + delta/L) t, so n = EA delta/L EXACTLY
    for any delta (no O(strain^2) term as a Green-Lagrange law would give).
  The O(h^2) tolerances are twice the leading constant; the O(h^2) order is
  measured on 20 and 40 cells where the error is O(h^2).
* Geometric nonlinearity: (delta/L)^2 relative with a constant of order 1
  (the tip-load elastica, A2_mattiasson_elastica_exact.csv at lambda = 0.2,
  deviates from linear theory by 1.03 (w/L)^2 in w and 0.82 (w/L)^2 in the
  rotation); tolerance 2 (delta/L)^2. The clamped-guided beam stretches
  (axial force P = 0.6 EA (delta/L)^2), stiffening it by P L^2/(10 EI).
* Newton: the output state is the one after the last correction; its
  residual is below the last one measured (quadratic convergence, checked in
  rollUp.py), so |R| < residualTolerance. A sum of N cell balances is then
  off by at most sqrt(N) |R|; a resultant at the clamp by sqrt(N) |R| (force)
  or sqrt(N)(1 + max lever) |R| (moment). Positions: the remaining error is
  below the last correction, (1 + L) sqrt(N) correctionTolerance.
* Output: beamEnds.dat has 12 significant digits (relative 5e-12)."""

import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("endConditions")

# Section and material of tutorials/beams/rollUp/constant/beamProperties
L0, R, E = 10.0, 0.1, 1.2732395447351628e6


def stiffness(nu=0.0, k=1.0):
    G = E/(2*(1 + nu))
    A, I, J = math.pi*R**2, math.pi*R**4/4, math.pi*R**4/2
    return {"EA": E*A, "kGA": k*G*A, "EI": E*I, "GJ": G*J}


S = stiffness()
EI, EA, kGA = S["EI"], S["EA"], S["kGA"]
# Newton tolerances: residual (N, N m) and correction (m, rad). The round-
# off floor of |R| is about 3e-10 N here (EA = 4e4 N), that of the
# correction about 1e-10 under large deformation but far lower near the
# reference state; the tolerances below sit above the floors
RES, COR = 1e-8, 1e-8           # large deformation
RES_LIN, COR_LIN = 1e-9, 1e-11  # linear regime (small loads)
PRINT = 5e-12                   # relative precision of beamEnds.dat
TWO_PI = 2*math.pi


def add_line_load(case, value):
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    new, n = re.subn(r"\n(\s*)nCells(\s+)([^;]*);",
                     lambda m: "\n%snCells%s%s;\n%slineLoad    %s;"
                     % (m.group(1), m.group(2), m.group(3), m.group(1),
                        value), text, count=1)
    if n != 1:
        raise KeyError("nCells not found in %s" % path)
    with open(path, "w") as f:
        f.write(new)


def case(name, nCells=20, steps=1, length=L0, nu=None, W_end=None,
         Theta_end=None, lineLoad=None, res=RES, cor=COR):
    """rollUp copy; the end conditions are replaced by W_end and Theta_end
    (patch bodies), load parameter t in [0, 1] with steps steps, only the
    last time written."""
    entries = [("constant/beamProperties", "nCells", str(nCells)),
               ("constant/beamProperties", "length", repr(length)),
               ("system/controlDict", "deltaT", repr(1.0/steps)),
               ("system/controlDict", "writeInterval", str(steps)),
               ("system/fvSolution", "residualTolerance", repr(res)),
               ("system/fvSolution", "correctionTolerance", repr(cor))]
    if nu is not None:
        entries.append(("constant/beamProperties", "nu", repr(nu)))
    c = bc.prepare("beams/rollUp", "endConditions_" + name, entries)
    bc.replace_patch(c, "W", "cantilever_end", W_end or "type free;")
    bc.replace_patch(c, "Theta", "cantilever_end", Theta_end or "type free;")
    if lineLoad is not None:
        add_line_load(c, lineLoad)
    bc.run(c)
    return c, bc.ends(c)


def last_field(case, name):
    """Cell values of field name at the last written time."""
    return bc.read_field(os.path.join(case, bc.times(case)[-1], name))[
        "internalField"]


def rel(a, b):
    return abs(a - b)/abs(b)


def vec(e, end, q):
    return [e["cantilever_%s_%s%s" % (end, q, c)] for c in "xyz"]


# ---------------------------------------------------------------------------
# 1. Dead uniform line load q e_y on the cantilever (end free)
# ---------------------------------------------------------------------------

# Linear regime: tip deflection delta = 1e-3 L
L, N = L0, 20
delta = 1e-3*L
q = delta*8*EI/L**4
load = "table ((0 (0 0 0)) (1 (0 %r 0)))" % q
c20, e = case("lineLoad20", lineLoad=load, res=RES_LIN, cor=COR_LIN)
_, e40 = case("lineLoad40", nCells=40, lineLoad=load, res=RES_LIN,
              cor=COR_LIN)
geo = 2*(delta/L)**2

w = e["cantilever_end_Wy"][-1]
wBend, wShear = q*L**4/(8*EI), q*L**2/(2*kGA)
tol = geo + (1 + L)*math.sqrt(N)*COR_LIN/wBend
check(rel(w, wBend + wShear) < tol,
      "line load q = %.3e N/m: tip deflection %.9e m, qL^4/(8EI) + qL^2/"
      "(2kGA) = %.9e m (shear part %.2e of it): rel. error %.2e (limit %.1e"
      " = 2 (delta/L)^2 + Newton; no discretisation error)"
      % (q, w, wBend + wShear, wShear/wBend, rel(w, wBend + wShear), tol))
check(rel(w, wBend) > 10*tol,
      "line load: the shear term is resolved: error against qL^4/(8EI) alone"
      " %.2e (> 10 x limit)" % rel(w, wBend))

th, th40 = e["cantilever_end_Thetaz"][-1], e40["cantilever_end_Thetaz"][-1]
thEx = q*L**3/(6*EI)
tol = 2*0.5*(1.0/N)**2 + geo
check(rel(th, thEx) < tol,
      "line load: tip rotation %.9e rad, qL^3/(6EI) = %.9e rad: rel. error"
      " %.3e (a priori +0.5 (h/L)^2 = %.3e; limit %.2e = (h/L)^2 +"
      " 2 (delta/L)^2)" % (th, thEx, rel(th, thEx), 0.5/N**2, tol))
order = math.log(rel(th, thEx)/rel(th40, thEx))/math.log(2)
check(order > 1.9,
      "line load: tip rotation error 20 -> 40 cells %.3e -> %.3e, order %.3f"
      " (>= 1.9)" % (rel(th, thEx), rel(th40, thEx), order))

n0, m0 = vec(e, "start", "n"), vec(e, "start", "m")
tolF = math.sqrt(N)*RES_LIN/(q*L) + PRINT
check(rel(n0[1][-1], q*L) < tolF and abs(n0[0][-1]) < tolF*q*L
      and abs(n0[2][-1]) < tolF*q*L,
      "line load: clamp force (%.2e, %.9e, %.2e) N, qL = %.9e N: rel. error"
      " %.2e (limit %.1e = sqrt(N) |R|/(qL) + print)"
      % (n0[0][-1], n0[1][-1], n0[2][-1], q*L, rel(n0[1][-1], q*L), tolF))
tolM = geo + math.sqrt(N)*(1 + L)*RES_LIN/(q*L*L/2) + PRINT
check(rel(m0[2][-1], q*L*L/2) < tolM,
      "line load: clamp moment %.9e N m, qL^2/2 = %.9e N m: rel. error %.2e"
      " (limit %.1e = 2 (delta/L)^2 + Newton; statics exact)"
      % (m0[2][-1], q*L*L/2, rel(m0[2][-1], q*L*L/2), tolM))

# Large load q L^3/EI = 10, 20 steps: a dead load keeps its direction, so
# the clamp force is q L e_y at every step whatever the deformation, and
# the clamp moment is q h sum_i x_i e_z (cell centres, deformed)
qL = 10*EI/L**3
cBig, e = case("lineLoadLarge", steps=20,
               lineLoad="table ((0 (0 0 0)) (1 (0 %r 0)))" % qL)
n0 = vec(e, "start", "n")
worst = max(max(abs(n0[0][i]), abs(n0[1][i] - qL*L*t), abs(n0[2][i]))
            /(qL*L*t) for i, t in enumerate(e["time"]))
tol = math.sqrt(N)*RES/(qL*L*e["time"][0]) + PRINT
tip = (e["cantilever_end_Wx"][-1], e["cantilever_end_Wy"][-1])
check(worst < tol,
      "large line load qL^3/EI = 10 (tip moves by (%.3f, %.3f) m, end "
      "rotation %.3f rad): clamp force = q(t) L e_y at all %d steps, worst "
      "rel. deviation %.2e (limit %.1e = sqrt(N) |R|/(qL) + print)"
      % (tip[0], tip[1], e["cantilever_end_Thetaz"][-1], len(e["time"]),
         worst, tol))
h = L/N
x = [(i + 0.5)*h + wi[0] for i, wi in enumerate(last_field(cBig, "W"))]
mEx = qL*h*sum(x)
m0z = e["cantilever_start_mz"][-1]
tol = math.sqrt(N)*(1 + L)*RES/mEx + PRINT
check(rel(m0z, mEx) < tol,
      "large line load: clamp moment %.9e N m = q h sum x_i (deformed cell "
      "centres) %.9e N m, rel. error %.2e (limit %.1e = Newton + print); "
      "undeformed qL^2/2 would be %.3f N m"
      % (m0z, mEx, rel(m0z, mEx), tol, qL*L*L/2))

# ---------------------------------------------------------------------------
# 2. Prescribed end rotation, end translation free
# ---------------------------------------------------------------------------

# Bending about z up to 2 pi in 40 steps: m_z = EI theta/L uniform
c, e = case("bending", steps=40, Theta_end="type fixedRotation; rotation "
            "table ((0 (0 0 0)) (1 (0 0 %r)));" % TWO_PI)
worst, worstF, worstOther = 0.0, 0.0, 0.0
for i, t in enumerate(e["time"]):
    mEx = EI*TWO_PI*t/L
    for end in ("start", "end"):
        m, n = vec(e, end, "m"), vec(e, end, "n")
        worst = max(worst, abs(m[2][i] - mEx))
        worstOther = max(worstOther, abs(m[0][i]), abs(m[1][i]))
        worstF = max(worstF, math.sqrt(sum(n[k][i]**2 for k in range(3))))
tolM = 2*math.sqrt(N)*(1 + L)*RES + PRINT*EI*TWO_PI/L
check(worst < tolM and worstOther < tolM,
      "end rotation about z to 2 pi, 40 steps: clamp and end moment = EI "
      "theta/L (%.4f N m at 2 pi) within %.2e N m at every step, other "
      "components %.1e (limit %.1e N m = 2 sqrt(N)(1 + L)|R| + print)"
      % (EI*TWO_PI/L, worst, worstOther, tolM))
mCells = last_field(c, "beamMoment")
worstCells = max(max(abs(m[0]), abs(m[1]), abs(m[2] - EI*TWO_PI/L))
                 for m in mCells)
check(len(mCells) == N and worstCells < tolM,
      "end rotation 2 pi: moment in all %d cells (beamMoment) = EI theta/L "
      "within %.2e N m (limit %.1e N m)" % (len(mCells), worstCells, tolM))
tolF = 2*math.sqrt(N)*RES
check(worstF < tolF, "end rotation: end forces %.2e N (limit 2 sqrt(N) |R| "
      "= %.1e N)" % (worstF, tolF))
gap = math.sqrt((L + e["cantilever_end_Wx"][-1])**2
                + e["cantilever_end_Wy"][-1]**2 + e["cantilever_end_Wz"][-1]**2)
tol = (1 + L)*math.sqrt(N)*COR + PRINT*L
check(gap < tol, "end rotation 2 pi: end to clamp %.2e m (limit %.1e m = "
      "(1 + L) sqrt(N) |phi| + print; closure exact)" % (gap, tol))

# Twist about the axis, nu = 0.3 (GJ = EI/1.3), to 2 pi in 20 steps
St = stiffness(nu=0.3)
c, e = case("twist", steps=20, nu=0.3, Theta_end="type fixedRotation; "
            "rotation table ((0 (0 0 0)) (1 (%r 0 0)));" % TWO_PI)
worst, worstOther, worstW = 0.0, 0.0, 0.0
for i, t in enumerate(e["time"]):
    mEx = St["GJ"]*TWO_PI*t/L
    for end in ("start", "end"):
        m = vec(e, end, "m")
        worst = max(worst, abs(m[0][i] - mEx))
        worstOther = max(worstOther, abs(m[1][i]), abs(m[2][i]))
    worstW = max(worstW, max(abs(e["cantilever_end_W" + k][i]) for k in "xyz"))
tolM = 2*math.sqrt(N)*(1 + L)*RES + PRINT*St["GJ"]*TWO_PI/L
check(worst < tolM and worstOther < tolM,
      "twist to 2 pi, 20 steps, GJ = %.4f N m^2: torque = GJ theta/L within "
      "%.2e N m at every step, bending moments %.1e (limit %.1e N m)"
      % (St["GJ"], worst, worstOther, tolM))
tol = (1 + L)*math.sqrt(N)*COR
check(worstW < tol, "twist: the end stays in place, |W| <= %.2e m (limit "
      "%.1e m)" % (worstW, tol))

# ---------------------------------------------------------------------------
# 3. Prescribed end displacement, end rotation held
# ---------------------------------------------------------------------------

held = "type fixedRotation; rotation constant (0 0 0);"

# Axial pull to delta = L/2 in 5 steps: n = EA delta/L exactly
delta = 0.5*L
c, e = case("pull", steps=5, Theta_end=held,
            W_end="type fixedDisplacement; displacement table ((0 (0 0 0)) "
                  "(1 (%r 0 0)));" % delta)
worst, worstOther = 0.0, 0.0
for i, t in enumerate(e["time"]):
    nEx = EA*delta*t/L
    for end in ("start", "end"):
        n, m = vec(e, end, "n"), vec(e, end, "m")
        worst = max(worst, rel(n[0][i], nEx))
        worstOther = max(worstOther, abs(n[1][i]), abs(n[2][i]),
                         *[abs(m[k][i]) for k in range(3)])
tol = math.sqrt(N)*RES/(EA*delta/L/5) + PRINT
check(worst < tol,
      "axial pull to strain 0.5, 5 steps: n = EA delta/L (%.6e N at 0.5) at"
      " both ends, worst rel. error %.2e (limit %.1e = sqrt(N)|R|/n + print;"
      " Green-Lagrange would be off by strain/2 = 25 %%)"
      % (EA*delta/L, worst, tol))
check(worstOther < 2*math.sqrt(N)*(1 + L)*RES,
      "axial pull: other force and moment components %.1e (limit %.1e)"
      % (worstOther, 2*math.sqrt(N)*(1 + L)*RES))

# Transverse end displacement of a clamped-guided beam, L = 1 m so that
# shear flexibility matters (Phi = 12 EI/(kGA L^2) = 0.06)
L = 1.0
delta = 1e-5*L
Phi = 12*EI/(kGA*L**2)
VEx = 12*EI*delta/L**3/(1 + Phi)
MEx = VEx*L/2
P = 0.6*EA*(delta/L)**2
errs = []
for N in (20, 40):
    c, e = case("guided%d" % N, nCells=N, length=L, Theta_end=held,
                res=RES_LIN, cor=COR_LIN,
                W_end="type fixedDisplacement; displacement table ((0 (0 0 "
                      "0)) (1 (0 %r 0)));" % delta)
    V0, V1 = e["cantilever_start_ny"][-1], e["cantilever_end_ny"][-1]
    M0, M1 = e["cantilever_start_mz"][-1], e["cantilever_end_mz"][-1]
    tol = (2*(1.0/N)**2 + P*L**2/(10*EI) + 2*(delta/L)**2
           + math.sqrt(N)*(1 + L)*RES_LIN/MEx + PRINT)
    eV, eM = max(rel(V0, VEx), rel(V1, VEx)), max(rel(M0, MEx), rel(-M1, MEx))
    check(eV < tol and eM < tol,
          "clamped-guided, %d cells, delta = 1e-5 L: shear force %.6e, %.6e N"
          " vs 12EI delta/L^3/(1+Phi) = %.6e N (Phi = %.3f); end moments "
          "%.6e, %.6e N m vs -+6EI delta/L^2/(1+Phi) = %.6e N m: rel. errors"
          " %.2e, %.2e (a priori (h/L)^2 = %.2e; limit %.2e = 2 (h/L)^2 + "
          "stretching + (delta/L)^2 + Newton)"
          % (N, V0, V1, VEx, Phi, M0, M1, MEx, eV, eM, (1.0/N)**2, tol))
    errs.append(rel(V0, VEx))
    if N == 20:
        check(rel(V0, 12*EI*delta/L**3) > 5*tol,
              "clamped-guided: without the shear correction the error would"
              " be %.2e (> 5 x limit)" % rel(V0, 12*EI*delta/L**3))
order = math.log(errs[0]/errs[1])/math.log(2)
check(order > 1.9, "clamped-guided: shear-force error 20 -> 40 cells %.3e ->"
      " %.3e, order %.3f (>= 1.9)" % (errs[0], errs[1], order))


# * * * * * * * * * * * Prescribed clamp rotation (predictor) * * * * * * * //
# The clamp of the cantilever (R/L = 1e-2, 9 cells) is turned about z by
# ANG in ONE load step: the exact answer is the rigid rotation of the whole
# beam (no strain: end displacement (R_z(ANG) - I) L e_x, no force or
# moment). Without the Newton predictor (the change of a prescribed value
# applied through the tangent of the converged state) the end face starts
# the step with the whole rotation as shear strain: measured with this very
# set-up before the predictor, 0.2 rad took 36 iterations and 0.4 rad did
# not converge within 40. Limits: the end position to (1 + L) sqrt(N) |phi|
# as above; reactions as the other cases; at most 15 iterations (with the
# predictor 6 and 10 are measured; 15 still fails the behaviour before it).
for ANG in (0.2, 0.4):
    c = bc.prepare("beams/rollUp", "endConditions_clampTurn%g" % ANG,
                   [("constant/beamProperties", "nCells", "9"),
                    ("system/fvSolution", "maxIterations", "40"),
                    ("system/controlDict", "deltaT", "1"),
                    ("system/controlDict", "writeInterval", "1"),
                    ("system/fvSolution", "residualTolerance", repr(RES)),
                    ("system/fvSolution", "correctionTolerance", repr(COR))])
    bc.replace_patch(c, "Theta", "cantilever_start",
                  "type fixedRotation; rotation table ((0 (0 0 0))"
                  " (1 (0 0 %r)));" % ANG)
    bc.replace_patch(c, "W", "cantilever_end", "type free;")
    bc.replace_patch(c, "Theta", "cantilever_end", "type free;")
    bc.run(c)
    e = bc.ends(c)
    tip = [x[-1] for x in vec(e, "end", "W")]
    exact = (L0*(math.cos(ANG) - 1), L0*math.sin(ANG), 0.0)
    dtip = math.dist(tip, exact)
    lim = (1 + L0)*math.sqrt(9)*COR + 1e-11*L0
    its = bc.newton(c)["iterations"]
    nm = max(math.hypot(*[x[-1] for x in vec(e, "start", q)])
             for q in ("n", "m"))
    check(dtip < lim and nm < 2*math.sqrt(9)*(1 + L0)*RES + 1e-9
          and max(its) <= 15,
          "clamp turned by %g rad in one step (R/L = 1e-2): end at the rigid"
          " rotation within %.2e m (limit %.1e m), clamp reactions %.1e"
          " (limit %.1e), %d Newton iterations (limit 15)"
          % (ANG, dtip, lim, nm, 2*math.sqrt(9)*(1 + L0)*RES + 1e-9,
             max(its)))

check.done()
