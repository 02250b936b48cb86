#!/usr/bin/env python3
"""The 5 x 5 net (tutorials/pointContact/net5x5, makeNet's defaults) with
inertia: its motion made slow against the beams' lowest frequency gives
the quasi-static contact forces (issue 20). Then the issue's 20 x 20 net,
set up as bench/dynamics runs it (netStatic, netDynamic): the same
400 contacts at the end and every contact force within 1 % of the
quasi-static one (measured 2.9e-6).

Quasi-static: the tutorial's case, 100 steps to t = 1. Dynamic: the same
case with steel's density rho = 7850 kg/m^3 (addInertia, next to makeNet):
the lowest bending frequency of its beams held at both ends, omega_1 =
(4.73/L)^2 sqrt(EI/(rho A)) = 200.9 rad/s (the 1.2 m weaving beams; the
0.9 m fixed ones 357 rad/s), a period T_1 = 0.0313 s. The ends move along
makeNet's path over t = 0 ... 1 s = 32 T_1 on the C2 ramp tau = s -
sin(2 pi s)/(2 pi) (no jump of velocity or acceleration at the start and
the end); the shortest time between two crossings of a leading end, at
the ramp's peak speed, is 0.075 s = 2.4 T_1. deltaT = 0.002 s = T_1/15.6
resolves the lowest mode. generalisedAlpha 0.5 damps what the time step
does not resolve: the contact springs (p_n = 5e7 N/m on about 0.1 m of
beam, sqrt(p_n/m) ~ 3e4 rad/s, omega dt ~ 60) and the short spans between
the crossings; no Rayleigh damping (no force that the quasi-static run
lacks). Measured (2026-12-23): every contact force within 0.001 % of the
quasi-static one; the same with Newmark (rho_inf = 1, nothing damped)
13.5 %, with Newmark and Rayleigh damping (mass 20/s) 9.1 %, (stiffness
1e-4 s) 8.0 %: the contact and short-span vibrations that the impacts of
the crossings excite are what a dissipative scheme must remove.

Checks:
- both runs reach the end with the 25 contacts of the weave;
- the run has inertia: at t = 0.5, the ramp's peak speed 2 D/T = 2 m/s,
  the kinetic energy (energy.dat) is at least 99 % of that of the weaving
  beams' translation, 1/2 (5 rho A L_w) (2 m/s)^2 = 7.40 J (every point of
  an axially stiff weaving beam moves at least at the speed of its ends;
  1 % for their axial strains), and less than 1.5 times it (the
  up-and-down motion of the weave adds a few per cent: 7.63 J measured);
- every contact force at t = 1 (contacts.dat: fx fy fz) within 1 % of the
  quasi-static one, |f_dyn - f_qs|/|f_qs| (the issue's tolerance)."""

import math
import os
import subprocess
import sys
from importlib.machinery import SourceFileLoader
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

NET = os.path.join(bc.TOP, "tutorials", "pointContact", "net5x5")
check = bc.Check("dynamicNet")


def last_forces(case):
    """{(beamA, beamB): (fx, fy, fz)} of the last row time of contacts.dat,
    and that time."""
    rows = bc.contacts(case)
    t = rows[-1]["time"]
    return t, {(r["beamA"], r["beamB"]): (r["fx"], r["fy"], r["fz"])
               for r in rows if r["time"] == t}


static = bc.prepare("pointContact/net5x5", "dynamicNet_static")
bc.run(static)
dynamic = bc.prepare("pointContact/net5x5", "dynamicNet_inertia")
out = subprocess.check_output([sys.executable,
                               os.path.join(NET, "addInertia"), dynamic,
                               "--duration", "1", "--deltaT", "0.002",
                               "--scheme", "generalisedAlpha 0.5"],
                              universal_newlines=True)
print(out.strip())
bc.run(dynamic)

ts, fs = last_forces(static)
td, fd = last_forces(dynamic)
check(ts == 1 and td == 1 and len(fs) == 25 and set(fs) == set(fd),
      "both runs reach t = 1 with the same 25 contacts (quasi-static: t = "
      "%g, %d; dynamic: t = %g, %d)" % (ts, len(fs), td, len(fd)))

energy = bc.table(dynamic, "energy.dat")
rhoA = 7850*math.pi*0.005**2
translation = 0.5*(5*rhoA*1.2)*2.0**2
i5 = min(range(len(energy["time"])), key=lambda i: abs(energy["time"][i]
                                                        - 0.5))
kinetic = energy["kinetic"][i5]
check(energy["time"][i5] == 0.5 and 0.99 <= kinetic/translation < 1.5,
      "the run has inertia: kinetic energy at t = %g s %.3f J, the weaving "
      "beams' translation at 2 m/s %.3f J (ratio %.3f, limits 0.99 .. 1.5)"
      "; largest %.3f J; %d steps" % (energy["time"][i5], kinetic,
                                      translation, kinetic/translation,
                                      max(energy["kinetic"]),
                                      len(energy["time"])))

worst, worstPair = 0.0, None
errors = []
for pair, f in fs.items():
    g = fd.get(pair, (float("nan"),)*3)
    e = math.sqrt(sum((a - b)**2 for a, b in zip(f, g))) \
        / math.sqrt(sum(a*a for a in f))
    errors.append(e)
    if not e <= worst:
        worst, worstPair = e, pair
errors.sort()
check(worst < 0.01,
      "every contact force at t = 1 within 1 %% of the quasi-static one: "
      "largest |f_dyn - f_qs|/|f_qs| %.2e (%s-%s), median %.2e; forces "
      "%.0f .. %.0f N" % (worst, worstPair[0] if worstPair else "-",
                          worstPair[1] if worstPair else "-",
                          errors[len(errors)//2],
                          min(math.sqrt(sum(a*a for a in f))
                              for f in fs.values()),
                          max(math.sqrt(sum(a*a for a in f))
                              for f in fs.values())))

# The case: the 20 x 20 net as bench/dynamics runs it (netStatic,
# netDynamic: steel, the motion over T = 10 s = 39 of the weaving beams'
# lowest periods, deltaT = T_1/16, generalisedAlpha 0.5, adjustTimeStep)
bench = SourceFileLoader("benchDynamics", os.path.join(
    bc.TOP, "bench", "dynamics")).load_module()
bench.RUN = os.path.join(bc.RUN, "dynamicNet_20x20")
big = {}
for dyn in (False, True):
    case = bench.net(20, dyn)
    subprocess.check_call(["beamMesh", "-case", case],
                          stdout=subprocess.DEVNULL)
    bc.run(case, apps=("beamContactFoam",))
    big[dyn] = bench.forces(case)
T = bench.netTiming(20)[0]
qs, dy = big[False], big[True]
errors = sorted(
    math.sqrt(sum((a - b)**2 for a, b in zip(f, dy[k])))
    / math.sqrt(sum(a*a for a in f)) if k in dy else float("inf")
    for k, f in qs.items())
check(len(qs) == 400 and set(qs) == set(dy) and errors[-1] < 0.01,
      "20 x 20 net with inertia (motion over T = %g s): the same %d "
      "contacts as the quasi-static run at its end, every contact force "
      "within 1 %% of the quasi-static one at t = 1: largest "
      "|f_dyn - f_qs|/|f_qs| %.2e, median %.2e"
      % (T, len(dy), errors[-1], errors[len(errors)//2]))
check.done()
