#!/usr/bin/env python3
"""A dynamic run stopped and restarted continues exactly: the flying
spaghetti (Newmark, dt = 5e-3) to t = 8 straight, and to t = 4 (during
the loads) then restarted from that time (startFrom latestTime) to
t = 8. The restart reads the velocities and accelerations of
uniform/beamState (they are not in the written fields to the last bit):
W, U and Omega at t = 8 must equal the straight run's within 1e-8
(m, m/s, rad/s; writePrecision 12 limits the comparison to about 1e-11
of the values), and so must the energy.dat rows of the restarted part.
Also with generalisedAlpha 0.5, whose auxiliary accelerations differ from
the accelerations: a restart without them would show here. And with
contact: tutorials/dynamics/beamImpact restarted in the middle of the
impact (at the first written time from t = 0.013 s where a contact is
active: the chattering contact moves by a few 1e-5 s with the round-off,
so each restart time is chosen from the straight run), to t = 0.0175 s:
W, U, Omega and contactForce as the straight run's (1e-8; contactForce
relative to its largest value), and the contacts.dat rows of the restart
(the pairs; their points and forces to 1e-8, the forces of the largest)
as the straight run's. The same with the augmented Lagrangian (penalty
1e6 N/m, gapTolerance 5.6e-6 m, nested updates, Newmark;
tests/regression/beamImpact.py) restarted where a contact holds with a
multiplier (the first such written time from 0.013 s), to t = 0.018 s: also the multipliers
(lambda of uniform/contactState at t = 0.018 s and in the times written
between, relative to the largest) as the straight run's (1e-8). And
restarted where the pair is tracked but inactive (the nested updates
keep the contact chattering from 0.0121 s, with gaps; the first such
written time from 0.0138 s), to t = 0.018 s: the same checks. Before the step-owned system dropped the
blocks a dynamic assembly did not use, that restart differed (U by
1.2e-2 m/s at 0.018 s): the straight run kept the old contact's blocks in
the pattern, the restart did not, so the elimination orders differed by
round-off, which the chattering contact amplified. And with friction
(the case of tests/regression/frictionImpact.py) restarted at
t = 0.0121 s, where the contact slides, to t = 0.0135 s: every
uniform/beamState written after the restart identical to the straight
run's, to the bit (a restart that took the stick point and force from
the start's own evaluation at the step end was 1.1e-10 m/s off)."""

import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("dynamicRestart")
for scheme in ("Newmark", "generalisedAlpha 0.5"):
    tag = scheme.split()[0]
    entries = [("system/fvSchemes", "default", scheme),
               ("system/controlDict", "endTime", "8"),
               ("system/controlDict", "writeInterval", "200")]
    straight = bc.prepare("dynamics/flyingSpaghetti",
                          "dynamicRestart_straight_" + tag, entries)
    bc.run(straight)
    case = bc.prepare("dynamics/flyingSpaghetti", "dynamicRestart_" + tag,
                      entries[:1] + [("system/controlDict", "endTime", "4"),
                                     entries[2]])
    bc.run(case)
    bc.set_entry(os.path.join(case, "system", "controlDict"), "endTime", "8")
    bc.set_entry(os.path.join(case, "system", "controlDict"), "startFrom",
                 "latestTime")
    bc.run(case, apps=("beamContactFoam",))
    worst = {}
    for field in ("W", "U", "Omega"):
        a = bc.read_field(os.path.join(straight, "8", field))["internalField"]
        b = bc.read_field(os.path.join(case, "8", field))["internalField"]
        worst[field] = max(abs(x - y) for u, v in zip(a, b)
                           for x, y in zip(u, v))
    _, ra = bc.per_step(straight, "energy.dat")
    _, rb = bc.per_step(case, "energy.dat", "4")
    ra = {r[0]: [float(x) for x in r] for r in ra}
    de = max(abs(x - y)/(1 + abs(x)) for r in rb
             for x, y in zip(ra[r[0]], [float(v) for v in r]))
    check(max(worst.values()) < 1e-8 and de < 1e-8 and len(rb) == 800,
          "%s: restart at t = 4 = straight run at t = 8: max difference W"
          " %.1e m, U %.1e m/s, Omega %.1e rad/s; energy.dat rows %.1e"
          " (%d rows; limit 1e-8)" % (scheme, worst["W"], worst["U"],
                                      worst["Omega"], de, len(rb)))
alm = """pointToPoint
    {
        minAngle    20;
        law         augmentedLagrangian;
        penalty     1e6;
        gapTolerance 5.6e-6;
        update      nested;
        maxUpdates  50;
    }"""


