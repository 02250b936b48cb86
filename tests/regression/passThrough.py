#!/usr/bin/env python3
"""Pass-through within one step that the search never sees (issue 18).

- Beams: the perpendicular beams (tutorials/pointContact/perpendicularBeams,
  R = 5.642 mm), beam2 started 5 cm above beam1 (beyond the radii and
  searchDistance) and pushed 0.2 m down through it. In one fixed step: a
  pass-through stop (exit 1, FOAM FATAL ERROR, the message names both
  beams and 'within the step'); with adjustTimeStep from the same single
  step: cut back until the contact is caught, and the contact force at
  t = 1 within 1 % of the run of 100 fixed steps.
- Surfaces: a simply supported beam (tutorials/beams/simplySupported,
  R = 0.05 m, its ends then both prescribed) moved down by 0.18 m onto a
  drum whose top is 5 cm below it: the same stop in one step, and with
  adjustTimeStep the force on the drum (surfaceForces.dat) at t = 1 within
  1 % of 100 fixed steps. The whole beam moved 0.4 m through a plane 10 cm
  below it in one step (no cell centre within the search of the plane
  after the step): the stop names the crossing found by the sweep.
  (A beam that passes clear through a cylinder within one step ends on
  its outside again: the sweep, which compares the sides of the cell
  centres at both ends of the step, cannot see that.)"""

import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("passThrough")


def solve(case):
    bc.run(case, apps=("beamMesh",))
    log = os.path.join(case, "log.beamContactFoam")
    with open(log, "w") as f:
        rc = subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                             stderr=subprocess.STDOUT)
    return rc, open(log).read()


def replace(path, old, new):
    text = open(path).read()
    assert old in text, "%s not in %s" % (old, path)
    open(path, "w").write(text.replace(old, new))


def steps(case, mode):
    path = os.path.join(case, "system", "controlDict")
    bc.set_entry(path, "endTime", 1)
    bc.set_entry(path, "deltaT", 0.01 if mode == "hundred" else 1)
    bc.set_entry(path, "writeControl", "adjustableRunTime")
    bc.set_entry(path, "writeInterval", 1)
    if mode == "adjust":
        replace(path, "\ndeltaT", "\nadjustTimeStep yes;\ndeltaT")


def beams(mode):
    case = bc.prepare("pointContact/perpendicularBeams", "pushBeams_" + mode)
    replace(os.path.join(case, "constant", "beamProperties"),
            "start       (0 1.1284e-2 -0.5);", "start       (0 0.061284 -0.5);")
    replace(os.path.join(case, "0", "W"),
            "table ((0 (0 0 0)) (6 (0 -0.12 0)))",
            "table ((0 (0 0 0)) (1 (0 -0.2 0)))")
    steps(case, mode)
    return case


def surface(mode):
    """The simply supported beam with both ends moved down 0.18 m onto a
    drum (radius 0.1 m, its axis along z 0.2 m below the middle: the top
    5 cm below the beam)."""
    case = bc.prepare("beams/simplySupported", "pushSurface_" + mode)
    path = os.path.join(case, "constant", "beamProperties")
    text = open(path).read().rstrip()
    text += ("\ncontact { pairs none; surfaces { drum { type cylinder;"
             " point (0.5 -0.2 0); axis (0 0 1); radius 0.1;"
             " law linearPenalty; penalty 1e5; } } }\n")
    open(path, "w").write(text)
    bc.set_entry(path, "lineLoad", "constant (0 0 0)")
    bc.set_entry(os.path.join(case, "system", "fvSolution"),
                 "residualTolerance", "1e-6")
    down = "table ((0 (0 0 0)) (1 (0 -0.18 0)))"
    bc.replace_patch(case, "W", "beam_start",
                     "type fixedDisplacement; displacement %s;" % down)
    bc.replace_patch(case, "W", "beam_end",
                     "type fixedDisplacement; displacement %s;" % down)
    steps(case, mode)
    return case
def force(case):
    return bc.table(case, "contactSummary.dat")["maxForce"][-1]


def plane(case):
    """|F| on the surface at the last step (surfaceForces.dat: time surface
    fx fy fz mx my mz)."""
    header, rows = bc.per_step(case, "surfaceForces.dat")
    return sum(float(x)**2 for x in rows[-1][2:5])**0.5



for name, make, measure in (("beams", beams, force), ("surface", surface,
                                                       plane)):
    rc, log = solve(make("one"))
    stop = "pass-through" in log and ("within the step" in log
                                      or "before the search saw" in log)
    check(rc == 1 and stop and "FOAM FATAL" in log,
          "%s, one fixed step: exit %d, pass-through stop named: %s"
          % (name, rc, stop))
    m = re.search(r"FOAM FATAL ERROR: *\n([^\n]*)", log)
    print("      %s" % (m.group(1)[:200] if m else "(no message)"))
    case = make("hundred")
    rc, log = solve(case)
    reference = measure(case) if rc == 0 else float("nan")
    case = make("adjust")
    rc2, log = solve(case)
    value = measure(case) if rc2 == 0 else float("nan")
    cuts = len(re.findall(r"Cut back", log))
    check(rc == 0 and rc2 == 0 and reference > 0
          and abs(value - reference) <= 0.01*reference,
          "%s, adjustTimeStep from one step: %d cut-back(s), force at t = 1"
          " %.6g N against %.6g N with 100 fixed steps (within 1 %%)"
          % (name, cuts, value, reference))

# The whole beam moved 0.4 m down through a plane 10 cm below it in one
# step: after the step no cell centre is within the search of the plane,
# only the sweep (the side of each cell centre at both ends of the step)
# sees the crossing
case = surface("plane")
path = os.path.join(case, "constant", "beamProperties")
text = open(path).read()
text = re.sub(r"drum \{[^}]*\}", "floor { type plane; point (0 -0.15 0);"
              " normal (0 1 0); law linearPenalty; penalty 1e5; }", text)
open(path, "w").write(text)
for end in ("start", "end"):
    bc.replace_patch(case, "W", "beam_" + end,
                     "type fixedDisplacement; displacement"
                     " table ((0 (0 0 0)) (1 (0 -0.4 0)));")
rc, log = solve(case)
check(rc == 1 and "pass-through within the step" in log
      and "surface floor" in log,
      "the beam moved 0.4 m through a plane in one step: exit %d, the sweep"
      " names the crossing: %s" % (rc, "pass-through within the step" in log))

check.done()
