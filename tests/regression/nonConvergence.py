#!/usr/bin/env python3
"""A load step that does not converge. beamContactFoam must
  (a) say so: "did not converge at time <t>" with the time of the failed
      step, and name the time it wrote;
  (b) exit with a non-zero status that is not a crash (1, no signal, no
      stack trace);
  (c) leave the last converged state as a time directory: the failed time
      is not written, beamEnds.dat and newton.dat end at the last converged
      step, and that directory's W, Theta, beamForce, beamMoment (cells and
      end patches) and polyMesh/points equal those of a run that stops
      there normally (1e-8 m, 1e-8 rad, 1e-8 of the load scale: both hold
      the same converged Newton state; output evaluated before or after
      the last correction differs by at most that correction, below
      correctionTolerance = 1e-8);
  (d) never write into 0/ (its files byte for byte unchanged).

Cases (roll-up tutorial, every regular step takes 5 Newton iterations):
  midRun:     end moment M(t) = 2 pi EI/L t up to t = 0.35, then a jump to
              the full M (a closed circle) in the step to 0.375, with
              maxIterations 8: steps 0.025..0.35 converge, 0.375 does not.
              0.35 is not a regular write time (writeInterval 4 steps).
  restart:    the same case restarted from 0.35 (startFrom latestTime):
              its first step fails; 0.35 stays byte for byte unchanged and
              nothing else is written.
  firstStep:  maxIterations 2: the very first step fails; nothing but 0/
              exists afterwards and 0/ is unchanged.
  unsupported: the clamp's translation left free (rigid-body motion): a
              beam in no contact pair is checked before the first step
              (beam::checkSupports); the run must name the free motion
              and the file 0/W (not "did not converge"), exit 1 and write
              nothing."""

import hashlib
import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

TOL = 1e-8
L = 10.0
M = 2*math.pi*100.0/L          # moment closing the circle (N m)

check = bc.Check("nonConvergence")


# * * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * //

def digest(directory):
    """md5 of the names and contents of all files under directory."""
    h = hashlib.md5()
    for root, dirs, files in os.walk(directory):
        dirs.sort()
        for f in sorted(files):
            p = os.path.join(root, f)
            h.update(os.path.relpath(p, directory).encode())
            with open(p, "rb") as fh:
                h.update(fh.read())
    return h.hexdigest()


def solve(case, log="log.beamContactFoam"):
    """Run beamContactFoam; (exit status, log text)."""
    with open(os.path.join(case, log), "w") as f:
        rc = subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                             stderr=subprocess.STDOUT)
    with open(os.path.join(case, log)) as f:
        return rc, f.read()


def last_time(case, name):
    with open(os.path.join(case, "postProcessing", "0", name)) as f:
        rows = [l for l in f if l.strip() and not l.startswith("#")]
    return rows[-1].split()[0]


def check_failure(label, rc, log, failed, wrote):
    """(a) and (b) for a run that must fail at time failed; wrote: the
    time it must name as written, or None."""
    msg = " ".join(log.split())
    said = re.search(r"did not converge at time %s\b" % re.escape(failed),
                     msg) is not None
    named = wrote is None or ("last converged state, time %s" % wrote) in msg
    text = (re.search(r"Newton did not converge.*?(?=From function|$)", msg)
            or re.search(r".{0,80}$", msg)).group(0).strip()
    check(said and named, "%s: message: %s" % (label, text))
    crash = re.search(r"sigFpe|sigSegv|Segmentation|printStack", log)
    check(rc == 1 and crash is None,
          "%s: exit status %d (expected 1: FatalError, no signal)%s"
          % (label, rc, "; crash: " + crash.group(0) if crash else ""))


ENDS = ("cantilever_start", "cantilever_end")
JUMP = ("table ((0 (0 0 0)) (0.35 (0 0 %.17g)) (0.375 (0 0 %.17g))"
        " (1 (0 0 %.17g)))" % (0.35*M, M, M))


# * * * * * * * * * * * * * * * * * midRun * * * * * * * * * * * * * * * * //

case = bc.prepare("beams/rollUp", "nonConvergence_midRun",
                  [("0/Theta", "moment", JUMP),
                   ("system/fvSolution", "maxIterations", "8")])
bc.run(case, apps=("beamMesh",))
zero = digest(os.path.join(case, "0"))
rc, log = solve(case)
check_failure("midRun", rc, log, "0.375", "0.35")

dirs = bc.times(case)
check(dirs == ["0", "0.1", "0.2", "0.3", "0.35"],
      "midRun: time directories %s (expected 0 0.1 0.2 0.3 0.35: the last"
      " converged time 0.35 written, the failed 0.375 not)" % " ".join(dirs))
check(last_time(case, "beamEnds.dat") == "0.35"
      and last_time(case, "newton.dat") == "0.35",
      "midRun: beamEnds.dat and newton.dat end at %s and %s (expected 0.35)"
      % (last_time(case, "beamEnds.dat"), last_time(case, "newton.dat")))
with open(os.path.join(case, "0.35", "uniform", "time")) as f:
    tv = re.search(r"\n\s*value\s+(\S+);", f.read()).group(1)
check(abs(float(tv) - 0.35) < 1e-12, "midRun: 0.35/uniform/time value %s"
      % tv)

