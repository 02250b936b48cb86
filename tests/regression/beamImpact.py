#!/usr/bin/env python3
"""Contact in motion: tutorials/dynamics/beamImpact, a free steel beam
(beam2, 27 cells) thrown at 1 m/s at a beam clamped at both ends (beam1)
across it, 5 mm above contact; dt = 1e-5 s to t = 0.03 s (the contacts,
a chatter of many short ones, end by t = 0.029 s). Runs: the tutorial
(linearPenalty 1e8 N/m, Newmark), and the augmented Lagrangian (penalty
1e6 N/m, gapTolerance 5.6e-6 m = 1e-3 R, nested updates) with
generalisedAlpha 0.5 and with Newmark. Checked for all three:

- the impact happens (a contact force at some step; beam2 turned back:
  its mean velocity after the contacts is upward and the same at the last
  two written times, 0.5 ms apart, to 1e-6 m/s: free flight), and no
  pass-through (the run completes; the largest penetration in
  contacts.dat below 5 % of R: the penalty bound sqrt(m v^2/p) for all of
  beam2's kinetic energy is 1.6 % of R);
- a plausible rebound (bounds of the energy per law below): the
  coefficient of restitution e = (beam2's mean velocity after)/(its speed
  before) in (0, 1], and the total energy (kinetic + strain + contact,
  energy.dat) not gained; with penalty at the end within 1 % of the
  start (no damping in the model; what is left is the time error of the
  contacts that open and close within steps, with the penalty contact's
  period 2 pi sqrt(m_cell/p) = 1e-4 s resolved by 10 steps: with dt =
  2e-5 it was +2.2 %, with 1e-5 -0.5 %; and the clamp faces make the
  discrete beam not exactly conservative, see
  tutorials/dynamics/cantileverVibration);
- momentum balance through the impact: the linear momentum of both beams
  (energy.dat) changes from step to step by the impulse of the clamps
  (reactions.dat) as the scheme integrates it: Newmark's midpoint rule
  dt R_{n+1/2} (its forces are those of the step's midpoint state, and
  reactions.dat holds the reactions of that state), generalised-alpha's dt ((1 - gamma) A_n +
  gamma A_{n+1}) with the sum of the auxiliary accelerations A of the
  beams (1 - alpha_m) A_{n+1} + alpha_m A_n = (1 - alpha_f) R_{n+1} +
  alpha_f R_n (the contact forces cancel between the beams; R_0 = 0 at
  rest): to 1e-8 of |p0| = rho A L v = 0.785 N s (the Newton residual,
  1e-5 N, times dt and the steps is at most 4e-8 of it; measured about
  1e-12).

And a line contact, beam2 of 0.8 m dropped at 1 m/s onto beam1 parallel
to it, 2 mm above contact (lineToLine, singlePass: two-half-pass counts
the spring of each pass in energy.dat, so its contact energy is twice
the stored one; linearPenalty 1e8 N/m^2, whose period 2 pi sqrt(rho A/p)
= 5.6e-4 s gets 56 steps, or the augmented Lagrangian 1e6 N/m^2 with the
same tolerance), to t = 0.02 s, with the same checks (every contacts.dat
row a line contact; p0 = 0.628 N s). Energy bounds at any step for the
line runs with Newmark: 8 % (measured +3.7 % penalty, +7.3 % augmented
Lagrangian, at t = 0.0135 s, after the last contact at 0.0110 s: in free
flight the energy of the augmented Lagrangian run moves between +1.6 %
and +7.3 % with no contact at all, the energy error of the implicit
midpoint rule on the nonlinear beam once the impact has excited its
short waves; with the trapezoidal form before it was +4.0 % and +2.9 %;
generalisedAlpha 0.5 damps them: +1.1e-13); at the end the augmented
Lagrangian at most 60 % below (measured +0.46 % Newmark, -51.4 %
generalisedAlpha 0.5: all 27 slave cells stop at once, restitution 0.574
and 0.549, penalty 0.901, +0.02 %).

Both laws are checked the same way, penalty with Newmark, the augmented
Lagrangian with generalisedAlpha 0.5 and with Newmark: the impact, no
pass-through, free flight, momentum as above, and a plausible rebound,
0 < e <= 1, with the energy never gained: penalty, the total energy at
the end within 1 % of the start and at no step more than 5 % above it
(measured -0.70 % and +3.9 %, +3.3 % at the steps with contact: the
time error of the penalty spring, resolved by 10 steps, with the forces
at the step midpoint; +2.1 % with the trapezoidal form before); the
augmented Lagrangian at no step above the start by more than 1e-6 of it
(measured 5.4e-8 Newmark and 2.8e-13 generalisedAlpha 0.5), and at the
end not more than 30 % below it (measured -14.6 % and -19.0 %, restitution
0.834 and 0.795: the multiplier's reaction stops the contact cells within
one step, an impulse that takes their relative kinetic energy, as a
rigid-body impact with no restitution at the contact point; the bounce is
that of the beams' vibrations). Before the reactions were taken as
impulses of their step (NewmarkReactions.C) and the gaps closed to their
targets (multiplierUpdates::setDynamic) the energy grew by +85 % and
+483 %. With Newmark's midpoint rule (forces at the step midpoint) the
targets are of the end gaps (the midpoint gap halfway between the last
step's end gap and its target) and the multipliers' gap stencils are in
the iterate's increments (half the midpoint's): with the midpoint gaps
as targets the energy grew by +235 % (the end gaps alternate freely),
with the stencils of the midpoint the updates overshot into opening
contacts (+0.8 %)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("beamImpact")
R, n = 5.642e-3, 27
laws = {
    ("point", "linearPenalty"): None,
    ("point", "augmentedLagrangian"): """pointToPoint
    {
        minAngle    20;
        law         augmentedLagrangian;
        penalty     1e6;
        gapTolerance 5.6e-6;
        update      nested;
        maxUpdates  50;
    }""",
    ("line", "linearPenalty"): """lineToLine
    {
        maxAngle    10;
        law         linearPenalty;
        penalty     1e8;
        passes      singlePass;
    }""",
    ("line", "augmentedLagrangian"): """lineToLine
    {
        maxAngle    10;
        law         augmentedLagrangian;
        penalty     1e6;
        gapTolerance 5.6e-6;
        update      nested;
        maxUpdates  50;
        passes      singlePass;
    }"""}
# (the bounds of the energy per kind and law: the docstring)
bounds = {("point", "linearPenalty"): (5e-2, 1e-2),
          ("point", "augmentedLagrangian"): (1e-6, 0.3),
          ("line", "linearPenalty"): (5e-2, 1e-2),
          ("line", "augmentedLagrangian"): (1e-6, 0.6)}


def mean_v(case, t):
    U = bc.read_field(os.path.join(case, t, "U"))["internalField"]
    return sum(u[1] for u in U[n:])/n


def run(name, kind, law, scheme):
    entries = [("system/fvSchemes", "default", scheme)]
    if kind == "line":
        entries.append(("system/controlDict", "endTime", "0.02"))
    case = bc.prepare("dynamics/beamImpact", name, entries)
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    if kind == "line":
        # beam2 (0.8 m) parallel above beam1, 2 mm above contact
        text = text.replace("start       (0 1.6284e-2 -0.5);",
                            "start       (-0.4 1.3284e-2 0);")
        old = "direction   (0 0 1);\n            length      1;"
        text = text.replace(old, "direction   (1 0 0);\n"
                            "            length      0.8;")
    if laws[(kind, law)]:
        i = text.index("pointToPoint")
        j = text.index("}", i) + 1
        text = text[:i] + laws[(kind, law)] + text[j:]
    with open(path, "w") as f:
        f.write(text)
    bc.run(case)
    _, rows = bc.per_step(case, "contacts.dat")
    forces = [(float(r[0]), float(r[8]), float(r[9]), r[1]) for r in rows]
    _, er = bc.per_step(case, "energy.dat")
    er = [[float(x) for x in r] for r in er]
    times = bc.times(case)
    v = mean_v(case, times[-1])
    return case, forces, er, times, v, abs(v - mean_v(case, times[-2]))


for kind, name, law, scheme in (
        ("point", "penalty", "linearPenalty", "Newmark"),
        ("point", "ALM_GA05", "augmentedLagrangian", "generalisedAlpha 0.5"),
        ("point", "ALM_Newmark", "augmentedLagrangian", "Newmark"),
        ("line", "line_penalty", "linearPenalty", "Newmark"),
        ("line", "line_ALM_GA05", "augmentedLagrangian",
         "generalisedAlpha 0.5"),
        ("line", "line_ALM_Newmark", "augmentedLagrangian", "Newmark")):
    case, forces, er, times, v, flight = run("beamImpact_" + name, kind,
                                             law, scheme)
    what = "%s contact, %s, %s" % (kind, law, scheme)
    length = 1.0 if kind == "point" else 0.8
    p0 = 7850*math.pi*R**2*length
    tEnd = 0.03 if kind == "point" else 0.02
    ends = [f[0] for f in forces] or [0]
    top = max(forces, key=lambda x: x[2]) if forces else (0, 0, 0)
    gapmin = min([f[1] for f in forces] or [0])
    rowKind = all(f[3] == kind for f in forces)
    check(forces and rowKind and float(times[-1]) == tEnd
          and -gapmin < 0.05*R and max(ends) < float(times[-2]) and v > 0
          and flight < 1e-6,
          "%s: contacts (all %s) from t = %.5f to %.5f s, largest force"
          " %.1f N at t = %.5f s, largest penetration %.2e m = %.2f %% of R"
          " (limit 5 %%), run to t = %s; beam2 mean velocity -1 -> %+.4f"
          " m/s (change over the last 0.5 ms %.1e, limit 1e-6)"
          % (what, kind, min(ends), max(ends), top[2], top[0], -gapmin,
             -100*gapmin/R, times[-1], v, flight))
    E = [r[1] + r[2] + r[3] for r in er]
    E0, E1, Emax = E[0], E[-1], max(E)
    penalty = law == "linearPenalty"
    gain, loss = bounds[(kind, law)]
    if kind == "line" and scheme == "Newmark":
        gain = 8e-2
    check(0 < v <= 1 and Emax - E0 <= gain*E0
          and (abs(E1 - E0) < loss*E0 if penalty else E0 - E1 < loss*E0),
          "%s: coefficient of restitution %.3f (limits 0 .. 1); total"
          " energy %.5f J at the start, at most %+.1e of it above (limit"
          " %.0e), %.5f J at t = %s (%+.2f %%, limit %s%.0f %%)"
          % (what, v, E0, (Emax - E0)/E0, gain, E1, times[-1],
             100*(E1 - E0)/E0, "+-" if penalty else "-", 100*loss))

    names, rr = bc.per_step(case, "reactions.dat")
    iy = [names.index("beam1_start_Ry"), names.index("beam1_end_Ry")]
    Ry = [0.0] + [sum(float(r[k]) for k in iy) for r in rr]
    t = [0.0] + [r[0] for r in er]
    py = [-p0] + [r[5] for r in er]
    rho = float(scheme.split()[1]) if len(scheme.split()) > 1 else None
    am, af = ((2*rho - 1)/(rho + 1), rho/(rho + 1)) if rho else (0, 0)
    gamma = 0.5 + af - am
    worst, p, A = 0, py[0], 0.0
    for k in range(1, len(py)):
        if not rho:
            p += (t[k] - t[k - 1])*Ry[k]
            worst = max(worst, abs(py[k] - p))
            continue
        Anew = ((1 - af)*Ry[k] + af*Ry[k - 1] - am*A)/(1 - am)
        p += (t[k] - t[k - 1])*((1 - gamma)*A + gamma*Anew)
        A = Anew
        worst = max(worst, abs(py[k] - p))
    check(worst < 1e-8*p0 and len(er) == round(tEnd/1e-5),
          "%s: momentum of the beams + impulse of the clamps conserved to"
          " %.2e of |p0| = %.3f N s over %d steps (limit 1e-8)"
          % (what, worst/p0, p0, len(er)))
check.done()
