#!/usr/bin/env python3
"""Parallel runs (beamMesh, beamDecompose, decomposePar, mpirun -np N
beamContactFoam -parallel) against the serial run of the same case:

- net5x5 (point contact: beams 1-5 on rank 0, 6-10 on rank 1, so every
  contact pair has its beams on different ranks; a rank with no contact:
  parallelFeatures.py),
  twistTwoBeams8pi to t = 0.5 (line contact, one beam per rank), the
  seven-wire strand on 2 and 3 ranks (line contact, 7 beams), two cables
  on the seabed (surface contact, one per rank; also with the seabed a
  triangulation, type triSurface, and two drums, type cylinder, one per
  cable: these two with blockLU gathered only, see there) and two hairpins
  (self-contact, one per rank, to t = 1.8: in contact from 1.67), and the
  tutorial tutorials/parallel/net20x20 to t = 0.1, each to the end of
  its (shortened) run; each also with linearSolver schurComplement (the
  distributed substructuring solve: the separator of a bisection of the
  cell centres; on 3 ranks for the strand, two levels of bisection, one
  part of one rank and one of two; net5x5 also on 4 ranks) on the same
  ranks, against the serial
  blockLU run (round-off: the sums of the elimination in another order;
  for the net20x20 the same Newton solves cut back, whose residuals are
  not compared: the diverging iterations amplify round-off).
- Per case: the same steps, the same Newton iterations per step, the
  residual norms of every iteration (logged with 17 digits: the
  newtonSolver debug switch) equal within 1e-10 of the step's first
  residual; the same contacts.dat rows (active contacts: time, kind,
  beams, cells) with numbers within 1e-10 (relative to each column's
  largest value; a force component's to the largest force, xi's to its
  range 1: a component or a closest-point parameter near zero carries the
  round-off of its vector's size); the other postProcessing files (newton,
  beamEnds, reactions, contactSummary, lineForce, surfaces) with the same
  comment lines, rows, words and times, and with blockLU gathered the
  same numbers (1e-10 of the largest of each quantity over the run; the
  distributed solvers' are printed: a force's round-off is that of the
  section's stiffness, not of the run's forces); w and Lambda of
  uniform/beamState (17 digits) of the
  last time within 1e-10 (of the beam length, of 1). The summed contact
  blocks of a pair across ranks are added in another order than in
  serial, so round-off may differ; 1e-10 leaves room for that and for
  nothing else (a wrong block or a lost contact changes the residuals
  at 1e-3 or more).
- net5x5: reconstructPar gives W, Theta and the points of the serial run
  (1e-10 of the largest value); a restart of the decomposed run from
  t = 0.5 reproduces the straight parallel run at t = 1 (beamState
  within 1e-8, the issue's tolerance), also with schurComplement, and
  on 3 ranks after reconstructPar and decomposePar of t = 0.5; the
  restart state (uniform/beamState, contactState) is written once, by
  the master, and the reconstructed case's holds every beam;
  foamToVTK runs on the reconstructed case, and foamToVTK -parallel on
  the decomposed one gives its cells, points and W (float32, 1e-6). The
  schurComplement run
  bisects the rows again only where the partition no longer holds (fewer
  bisections than half its steps), and prints every rank's split.
- The critical-point check (stopAtCriticalPoints, eigenvalue estimates by
  solveAgain) on two round beams shortened past buckling, one per rank,
  gathered and schurComplement: the same stop, the same residuals within
  1e-10.
- Bad input: a decomposition that splits a beam, a missing processor
  directory, more ranks than processor directories, beamDecompose with
  method scotch or more ranks than beams: each exits non-zero with a
  message naming the cause.
- Dynamics, friction, the nested augmented Lagrangian update and a
  contact that changes owner: tests/regression/parallelFeatures.py.
"""

import functools
import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc
import parallelcase as pc

check = bc.Check("parallel")
TOL = pc.TOL


compare = functools.partial(pc.compare, check)
run_case = functools.partial(pc.run_case, check, schur=True)
run_schur = functools.partial(pc.run_schur, check)
use_solver = pc.use_solver
case_pair, duplicate_beam, debug_switch = (pc.case_pair, pc.duplicate_beam,
                                           pc.debug_switch)
state, state_difference, fails = pc.state, pc.state_difference, pc.fails
rows_of_rank = pc.rows_of_rank