def use_alm(case):
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    i = text.index("pointToPoint")
    j = text.index("}", i) + 1
    with open(path, "w") as f:
        f.write(text[:i] + alm + text[j:])


def multipliers(case, t):
    path = os.path.join(case, t, "uniform", "contactState")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        text = f.read()
    m = re.search(r"\nlambda\s+(\d+)\s*\(([^)]*)\)", text)
    return [float(x) for x in m.group(2).split()] if m else []


def tracked(case, t):
    """(pairs in uniform/contactState, of them active) at time t."""
    path = os.path.join(case, t, "uniform", "contactState")
    if not os.path.exists(path):
        return 0, 0
    with open(path) as f:
        m = re.search(r"\nactive\s+(\d+)\s*\(([^)]*)\)", f.read())
    flags = [int(x) for x in m.group(2).split()] if m else []
    return len(flags), sum(flags)


def active_rows(case, t):
    """The contacts.dat rows of time t (the active contacts)."""
    _, rows = bc.per_step(case, "contacts.dat")
    return sum(1 for r in rows if abs(float(r[0]) - float(t)) < 1e-9)


def holds(case, law, t, between):
    """Is time t of the straight run what the restart is to start from: a
    contact that holds (with a multiplier for the augmented Lagrangian),
    or (between) a tracked pair between two contacts?"""
    pairs, on = tracked(case, t)
    if between:
        return active_rows(case, t) == 0 and pairs >= 1 and on == 0
    return active_rows(case, t) >= 1 and (law == "linearPenalty"
                                          or max([0.0] + multipliers(case, t))
                                          > 0)


# The restart time: the first written time of the straight run in a window
# where its premise holds (the chatter of the contact moves by a few 1e-5 s
# with the round-off, and a contact holds at a written time or not)
for law, lo, hi, between, t1, tag in (
        ("linearPenalty", 0.013, 0.0145, False, "0.0175", ""),
        ("augmentedLagrangian", 0.013, 0.0145, False, "0.018", "ALMholds"),
        ("augmentedLagrangian", 0.0138, 0.0146, True, "0.018", "ALMgap")):
    entries = [("system/controlDict", "endTime", t1)]
    straight = bc.prepare("dynamics/beamImpact",
                          "dynamicRestart_impactStraight" + tag, entries)
    if tag:
        use_alm(straight)
    bc.run(straight)
    t0 = next((t for t in bc.times(straight) if lo <= float(t) <= hi
               and holds(straight, law, t, between)), None)
    if t0 is None:
        check(False, "beamImpact (%s, Newmark): a written time in [%g, %g] s"
              " where %s" % (law, lo, hi, "the pair is tracked but inactive"
                             if between else "a contact holds"))
        continue
    case = bc.prepare("dynamics/beamImpact", "dynamicRestart_impact" + tag,
                      [("system/controlDict", "endTime", t0)])
    if tag:
        use_alm(case)
    bc.run(case)
    bc.set_entry(os.path.join(case, "system", "controlDict"), "endTime", t1)
    bc.set_entry(os.path.join(case, "system", "controlDict"), "startFrom",
                 "latestTime")
    bc.run(case, apps=("beamContactFoam",))
    worst = {}
    for field in ("W", "U", "Omega", "contactForce"):
        a = bc.read_field(os.path.join(straight, t1, field))
        b = bc.read_field(os.path.join(case, t1, field))
        a, b = a["internalField"], b["internalField"]
        scale = max(1.0, max(abs(x) for u in a for x in u))
        worst[field] = max(abs(x - y) for u, v in zip(a, b)
                           for x, y in zip(u, v))/scale
    _, ra = bc.per_step(straight, "contacts.dat")
    _, rb = bc.per_step(case, "contacts.dat", t0)
    at = {}
    for r in ra:
        at.setdefault(r[0], []).append(r)
    # the same pairs (kind, beams, cells), the points in the cells (xi in
    # [-1, 1]) within 1e-8 and the forces within 1e-8 of the largest force
    # (as contactForce): the restart rebuilds the rotations from the
    # written rotation vectors, so a parameter that is zero in the straight
    # run may come out at round-off (1e-14), and a gap at round-off of the
    # positions (1e-15 m) times the penalty 1e8 N/m
    fmax = max(abs(float(q[9])) for q in ra)
    same = all(at.get(r[0], []) and any(
        r[1:4] == q[1:4] and r[5:7] == q[5:7]
        and max(abs(float(r[k]) - float(q[k])) for k in (4, 7)) <= 1e-8
        and abs(float(r[9]) - float(q[9])) <= 1e-8*fmax
        for q in at[r[0]]) for r in rb)
    active = active_rows(case, t0)
    lam0 = multipliers(case, t0)
    dl, nl, top = 0.0, 0, max([1.0] + lam0)
    for t in bc.times(case):
        if float(t) > float(t0):
            la, lb = multipliers(straight, t), multipliers(case, t)
            nl += len(lb)
            dl = (float("inf") if len(la) != len(lb) else
                  max([dl] + [abs(x - y) for x, y in zip(la, lb)]))
    # At t0 of the restart, as of the straight run: a contact holds (with
    # a multiplier for the augmented Lagrangian), or between two contacts
    # the pair is tracked but inactive (no multiplier)
    pairs, _ = tracked(case, t0)
    held = holds(case, law, t0, between)
    check(max(worst.values()) < 1e-8 and same and len(rb) > 0
          and held and dl <= 1e-8*top,
          "beamImpact (%s, Newmark): restart at t = %s s (%d active"
          " contact(s) then, %d pair(s) tracked, multipliers %s N) ="
          " straight run at t = %s s:"
          " max difference W %.1e m, U %.1e m/s, Omega %.1e rad/s,"
          " contactForce %.1e relative, multipliers %.1e relative (%d in"
          " the written times); %d contacts.dat rows of the restart as the"
          " straight run's: %s (limit 1e-8)"
          % (law, t0, active, pairs,
             " ".join("%.1f" % x for x in lam0) or "none",
             t1, worst["W"], worst["U"], worst["Omega"],
             worst["contactForce"], dl/top, nl, len(rb), same))

