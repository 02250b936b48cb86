#!/usr/bin/env python3
"""No read of uninitialised memory, under valgrind's memcheck, in the runs
whose results depended on it: restarts with contact pairs read from the
restart state and updated by the nested augmented Lagrangian before any
force of theirs was computed, and the first steps of such a run.

Why: a pair's kernel held the friction derivative of its force (dFtdN)
only once its forces had been computed; the nested update's stencil read
it for every pair it updated. After a restart a tracked pair not yet in
contact had none: its value was that of the heap. The twisted beams'
restart below then matched the straight run or not by the case's
directory (6.6e-14 m off and one multiplier update more in a fresh CI
clone, and a singular pivot block where the garbage reached the nested
update's second tangent; bit for bit in the working tree).

Cases (each a short run under memcheck, --error-exitcode):
- twistTwoBeams2pi with the nested augmented Lagrangian (as
  twistTwoBeams.py), run to t = 0.5 without valgrind and restarted under
  it for two steps (to t = 0.6);
- the same from t = 0 for two steps (pairs found and updated in the same
  step);
- stickSlip (Coulomb friction, the stick state read at the restart), run
  to t = 1 and restarted under memcheck for two steps;
- net5x5 on 2 ranks with schurComplement for five steps, each rank under
  memcheck with Open MPI's suppressions: no report with a frame of ours
  (PMIx's own report of a writev is not ours).
Each must exit 0 with no memcheck error (the error count of its summary
0, its log free of 'uninitialised'). Without the kernel's reset of dFtdN
the first case has 314 errors; the next two are clean either way. Without
beamCollection::points zeroing the other ranks' points (its contract)
each rank of the last has a report in beamModel::checkPoints, whose
tolerance took the largest coordinate of all points: the check of the
mesh points was as wide as the heap made it (about 45 s in all)."""

import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("memcheck")

if shutil.which("valgrind") is None:
    check(False, "valgrind is not installed (etc/bootstrap installs it)")
    check.done()

ALM = ("law augmentedLagrangian; penalty 1000; gapTolerance 5e-6;"
       " update nested; maxUpdates 300;")


def alm(case):
    """The twisted beams' lineToLine entry with the nested augmented
    Lagrangian (as twistTwoBeams.py)."""
    path = os.path.join(case, "constant", "beamProperties")
    new = re.sub(r"(lineToLine\s*\{)[^}]*\}", r"\1 maxAngle 10; %s }" % ALM,
                 open(path).read())
    open(path, "w").write(new)


def memcheck(case):
    """beamContactFoam under memcheck: (exit status, errors, log)."""
    log = os.path.join(case, "log.memcheck")
    with open(log, "w") as f:
        rc = subprocess.call(
            ["valgrind", "--error-exitcode=99", "--track-origins=yes",
             "beamContactFoam", "-case", case],
            stdout=f, stderr=subprocess.STDOUT)
    text = open(log).read()
    m = re.findall(r"ERROR SUMMARY: (\d+) errors", text)
    errors = int(m[-1]) if m else -1
    return rc, errors, text


def restart(case, t0, t1):
    """The case run to t0, then under memcheck from there to t1."""
    controlDict = os.path.join(case, "system", "controlDict")
    bc.set_entry(controlDict, "endTime", t0)
    bc.run(case)
    bc.set_entry(controlDict, "endTime", t1)
    bc.set_entry(controlDict, "startFrom", "latestTime")
    return memcheck(case)


def report(name, case, result, t):
    """The check of a case's run under memcheck, which should reach t."""
    rc, errors, text = result
    last = bc.times(case)[-1]
    check(rc == 0 and errors == 0 and "uninitialised" not in text
          and last == t,
          "%s: exit %d, %d memcheck errors, last time %s (expected %s)"
          % (name, rc, errors, last, t))


case = bc.prepare("lineContact/twistTwoBeams2pi", "memcheck_twistRestart",
                  [("system/fvSolution", "maxIterations", 500),
                   ("system/controlDict", "writeInterval", 2)])
alm(case)
report("twistTwoBeams2pi, nested augmented Lagrangian, restart at 0.5",
       case, restart(case, 0.5, 0.6), "0.6")

case = bc.prepare("lineContact/twistTwoBeams2pi", "memcheck_twistStart",
                  [("system/fvSolution", "maxIterations", 500),
                   ("system/controlDict", "endTime", 0.1)])
alm(case)
bc.run(case, ("beamMesh",))
report("twistTwoBeams2pi, nested augmented Lagrangian, t = 0 to 0.1",
       case, memcheck(case), "0.1")

case = bc.prepare("friction/stickSlip", "memcheck_stickSlip",
                  [("system/controlDict", "writeInterval", 2)])
report("stickSlip (Coulomb friction), restart at 1",
       case, restart(case, 1, 1.1), "1.1")

case = bc.prepare("pointContact/net5x5", "memcheck_net5x5parallel",
                  [("system/controlDict", "endTime", 0.05),
                   ("system/fvSolution", "linearSolver", "schurComplement")])
bc.write_decompose_dict(case, 2)
bc.run(case, ("beamMesh", "beamDecompose", "decomposePar"))
supp = "/usr/share/openmpi/openmpi-valgrind.supp"
cmd = bc.mpirun(2) + ["valgrind", "-q", "--log-file=%s/vg.%%q{"
                      "OMPI_COMM_WORLD_RANK}.log" % case]
if os.path.exists(supp):
    cmd.append("--suppressions=" + supp)
with open(os.path.join(case, "log.memcheck"), "w") as f:
    rc = subprocess.call(cmd + ["beamContactFoam", "-parallel", "-case",
                                case], stdout=f, stderr=subprocess.STDOUT)
ours = []
for r in range(2):
    path = os.path.join(case, "vg.%d.log" % r)
    text = open(path).read() if os.path.exists(path) else "missing"
    ours.append(len(re.findall(r"Foam::|beamContactFoam", text)))
last = bc.times(os.path.join(case, "processor0"))[-1]
check(rc == 0 and ours == [0, 0] and last == "0.05",
      "net5x5 on 2 ranks (schurComplement) to t = 0.05: exit %d, frames of"
      " ours in the ranks' memcheck reports %s, last time %s"
      % (rc, ours, last))

check.done()
