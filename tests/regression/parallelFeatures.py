#!/usr/bin/env python3
"""What a serial run does, on 2 ranks (issue 22: the distributed design
carries dynamics, friction, the nested augmented Lagrangian update, pairs
that change ranks). Each case runs serially and on 2 or 3 ranks (beamMesh,
beamDecompose, decomposePar, mpirun -parallel) and is compared as in
parallel.py (tests/lib/parallelcase.py): the same steps and Newton
iterations, every residual within 1e-10 of its step's first (17 digits:
the newtonSolver debug switch), the contacts.dat rows (the same active
contacts, their numbers within 1e-10 of the largest of their group: a
vector's components together), beamState at the last time within 1e-10;
dynamic runs also the energy.dat rows (energies, p, h: 1e-10) and W, U,
Omega of the processors (1e-10).

- Dynamics: tutorials/dynamics/beamImpact (one beam per rank: the pair
  across ranks) with its penalty and the implicit midpoint rule, the
  same with the nested augmented Lagrangian and generalisedAlpha 0.5,
  the line-contact variant (beam2 dropped parallel onto beam1, as
  beamImpact.py), the first to the tutorial's end, t = 0.03 s (contacts
  from 0.005 s to 0.024 s), the others to 0.01 s; the 5 x 5 net with
  inertia (dynamicNet.py's, to t = 0.4). Restart of the decomposed
  midpoint run from t = 0.015 s, mid-chatter (velocities and
  accelerations of uniform/beamState) = the straight parallel run at
  0.03 s: W, U, beamState, energy.dat rows within 1e-8.
- Nested augmented Lagrangian, quasi-static: contactALM.py's load-unload
  of the perpendicular beams (one per rank) to t = 8.
- Friction: the crossed beams of tutorials/friction/stickSlip (coulomb,
  mu = 0.3) to t = 5 on 3 ranks, with a third beam far from them and in
  no pair between them in beamProperties: lower on rank 0, far on rank 1
  (a rank with no contact at all: its contactForce zero at every written
  time), upper on rank 2; the decomposed run restarted at t = 1.75
  (slipping) equals the straight parallel run at t = 5, uniform/
  contactState (stick points s0, u0, D0 and force ft0 included) within
  1e-8 of each entry's largest value, and the serial one.
- A contact that changes ranks: beam upper (13 cells, rank 1) pressed on
  beam lower (21 cells, rank 0) and slid along x onto lower2 (21 cells,
  rank 1), the two tilted by 0.02 in opposite directions, so that the
  active pair (lower, upper), whose rows ranks 0 and 1 add, hands over to
  (lower2, upper), on rank 1 alone: both in contacts.dat, one after the
  other, and the run = serial.
- Friction on a surface: two cables laid onto the seabed of
  tutorials/surfaceContact/cableOnSeabed with coulomb friction (mu = 0.3,
  eps_T 2e5 N/m^2), one per rank, to t = 0.5: the run = serial, contact
  rows of both cables, some sliding and some sticking; the decomposed run
  restarted at t = 0.3 = the straight parallel run at 0.5 (beamState,
  uniform/contactState (the master's) within 1e-8).
- A pass-through within one step that the search never sees: the
  perpendicular beams pushed through each other in one step (passThrough.py's
  case), one per rank, whose sweep each rank runs on its share of the
  grid: exit 1 and the serial run's stop word for word.
Each rank adds the rows of its own cells of every pair, in the order of
the pairs, so each row is summed as in the serial run: every difference
above is 0. (With a pair added by one rank into the other's rows, as
before, a cell's beam, contact and inertia terms were summed in another
order: 1e-12 of a step's first residual on beamImpact at 0.01 s, grown
by the chattering impact to 2e-10 at 0.012 s and 1e-5 at 0.018 s, as a
serial run whose thrown cell starts at 1 + 1e-15 m/s does; measured
2026-12-23.)"""

import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc
import parallelcase as pc

check = bc.Check("parallelFeatures")
TOL = pc.TOL


def set_contact(case, kind, body):
    """Replace the dictionary of contact kind (pointToPoint, ...)."""
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    i = text.index(kind)
    j = pc.block_end(text, text.index("{", i))
    with open(path, "w") as f:
        f.write(text[:i] + kind + "\n    {" + body + "}" + text[j:])


def dynamic_pair(name, entries=(), edit=None):
    serial, par = pc.case_pair("dynamics/beamImpact", name, entries, edit)
    bc.run(serial)
    bc.run_parallel(par, 2)
    return serial, par


def numbers(path):
    """The entries of a uniform/contactState file: key -> numbers."""
    with open(path) as f:
        text = f.read()
    text = text[text.index("// * *"):]
    out = {}
    for m in re.finditer(r"\n(\w+)\s+\d+\((.*)\);", text):
        vals = re.findall(r"[-+]?\d[\d.eE+-]*", m.group(2))
        out[m.group(1)] = [float(v) for v in vals]
    return out


