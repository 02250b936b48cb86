#!/usr/bin/env python3
"""Automatic load-step control (adjustTimeStep yes, loadStepControl.H).

  rollUp:    the full roll-up asked for in one step (deltaT 1, written at
             t = 1 only): it must cut back by itself, reach t = 1 and still
             close the circle to 1e-4 L; every cut-back is a comment line of
             newton.dat.
  follower:  the follower load (40 cells) asked for in 10 steps reaches
             134 kN on the curve of the shipped 1000-step run: every tip
             position lies within 1e-3 m of that curve (both are converged
             states of the same discrete problem; the 1000-step curve,
             taken as straight between its steps, is itself accurate to
             about 1e-4 m) and ends within 1e-6 m of its end point. With
             writeInterval 0.3 (adjustableRunTime) the written times are
             exactly 0.3, 0.6, 0.9 and 1 (names and uniform/time values).
  restart:   the follower run restarted from 0.6: the steps after 0.6
             (times and deltaT in newton.dat) and the end state equal those
             of the straight run (1e-9 m: the restart reads fields written
             with 12 digits).
  twist:     a clamp turned by 2 pi about the beam axis in one requested
             step (the other end clamped): the step is shortened to turns
             of maxRotationStep (pi/4) and the twist is 2 pi x/L in every
             cell (1e-9 rad); with adjustTimeStep no the same case stops
             with a message (the turn of 2 pi in one step would be lost).
  maxDeltaT: the follower load from deltaT 0.001 (the shipped step) with
             adjustTimeStep and no maxDeltaT: no step exceeds the
             documented default 10 deltaT = 0.01 (steps spread evenly
             onto endTime may be a little shorter: the largest must lie
             in [0.009, 0.01]); without the bound (maxDeltaT 1, the old
             default) the steps grow to 0.054 (printed). Restarted from
             its first written time (the restart's Time has the last
             step as deltaT; the default comes from controlDict's) it
             takes the straight run's steps (written at 0.4 and 0.8,
             adjustableRunTime: a restart starts from the time of the
             directory name, which with timeStep control and
             timePrecision 6 is not the time to the last digit).
  minStep:   maxIterations 2 (no step converges): the run halves the step
             down to minDeltaT, then stops with exit 1, says why and leaves
             0/ unchanged."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

L = 10.0
check = bc.Check("loadStepControl")


def add_entries(case, path, text):
    """Append entries to a dictionary file of the case."""
    with open(os.path.join(case, path), "a") as f:
        f.write("\n" + text + "\n")


def adjustable(case, writeInterval):
    add_entries(case, "system/controlDict", "adjustTimeStep yes;")
    bc.set_entry(os.path.join(case, "system/controlDict"), "writeControl",
                 "adjustableRunTime")
    bc.set_entry(os.path.join(case, "system/controlDict"), "writeInterval",
                 writeInterval)


def newton_rows(case, start="0"):
    """Rows (time, iterations, deltaT, cutBacks) and cut-back lines of
    newton.dat."""
    rows, cuts = [], []
    with open(os.path.join(case, "postProcessing", start, "newton.dat")) as f:
        for line in f:
            if line.startswith("# cut-back"):
                cuts.append(line)
            elif not line.startswith("#") and line.strip():
                v = line.split()
                rows.append((float(v[0]), int(v[1]), float(v[4]), int(v[5])))
    return rows, cuts


def uniform_time(case, d):
    with open(os.path.join(case, d, "uniform", "time")) as f:
        return float(re.search(r"\n\s*value\s+(\S+);", f.read()).group(1))


# * * * * * * * * * * * * * * * * * roll-up * * * * * * * * * * * * * * * * //

case = bc.prepare("beams/rollUp", "loadStepRollUp",
                  [("system/controlDict", "deltaT", "1"),
                   ("system/controlDict", "writeInterval", "1")])
adjustable(case, "1")
bc.run(case)
e = bc.ends(case)
rows, cuts = newton_rows(case)
gap = math.sqrt((L + e["cantilever_end_Wx"][-1])**2
                + e["cantilever_end_Wy"][-1]**2 + e["cantilever_end_Wz"][-1]**2)
check(rows[-1][0] == 1 and gap < 1e-4*L,
      "roll-up in one requested step: reaches t = %g in %d steps, end to"
      " clamp %.2e m (limit 1e-4 L)" % (rows[-1][0], len(rows), gap))
check(len(cuts) >= 1 and sum(r[3] for r in rows) == len(cuts),
      "roll-up: %d cut-backs, each a comment line of newton.dat (%d)"
      % (sum(r[3] for r in rows), len(cuts)))

# * * * * * * * * * * * * * * * * follower load * * * * * * * * * * * * * * //

fixed = bc.prepare("beams/followerLoad", "loadStepFollowerFixed",
                   [("system/controlDict", "writeInterval", "100000")])
bc.run(fixed)
ef = bc.ends(fixed)
curve = [(0.0, 0.0)] + list(zip(ef["cantilever_end_Wx"],
                                ef["cantilever_end_Wz"]))
follower = bc.prepare("beams/followerLoad", "loadStepFollower",
                      [("system/controlDict", "deltaT", "0.1")])
adjustable(follower, "0.3")
bc.run(follower)
ea = bc.ends(follower)
rowsF, cutsF = newton_rows(follower)
dist = max(bc.curve_distance(p, curve) for p in
           zip(ea["cantilever_end_Wx"], ea["cantilever_end_Wz"]))
end = math.hypot(ea["cantilever_end_Wx"][-1] - ef["cantilever_end_Wx"][-1],
                 ea["cantilever_end_Wz"][-1] - ef["cantilever_end_Wz"][-1])
check(ea["time"][-1] == 1 and dist < 1e-3 and end < 1e-6,
      "follower load asked for in 10 steps: reaches %g x 134 kN in %d steps"
      " (%d cut-backs); tip within %.1e m of the 1000-step curve (limit"
      " 1e-3), %.1e m from its end point (limit 1e-6)"
      % (ea["time"][-1], len(rowsF), len(cutsF), dist, end))

written = [d for d in bc.times(follower) if d != "0"]
values = [uniform_time(follower, d) for d in written]
check(written == ["0.3", "0.6", "0.9", "1"]
      and values == [0.3, 0.6, 0.9, 1.0],
      "follower load, writeInterval 0.3: written times %s, uniform/time"
      " values %s (exactly 0.3, 0.6, 0.9 and the last step 1)"
      % (written, values))

# Restart from 0.6: the same steps and the same end state
for d in written[2:]:
    subprocess.call(["rm", "-rf", os.path.join(follower, d)])
bc.set_entry(os.path.join(follower, "system/controlDict"), "startFrom",
             "latestTime")
bc.run(follower, apps=("beamContactFoam",))
rowsR, _ = newton_rows(follower, "0.6")
after = [r for r in rowsF if r[0] > 0.6 + 1e-12]
same = len(rowsR) == len(after) and all(
    abs(a[0] - b[0]) < 1e-12 and abs(a[2] - b[2]) < 1e-12
    for a, b in zip(after, rowsR))
eR = bc.ends(follower, "0.6")
d = max(abs(eR[k][-1] - ea[k][-1]) for k in
        ("cantilever_end_Wx", "cantilever_end_Wy", "cantilever_end_Wz"))
check(same and d < 1e-9,
      "restart from 0.6: %d steps after it with the straight run's times and"
      " deltaT: %s; end displacement differs by %.1e m (limit 1e-9)"
      % (len(rowsR), same, d))

# * * * * * * * * * * * * * * * * clamp turned by 2 pi * * * * * * * * * * * //


def twist_case(name, adjust):
    case = bc.prepare("beams/rollUp", name,
                      [("system/controlDict", "deltaT", "1"),
                       ("system/controlDict", "writeInterval", "1")])
    bc.replace_patch(case, "Theta", "cantilever_end",
                     "type fixedRotation; rotation table ((0 (0 0 0))"
                     " (1 (6.283185307179586 0 0)));")
    bc.replace_patch(case, "W", "cantilever_end",
                     "type fixedDisplacement; displacement constant (0 0 0);")
    if adjust:
        adjustable(case, "1")
    return case


twist = twist_case("loadStepTwist", True)
bc.run(twist)
rowsT, _ = newton_rows(twist)
theta = bc.read_field(os.path.join(twist, "1", "Theta"))["internalField"]
n = len(theta)
err = max(abs(th[0] - 2*math.pi*(i + 0.5)/n) + abs(th[1]) + abs(th[2])
          for i, th in enumerate(theta))
check(rowsT[-1][0] == 1 and err < 1e-9,
      "clamp turned by 2 pi in one requested step: %d steps of deltaT %s;"
      " twist differs from 2 pi x/L by %.1e rad (limit 1e-9)"
      % (len(rowsT), sorted(set(r[2] for r in rowsT)), err))

fixedTwist = twist_case("loadStepTwistFixed", False)
bc.run(fixedTwist, apps=("beamMesh",))
p = subprocess.run(["beamContactFoam", "-case", fixedTwist],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   universal_newlines=True)
check(p.returncode == 1 and "less than pi" in p.stdout
      and "cantilever_end" in p.stdout,
      "the same with adjustTimeStep no: exit %d, message names the patch"
      " and the limit: %s" % (p.returncode, "less than pi" in p.stdout))

# * * * * * * * * * * * * * * * default maxDeltaT * * * * * * * * * * * * * //


def grown(name, maxDeltaT=None):
    case = bc.prepare("beams/followerLoad", name)
    adjustable(case, "0.4")
    if maxDeltaT:
        add_entries(case, "system/controlDict", "maxDeltaT %s;" % maxDeltaT)
    bc.run(case)
    return case, newton_rows(case)[0]


free, rowsD = grown("loadStepDefaultMax")
_, rowsB = grown("loadStepUnbounded", "1")
largest = max(r[2] for r in rowsD)
check(rowsD[-1][0] == 1 and 0.009 <= largest <= 0.01*(1 + 1e-12),
      "follower load from deltaT 0.001 without maxDeltaT: %d steps to t = %g,"
      " largest %.6g (default maxDeltaT 10 deltaT = 0.01; limits [0.009,"
      " 0.01]); with maxDeltaT 1 (the old default) %d steps, largest %.4g"
      % (len(rowsD), rowsD[-1][0], largest, len(rowsB),
         max(r[2] for r in rowsB)))
first = [d for d in bc.times(free) if d != "0"][0]
for d in bc.times(free):
    if d not in ("0", first):
        subprocess.call(["rm", "-rf", os.path.join(free, d)])
bc.set_entry(os.path.join(free, "system/controlDict"), "startFrom",
             "latestTime")
bc.run(free, apps=("beamContactFoam",))
rowsR, _ = newton_rows(free, first)
after = [r for r in rowsD if r[0] > float(first) + 1e-12]
check(len(rowsR) == len(after) and all(
    abs(a[0] - b[0]) < 1e-12 and abs(a[2] - b[2]) < 1e-12
    for a, b in zip(after, rowsR)),
      "restart from %s without maxDeltaT: %d steps, the straight run's times"
      " and deltaT (%d)" % (first, len(rowsR), len(after)))

# * * * * * * * * * * * * * * * * minimum step * * * * * * * * * * * * * * * //

stuck = bc.prepare("beams/rollUp", "loadStepMinimum",
                   [("system/controlDict", "deltaT", "0.5"),
                    ("system/fvSolution", "maxIterations", "2")])
adjustable(stuck, "0.5")
with open(os.path.join(stuck, "system/fvSolution")) as f:
    text = f.read()
with open(os.path.join(stuck, "system/fvSolution"), "w") as f:
    f.write(text.replace("maxIterations", "minDeltaT 0.01;\n    maxIterations"))
bc.run(stuck, apps=("beamMesh",))
before = open(os.path.join(stuck, "0", "W")).read()
p = subprocess.run(["beamContactFoam", "-case", stuck],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   universal_newlines=True)
cutsS = p.stdout.count("Cut back:")
check(p.returncode == 1 and "below minDeltaT 0.01" in p.stdout
      and cutsS == 5 and bc.times(stuck) == ["0"]
      and open(os.path.join(stuck, "0", "W")).read() == before,
      "no step converges: exit %d after %d cut-backs (0.5 -> 0.0156, the"
      " next is below minDeltaT 0.01), says so: %s; nothing written, 0/"
      " unchanged" % (p.returncode, cutsS, "below minDeltaT" in p.stdout))

check.done()