# Point contact: the net (beams 1-5 on rank 0, 6-10 on rank 1)
serial, par = run_case("net5x5", "pointContact/net5x5", "net5x5", [2], "1")
# ... and the distributed solve on 4 ranks (2 or 3 beams each; three
# separators of two levels of bisection)
run_schur("net5x5", "pointContact/net5x5", "net5x5", serial, "1", ranks=4)
rows, own0, across = rows_of_rank(par, ["beam%d" % i for i in range(1, 6)])
check(len(rows) > 0 and len(across) == len(rows),
      "net5x5: %d contact rows, %d of pairs with their beams on different"
      " ranks (each rank adds its beam's rows)" % (len(rows), len(across)))

# The distributed solver: MUMPS's LU of the matrix distributed over the
# ranks (linearSolver petsc) against the serial blockLU run
petscPar = bc.prepare("pointContact/net5x5", "parallel_net5x5_petsc")
use_solver(petscPar, "petsc; petscCoeffs { type direct; }")
debug_switch(petscPar)
bc.run_parallel(petscPar, 2)
compare("net5x5, petsc direct", serial, petscPar, 2, "1", exact=False)

# reconstructPar and foamToVTK
with open(os.path.join(par, "log.reconstructPar"), "w") as f:
    rc = subprocess.call(["reconstructPar", "-case", par], stdout=f,
                         stderr=subprocess.STDOUT)
worst = 0.0
for field in ("W", "Theta"):
    a = bc.read_field(os.path.join(serial, "1", field))["internalField"]
    b = bc.read_field(os.path.join(par, "1", field))["internalField"]
    scale = max(abs(c) for v in a for c in v) or 1.0
    worst = max([worst] + [abs(p - q)/scale for u, v in zip(a, b)
                           for p, q in zip(u, v)])
pa = bc.read_points(os.path.join(serial, "1", "polyMesh", "points"))
pb = bc.read_points(os.path.join(par, "1", "polyMesh", "points"))
worst = max([worst] + [abs(p - q) for u, v in zip(pa, pb)
                       for p, q in zip(u, v)])
check(rc == 0 and len(pa) == len(pb) and worst <= TOL,
      "net5x5: reconstructPar exit %d, W, Theta, points at t = 1 within"
      " %.1e of the serial run (<= %g)" % (rc, worst, TOL))

# The restart state once per written time: the master's (processor0),
# which reconstructPar copies to the case whole (every beam)
copies = [name for p in (0, 1) for name in ("beamState", "contactState")
          if os.path.exists(os.path.join(par, "processor%d" % p, "1",
                                         "uniform", name))]
d = state_difference(state(serial, "1"), state(par, "1"))
check(copies == ["beamState", "contactState"] and d <= TOL,
      "net5x5: uniform/beamState and contactState written by the master"
      " only (found %s), the reconstructed beamState that of every beam"
      " within %.1e of the serial one (<= %g)" % (copies, d, TOL))
with open(os.path.join(par, "log.foamToVTK"), "w") as f:
    rc = subprocess.call(["foamToVTK", "-case", par, "-latestTime"],
                         stdout=f, stderr=subprocess.STDOUT)
check(rc == 0 and os.path.isdir(os.path.join(par, "VTK")),
      "net5x5: foamToVTK on the reconstructed case, exit %d" % rc)


def vtk_arrays(case, name):
    """NumberOfCells and the Points and W arrays of the internal.vtu of
    the latest time that foamToVTK -ascii -name <name> wrote in case."""
    top = os.path.join(case, name)
    series = sorted(d for d in os.listdir(top)
                    if os.path.isdir(os.path.join(top, d)))
    with open(os.path.join(top, series[-1], "internal.vtu")) as f:
        text = f.read()
    cells = int(re.search(r"NumberOfCells='(\d+)'", text).group(1))
    arrays = {}
    for key in ("Points", "W"):
        m = re.search(r"<DataArray[^>]*Name='%s'[^>]*>(.*?)</DataArray>"
                      % key, text, re.S)
        arrays[key] = [float(x) for x in m.group(1).split()] if m else []
    return cells, arrays


# foamToVTK -parallel on the decomposed case: the same cells, points and W
# as foamToVTK on the reconstructed one (both ASCII, float32)
with open(os.path.join(par, "log.foamToVTK.ascii"), "w") as f:
    rcS = subprocess.call(["foamToVTK", "-case", par, "-latestTime",
                           "-ascii", "-name", "VTKreconstructed"],
                          stdout=f, stderr=subprocess.STDOUT)
