#!/usr/bin/env python3
"""Coulomb friction on a rigid surface: a free beam (2 m, 20 cells,
R = 0.02 m) lying across a plane tilted by alpha (normal
(-sin a, 0, cos a)) under its own weight w = 50 N/m (lineLoad, ramped over
5 steps), linearPenalty 2e5 N/m^2, coulomb mu = 0.5, eps_T = 1e5 N/m^2.

- tan(alpha) < mu (alpha = 20 deg, tan = 0.364): the beam sticks. Each
  cell carries w sin(a) along the slope by the stick spring and w cos(a)
  by the penalty, so every cell moves by w sin(a)/eps_T down the slope and
  w cos(a)/p_n into the plane (less the micrometre it starts in it)
  (a rigid translation: no bending; the
  twist, which the contact forces through the centreline do not hold, is
  held by fixedTwist at one end), within
  1e-6 relative (the model is linear in these: the normal does not turn);
  no contact slips; the tangential force of each row is w sin(a) L_C
  within 1e-6.
- tan(alpha) > mu (alpha = 30 deg, tan = 0.577): no equilibrium; the run
  stops at its first step with exit status 1 and a message naming the
  contacts sliding on the Coulomb cone and "no equilibrium with friction
  on this path".
- Restart: the stick case stopped at t = 0.6 and restarted reproduces the
  straight run's W to 1e-8 relative (stick points x0, ft0 included).
- With inertia (Newmark, rho = w/(A g), the weight ramped over 0.05 s,
  dt = 5e-4 s) the 30 deg case slides: the mean velocity down the slope
  grows at g (sin a - mu cos a) = 0.657 m/s^2 within 1 % (least squares
  over t = 0.1 .. 0.4: the normal penalty's oscillation, about 0.03 s,
  averages out; friction is linear in the normal force while it slides;
  frictionless it would be g sin a = 4.9 m/s^2)."""

import math
import os
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("surfaceFriction")
W, PN, MU, EPS, R, L, N = 50.0, 2e5, 0.5, 1e5, 0.02, 2.0, 20

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    object      %s;
}
"""


def make_case(name, alpha_deg):
    a = math.radians(alpha_deg)
    n = (-math.sin(a), 0.0, math.cos(a))
    case = bc.prepare("friction/stickSlip", name)
    shutil.rmtree(os.path.join(case, "0"))
    os.makedirs(os.path.join(case, "0"))
    # (a micrometre into the plane: the contacts are active from the start)
    start = "(%.17g 0 %.17g)" % ((R - 1e-6)*n[0], (R - 1e-6)*n[2])
    with open(os.path.join(case, "constant/beamProperties"), "w") as f:
        f.write(HEADER % ("dictionary", "beamProperties"))
        f.write("""
beams
{
    bar
    {
        nCells      %d;
        centreline { type straightLine; start %s; direction (0 1 0);
            length %g; orientation (1 0 0); }
        crossSection { radius %g; }
        material { E 1e11; nu 0.3; }
        lineLoad    table ((0 (0 0 0)) (1 (0 0 %g)));
    }
}

