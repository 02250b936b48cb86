#!/usr/bin/env python3
"""Choice between point and line contact: beam2 lies on beam1 (the
perpendicular beams, centre distance 2R - 0.5 mm) and is turned about the
common normal through their contact point from 90 degrees to 0 degrees in
45 steps (both ends on a circle, their rotations following), so that the
crossing becomes a side-by-side line contact. pointToPoint (minAngle 20,
linear penalty 1e6 N/m) and lineToLine (maxAngle 10, linear penalty
1e7 N/m^2, two-half-pass) are both given.

Checked on contacts.dat at every converged step:
- the contact is never lost: every step has at least one active contact;
- never counted twice: no step has both a point and a line contact;
- the formulation changes once, from point to line, and the point contact
  holds down to maxAngle (the hysteresis band between maxAngle and
  minAngle keeps the kind a contact has);
- at 0 degrees the two half passes carry equal total forces within 1 %
  (each beam is slave once; the beams are symmetric). (The contact then
  lies near the held ends only: the beams bend apart in the middle under
  the line force of the 0.5 mm overlap.)"""

import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("contactFormulation")
R = 5.642e-3
y0 = 2*R - 5e-4
steps = 45
case = bc.prepare("pointContact/perpendicularBeams", "contactFormulation", [
    ("system/controlDict", "endTime", 1),
    ("system/controlDict", "deltaT", 1.0/steps),
    ("system/controlDict", "writeInterval", steps)])
path = os.path.join(case, "constant", "beamProperties")
text = open(path).read()
assert "start       (0 1.1284e-2 -0.5);" in text
text = text.replace("start       (0 1.1284e-2 -0.5);",
                    "start       (0 %.10g -0.5);" % y0)
# the 0.5 mm overlap of the start is deliberate
text, n = re.subn(r"pointToPoint\s*\{[^}]*\}",
                  "pointToPoint { minAngle 20; law linearPenalty;"
                  " penalty 1e6; }"
                  "\n    lineToLine { maxAngle 10; law linearPenalty;"
                  " penalty 1e7; passes twoHalfPass; }"
                  "\n    allowInitialOverlap yes;", text)
assert n == 1, "no pointToPoint entry in the tutorial"
open(path, "w").write(text)

# beam2's ends: the direction turns from z to x (rotation about y by phi)
rows_W = {"start": [], "end": []}
rows_T = []
for i in range(steps + 1):
    t = i/steps
    phi = 0.5*math.pi*t
    d = (math.sin(phi), 0, math.cos(phi))
    for end, sign in (("start", -1), ("end", 1)):
        p = [sign*0.5*c for c in d]
        p0 = [0, 0, sign*0.5]
        rows_W[end].append("(%.12g (%.12g 0 %.12g))"
                           % (t, p[0] - p0[0], p[2] - p0[2]))
    rows_T.append("(%.12g (0 %.12g 0))" % (t, phi))
for end in ("start", "end"):
    bc.replace_patch(case, "W", "beam2_" + end,
                     "type fixedDisplacement; displacement table (%s);"
                     % " ".join(rows_W[end]))
    bc.replace_patch(case, "Theta", "beam2_" + end,
                     "type fixedRotation; rotation table (%s);"
                     % " ".join(rows_T))
bc.run(case)

rows = bc.contacts(case)
times = sorted(set(r["time"] for r in rows))
kinds = []
for t in times:
    k = set(r["type"] for r in rows if r["time"] == t)
    kinds.append(k)
check(len(times) == steps, "an active contact at every one of the %d steps:"
      " %d steps with contact" % (steps, len(times)))
both = [t for t, k in zip(times, kinds) if len(k) > 1]
check(not both, "never point and line contact at once: %d steps with both"
      % len(both))
seq = [min(k) for k in kinds]
changes = [i for i in range(1, len(seq)) if seq[i] != seq[i - 1]]
switch = times[changes[0]] if changes else None
angle = 90*(1 - switch) if switch is not None else None
check(len(changes) == 1 and seq[0] == "point" and seq[-1] == "line"
      and angle is not None and angle <= 10 + 90.0/steps,
      "one change, point to line, at t = %s (crossing angle %s degrees;"
      " the point contact holds to maxAngle 10)"
      % (switch, "%.1f" % angle if angle is not None else "-"))

last = [r for r in rows if r["time"] == times[-1]]
byslave = {}
for r in last:
    byslave[r["beamA"]] = byslave.get(r["beamA"], 0) + r["force"]
f1, f2 = byslave.get("beam1", 0), byslave.get("beam2", 0)
cells = len(set((r["beamA"], r["cellA"]) for r in last))
check(f1 > 0 and abs(f1 - f2) < 0.01*max(f1, f2),
      "at 0 degrees: slave beam1 carries %.6g N, slave beam2 %.6g N"
      " (within 1 %%), on %d slave cells" % (f1, f2, cells))
check.done()