# The reference: the same case stopped at 0.35 normally
ref = bc.prepare("beams/rollUp", "nonConvergence_reference",
                 [("0/Theta", "moment", JUMP),
                  ("system/controlDict", "endTime", "0.35"),
                  ("system/controlDict", "writeInterval", "1")])
bc.run(ref)
scales = {"W": (1.0, "m"), "Theta": (1.0, "rad"), "beamForce": (M/L, "N"),
          "beamMoment": (M, "N m")}
for q, (scale, unit) in scales.items():
    a = bc.read_field(os.path.join(case, "0.35", q), ENDS)
    b = bc.read_field(os.path.join(ref, "0.35", q), ENDS)
    for part in ("internalField",) + ENDS:
        d = max(math.dist(x, y) for x, y in zip(a[part], b[part]))
        what = "cells" if part == "internalField" else "patch " + part
        check(d <= TOL*scale,
              "midRun: 0.35/%s, %s: differs from the normally written"
              " state by %.2e %s (limit %.1e)%s"
              % (q, what, d, unit, TOL*scale,
                 "" if d <= TOL*scale else ": written %s, converged %s"
                 % (a[part][-1], b[part][-1])))
pa = bc.read_points(os.path.join(case, "0.35", "polyMesh", "points"))
pb = bc.read_points(os.path.join(ref, "0.35", "polyMesh", "points"))
d = [math.dist(x, y) for x, y in zip(pa, pb)]
check(len(pa) == len(pb) and max(d) <= TOL,
      "midRun: 0.35/polyMesh/points: max difference %.2e m over %d points"
      " (%d beyond the limit %g m)" % (max(d), len(pa),
                                       sum(x > TOL for x in d), TOL))
check(digest(os.path.join(case, "0")) == zero,
      "midRun: 0/ unchanged (md5 of its files %s)" % zero)


# * * * * * * * * * * * * * * * * restart * * * * * * * * * * * * * * * * * //

bc.set_entry(os.path.join(case, "system", "controlDict"), "startFrom",
             "latestTime")
last = digest(os.path.join(case, "0.35"))
rc, log = solve(case, "log.beamContactFoam.restart")
check_failure("restart", rc, log, "0.375", None)
dirs = bc.times(case)
check(dirs == ["0", "0.1", "0.2", "0.3", "0.35"]
      and digest(os.path.join(case, "0.35")) == last
      and digest(os.path.join(case, "0")) == zero,
      "restart: first step after the restart failed: time directories %s,"
      " 0.35/ and 0/ byte for byte unchanged" % " ".join(dirs))


# * * * * * * * * * * * * * * * * firstStep * * * * * * * * * * * * * * * * //

case = bc.prepare("beams/rollUp", "nonConvergence_firstStep",
                  [("system/fvSolution", "maxIterations", "2")])
bc.run(case, apps=("beamMesh",))
zero = digest(os.path.join(case, "0"))
rc, log = solve(case)
check_failure("firstStep", rc, log, "0.025", None)
dirs = bc.times(case)
check(dirs == ["0"] and digest(os.path.join(case, "0")) == zero,
      "firstStep: time directories %s (expected 0 only); 0/ byte for byte"
      " unchanged (md5 %s)" % (" ".join(dirs), zero))


# * * * * * * * * * * * * * * * * unsupported * * * * * * * * * * * * * * * //

case = bc.prepare("beams/rollUp", "nonConvergence_unsupported")
w = os.path.join(case, "0", "W")
with open(w) as f:
    text = f.read()
bc.replace_patch(case, "W", "cantilever_start", "type free;")
with open(w) as f:
    free = f.read()
bc.run(case, apps=("beamMesh",))
zero = digest(os.path.join(case, "0"))
rc, log = solve(case)
msg = " ".join(log.split())
m = re.search(r"beam 'cantilever': a translation in any direction is free"
              r".*?file: \S*nonConvergence_unsupported/0/W", msg)
check(free != text and m is not None
      and "did not converge" not in msg,
      "unsupported: message: %s" % (m.group(0) if m else msg[-200:]))
crash = re.search(r"sigFpe|sigSegv|Segmentation|printStack", log)
dirs = bc.times(case)
check(rc == 1 and crash is None and dirs == ["0"]
      and digest(os.path.join(case, "0")) == zero,
      "unsupported: exit status %d (expected 1, no signal), time"
      " directories %s (expected 0 only, unchanged)" % (rc, " ".join(dirs)))

# * * * * * * * * * * * * * * * * roundOffFloor * * * * * * * * * * * * * * //

# A residualTolerance below the round-off floor of the residual: the
# message says that the residual test failed, with the numbers, that the
# corrections are at round-off and what to change
case = bc.prepare("beams/simplySupported", "nonConvergence_floor",
                  [("system/fvSolution", "residualTolerance", "1e-16")])
bc.run(case, apps=("beamMesh",))
rc, log = solve(case)
named = all(t in log for t in ("the residual test failed",
                               "against residualTolerance 1e-16",
                               "round-off floor", "Raise residualTolerance"))
m = re.search(r"round-off floor, about ([0-9.e+-]*[0-9])", log)
check(rc == 1 and named,
      "roundOffFloor: residualTolerance 1e-16: exit %d, the message names the"
      " residual test, its tolerance, the floor (%s) and the remedy: %s"
      % (rc, m.group(1) if m else "-", named))
check.done()