with open(os.path.join(par, "log.foamToVTK.parallel"), "w") as f:
    rcP = subprocess.call(bc.mpirun(2) + ["foamToVTK", "-parallel", "-case",
                                          par, "-latestTime", "-ascii",
                                          "-name", "VTKparallel"],
                          stdout=f, stderr=subprocess.STDOUT)
try:
    nS, aS = vtk_arrays(par, "VTKreconstructed")
    nP, aP = vtk_arrays(par, "VTKparallel")
except (OSError, AttributeError, IndexError):
    nS, aS, nP, aP = -1, {}, -2, {}
worst = 0.0
same = nS == nP and all(aS.get(k) and len(aS[k]) == len(aP.get(k, []))
                        for k in ("Points", "W"))
if same:
    for k in ("Points", "W"):
        scale = max(abs(x) for x in aS[k]) or 1.0
        worst = max([worst] + [abs(x - y)/scale
                               for x, y in zip(aS[k], aP[k])])
check(rcS == 0 and rcP == 0 and same and nS == 510 and worst <= 1e-6,
      "net5x5: foamToVTK -parallel on the decomposed case, exit %d: %d"
      " cells (reconstructed %d, want 510), points and W within %.1e of"
      " the reconstructed case's (<= 1e-6, float32)" % (rcP, nP, nS, worst))

# Restart of the decomposed run from t = 0.5
restart = pc.restart_case(par, "parallel_net5x5_restart", "0.5")
bc.run_parallel(restart, 2, log="log.restart", mesh=False)
d = state_difference(state(par + "/processor0", "1"),
                     state(restart + "/processor0", "1"))
check(d <= 1e-8, "net5x5: restart of the decomposed run from t = 0.5 ="
      " straight parallel run at t = 1 within %.1e (<= 1e-8)" % d)

# ... and on 3 ranks: its t = 0.5 reconstructed (reconstructPar
# -latestTime), decomposed again (beamDecompose and decomposePar -force
# -latestTime for 3 ranks) and run on to t = 1
restart3 = pc.restart_case(par, "parallel_net5x5_restart3", "0.5")
rcs = [subprocess.call(["reconstructPar", "-latestTime", "-case", restart3],
                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)]
for d in os.listdir(restart3):
    if d.startswith("processor"):
        shutil.rmtree(os.path.join(restart3, d))
bc.write_decompose_dict(restart3, 3)
bc.run(restart3, ("beamDecompose",))
rcs.append(subprocess.call(["decomposePar", "-force", "-latestTime", "-case",
                            restart3], stdout=subprocess.DEVNULL,
                           stderr=subprocess.STDOUT))
bc.run_parallel(restart3, 3, log="log.restart", mesh=False)
d = state_difference(state(par + "/processor0", "1"),
                     state(restart3 + "/processor0", "1"))
t3 = bc.times(restart3 + "/processor2")
check(rcs == [0, 0] and t3[:1] == ["0.5"] and t3[-1:] == ["1"]
      and d <= 1e-8,
      "net5x5: the decomposed run's t = 0.5 reconstructed, decomposed for"
      " 3 ranks and run on = straight 2-rank run at t = 1 within %.1e"
      " (<= 1e-8; processor2 holds %s .. %s)"
      % (d, t3[0] if t3 else "nothing", t3[-1] if t3 else ""))

# The partition of the rows kept while it holds (100 steps, contacts
# appearing until t = 0.6), and each rank's split: rank 0's the master's
# own line (the same numbers)
schur5 = os.path.join(bc.RUN, "parallel_net5x5_schur2")
with open(os.path.join(schur5, "log.beamContactFoam")) as f:
    text = f.read()
line = re.findall(r"Wall-clock time: .*", text)[-1]
m = re.search(r"(\d+) bisections of the rows", line)
ranks = re.findall(r"^    rank (\d+): assembly (\S+) s .*linear solver (\S+)"
                   r" s", text, re.M)
own = (re.search(r"assembly (\S+) s", line).group(1),
       re.search(r"linear solver (\S+) s", line).group(1))