contact
{
    pairs           none;
    searchDistance  %g;
    surfaces
    {
        slope
        {
            type        plane;
            point       (0 0 0);
            normal      (%.17g 0 %.17g);
            law         linearPenalty;
            penalty     %g;
            friction { law coulomb; mu %g; penalty %g; }
        }
    }
}
""" % (N, start, L, R, -W, R, n[0], n[2], PN, MU, EPS))
    for field, dims in (("W", "[0 1 0 0 0 0 0]"), ("Theta", "[0 0 0 0 0 0 0]")):
        with open(os.path.join(case, "0", field), "w") as f:
            f.write(HEADER % ("volVectorField", field))
            # (the twist, which no contact force holds, held at one end)
            first = "free" if field == "W" else "fixedTwist"
            f.write("dimensions %s;\ninternalField uniform (0 0 0);\n"
                    "boundaryField\n{\n    bar_start { type %s; }\n"
                    "    bar_end { type free; }\n    surface { type free; }\n"
                    "}\n" % (dims, first))
    cd = os.path.join(case, "system/controlDict")
    bc.set_entry(cd, "endTime", "1")
    bc.set_entry(cd, "deltaT", "0.2")
    bc.set_entry(cd, "writeInterval", "1")
    return case, a, n


# Stick: tan 20 deg < mu
case, a, n = make_case("surfaceFriction_stick", 20)
bc.run(case)
t_up = (math.cos(a), 0.0, math.sin(a))
# (from the start 1e-6 m deep to the gap -w cos(a)/p_n)
expect = [-(W*math.sin(a)/EPS)*t_up[i] - (W*math.cos(a)/PN - 1e-6)*n[i]
          for i in range(3)]
w = bc.read_field(os.path.join(case, "1", "W"))["internalField"]
scale = math.sqrt(sum(x*x for x in expect))
worst = max(max(abs(c[i] - expect[i]) for i in range(3)) for c in w)/scale
check(len(w) == N and worst <= 1e-6,
      "tan(alpha) = %.3f < mu = %g: every cell moved by the stick and the "
      "penalty, (%.6e %.6e %.6e) m: largest difference %.2e relative "
      "(limit 1e-6)" % (math.tan(a), MU, expect[0], expect[1], expect[2],
                        worst))
rows = [r for r in bc.contacts(case) if abs(r["time"] - 1) < 1e-9]
ft = W*math.sin(a)*L/N
worst_ft = max(abs(math.sqrt(r["ftx"]**2 + r["fty"]**2 + r["ftz"]**2) - ft)
               for r in rows)/ft
check(len(rows) == N and all(r["slip"] == 0 for r in rows)
      and worst_ft <= 1e-6,
      "%d cells stick at t = 1, tangential force w sin(a) L_C = %.6g N "
      "within %.2e (limit 1e-6)" % (len(rows), ft, worst_ft))

# Restart at t = 0.6
part, _, _ = make_case("surfaceFriction_restart", 20)
cd = os.path.join(part, "system/controlDict")
bc.set_entry(cd, "endTime", "0.6")
bc.run(part)
bc.set_entry(cd, "endTime", "1")
bc.set_entry(cd, "startFrom", "latestTime")
bc.run(part, apps=("beamContactFoam",))
w2 = bc.read_field(os.path.join(part, "1", "W"))["internalField"]
worst = max(max(abs(p[i] - q[i]) for i in range(3))
            for p, q in zip(w, w2))/scale
check(len(w2) == N and worst <= 1e-8,
      "restart at t = 0.6 = straight run: largest difference %.2e of the "
      "displacement (limit 1e-8)" % worst)

# Slide: tan 30 deg > mu
case, a, n = make_case("surfaceFriction_slide", 30)
subprocess.call(["beamMesh", "-case", case], stdout=subprocess.DEVNULL,
                stderr=subprocess.STDOUT)
with open(os.path.join(case, "log.beamContactFoam"), "w") as log:
    rc = subprocess.call(["beamContactFoam", "-case", case], stdout=log,
                         stderr=subprocess.STDOUT)
text = open(os.path.join(case, "log.beamContactFoam")).read()
joined = " ".join(text.split())
named = "no equilibrium with friction on this path" in joined \
    and "slide on the Coulomb cone" in joined
written = [d for d in bc.times(case) if d != "0"]
check(rc == 1 and named,
      "tan(alpha) = %.3f > mu = %g: exit %d, message %s, times written %s"
      % (math.tan(a), MU, rc, "names the sliding contacts and 'no "
         "equilibrium with friction'" if named else "MISSING", written))


# Slide with inertia: the same 30 deg slope in a dynamic run (Newmark,
# rho = w/(A g), the weight ramped over 0.05 s, dt = 5e-4 s to t = 0.4)
case, a, n = make_case("surfaceFriction_dynamicSlide", 30)
G = 9.81
rho = W/(math.pi*R**2*G)
bp = os.path.join(case, "constant/beamProperties")
text = open(bp).read()
for old, new in (
    ("material { E 1e11; nu 0.3; }",
     "material { E 1e11; nu 0.3; rho %.17g; }" % rho),
    ("lineLoad    table ((0 (0 0 0)) (1 (0 0 %g)));" % -W,
     "lineLoad    table ((0 (0 0 0)) (0.05 (0 0 %g)) (10 (0 0 %g)));"
     % (-W, -W)),
):
    assert old in text, old
    text = text.replace(old, new)
open(bp, "w").write(text)
with open(os.path.join(case, "system/fvSchemes"), "a") as f:
    f.write("\nd2dt2Schemes { default Newmark; }\n")
cd = os.path.join(case, "system/controlDict")
bc.set_entry(cd, "endTime", "0.4")
bc.set_entry(cd, "deltaT", "0.0005")
bc.set_entry(cd, "writeInterval", "20")
bc.run(case)
down = (-math.cos(a), 0.0, -math.sin(a))
samples = []
for d in bc.times(case):
    if d != "0" and float(d) >= 0.1:
        U = bc.read_field(os.path.join(case, d, "U"))["internalField"]
        samples.append((float(d), sum(sum(u[i]*down[i] for i in range(3))
                                      for u in U)/len(U)))
mt = sum(s[0] for s in samples)/len(samples)
mv = sum(s[1] for s in samples)/len(samples)
acc = sum((s[0] - mt)*(s[1] - mv) for s in samples) \
    / sum((s[0] - mt)**2 for s in samples)
ref = G*(math.sin(a) - MU*math.cos(a))
check(abs(acc/ref - 1) < 0.01,
      "tan(alpha) = %.3f > mu = %g with inertia (Newmark): it slides with "
      "%.6g m/s^2 down the slope (least squares of the mean velocity, "
      "t = 0.1 .. 0.4, %d times) against g (sin a - mu cos a) = %.6g: "
      "%+.2e (limit 1 %%)" % (math.tan(a), MU, acc, len(samples), ref,
                              acc/ref - 1))

# A cable laid onto a seabed with friction (tutorials/surfaceContact/
# cableOnSeabed with coulomb mu = 0.3, eps_T = 2e5 N/m^2): at the start its
# contacts touch without normal force (a cone of radius zero), which is no
# sign of a path without equilibrium (before, the start stopped with "200
# of the 200 contacts with friction slide on the Coulomb cone"). The run
# reaches its end, and every row of contacts.dat is inside or on the cone,
# |f_T| <= mu f_N (1e-9 of the largest normal force), with rows that
# stick and rows that slide.
case = bc.prepare("surfaceContact/cableOnSeabed", "surfaceFriction_seabed")
bp = os.path.join(case, "constant", "beamProperties")
with open(bp) as f:
    text = f.read()
old = "            penalty     2e5;"
assert text.count(old) == 1, old
text = text.replace(old, old + "\n            friction { law coulomb; mu 0.3;"
                    " penalty 2e5; }")
with open(bp, "w") as f:
    f.write(text)
bc.run(case)
rows = bc.contacts(case)
fmax = max(r["force"] for r in rows)
excess = max(math.sqrt(r["ftx"]**2 + r["fty"]**2 + r["ftz"]**2)
             - 0.3*r["force"] for r in rows)
slide = sum(1 for r in rows if r["slip"] == 1)
check(bc.times(case)[-1] == "1" and excess <= 1e-9*fmax
      and 0 < slide < len(rows),
      "cable laid onto a seabed with friction (mu = 0.3): runs to t = %s; "
      "%d contact rows, %d sliding, %d sticking; largest |f_T| - mu f_N "
      "%.1e N (limit 1e-9 of the largest normal force %.1f N)"
      % (bc.times(case)[-1], len(rows), slide, len(rows) - slide, excess,
         fmax))

check.done()