def entries_difference(a, b):
    """Largest difference of two contactStates, each entry relative to its
    largest value; infinite if their entries differ in kind or size."""
    if set(a) != set(b) or any(len(a[k]) != len(b[k]) for k in a):
        return float("inf")
    worst = 0.0
    for k in a:
        scale = max([abs(x) for x in a[k]] + [0.0]) or 1.0
        worst = max([worst] + [abs(x - y)/scale
                               for x, y in zip(a[k], b[k])])
    return worst


# Dynamics: the point impact, midpoint rule, and its restart
END = ("system/controlDict", "endTime", "0.01")
serial, par = dynamic_pair("impact")
pc.compare_dynamic(check, "beamImpact (midpoint rule)", serial, par, 2,
                   "0.03")
restart = pc.restart_case(par, "parallel_impact_restart", "0.015")
bc.run_parallel(restart, 2, log="log.restart", mesh=False)
d = {f: pc.field_difference(pc.processor_field(par, "0.03", f),
                            pc.processor_field(restart, "0.03", f))
     for f in ("W", "U")}
d["state"] = pc.state_difference(pc.state(par + "/processor0", "0.03"),
                                 pc.state(restart + "/processor0", "0.03"))
_, ra = bc.per_step(par, "energy.dat")
_, rb = bc.per_step(restart, "energy.dat", "0.015")
ra = [[float(x) for x in r] for r in ra if float(r[0]) > 0.015]
rb = [[float(x) for x in r] for r in rb]
d["energy"] = (pc.column_difference([r[1:] for r in ra], [r[1:] for r in rb],
                                    pc.ENERGY_GROUPS)
               if len(ra) == len(rb) and ra else float("inf"))
check(max(d.values()) <= 1e-8,
      "beamImpact, 2 ranks: restart of the decomposed run at t = 0.015 s ="
      " straight parallel run at 0.03 s: W %.1e, U %.1e, beamState %.1e,"
      " %d energy.dat rows %.1e (<= 1e-8)"
      % (d["W"], d["U"], d["state"], len(rb), d["energy"]))

# The nested augmented Lagrangian with generalisedAlpha 0.5
ALM = """
        minAngle    20;
        law         augmentedLagrangian;
        penalty     1e6;
        gapTolerance 5.6e-6;
        update      nested;
        maxUpdates  50;
    """
GA = ("system/fvSchemes", "default", "generalisedAlpha 0.5")
serial, par = dynamic_pair("impactALM", [END, GA],
                           lambda c: set_contact(c, "pointToPoint", ALM))
pc.compare_dynamic(check, "beamImpact (nested ALM, generalisedAlpha 0.5)",
                   serial, par, 2, "0.01")


# The line contact: beam2 (0.8 m) dropped parallel onto beam1
def line_impact(case):
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    text = text.replace("start       (0 1.6284e-2 -0.5);",
                        "start       (-0.4 1.3284e-2 0);")
    text = text.replace("direction   (0 0 1);\n            length      1;",
                        "direction   (1 0 0);\n            length      0.8;")
    with open(path, "w") as f:
        f.write(text)
    set_contact(case, "pointToPoint", "")
    with open(path) as f:
        text = f.read()
    text = text.replace("pointToPoint\n    {}", """lineToLine
    {
        maxAngle    10;
        law         linearPenalty;
        penalty     1e8;
        passes      singlePass;
    }""")
    with open(path, "w") as f:
        f.write(text)


serial, par = dynamic_pair("impactLine", [END], line_impact)
pc.compare_dynamic(check, "beamImpact (line contact)", serial, par, 2, "0.01")

# The 5 x 5 net with inertia (beams 1-5 on rank 0, 6-10 on rank 1)
serial, par = pc.case_pair("pointContact/net5x5", "dynamicNet")
for c in (serial, par):
    bc.run(c, ())
    subprocess.check_call([sys.executable, os.path.join(
        bc.TOP, "tutorials", "pointContact", "net5x5", "addInertia"), c,
        "--duration", "1", "--deltaT", "0.002", "--scheme",
        "generalisedAlpha 0.5"], stdout=subprocess.DEVNULL)
    bc.set_entry(os.path.join(c, "system", "controlDict"), "endTime", "0.4")
bc.run(serial)
bc.run_parallel(par, 2)
pc.compare_dynamic(check, "net5x5 with inertia", serial, par, 2, "0.4")

# The nested augmented Lagrangian, quasi-static (contactALM.py's case)
def alm_load_unload(case):
    set_contact(case, "pointToPoint", " minAngle 20; law augmentedLagrangian;"
                " penalty 5e4; gapTolerance 5.6e-6; update nested;"
                " maxUpdates 50; ")
    path = os.path.join(case, "0", "W")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("table ((0 (0 0 0)) (6 (0 -0.12 0)))",
                             "table ((0 (0 0 0)) (6 (0 -0.12 0))"
                             " (12 (0 0 0)))"))


