#!/usr/bin/env python3
"""Contact that never gives a wrong answer silently (issue 18): the
overlap of the start and deep penetrations. Cases from the perpendicular
beams (tutorials/pointContact/perpendicularBeams: R = 5.642 mm, beam2
pushed down onto beam1 by 0.12 m in 60 steps, linear penalty 1e8 N/m) and
a beam on a plane.

- beam2 started 9 mm into beam1 (more than its radius): beamContactFoam
  stops before the first step (exit 1, FOAM FATAL IO ERROR, no time
  written) naming both beams, their cells, the overlap 0.009 m and the
  keyword allowInitialOverlap; with 'allowInitialOverlap yes;' it runs
  and its log says that the overlap was accepted. A start 0.01 mm into
  beam1 (0.18 % of the radius, below the 1 % tolerance) runs.
- beam2 started through beam1's axis with allowInitialOverlap yes: the
  closest points are not defined; the stop names the beams, the cells and
  the meeting centrelines (it was "Overflow ... (units?)").
- a beam started 5 mm into a plane: the same stop, naming the beam and
  the surface.
- the point penalty in the wrong units (1e3 instead of 1e8 N/m): the run
  is warned of once ('Contact penetration ... beams beam1 and beam2',
  exactly one warning for the pair), and the end of the log gives the
  largest penetration of the run, equal to the largest -minGap of
  contactSummary.dat to 1e-9 relative; the shipped penalty 1e8 gives no
  warning.
- the augmented Lagrangian (insideNewton: Uzawa updates, linear; penalty
  1e4 N/m, so that they converge slowly) with maxUpdates 2 and
  gapTolerance 1e-9 m: the
  step whose updates are used up with a gap still open stops (exit 1),
  naming the pair and the keyword (before, it was accepted as a penalty
  solution with a warning).
- the line penalty in point units (1e8 N/m^2 on the 2 pi twist, 32 CVs)
  is warned of at the start (more than 100 times the beams' short-wave
  stiffness 6.3e5 N/m^2); the shipped 1000 N/m^2 is not.
- per-pair line forces: with one partner, postProcessing/lineForce/<time>/
  <beam>_<partner>.dat holds the rows of <beam>.dat."""

import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("contactChecks")
TUTORIAL = "pointContact/perpendicularBeams"
START = "start       (0 1.1284e-2 -0.5);"


def solve(case):
    """beamMesh, then beamContactFoam: its exit status and log."""
    bc.run(case, apps=("beamMesh",))
    log = os.path.join(case, "log.beamContactFoam")
    with open(log, "w") as f:
        rc = subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                             stderr=subprocess.STDOUT)
    return rc, open(log).read()


def perpendicular(name, y=None, extra="", penalty=None, endTime=None):
    entries = []
    if endTime:
        entries.append(("system/controlDict", "endTime", endTime))
    case = bc.prepare(TUTORIAL, name, entries)
    path = os.path.join(case, "constant", "beamProperties")
    text = open(path).read()
    assert START in text, "the tutorial's beam2 start changed"
    if y is not None:
        text = text.replace(START, "start       (0 %.10g -0.5);" % y)
    if penalty is not None:
        text, n = re.subn(r"(pointToPoint\s*\{[^}]*penalty\s+)[^;]*;",
                          r"\g<1>%s;" % penalty, text)
        assert n == 1, "no point penalty in the tutorial"
    if extra:
        text, n = re.subn(r"(\n\s*pairs [^\n]*\n)", r"\g<1>    %s\n" % extra,
                          text, count=1)
        assert n == 1, "no pairs entry in the tutorial"
    open(path, "w").write(text)
    return case


def written(case):
    return [t for t in bc.times(case) if float(t) > 0]


# 1. The overlap of the start
R = 5.642e-3
case = perpendicular("overlapStart", y=2*R - 9e-3, endTime=0.1)
rc, log = solve(case)
named = all(s in log for s in ("beam1", "beam2", "cell", "0.009",
                               "allowInitialOverlap", "FOAM FATAL IO ERROR"))
check(rc == 1 and named and not written(case),
      "beam2 started 9 mm into beam1: exit %d, message names the beams,"
      " cells, overlap and allowInitialOverlap: %s, times written %s"
      % (rc, named, written(case)))
m = re.search(r"(beams beam1 and beam2 overlap at the start[^\n]*)", log)
print("      message: %s" % (m.group(1) if m else "(none)"))

case = perpendicular("overlapAccepted", y=2*R - 9e-3,
                     extra="allowInitialOverlap yes;", endTime=0.1)
rc, log = solve(case)
check(rc == 0 and "Initial overlap accepted" in log,
      "the same with allowInitialOverlap yes: exit %d, log says it was"
      " accepted: %s" % (rc, "Initial overlap accepted" in log))

case = perpendicular("overlapSmall", y=2*R - 1e-5, endTime=0.1)
rc, log = solve(case)
check(rc == 0 and "overlap at the start" not in log,
      "beam2 started 0.01 mm into beam1 (0.18 %% of R, tolerance 1 %%):"
      " exit %d" % rc)

case = perpendicular("coincident", y=0.0, extra="allowInitialOverlap yes;",
                     endTime=0.1)
rc, log = solve(case)
named = all(s in log for s in ("beams beam1 and beam2", "cell 13 of beam1",
                               "are not defined", "centrelines meet"))
check(rc == 1 and named and "Overflow" not in log and not written(case),
      "beam2 started through beam1's axis (allowInitialOverlap yes): exit %d,"
      " the message names the beams, the cells and the meeting centrelines"
      " (not 'Overflow'): %s" % (rc, named))