check(m is not None and 1 <= int(m.group(1)) < 50
      and [r[0] for r in ranks] == ["0", "1"] and ranks[0][1:] == own,
      "net5x5, schurComplement: %s bisections of the rows in 100 steps"
      " (1 ... 49: kept while they hold); the split of each rank printed"
      " (ranks %s), rank 0's = the master's (assembly %s s, linear solver"
      " %s s)" % (m.group(1) if m else "no", [r[0] for r in ranks],
                  own[0], own[1]))

# ... with schurComplement, whose partition at the restart has no pattern
# of a step before to go by (the straight run's had one)
restart = pc.restart_case(schur5, "parallel_net5x5_schur_restart", "0.5")
bc.run_parallel(restart, 2, log="log.restart", mesh=False)
d = state_difference(state(schur5 + "/processor0", "1"),
                     state(restart + "/processor0", "1"))
check(d <= 1e-8, "net5x5, schurComplement: restart of the decomposed run"
      " from t = 0.5 = straight parallel run at t = 1 within %.1e (<= 1e-8)"
      % d)

# Line contact, one beam per rank
run_case("twistTwoBeams8pi", "lineContact/twistTwoBeams8pi", "twist8pi",
         [2], "0.5", [("system/controlDict", "endTime", "0.5"),
                      ("system/controlDict", "writeInterval", "50")])

# The strand: 7 beams on 2 and 3 ranks
run_case("sevenWireStrand", "strands/sevenWireStrand", "strand", [2, 3],
         "1")

# Surface contact: two cables on the seabed, one per rank; the seabed as
# a plane, and with the gathered blockLU (the results of the serial run to
# the last bit) as a triangulation of it (triSurface: four triangles whose
# shared edges do not pass under the cables) and as two drums (cylinders
# of radius 1000 m whose top lines lie under the cables: one surface per
# cable, so that each rank has the contacts of one surface only). Not with
# schurComplement: the first step of this case (37 Newton iterations, the
# residual rising and falling by 100 times) amplifies the round-off of
# another elimination order, and on the triangulated seabed the serial
# run with sparseLU differs from the one with blockLU by 3.2e-5 of the
# step's first residual, schurComplement by 3.5e-5 (the converged states
# within 1.2e-13; on the drums schurComplement's contacts.dat numbers
# 2.4e-10 of their columns' largest; measured 2026-12-24)
def two_cables(case, surface=None):
    duplicate_beam(case, "cable", "cable2", "start", (0, 5, 0))
    if surface is None:
        return
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    m = re.search(r"\n\s*seabed\s*\{", text)
    end = pc.block_end(text, m.end() - 1)
    block = text[m.start():end]
    plane = (r"type\s+plane;\s*point\s+\(0 0 0\);\s*normal\s+\(0 0 1\);"
             r"(\s*//[^\n]*)?")
    if surface == "triSurface":
        block, n = re.subn(plane, 'type triSurface; file "seabed.stl";',
                           block)
    else:
        drums = []
        for name, y, beam in (("drum", 0, "cable"), ("drum2", 5, "cable2")):
            b, n = re.subn(plane, "type cylinder; point (0 %d -1000); axis"
                           " (1 0 0); radius 1000;" % y, block)
            b = b.replace("seabed", name, 1).replace("beams       all;",
                                                      "beams (%s);" % beam)
            drums.append(b)
        block = "".join(drums)
    assert n == 1, "no seabed plane in %s" % path
    with open(path, "w") as f:
        f.write(text[:m.start()] + block + text[end:])
    if surface == "triSurface":
        stl = os.path.join(case, "constant", "triSurface", "seabed.stl")
        os.makedirs(os.path.dirname(stl))
        p = [(-20, -20), (100, -20), (100, 2.5), (-20, 2.5), (100, 25),
             (-20, 25)]
        with open(stl, "w") as f:
            f.write("solid seabed\n")
            for tri in ((0, 1, 2), (0, 2, 3), (3, 2, 4), (3, 4, 5)):
                f.write("  facet normal 0 0 1\n    outer loop\n")
                for k in tri:
                    f.write("      vertex %r %r 0\n" % p[k])
                f.write("    endloop\n  endfacet\n")
            f.write("endsolid seabed\n")