pc.run_case(check, "perpendicular beams, nested ALM load-unload",
            "pointContact/perpendicularBeams", "almNested", [2], "8",
            [("system/controlDict", "endTime", "8"),
             ("system/controlDict", "writeInterval", "10"),
             ("system/fvSolution", "maxIterations", "500")],
            alm_load_unload)

# Friction: the crossed beams (and a beam far from them, in no pair: rank 1
# has no contact at all), and a restart in slip
def far_beam(case):
    pc.duplicate_beam(case, "lower", "far", "start", (0, 0, 5))


serial, par = pc.run_case(check, "stickSlip (coulomb)", "friction/stickSlip",
                          "stickSlip", [3], "5", (), far_beam)
with open(os.path.join(par, "constant", "cellDecomposition")) as f:
    labels = f.read().split("(", 1)[1].split(")")[0].split()
written = [t for t in bc.times(os.path.join(par, "processor1"))
           if float(t) > 0]
force = [pc.processor_field(par, t, "contactForce")[13:26] for t in written]
check(labels == ["0"]*13 + ["1"]*13 + ["2"]*13 and written
      and all(c == 0 for f in force for v in f for c in v),
      "stickSlip, 3 ranks: lower on rank 0, far on rank 1, upper on rank 2;"
      " rank 1 has no contact: its contactForce zero at the %d written"
      " times" % len(written))
restart = pc.restart_case(par, "parallel_stickSlip_restart", "1.75")
bc.run_parallel(restart, 3, log="log.restart", mesh=False)
worst = 0.0
for case in (par, restart):
    for proc in ("processor1", "processor2"):
        worst = max(worst, float(os.path.exists(os.path.join(
            case, proc, "5", "uniform", "contactState")))*1e300)
a = numbers(os.path.join(par, "processor0", "5", "uniform", "contactState"))
b = numbers(os.path.join(restart, "processor0", "5", "uniform",
                         "contactState"))
c = numbers(os.path.join(serial, "5", "uniform", "contactState"))
worst = max(worst, entries_difference(a, b), entries_difference(c, b))
d = pc.state_difference(pc.state(par + "/processor0", "5"),
                        pc.state(restart + "/processor0", "5"))
check(max(worst, d) <= 1e-8 and "D0" in a,
      "stickSlip, 3 ranks: restart at t = 1.75 (slipping) = straight run at"
      " t = 5: contactState (s0, u0, D0, ft0; the master's, the only one)"
      " within"
      " %.1e of the straight parallel and serial ones, beamState %.1e"
      " (<= 1e-8)" % (worst, d))


# A contact that changes owner: upper slides from lower (rank 0) onto
# lower2 (rank 1)
def owner_change(case):
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    text = text.replace("nCells      $_nCells;", "nCells      21;", 1)
    text = text.replace("start       (-0.5 0 0);\n            direction"
                        "   (1 0 0);", "start       (-0.5 0.01 -0.2);\n"
                        "            direction   (1 -0.02 0);")
    text = text.replace("start       (0 0.1 -0.5);",
                        "start       (-0.1 0.104 -0.5);")
    text = re.sub(r"friction\s*\{[^}]*\}", "", text)
    text = text.replace("((lower upper))", "((lower upper) (lower2 upper))")
    with open(path, "w") as f:
        f.write(text)
    pc.duplicate_beam(case, "lower", "lower2", "start", (0, -0.02, 0.4))
    with open(path) as f:
        text = f.read()
    i = text.index("lower2")
    text = text[:i] + text[i:].replace("direction   (1 -0.02 0);",
                                       "direction   (1 0.02 0);", 1)
    with open(path, "w") as f:
        f.write(text)
    path = os.path.join(case, "0", "W")
    with open(path) as f:
        text = f.read()
    text = re.sub(r"_path\s+table\s*\([^;]*\);", "_path table ((0 (0 0 0))"
                  " (1 (0 -0.005 0)) (3 (0.2 -0.005 0)));", text)
    with open(path, "w") as f:
        f.write(text)


serial, par = pc.run_case(check, "owner change", "friction/stickSlip",
                          "ownerChange", [2], "3",
                          [("system/controlDict", "endTime", "3")],
                          owner_change)
with open(os.path.join(par, "constant", "cellDecomposition")) as f:
    labels = f.read().split("(", 1)[1].split(")")[0].split()
