#!/usr/bin/env python3
"""OpenFOAM's foamLog on a beamContactFoam log (newtonSolver.H): every
Newton iteration is also printed as 'Newton:  Solving for R, Initial
residual = |R|, Final residual = |R|, No Iterations i' (and dw, dpsi),
which foamLog's default rules (its 'Solving for' extraction, the
separator 'Time = ') turn into logs/R_k, logs/dw_k, logs/dpsi_k: the time
and the norm of iteration k + 1 of every try of a step.

  rollUp:   the tutorial as shipped (40 steps of 5 iterations).
  cutBack:  the roll-up asked for in one step with adjustTimeStep (the
            failed tries are cut back: their iterations are rows too,
            under the time tried, as in the log).

For both: the rows of logs/R_k (k = 0, 1, ...) are, in order, exactly the
|R| of the 'Newton iteration k+1' lines of the log (same count, same
times, same values: both are the same 6 digits, compared as numbers with
no tolerance), and likewise |dw| and |dpsi|; logs/RIters_k holds k + 1.
foamLog is part of OpenFOAM's bin/ (not of Debian's binary package: the
project's ThirdParty/OpenFOAM-v1912 provides it on PATH); without it the
test says so and passes."""

import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("foamLog")
if shutil.which("foamLog") is None:
    print("skipped: foamLog is not on PATH (source etc/openfoam.env)")
    check.done()


def log_tries(log):
    """(time, [(|R|, |dw|, |dpsi|) per iteration]) per 'Time = ' of the
    log."""
    tries = []
    pattern = re.compile(r"Newton iteration (\d+): \|R\| = (\S+), "
                         r"\|dw\| = (\S+), \|dpsi\| = (\S+)")
    with open(log) as f:
        for line in f:
            m = re.match(r"Time = (\S+)", line)
            if m:
                tries.append((float(m.group(1)), []))
                continue
            m = pattern.search(line)
            if m:
                its = tries[-1][1]
                if int(m.group(1)) != len(its) + 1:
                    raise ValueError("iteration %s after %d in %s"
                                     % (m.group(1), len(its), log))
                its.append(tuple(float(x) for x in m.groups()[1:]))
    return tries


def foamlog_rows(case, name):
    """Rows (time, value) of logs/<name>_k for k = 0, 1, ...: a list per
    k."""
    out = []
    while os.path.exists(os.path.join(case, "logs", "%s_%d" % (name,
                                                             len(out)))):
        path = os.path.join(case, "logs", "%s_%d" % (name, len(out)))
        with open(path) as f:
            out.append([tuple(float(x) for x in l.split()) for l in f
                        if l.strip()])
    return out


def compare(label, case):
    log = os.path.join(case, "log.beamContactFoam")
    p = subprocess.run(["foamLog", "log.beamContactFoam"], cwd=case,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    tries = log_tries(log)
    iterations = sum(len(its) for _, its in tries)
    for q, name in enumerate(("R", "dw", "dpsi")):
        rows = foamlog_rows(case, name)
        expected = [[(t, its[k][q]) for t, its in tries if len(its) > k]
                    for k in range(max(len(its) for _, its in tries))]
        check(p.returncode == 0 and rows == expected,
              "%s: foamLog (exit %d) logs/%s_0 ... %s_%d: %d rows, the log"
              " %d iterations in %d tries; times and values equal: %s"
              % (label, p.returncode, name, name, len(rows) - 1,
                 sum(len(r) for r in rows), iterations, len(tries),
                 rows == expected))
    iters = foamlog_rows(case, "RIters")
    check(all(all(v == k + 1 for _, v in r) for k, r in enumerate(iters)),
          "%s: logs/RIters_k holds k + 1 (the iteration) in all %d files"
          % (label, len(iters)))
    return tries


case = bc.prepare("beams/rollUp", "foamLogRollUp")
bc.run(case)
compare("rollUp", case)

case = bc.prepare("beams/rollUp", "foamLogCutBack",
                  [("system/controlDict", "deltaT", "1"),
                   ("system/controlDict", "writeInterval", "1")])
with open(os.path.join(case, "system/controlDict"), "a") as f:
    f.write("\nadjustTimeStep yes;\n")
bc.run(case)
tries = compare("cutBack", case)
times = [t for t, _ in tries]
check(len(times) > len(set(times)) or any(b <= a for a, b in
                                          zip(times, times[1:])),
      "cutBack: %d tries for %d step times (cut-backs retried, each try"
      " its own rows)" % (len(times), len(set(times))))
check.done()