for label, name, surface in [
        ("cableOnSeabed x 2", "seabed", None),
        ("cableOnSeabed x 2, triSurface", "seabedSTL", "triSurface"),
        ("cableOnSeabed x 2, cylinders", "seabedDrum", "cylinder")]:
    serial, par = pc.run_case(check, label, "surfaceContact/cableOnSeabed",
                              name, [2], "0.3",
                              [("system/controlDict", "endTime", "0.3")],
                              functools.partial(two_cables, surface=surface),
                              schur=surface is None)
    rows = bc.contacts(par)
    cables = {b: sum(1 for r in rows if r["beamA"] == b)
              for b in ("cable", "cable2")}
    check(all(cables.values()) and sum(cables.values()) == len(rows),
          "%s: contact rows of both cables (cable on rank 0: %d, cable2 on"
          " rank 1: %d)" % (label, cables["cable"], cables["cable2"]))


# Self-contact: two hairpins, one per rank
def two_hairpins(case):
    duplicate_beam(case, "beam", "beam2", "centre", (0.5, 0, 0))
    bc.set_entry(os.path.join(case, "constant", "beamProperties"), "self",
                 "(beam beam2)")


serial, par = run_case("hairpin x 2", "selfContact/hairpin", "hairpin", [2],
                       "1.8", [("system/controlDict", "endTime", "1.8")],
                       two_hairpins)
rows = bc.contacts(par)
selfRows = {b: sum(1 for r in rows if r["beamA"] == r["beamB"] == b)
            for b in ("beam", "beam2")}
check(rows and all(selfRows.values())
      and sum(selfRows.values()) == len(rows),
      "hairpin x 2: every one of the %d contact rows a self-contact (beam on"
      " rank 0: %d, beam2 on rank 1: %d), each owned by its beam's rank"
      % (len(rows), selfRows["beam"], selfRows["beam2"]))

# The critical-point check (estimates of the eigenvalues by solveAgain,
# the determinant's sign): two round clamped beams (buckling.py's) shortened
# past buckling, one per rank; stopAtCriticalPoints stops both runs at the
# same state. The shortening in 12 digits (decomposePar writes the
# conditions with writePrecision 12)
def two_buckling(case):
    for f, key, value in [
            ("constant/beamProperties", "nCells", "80"),
            ("constant/beamProperties", "radius", "0.01"),
            ("constant/beamProperties", "lineLoad",
             "table ((0 (0 0 0)) (1 (0 0 0)))"),
            ("system/controlDict", "deltaT", "0.002"),
            ("system/controlDict", "writeInterval", "500"),
            ("system/fvSolution", "residualTolerance", "1e-8")]:
        bc.set_entry(os.path.join(case, f), key, value)
    sol = os.path.join(case, "system", "fvSolution")
    with open(sol) as f:
        text = f.read()
    with open(sol, "w") as f:
        f.write(text.replace("maxIterations",
                             "stopAtCriticalPoints yes;\n    maxIterations"))
    bc.replace_patch(case, "W", "beam_end", "type fixedDisplacement;"
                     " displacement table ((0 (0 0 0)) (1 (-0.00118201931552"
                     " 0 0)));")
    for end in ("beam_start", "beam_end"):
        bc.replace_patch(case, "Theta", end,
                         "type fixedRotation; rotation constant (0 0 0);")
    duplicate_beam(case, "beam", "beam2", "start", (0, 1, 0))


serial, par = case_pair("beams/simplySupported", "buckling", (),
                        two_buckling)
