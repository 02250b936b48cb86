#!/usr/bin/env python3
"""A clamped-clamped beam shortened along its axis stops at its buckling
load (project issue 18).

Case: from tutorials/beams/simplySupported: L = 1 m, R = 0.01 m, E = 1e7 Pa,
nu = 0, 80 cells; both ends clamped (fixedDisplacement, fixedRotation), the
end x = L moved along -x by a table so that the axial force of the straight
beam would reach 1.2 P_cr at t = 1 (u = 1.2 P_cr L/EA), in 500 steps (0.24 %
of P_cr a step). I3 = 2 I2 (scaleI3 2): the lowest buckling mode is single
(bending about d2). A round section buckles in two planes at once, a double
eigenvalue, which leaves the sign of det(J) as it was: the detection does
not see it (loadStepControl.H).

Closed form (Timoshenko beam, shear coefficient k = 1 of beamSection,
C_N = diag(EA, kGA, kGA)): P_E = 4 pi^2 E I2/L^2 (clamped-clamped), with the
shear correction P_cr = P_E/(1 + P_E/kGA) (0.2 % here). The sign of det of
the tangent at a converged state is read from the next step's predictor,
so with stopAtCriticalPoints yes the run stops (exit status 1, with the
critical-point message) at the
first converged state past the critical point, naming the state before;
both axial forces must lie within 1 % of P_cr.

Where the tolerance comes from: mesh study (buckling.py nCells steps, 2000
steps of 0.06 % of P_cr; 2026-12-23), critical force of the discrete beam
between the two states named, relative to P_cr:
      nCells        20             40             80            160
      bracket  +1.76..1.82 %  +0.50..0.56 %  +0.20..0.26 %  +0.08..0.14 %
second order (20 -> 40 -> 80 cells: differences in a ratio 4) towards about
+0.05 %, the shortening of the beam by the axial strain (1e-3) that the
formula leaves out. At 40 cells the discrete load is 0.5 % above P_cr, and
the state past it up to a step further: too close to 1 %; at 80 cells
0.23 %, and the stopped state +0.32 % with 500 steps.

Without it (the default) the run goes on along the straight (unstable)
path to t = 1, and the log warns of the critical point.

Usage: buckling.py [nCells [steps]] (default 80 500), for the mesh study."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("buckling")

L, R, E, nu = 1.0, 0.01, 1e7, 0.0
nCells = int(sys.argv[1]) if len(sys.argv) > 1 else 80
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 500
G = E/(2*(1 + nu))
A = math.pi*R**2
I2 = math.pi*R**4/4
EA, EI, kGA = E*A, E*I2, 1.0*G*A
PE = 4*math.pi**2*EI/L**2
Pcr = PE/(1 + PE/kGA)
u = 1.2*Pcr*L/EA


def case(name, stop=True):
    c = bc.prepare("beams/simplySupported", "buckling_" + name, [
        ("constant/beamProperties", "nCells", str(nCells)),
        ("constant/beamProperties", "radius", repr(R)),
        ("constant/beamProperties", "lineLoad",
         "table ((0 (0 0 0)) (1 (0 0 0)))"),
        ("system/controlDict", "deltaT", repr(1.0/steps)),
        ("system/controlDict", "writeInterval", str(steps)),
        ("system/fvSolution", "residualTolerance", "1e-8"),
    ])
    props = os.path.join(c, "constant", "beamProperties")
    with open(props) as f:
        text = f.read()
    text = text.replace("radius      %r;" % R,
                        "radius      %r;\n            scaleI3     2;" % R)
    with open(props, "w") as f:
        f.write(text)
    if stop:
        sol = os.path.join(c, "system", "fvSolution")
        with open(sol) as f:
            text = f.read()
        assert "maxIterations" in text
        with open(sol, "w") as f:
            f.write(text.replace("maxIterations",
                                 "stopAtCriticalPoints yes;\n    maxIterations"))
    bc.replace_patch(c, "W", "beam_end",
                     "type fixedDisplacement; displacement table "
                     "((0 (0 0 0)) (1 (%r 0 0)));" % -u)
    for end in ("beam_start", "beam_end"):
        bc.replace_patch(c, "Theta", end,
                         "type fixedRotation; rotation constant (0 0 0);")
    bc.run(c, apps=("beamMesh",))
    with open(os.path.join(c, "log.beamContactFoam"), "w") as log:
        rc = subprocess.call(["beamContactFoam", "-case", c], stdout=log,
                             stderr=subprocess.STDOUT)
    with open(os.path.join(c, "log.beamContactFoam")) as f:
        return c, rc, f.read()


c, rc, log = case("stop")
flat = " ".join(log.split())
check(rc == 1 and "Critical point" in flat and "Beam beam carries the"
      " largest compressive axial force" in flat and "imperfection" in flat,
      "the run stops (exit %d, expected 1) with the critical-point message"
      " naming the beam and what helps" % rc)

m = re.search(r"compressive axial force, (\S+) N at time (\S+) \(beam beam,"
              r" (\S+) N at time (\S+)\)", flat)
check(m is not None, "the message gives the axial force at both states")
NAfter, tAfter, NBefore, tBefore = (float(x) for x in m.groups())

last = bc.times(c)[-1]
forces = bc.read_field(os.path.join(c, last, "beamForce"))["internalField"]
N = max(-f[0] for f in forces)
err, errBefore = (N - Pcr)/Pcr, (NBefore - Pcr)/Pcr
print("P_E = 4 pi^2 EI/L^2 = %.6f N, kGA = %.3f N, P_cr = P_E/(1 + P_E/kGA)"
      " = %.6f N" % (PE, kGA, Pcr))
print("critical point between time %g (%.6f N, %+.3e) and %g (%.6f N,"
      " %+.3e); written: time %s, %.6f N" % (tBefore, NBefore, errBefore,
                                            tAfter, NAfter, err, last, N))
check(float(last) == tAfter and abs(N - NAfter) < 1e-9*Pcr
      and tAfter - tBefore < 1.5/steps,
      "the last converged state written (time %s, %.9f N) is the later one"
      " named, one step after the other" % (last, N))
check(abs(err) < 0.01 and abs(errBefore) < 0.01,
      "axial force at the last converged state %.6f N and at the state"
      " before %.6f N, P_cr %.6f N: rel. differences %+.3e, %+.3e (limit"
      " 1 %%)" % (N, NBefore, Pcr, err, errBefore))

c2, rc2, log2 = case("goOn", stop=False)
warned = "Critical point" in " ".join(log2.split())
check(rc2 == 0 and bc.times(c2)[-1] == "1" and warned,
      "without stopAtCriticalPoints (default no): the run goes on to t = 1"
      " (exit %d, last time %s) with the critical point warned of: %s"
      % (rc2, bc.times(c2)[-1], warned))

check.done()
