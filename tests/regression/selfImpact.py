#!/usr/bin/env python3
"""Self-contact in motion: a free U-shaped beam thrown so that its legs
close on each other (the hairpin of tutorials/selfContact/hairpin, its
centreline a 'points' curve: two straight legs of 0.2 m at x = -+0.05 m
joined by a half circle of radius 0.05 m below, R = 0.01 m, 128 cells,
rho = 1000; legs thrown at +2 and -1.6 m/s in x, the arc in between,
with a common drift (0, 0.3, 0.2) m/s; self (beam), selfExclusion 4,
searchDistance 0.01, pointToPoint (minAngle 10, linearPenalty 1e6 N/m)
and lineToLine (maxAngle 10, linearPenalty 1e8 N/m^2, singlePass);
Newmark, dt = 2.5e-5 s).

- E = 1e6 Pa, to t = 0.04 s: the legs touch from t = 0.0205 s to 0.025 s.
  Checked: self-contact happens (contacts.dat rows with beamA = beamB);
  no pass-through (largest penetration below 5 % of R; measured 3.0 %);
  the forces are internal and the midpoint rule keeps both momenta: the
  total linear momentum (energy.dat) constant to 1e-10 of sum(m |v|) at
  the start, the angular momentum about the origin to 1e-8 of
  sum(m |r| |v|) (measured about 1e-13 and 1e-13); the total energy
  (kinetic + strain + contact) at every step within 2 % of the start
  (measured 0.48 %: the line penalty's period 2 pi sqrt(rho A/p) =
  3.5e-4 s has 14 steps). The contact energy is that of the converged
  state (the end gaps), as the beams' energies are; evaluated at the
  midpoint state of the contact kernels (before) the same run was 2.6 %
  off.
- E = 1e4 Pa (the beam 100 times softer: EA = 3.1 N, GA about 1 N), to
  t = 0.05 s: the legs meet at t = 0.022 s in an elastic line contact.
  Where the legs join the arc (the neck) the centreline then kinks within
  a cell: at t = 0.023 s cell 45's centre is 2.3 mm nearer the other leg
  than cell 43's, and the curve's tangent at face 45 is 46 degrees off
  the directors of its cells (shear). The neck closes as two such knuckles
  at 16-17 degrees between the tangents at the slave cell centres (beyond
  lineToLine's maxAngle 10), while in a plane the closest points of two
  curves are at parallel tangents only (below pointToPoint's minAngle):
  neither kind sees the approach, and at t = 0.023575 s a line contact
  (cells 45 / 82) is found 3.4 mm (34 % of R) deep. (The same with the
  penalties 30 and 100 times smaller, 44 % of R.) Before, that contact
  shot the beam apart (kinetic energy 0.25 -> 2.6 J in a step, 24 J at
  t = 0.03 s, exit 0); a dynamic run now stops at a new contact deeper
  than penetrationWarning (0.1 of R). Checked: exit 1, FOAM FATAL ERROR
  naming the new line contact of the self-contact, 'dynamic run' and the
  time, the last converged state (t = 0.02355) written, and the balances
  up to it as above (measured: momenta 3.9e-13, 3.8e-13; energy 0.92 %)."""

import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("selfImpact")
R, RB, n, rho = 0.01, 0.05, 128, 1000.0
drift = (0.0, 0.3, 0.2)
L = 0.4 + math.pi*RB


def make(name, E, endTime):
    case = bc.prepare("selfContact/hairpin", name, [
        ("system/controlDict", "endTime", endTime),
        ("system/controlDict", "deltaT", "2.5e-5"),
        ("system/controlDict", "writeInterval", "400")])
    for f in ("W", "Theta"):
        for p in ("beam_start", "beam_end"):
            bc.replace_patch(case, f, p, "type free;")
    pts = [(-RB, 0.2 - 0.01*k, 0) for k in range(20)]
    pts += [(-RB*math.cos(math.pi*k/12), -RB*math.sin(math.pi*k/12), 0)
            for k in range(13)]
    pts += [(RB, 0.01*k, 0) for k in range(1, 21)]
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    i = text.index("centreline\n")
    j = text.index("}", i) + 1
    text = (text[:i] + "centreline\n        {\n            type points;\n"
            "            points (%s);\n        }"
            % " ".join("(%.12g %.12g %.12g)" % p for p in pts) + text[j:])
    text = text.replace("E           1e9;", "E           %s;\n"
                        "            rho         %g;" % (E, rho))
    text = text.replace("penalty     1e10;", "penalty     1e8;")
    text = text.replace("    lineToLine\n", "    pointToPoint\n    {\n"
                        "        minAngle    10;\n"
                        "        law         linearPenalty;\n"
                        "        penalty     1e6;\n    }\n    lineToLine\n",
                        1)
    with open(path, "w") as f:
        f.write(text)
    # Legs at +2 and -1.6 m/s in x, the arc in between, and the drift
    rows = []
    for c in range(n):
        s = (c + 0.5)*L/n
        if s < 0.2:
            vx = 2.0
        elif s > 0.2 + math.pi*RB:
            vx = -1.6
        else:
            vx = 2.0 - 3.6*(1 - math.cos((s - 0.2)/RB))/2
        rows.append((vx + drift[0], drift[1], drift[2]))
    w = open(os.path.join(case, "0", "W")).read()
    head = w[:w.index("dimensions")].replace("object      W;",
                                             "object      U;")
    with open(os.path.join(case, "0", "U"), "w") as f:
        f.write(head + "dimensions [0 1 -1 0 0 0 0];\n\ninternalField"
                " nonuniform List<vector> %d\n(\n%s\n);\n\nboundaryField\n"
                "{\n    beam_start { type free; }\n    beam_end { type free;"
                " }\n    surface { type free; }\n}\n"
                % (n, "\n".join("(%.12g %.12g %.12g)" % v for v in rows)))
    with open(os.path.join(case, "system", "fvSchemes"), "a") as f:
        f.write("\nd2dt2Schemes { default Newmark; }\n")
    return case, rows