schurPar = bc.prepare("beams/simplySupported", "parallel_buckling_schur")
two_buckling(schurPar)
debug_switch(schurPar)
use_solver(schurPar, "schurComplement")
bc.run(serial, ("beamMesh",))
stops = []
for c, cmd in ((serial, ["beamContactFoam", "-case", serial]), (par, None),
               (schurPar, None)):
    if cmd is None:
        bc.write_decompose_dict(c, 2)
        bc.run(c, ("beamMesh", "beamDecompose"))
        subprocess.call(["decomposePar", "-force", "-case", c],
                        stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        cmd = bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case", c]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    with open(os.path.join(c, "log.beamContactFoam"), "w") as f:
        f.write(p.stdout)
    m = re.search(r"Critical point: (.*?) between the converged states of"
                  r" time (\S+) and (\S+):", " ".join(p.stdout.split()))
    stops.append((p.returncode, m.groups() if m else None))
for k, (c, what) in enumerate(((par, ""), (schurPar,
                                           ", schurComplement"))):
    s_, p_ = bc.newton_steps(os.path.join(serial, "log.beamContactFoam")), \
        bc.newton_steps(os.path.join(c, "log.beamContactFoam"))
    worst = max(abs(x[0] - y[0])/a[0][0] for a, b in zip(s_, p_)
                for x, y in zip(a, b))
    check(stops[0][1] is not None and stops[0] == stops[k + 1]
          and len(s_) == len(p_) and worst <= TOL,
          "two buckling beams, 2 ranks%s: both stop (exit %d, %d) at the"
          " critical point between t = %s and %s (%s), %d steps each,"
          " residuals within %.1e (<= %g)"
          % (what, stops[0][0], stops[k + 1][0],
             stops[0][1][1] if stops[0][1] else "?",
             stops[0][1][2] if stops[0][1] else "?",
             stops[0][1][0][:40] if stops[0][1] else "none",
             len(s_), worst, TOL))

# The parallel tutorial (the 20 x 20 net), to t = 0.1 (its first row of
# contacts from t = 0.07)
# (the gathered blockLU: the tutorial's schurComplement is the run below)
serial, par = run_case("tutorial net20x20", "parallel/net20x20", "net20x20",
                       [2], "0.1", [("system/controlDict", "endTime", "0.1")],
                       edit=lambda c: pc.use_solver(c, "blockLU"),
                       schur=False)
# ... with schurComplement, but for the residuals of the Newton solves that
# diverge where the contacts come on (t = 0.0941 and 0.0926, cut back; the
# same in both runs): their iterations (corrections of 300 rad) grow any
# round-off 50-fold per iteration, so that there another order of the
# elimination's sums (schurComplement 1.1e-9, MUMPS 7.4e-10 of the step's
# first |R|) says nothing about the solver
run_schur("tutorial net20x20", "parallel/net20x20", "net20x20", serial,
          "0.1", [("system/controlDict", "endTime", "0.1")],
          converged_only=True)

# Bad input
bad = bc.prepare("pointContact/net5x5", "parallel_bad")
bc.write_decompose_dict(bad, 2)
bc.run(bad, ("beamMesh", "beamDecompose"))
path = os.path.join(bad, "constant", "cellDecomposition")
with open(path) as f:
    text = f.read()
head, body = text.split("(", 1)
labels = body.split(")")[0].split()
labels[25] = "1"                     # one cell of beam1 on rank 1
with open(path, "w") as f:
    f.write(head + "(\n" + "\n".join(labels) + "\n)\n")
subprocess.call(["decomposePar", "-force", "-case", bad],
                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
ok, rc = fails(bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case", bad],
               bad, "log.split", ["Beam beam1 is split across ranks",
                                  "whole on one rank", "beamDecompose"])
check(ok, "a beam split across ranks: exit %d, 'Beam beam1 is split across"
      " ranks: processor 0 shares faces with processor 1 (patch"
      " procBoundary0to1), but every beam must be whole on one rank'" % rc)

bc.run(bad, ("beamDecompose",))
subprocess.call(["decomposePar", "-force", "-case", bad],
                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
ok, rc = fails(bc.mpirun(3) + ["beamContactFoam", "-parallel", "-case", bad],
               bad, "log.np3", ["number of processor directories = 2",
                                "number of processors = 3"])
check(ok, "3 ranks on a case decomposed for 2: exit %d, OpenFOAM's"
      " 'number of processor directories = 2 is not equal to the number of"
      " processors = 3'" % rc)
shutil.rmtree(os.path.join(bad, "processor1"))
ok, rc = fails(bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case", bad],
               bad, "log.missing", ["processor1", "of rank 1 is missing",
                                    "decomposePar"])
check(ok, "processor1 missing: exit %d, 'The directory .../processor1 of"
      " rank 1 is missing: run beamMesh, beamDecompose and decomposePar'"
      % rc)

bc.write_decompose_dict(bad, 2, "scotch")
ok, rc = fails(["beamDecompose", "-case", bad], bad, "log.scotch",
               ["Entry 'method'", "decomposeParDict", "valid: manual"])
check(ok, "beamDecompose with method scotch: exit %d, names 'method' and"
      " the valid choice manual" % rc)
bc.write_decompose_dict(bad, 11)
ok, rc = fails(["beamDecompose", "-case", bad], bad, "log.np11",
               ["Entry 'numberOfSubdomains'", "is 11",
                "at most the number of beams (10)"])
check(ok, "beamDecompose for 11 ranks and 10 beams: exit %d, 'at most the"
      " number of beams (10)'" % rc)

check.done()