# 2. A beam started 5 mm into a plane
case = bc.prepare("beams/simplySupported", "overlapSurface",
                  [("system/controlDict", "endTime", 1)])
path = os.path.join(case, "constant", "beamProperties")
text = open(path).read().rstrip()
text = text[:text.rfind("//")] if text.endswith("//") else text
text += ("\ncontact { pairs none; surfaces { floor { type plane;"
         " point (0 -0.045 0); normal (0 1 0); law linearPenalty;"
         " penalty 1e6; } } }\n")
open(path, "w").write(text)
rc, log = solve(case)
named = all(s in log for s in ("beam beam", "surface floor", "0.005",
                               "allowInitialOverlap"))
check(rc == 1 and named and not written(case),
      "a beam of radius 0.05 m started 5 mm into a plane: exit %d, names"
      " the beam, the surface, the overlap: %s" % (rc, named))

# 3. Deep penetrations
case = perpendicular("penaltyUnits", penalty="1e3")
rc, log = solve(case)
warnings = re.findall(r"Contact penetration at time ([^:]*): beams beam1 and"
                      r" beam2 \([^)]*\) penetrate by ([^ ]*) m", log)
m = re.search(r"Largest contact penetration of the run: ([^ ]*) m", log)
summary = bc.table(case, "contactSummary.dat")
deepest = max(-g for g in summary["minGap"])
largest = float(m.group(1)) if m else float("nan")
check(len(warnings) == 1,
      "point penalty 1e3 N/m (wrong units): %d warning(s) for the pair"
      " (exactly 1), at time %s, depth %s m (exit %d)"
      % (len(warnings), warnings[0][0] if warnings else "-",
         warnings[0][1] if warnings else "-", rc))
check(m is not None and abs(largest - deepest) <= 1e-9*deepest,
      "largest penetration of the run %.6g m = the largest -minGap of"
      " contactSummary.dat %.6g m (1e-9 relative), %.0f %% of R"
      % (largest, deepest, 100*deepest/R))

case = perpendicular("penaltyShipped", endTime=1)
rc, log = solve(case)
check(rc == 0 and "Contact penetration at time" not in log
      and "Largest contact penetration of the run" in log,
      "the shipped penalty 1e8 N/m: exit %d, no warning, the largest"
      " penetration printed" % rc)

# 4. The multiplier updates of a step used up
case = perpendicular("updatesUsedUp", endTime=0.5, penalty="1e4")
path = os.path.join(case, "constant", "beamProperties")
text = open(path).read()
text, n = re.subn(r"law\s+linearPenalty;", "law augmentedLagrangian;"
                  " gapTolerance 1e-9; update insideNewton; maxUpdates 2;",
                  text,
                  count=1)
assert n == 1
open(path, "w").write(text)
rc, log = solve(case)
used = "used all their updates (maxUpdates 2)" in log
check(rc == 1 and used and "beams beam1 and beam2" in log,
      "augmented Lagrangian insideNewton, penalty 1e4 N/m, gapTolerance"
      " 1e-9 m, maxUpdates 2: exit %d,"
      " the step stops naming the updates used up and the pair: %s"
      % (rc, used))

# 5. A penalty far above the beams' short-wave stiffness (the line penalty
# in point units on the 2 pi twist: Newton fails at t = 0.35)
for penalty, warned in (("1e8", True), ("1000", False)):
    case = bc.prepare("lineContact/twistTwoBeams2pi", "penaltyOrder_" + penalty,
                      [("system/controlDict", "endTime", 0)])
    path = os.path.join(case, "constant", "beamProperties")
    text, n = re.subn(r"(lineToLine\s*\{[^}]*penalty\s+)[^;]*;",
                      r"\g<1>%s;" % penalty, open(path).read())
    assert n == 1
    open(path, "w").write(text)
    rc, log = solve(case)
    m = re.search(r"The penalty [^ ]* N/m\^2 of lineToLine \(beams beam1 and"
                  r" beam2\) is ([^ ]*) times", log)
    check(rc == 0 and (m is not None) == warned,
          "2 pi twist, line penalty %s N/m^2: warned at the start: %s%s"
          " (expected %s)" % (penalty, m is not None,
                              ", %.0f times the short-wave stiffness"
                              % float(m.group(1)) if m else "", warned))

# 6. Per-pair line forces: with one partner, <beam>_<partner>.dat holds
# the rows of <beam>.dat (the 2 pi twist at t = 0.5, in contact)
case = bc.prepare("lineContact/twistTwoBeams2pi", "pairLineForce",
                  [("system/controlDict", "endTime", 0.5),
                   ("system/controlDict", "writeInterval", 10)])
rc, log = solve(case)
same = []
for beam, partner in (("beam1", "beam2"), ("beam2", "beam1")):
    d = os.path.join(case, "postProcessing", "lineForce", "0.5")
    rows = [open(os.path.join(d, f)).read().split("\n")[1:]
            for f in (beam + ".dat", "%s_%s.dat" % (beam, partner))]
    loaded = [r for r in rows[0][1:] if r and float(r.split()[4]) > 0]
    same.append(rows[0] == rows[1] and len(rows[0]) > 30 and len(loaded) > 0)
check(rc == 0 and all(same),
      "2 pi twist at t = 0.5: beam1_beam2.dat and beam2_beam1.dat hold the"
      " rows of beam1.dat and beam2.dat (one partner each, cells with line"
      " force): %s" % same)

check.done()
