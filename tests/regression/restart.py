#!/usr/bin/env python3
"""Restart correctness. Run A goes straight to endTime; run B stops at an
intermediate written time and continues from it to the same endTime. B's
final W and Theta (last time directory: cells and end patches) and every
row of its postProcessing/<restartTime>/beamEnds.dat (W, Theta, n, m at
both ends) must equal A's. Since Newton would re-converge even from a
slightly wrong restored state, the first step after the restart must also
start from A's state: same first Newton residual (to 1e-5, or the digits
printed) and the same number of iterations.

Cases:
  rollUp, restart at t = 0.7 (startFrom latestTime): the tip has turned by
      1.4 pi and the 6 cells nearest the tip by more than pi: the stored
      rotation vector Theta must be the total rotation (continuous in
      time, not wrapped to pi), and the run must end at the full circle.
  rollUp, restart at t = 0.5 (startFrom startTime; startTime 0.5): the tip
      node is at exactly pi, the ill-conditioned branch of the logarithm.
  followerLoad (40 cells, 100 steps), restart at t = 0.5: a follower force
      (direction from the end rotation) growing with time.
For each, the load must continue as its Function1 of time: the end moment
of roll-up is M(t) = 2 pi EI/L t and the follower force magnitude
|n_end| = 134 kN t at every step after the restart (relative 1e-9).

Tolerance: both runs converge every step to |phi| = max(|dw|, |dpsi|) <
correctionTolerance = 1e-8 (m, rad); with quadratic convergence the error
left after that last correction is much smaller. The restart only rounds
the state to writePrecision (12 digits), which the next Newton step
removes. So the two final states must agree to 1e-8 m in displacement and
1e-8 rad in rotation (about 1e-9 L here); forces and moments to 1e-8 of
the load scale. Rotations are compared as rotations (the angle of
exp(Theta_A)^T exp(Theta_B)), so that a log flipping from +pi to -pi is no
difference but a wrong total rotation is."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

TOL = 1e-8          # m, rad; and relative to the load scale for n, m
LOADTOL = 1e-9      # relative: the end load against its Function1

check = bc.Check("restart")


# * * * * * * * * * * * * * * * OpenFOAM fields * * * * * * * * * * * * * * //

# * * * * * * * * * * * * * * * * Rotations * * * * * * * * * * * * * * * * //

def rot(theta):
    """Rotation matrix exp(theta) (Rodrigues)."""
    t = math.sqrt(sum(x*x for x in theta))
    K = [[0.0, -theta[2], theta[1]],
         [theta[2], 0.0, -theta[0]],
         [-theta[1], theta[0], 0.0]]
    K2 = [[sum(K[i][k]*K[k][j] for k in range(3)) for j in range(3)]
          for i in range(3)]
    a = 1.0 if t < 1e-8 else math.sin(t)/t
    b = 0.5 if t < 1e-8 else (1.0 - math.cos(t))/(t*t)
    return [[(i == j) + a*K[i][j] + b*K2[i][j] for j in range(3)]
            for i in range(3)]


def rot_angle(a, b):
    """Angle of the rotation taking exp(a) to exp(b): |R_a - R_b|_F =
    2 sqrt(2) sin(phi/2) (well conditioned for small phi)."""
    Ra, Rb = rot(a), rot(b)
    d = math.sqrt(sum((Ra[i][j] - Rb[i][j])**2
                      for i in range(3) for j in range(3)))
    return 2*math.asin(min(1.0, d/(2*math.sqrt(2))))


# * * * * * * * * * * * * * * * * * Runs * * * * * * * * * * * * * * * * * //

def solve(case, log):
    with open(os.path.join(case, log), "w") as f:
        rc = subprocess.call(["beamContactFoam", "-case", case], stdout=f,
                             stderr=subprocess.STDOUT)
    if rc != 0:
        raise RuntimeError("beamContactFoam failed in %s (exit %d, see %s)"
                           % (case, rc, log))


def history(log, t):
    """Residuals |R| of the Newton iterations of the step at time t, and the
    unit of the last printed digit of the first one."""
    out, unit, inside = [], None, False
    with open(log) as f:
        for line in f:
            if line.startswith("Time = "):
                inside = abs(float(line.split()[2]) - t) < 1e-12
            m = re.search(r"Newton iteration \d+: \|R\| = (\S+),", line)
            if inside and m:
                out.append(float(m.group(1)))
                if unit is None:
                    # at least 6 significant digits (trailing zeros are
                    # not printed)
                    mant = m.group(1).lower().partition("e")[0]
                    sig = len(mant.replace("-", "").replace(".", "")
                              .lstrip("0"))
                    unit = 10.0**(math.floor(math.log10(out[0]))
                                  - max(sig, 6) + 1)
    return out, unit


def vec(e, name, i):
    return tuple(e[name + c][i] for c in "xyz")


def restart_pair(label, tutorial, entries, tRestart, mode, Fs, Ms):
    """Runs A and B; returns (A, B) case directories. mode: latestTime or
    startTime. Fs, Ms: force and moment scales (N, N m)."""
    A = bc.prepare(tutorial, "restart_%s_A" % label, entries)
    bc.run(A)

    B = bc.prepare(tutorial, "restart_%s_B" % label,
                   list(entries) + [("system/controlDict", "endTime",
                                     tRestart)])
    bc.run(B)
    check(os.path.isdir(os.path.join(B, tRestart)),
          "%s: first part of B wrote the restart time %s" % (label, tRestart))
    cd = os.path.join(B, "system", "controlDict")
    bc.set_entry(cd, "endTime", "1")
    if mode == "latestTime":
        bc.set_entry(cd, "startFrom", "latestTime")
    else:
        bc.set_entry(cd, "startFrom", "startTime")
        bc.set_entry(cd, "startTime", tRestart)
    solve(B, "log.beamContactFoam.restart")

    # Final time directory: cells and both end patches
    ends = ("cantilever_start", "cantilever_end")
    fa = {q: bc.read_field(os.path.join(A, "1", q), ends) for q in ("W", "Theta")}
    fb = {q: bc.read_field(os.path.join(B, "1", q), ends) for q in ("W", "Theta")}
    dW = max(math.dist(a, b) for k in fa["W"]
             for a, b in zip(fa["W"][k], fb["W"][k]))
    dT = max(rot_angle(a, b) for k in fa["Theta"]
             for a, b in zip(fa["Theta"][k], fb["Theta"][k]))
    check(dW <= TOL and dT <= TOL,
          "%s: restart at %s (%s): final W differs by %.2e m, Theta by"
          " %.2e rad (cells and end patches of 1/; limit %g)"
          % (label, tRestart, mode, dW, dT, TOL))

    # Every step after the restart: same times, same end values
    ea, eb = bc.ends(A), bc.ends(B, tRestart)
    ia = {round(t, 9): i for i, t in enumerate(ea["time"])}
    after = [t for t in ea["time"] if t > float(tRestart) + 1e-12]
    same = (len(eb["time"]) == len(after)
            and all(abs(x - y) < 1e-12 for x, y in zip(eb["time"], after)))
    check(same, "%s: B continued at the same times: %d steps %g..%g"
          " (A: %d steps after %s)"
          % (label, len(eb["time"]), eb["time"][0], eb["time"][-1],
             len(after), tRestart))
    worst = {"W": 0.0, "Theta": 0.0, "n": 0.0, "m": 0.0}
    for j, t in enumerate(eb["time"]):
        i = ia[round(t, 9)]
        for end in ends:
            for q in worst:
                a, b = vec(ea, end + "_" + q, i), vec(eb, end + "_" + q, j)
                d = rot_angle(a, b) if q == "Theta" else math.dist(a, b)
                worst[q] = max(worst[q], d)
    check(worst["W"] <= TOL and worst["Theta"] <= TOL
          and worst["n"] <= TOL*Fs and worst["m"] <= TOL*Ms,
          "%s: beamEnds.dat after the restart, max difference to A: W %.2e"
          " m, Theta %.2e rad (limit %g), n %.2e N (limit %.1e), m %.2e N m"
          " (limit %.1e)" % (label, worst["W"], worst["Theta"], TOL,
                             worst["n"], TOL*Fs, worst["m"], TOL*Ms))

    # The first step after the restart starts from the restored state: its
    # first Newton residual (the equilibrium defect of that state under the
    # new load) must be A's. (The final states above would agree even for a
    # somewhat wrong restored state, since Newton re-converges to the same
    # equilibrium; this residual would not.) The restored state is A's
    # rounded to 12 digits, which changes |R| by about stiffness x rounding
    # (EA/dL x 1e-12 |W|: 1e-7 of |R| here). Limit: 1e-5 relative, or one
    # unit of the last digit printed in the log of each run if larger (the
    # log prints at least 6 significant digits). Sensitivity: turning one
    # cell of the restart directory 0.7 of roll-up by 1e-6 rad changes this
    # residual by 4.5e-5 relative (7e-5 absolute, limit 2e-5).
    t1 = eb["time"][0]
    ra, ua = history(os.path.join(A, "log.beamContactFoam"), t1)
    rb, ub = history(os.path.join(B, "log.beamContactFoam.restart"), t1)
    limit = max(1e-5*ra[0], ua + ub)
    d1 = abs(rb[0] - ra[0])
    check(d1 <= limit and len(ra) == len(rb),
          "%s: first step after the restart (t = %g): first |R| %.11g (A:"
          " %.11g, difference %.1e, limit %.1e), %d Newton iterations (A: %d)"
          % (label, t1, rb[0], ra[0], d1, limit, len(rb), len(ra)))
    return A, B, eb


# * * * * * * * * * * * * * * * * * Roll-up * * * * * * * * * * * * * * * * //

L, N = 10.0, 20
M = 2*math.pi*100.0/L          # end moment at t = 1 (N m)

# The restart directory holds the total rotation vectors, continuous in
# time (not wrapped to |Theta| <= pi): at t = 0.7 cell i has turned by
# kappa s_i = 1.4 pi (i + 1/2)/N about z, beyond pi for the cells nearest
# the tip, and the stored Theta_z must be exactly that
A, B, eb = restart_pair("rollUp07", "beams/rollUp", (), "0.7", "latestTime",
                        M/L, M)
th = bc.read_field(os.path.join(B, "0.7", "Theta"), ())["internalField"]
exact = [0.7*2*math.pi*(i + 0.5)/N for i in range(N)]
beyond = [i for i in range(N) if exact[i] > math.pi]
err = max(abs(th[i][2] - exact[i]) for i in range(N))
check(len(beyond) > 0 and err < 1e-6,
      "rollUp07: restart field 0.7/Theta has %d cells beyond pi (total"
      " rotation up to %.4f rad, stored Theta_z up to %.4f); stored ="
      " exact total rotation within %.1e rad" % (len(beyond), max(exact),
                                                 max(t[2] for t in th),
                                                 err))

# Final tip of B: back at the clamp with the total rotation 2 pi (identity)
tipW = vec(eb, "cantilever_end_W", -1)
tipT = vec(eb, "cantilever_end_Theta", -1)
gap = math.dist((L + tipW[0], tipW[1], tipW[2]), (0, 0, 0))
check(gap < 1e-4*L and rot_angle(tipT, (0, 0, 0)) < 1e-6,
      "rollUp07: B's tip back at the clamp (%.2e m) with the total rotation"
      " 2 pi (angle to the identity %.2e rad)"
      % (gap, rot_angle(tipT, (0, 0, 0))))

# Time-varying load: end moment = M t at every step after the restart
dm = max(abs(eb["cantilever_end_mz"][j] - M*t)/M
         for j, t in enumerate(eb["time"]))
check(dm < LOADTOL, "rollUp07: end moment after the restart = M t (table"
      " Function1), max relative deviation %.1e (limit %g)" % (dm, LOADTOL))

restart_pair("rollUp05", "beams/rollUp", (), "0.5", "startTime", M/L, M)


# * * * * * * * * * * * * * * * Follower load * * * * * * * * * * * * * * * //

P = 134e3
_, _, eb = restart_pair(
    "followerLoad", "beams/followerLoad",
    (("system/controlDict", "deltaT", "0.01"),), "0.5", "latestTime",
    P, P*100.0)
dn = max(abs(math.sqrt(sum(x*x for x in vec(eb, "cantilever_end_n", j)))
             - P*t)/P for j, t in enumerate(eb["time"]))
check(dn < LOADTOL, "followerLoad: |end force| after the restart = 134 kN t"
      " (table Function1), max relative deviation %.1e (limit %g)"
      % (dn, LOADTOL))
check.done()