ranks = (labels[:21] == ["0"]*21 and labels[21:] == ["1"]*34)
rows = bc.contacts(par)
t0 = [r["time"] for r in rows if r["beamA"] == "lower"]
t1 = [r["time"] for r in rows if r["beamA"] == "lower2"]
both = sorted(set(t0) & set(t1))
check(ranks and t0 and t1 and min(t0) < min(t1) and max(t0) < max(t1)
      and max(t1) == 3,
      "owner change, 2 ranks: lower on rank 0, lower2 and upper on rank 1 %s;"
      " the contact of upper with lower (rows on ranks 0 and 1) from t = %s"
      " to %s, with lower2 (rank 1 alone) from t = %s to %s (both %d steps)"
      % (ranks, min(t0) if t0 else "-", max(t0) if t0 else "-",
         min(t1) if t1 else "-", max(t1) if t1 else "-", len(both)))


# Friction on a surface: two cables laid onto a seabed with Coulomb
# friction (mu = 0.3), one per rank, to t = 0.5 (sliding and sticking
# rows), and a restart of the decomposed run at t = 0.3
def seabed_friction(case):
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    old = "            penalty     2e5;"
    assert text.count(old) == 1, old
    with open(path, "w") as f:
        f.write(text.replace(old, old + "\n            friction { law coulomb;"
                             " mu 0.3; penalty 2e5; }"))
    pc.duplicate_beam(case, "cable", "cable2", "start", (0, 5, 0))


serial, par = pc.run_case(check, "two cables on a seabed with friction",
                          "surfaceContact/cableOnSeabed", "seabedFriction",
                          [2], "0.5", [("system/controlDict", "endTime",
                                        "0.5")], seabed_friction)
rows = bc.contacts(par)
slide = sum(1 for r in rows if r["slip"] == 1)
cables = set(r["beamA"] for r in rows)
restart = pc.restart_case(par, "parallel_seabedFriction_restart", "0.3")
bc.run_parallel(restart, 2, log="log.restart", mesh=False)
d = pc.state_difference(pc.state(par + "/processor0", "0.5"),
                        pc.state(restart + "/processor0", "0.5"))
worst = 0.0
a = numbers(os.path.join(par, "processor0", "0.5", "uniform",
                         "contactState"))
b = numbers(os.path.join(restart, "processor0", "0.5", "uniform",
                         "contactState"))
worst = max(worst, entries_difference(a, b))
check(0 < slide < len(rows) and cables == {"cable", "cable2"}
      and max(worst, d) <= 1e-8,
      "two cables on a seabed with friction, 2 ranks: %d contact rows of"
      " both cables, %d sliding; restart at t = 0.3 = straight run at"
      " t = 0.5: beamState %.1e, contactState (the master's) %.1e"
      " (<= 1e-8)" % (len(rows), slide, d, worst))


# A pass-through within one step that the search never sees, on 2 ranks:
# each rank sweeps its share of the grid, and the stop is the serial one
def push_through(name):
    case = bc.prepare("pointContact/perpendicularBeams", name)
    for path, old, new in (
            ("constant/beamProperties", "start       (0 1.1284e-2 -0.5);",
             "start       (0 0.061284 -0.5);"),
            ("0/W", "table ((0 (0 0 0)) (6 (0 -0.12 0)))",
             "table ((0 (0 0 0)) (1 (0 -0.2 0)))")):
        full = os.path.join(case, path)
        text = open(full).read()
        assert old in text, "%s not in %s" % (old, full)
        open(full, "w").write(text.replace(old, new))
    control = os.path.join(case, "system", "controlDict")
    bc.set_entry(control, "endTime", 1)
    bc.set_entry(control, "deltaT", 1)
    return case


def stop_message(log):
    m = re.search(r"Contact pass-through within the step.*?larger"
                  r" searchDistance[^.]*\.",
                  " ".join(open(log).read().split()))
    return m.group(0) if m else None


serial = push_through("parallel_pushBeams_serial")
bc.run(serial, apps=("beamMesh",))
okS, rcS = pc.fails(["beamContactFoam", "-case", serial], serial,
                    "log.beamContactFoam", ["within the step"])
par = push_through("parallel_pushBeams_parallel")
bc.write_decompose_dict(par, 2)
bc.run(par, ("beamMesh", "beamDecompose"))
subprocess.call(["decomposePar", "-force", "-case", par],
                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
okP, rcP = pc.fails(bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case",
                                    par], par, "log.beamContactFoam",
                    ["within the step", "beam1", "beam2"])
mS = stop_message(os.path.join(serial, "log.beamContactFoam"))
mP = stop_message(os.path.join(par, "log.beamContactFoam"))
check(okS and okP and mS is not None and mS == mP,
      "perpendicular beams pushed through each other in one step, 2 ranks:"
      " exit %d (serial %d), the serial run's pass-through stop %s"
      % (rcP, rcS, "word for word" if mS and mS == mP else
         "NOT found: %r against %r" % (mP, mS)))

check.done()