def balances(case, U, what):
    """Self-contact rows, penetration, momenta and energy of the run."""
    # The scales of the momenta at the start: sum m |v| and sum m |r| |v|
    # (r the centre of each cell on the U, along its arc length)
    m = rho*math.pi*R**2*L/n
    P = H = 0
    for c, v in enumerate(U):
        s = (c + 0.5)*L/n
        if s < 0.2:
            r = (-RB, 0.2 - s)
        elif s > 0.2 + math.pi*RB:
            r = (RB, s - 0.2 - math.pi*RB)
        else:
            a = (s - 0.2)/RB
            r = (-RB*math.cos(a), -RB*math.sin(a))
        P += m*math.sqrt(sum(x*x for x in v))
        H += m*math.hypot(*r)*math.sqrt(sum(x*x for x in v))
    rows = bc.contacts(case)
    selfRows = [r for r in rows if r["beamA"] == r["beamB"]]
    gmin = min([r["gap"] for r in rows] or [0])
    er = bc.table(case, "energy.dat")
    E = [a + b + c for a, b, c in
         zip(er["kinetic"], er["strain"], er["contact"])]
    dE = max(abs(e - E[0]) for e in E)/E[0]
    dp = max(math.sqrt(sum((er[k][i] - er[k][0])**2
                           for k in ("px", "py", "pz")))
             for i in range(len(E)))
    dh = max(math.sqrt(sum((er[k][i] - er[k][0])**2
                           for k in ("hx", "hy", "hz")))
             for i in range(len(E)))
    check(selfRows and len(selfRows) == len(rows) and -gmin < 0.05*R,
          "%s: %d self-contact rows (beamA = beamB) in %d steps, from t = %s"
          " to %s s; largest penetration %.3g m = %.2f %% of R (limit 5 %%)"
          % (what, len(selfRows), len(set(r["time"] for r in rows)),
             min(r["time"] for r in rows) if rows else "-",
             max(r["time"] for r in rows) if rows else "-",
             -gmin, -100*gmin/R))
    check(dp < 1e-10*P and dh < 1e-8*H,
          "%s: linear momentum constant to %.2e of sum(m|v|) = %.4f N s"
          " (limit 1e-10), angular momentum about the origin to %.2e of"
          " sum(m|r||v|) = %.5f N m s (limit 1e-8)"
          % (what, dp/P, P, dh/H, H))
    check(dE < 0.02,
          "%s: total energy %.6f J at the start, at most %.3f %% off at any"
          " of %d steps (limit 2 %%), %.6f J at t = %g s"
          % (what, E[0], 100*dE, len(E), E[-1], er["time"][-1]))


# A resolved impact: self-contact, momenta and energy kept
case, U = make("selfImpact_E1e6", "1e6", "0.04")
bc.run(case)
balances(case, U, "E = 1e6")

# The soft beam: a new contact found deep, the run stops
case, U = make("selfImpact_E1e4", "1e4", "0.05")
bc.run(case, ("beamMesh",))
log = os.path.join(case, "log.beamContactFoam")
with open(log, "w") as f:
    rc = bc.subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                            stderr=bc.subprocess.STDOUT)
text = open(log).read()
i = text.find("A new line contact")
stop = text[i:text.find("\n", i)] if i >= 0 else ""
last = bc.times(case)[-1]
check(rc == 1 and "FOAM FATAL" in text and "self-contact" in stop
      and "dynamic run" in stop and "time 0.023575" in stop
      and last == "0.02355",
      "E = 1e4: exit %d, last converged state written at t = %s, stop: %s"
      % (rc, last, stop[:160] + " ..."))
balances(case, U, "E = 1e4 up to the stop")
check.done()