# Friction in the impact (the case of tests/regression/frictionImpact.py:
# coulomb mu 0.2, beam2 thrown also along beam1, so the contact slides),
# restarted at t = 0.0121 s, where the contact is active and sliding, to
# t = 0.0135 s: the restart starts from the stick point and force read.
# (Before, its first storeState took them from the start's evaluation at
# the step end, where the straight run's are of its step midpoint: U
# 1.1e-10 m/s off at 0.0135 s, below any 1e-8 tolerance; so the check is
# of the bits, every uniform/beamState written after the restart)
def friction_case(name, end):
    case = bc.prepare("dynamics/beamImpact", name,
                      [("system/controlDict", "endTime", end),
                       ("system/controlDict", "writeInterval", "10")])
    bp = os.path.join(case, "constant", "beamProperties")
    with open(bp) as f:
        text = f.read()
    old = "        penalty     1e8;                // N/m\n"
    with open(bp, "w") as f:
        f.write(text.replace(old, old + "        friction { law coulomb;"
                             " mu 0.2; penalty 1e8; }\n"))
    u = os.path.join(case, "0", "U")
    with open(u) as f:
        text = f.read()
    with open(u, "w") as f:
        f.write(text.replace("(0 -1 0)", "(1 -1 0)"))
    return case


def read(path):
    with open(path) as f:
        return f.read()


t0, t1 = "0.0121", "0.0135"
straight = friction_case("dynamicRestart_frictionStraight", t1)
case = friction_case("dynamicRestart_friction", t0)
bc.run(straight)
bc.run(case)
bc.set_entry(os.path.join(case, "system", "controlDict"), "endTime", t1)
bc.set_entry(os.path.join(case, "system", "controlDict"), "startFrom",
             "latestTime")
bc.run(case, apps=("beamContactFoam",))
m = re.search(r"\nft0\s+\d+\s*\(\(([^)]*)\)",
              read(os.path.join(case, t0, "uniform", "contactState")))
ft0 = sum(float(x)**2 for x in m.group(1).split())**0.5 if m else 0.0
later = [t for t in bc.times(case) if float(t) > float(t0)]
same = [read(os.path.join(straight, t, "uniform", "beamState"))
        == read(os.path.join(case, t, "uniform", "beamState"))
        for t in later]
du = max(abs(x - y) for t in later for u, v in zip(
    bc.read_field(os.path.join(straight, t, "U"))["internalField"],
    bc.read_field(os.path.join(case, t, "U"))["internalField"])
    for x, y in zip(u, v))
check(tracked(case, t0) == (1, 1) and ft0 > 0 and len(same) == 14
      and all(same) and du == 0,
      "beamImpact with friction (coulomb 0.2, sliding) restarted at t = %s s"
      " (a contact active, tangential force %.1f N): uniform/beamState at"
      " %d of the %d times written to t = %s s identical to the straight"
      " run's (limit: all); max difference U %.1e m/s"
      % (t0, ft0, sum(same), len(same), t1, du))
check.done()
