#!/usr/bin/env python3
"""Parallel runs (beamMesh, beamDecompose, decomposePar, mpirun -np N
beamContactFoam -parallel) against the serial run of the same case:

- net5x5 (point contact: beams 1-5 on rank 0, 6-10 on rank 1, so every
  contact pair has its beams on different ranks and rank 1 owns no pair),
  twistTwoBeams8pi to t = 0.5 (line contact, one beam per rank), the
  seven-wire strand on 2 and 3 ranks (line contact, 7 beams), two cables
  on the seabed (surface contact, one per rank) and two hairpins
  (self-contact, one per rank, to t = 1.8: in contact from 1.67), and the
  tutorial tutorials/parallel/net20x20 to t = 0.1, each to the end of
  its (shortened) run; each also with linearSolver schurComplement (the
  distributed substructuring solve) on 2 ranks, against the serial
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
  round-off of its vector's size); w and Lambda of uniform/beamState (17 digits) of the
  last time within 1e-10 (of the beam length, of 1). The summed contact
  blocks of a pair across ranks are added in another order than in
  serial, so round-off may differ; 1e-10 leaves room for that and for
  nothing else (a wrong block or a lost contact changes the residuals
  at 1e-3 or more).
- net5x5: reconstructPar gives W, Theta and the points of the serial run
  (1e-10 of the largest value); a restart of the decomposed run from
  t = 0.5 reproduces the straight parallel run at t = 1 (beamState
  within 1e-8, the issue's tolerance) ; foamToVTK runs on the
  reconstructed case.
- The critical-point check (stopAtCriticalPoints, eigenvalue estimates by
  solveAgain) on two round beams shortened past buckling, one per rank,
  gathered and schurComplement: the same stop, the same residuals within
  1e-10.
- Bad input: a decomposition that splits a beam, a missing processor
  directory, more ranks than processor directories, beamDecompose with
  method scotch or more ranks than beams, the nested augmented
  Lagrangian update and a dynamic run in parallel: each exits non-zero
  with a message naming the cause.
"""

import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("parallel")
TOL = 1e-10


def debug_switch(case):
    """17-digit residual norms in the log (newtonSolver debug switch)."""
    path = os.path.join(case, "system", "controlDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text + "\nDebugSwitches { newtonSolver 1; }\n")


def block_end(text, i):
    """Index after the brace block that starts at text[i] == '{'."""
    depth = 0
    for j in range(i, len(text)):
        if text[j] == "{":
            depth += 1
        elif text[j] == "}":
            depth -= 1
            if depth == 0:
                return j + 1
    raise ValueError("unbalanced braces")


def duplicate_beam(case, name, new, key, shift):
    """Add beam 'new' to the case: a copy of beam 'name' with the point
    entry 'key' of its centreline shifted by shift, and copies of its end
    patches' conditions in 0/W and 0/Theta."""
    path = os.path.join(case, "constant", "beamProperties")
    with open(path) as f:
        text = f.read()
    m = re.search(r"\n(\s*)%s\s*\n\s*\{" % re.escape(name), text)
    start = m.start() + 1
    end = block_end(text, m.end() - 1)
    block = text[start:end]
    k = re.search(r"(%s\s*)\(([^)]*)\)" % key, block)
    x = [float(v) + s for v, s in zip(k.group(2).split(), shift)]
    copy = (block[:k.start()] + k.group(1) + "(%r %r %r)" % tuple(x)
            + block[k.end():])
    copy = copy.replace(name, new, 1)
    text = text[:end] + "\n" + copy + text[end:]
    with open(path, "w") as f:
        f.write(text)
    for field in ("W", "Theta"):
        path = os.path.join(case, "0", field)
        with open(path) as f:
            text = f.read()
        for e in ("_start", "_end"):
            m = re.search(r"\n(\s*)%s\s*\{" % re.escape(name + e), text)
            end = block_end(text, m.end() - 1)
            block = text[m.start():end].replace(name + e, new + e, 1)
            text = text[:end] + block + text[end:]
        with open(path, "w") as f:
            f.write(text)


def state(case, time):
    """w and Lambda per beam of <case>/<time>/uniform/beamState."""
    path = os.path.join(case, time, "uniform", "beamState")
    with open(path) as f:
        text = f.read()
    out = {}
    for m in re.finditer(r"\n(\w+)\s*\{\s*w\s+(\d+)\s*\(", text):
        rest = text[m.end():]
        w = [tuple(float(x) for x in v.groups())
             for v in re.finditer(bc.VEC, rest)][:int(m.group(2))]
        lam = re.search(r"Lambda\s+(\d+)\s*\(", rest)
        t = re.findall(r"\(([^()]*)\)", rest[lam.end():])[:int(lam.group(1))]
        out[m.group(1)] = (w, [tuple(float(x) for x in v.split()) for v in t])
    return out


def state_difference(a, b):
    """Largest difference of w (in units of the largest |w|, at least 1)
    and of Lambda components between two beamStates; beams missing in
    either count as infinite."""
    if set(a) != set(b):
        return float("inf")
    dw = dl = 0.0
    scale = max([1.0] + [abs(c) for w, _ in a.values() for v in w
                         for c in v])
    for name in a:
        for u, v in zip(a[name][0], b[name][0]):
            dw = max(dw, max(abs(p - q) for p, q in zip(u, v))/scale)
        for u, v in zip(a[name][1], b[name][1]):
            dl = max(dl, max(abs(p - q) for p, q in zip(u, v)))
    return max(dw, dl)


def column_scale(rows, h):
    """The scale of a contacts.dat column: xi its range (1), a force
    component the largest force (the normal force column, or the
    component's own largest if larger), else the column's largest value."""
    own = max(abs(r[h]) for r in rows) or 1.0
    if h.startswith("xi"):
        return max(1.0, own)
    if h in ("fx", "fy", "fz", "ftx", "fty", "ftz"):
        return max([own] + [abs(r["force"]) for r in rows])
    return own


def cut_back(log):
    """Indices (in bc.newton_steps order) of the Newton solves that were
    cut back (diverged or did not converge)."""
    out, n = set(), -1
    with open(log) as f:
        for line in f:
            if re.search(r"Newton iteration 1:", line):
                n += 1
            elif line.lstrip().startswith("Cut back:"):
                out.add(n)
    return out


def compare(label, serial, par, ranks, time, converged_only=False):
    """The checks of one case: steps, iterations, residuals, contacts,
    final state. converged_only: the residuals of the solves that were cut
    back (the same in both runs) are not compared (printed)."""
    s = bc.newton_steps(os.path.join(serial, "log.beamContactFoam"))
    p = bc.newton_steps(os.path.join(par, "log.beamContactFoam"))
    iters = [len(x) for x in s] == [len(x) for x in p]
    cut = cut_back(os.path.join(serial, "log.beamContactFoam"))
    same_cut = cut == cut_back(os.path.join(par, "log.beamContactFoam"))
    worst = worst_cut = 0.0
    for k, (a, b) in enumerate(zip(s, p)):
        for x, y in zip(a, b):
            d = abs(x[0] - y[0])/a[0][0]
            if converged_only and k in cut:
                worst_cut = max(worst_cut, d)
            else:
                worst = max(worst, d)
    check(len(s) == len(p) and iters and worst <= TOL and len(s) > 0
          and same_cut,
          "%s, %d ranks: %d/%d steps, same iterations per step %s (%d in"
          " all), the same %d solves cut back %s, residuals within %.1e of"
          " the step's first (<= %g)%s"
          % (label, ranks, len(p), len(s), iters, sum(len(x) for x in s),
             len(cut), same_cut, worst, TOL,
             "; in the solves cut back (not compared) %.1e" % worst_cut
             if converged_only else ""))
    cs = os.path.join(serial, "postProcessing", "0", "contacts.dat")
    if os.path.exists(cs):
        rs, rp = bc.contacts(serial), bc.contacts(par)
        keys = lambda rows: [(r["time"], r["type"], r["beamA"], r["cellA"],
                              r["beamB"], r["cellB"]) for r in rows]
        same = keys(rs) == keys(rp)
        worst = 0.0
        for h in rs[0] if rs else []:
            if isinstance(rs[0][h], float):
                scale = column_scale(rs, h)
                worst = max([worst] + [abs(a[h] - b[h])/scale
                                       for a, b in zip(rs, rp)])
        check(same and worst <= TOL,
              "%s, %d ranks: contacts.dat the same %d rows (active"
              " contacts, beams, cells) %s, numbers within %.1e (<= %g)"
              % (label, ranks, len(rs), same, worst, TOL))
    d = state_difference(state(serial, time), state(par + "/processor0",
                                                      time))
    check(d <= TOL, "%s, %d ranks: beamState at t = %s within %.1e of the"
          " serial one (<= %g)" % (label, ranks, time, d, TOL))


def case_pair(tutorial, name, entries=(), edit=None):
    """Serial and parallel copies of a tutorial, with the same changes."""
    out = []
    for suffix in ("serial", "parallel"):
        c = bc.prepare(tutorial, "parallel_%s_%s" % (name, suffix), entries)
        if edit:
            edit(c)
        debug_switch(c)
        out.append(c)
    return out


def use_solver(case, entry):
    """The newton dictionary's linearSolver entry set to entry (the text
    after the keyword), added if absent."""
    path = os.path.join(case, "system", "fvSolution")
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"linearSolver\s+\w+\s*;", "linearSolver %s;" % entry,
                      text)
    if n == 0:
        text, n = re.subn(r"(\nnewton\s*\{)", r"\1\n    linearSolver %s;"
                          % entry, text)
    assert n == 1, "no newton dictionary in %s" % path
    with open(path, "w") as f:
        f.write(text)


def run_schur(label, tutorial, name, serial, time, entries=(), edit=None,
              converged_only=False):
    """The case on 2 ranks with linearSolver schurComplement (the
    distributed substructuring solve) against the serial blockLU run."""
    c = bc.prepare(tutorial, "parallel_%s_schur" % name, entries)
    if edit:
        edit(c)
    use_solver(c, "schurComplement")
    debug_switch(c)
    bc.run_parallel(c, 2)
    compare(label + ", schurComplement", serial, c, 2, time, converged_only)
    return c


def run_case(label, tutorial, name, ranks, time, entries=(), edit=None,
             schur=True):
    serial, par = case_pair(tutorial, name, entries, edit)
    bc.run(serial)
    results = []
    for n in ranks:
        bc.run_parallel(par, n)
        compare(label, serial, par, n, time)
        results.append(par)
    if schur:
        run_schur(label, tutorial, name, serial, time, entries, edit)
    return serial, par


def rows_of_rank(case, beams):
    """Rows of contacts.dat whose pair is owned by (beam A on) the given
    beams, and whose beam B is not among them."""
    rows = bc.contacts(case)
    own = [r for r in rows if r["beamA"] in beams]
    across = [r for r in own if r["beamB"] not in beams]
    return rows, own, across


def fails(cmd, case, log, words):
    """Run cmd; True if it exits non-zero and its output has all words."""
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    with open(os.path.join(case, log), "w") as f:
        f.write(p.stdout)
    text = " ".join(p.stdout.split())
    return p.returncode != 0 and all(w in text for w in words), p.returncode


# Point contact: the net (beams 1-5 on rank 0, 6-10 on rank 1)
serial, par = run_case("net5x5", "pointContact/net5x5", "net5x5", [2], "1")
rows, own0, across = rows_of_rank(par, ["beam%d" % i for i in range(1, 6)])
own1 = [r for r in rows if r["beamA"] in ["beam%d" % i
                                          for i in range(6, 11)]]
check(len(rows) > 0 and len(across) == len(rows) and not own1,
      "net5x5: %d contact rows, %d of pairs with their beams on different"
      " ranks, %d owned by rank 1 (a rank with no contact)"
      % (len(rows), len(across), len(own1)))

# The distributed solver: MUMPS's LU of the matrix distributed over the
# ranks (linearSolver petsc) against the serial blockLU run
petscPar = bc.prepare("pointContact/net5x5", "parallel_net5x5_petsc")
use_solver(petscPar, "petsc; petscCoeffs { type direct; }")
debug_switch(petscPar)
bc.run_parallel(petscPar, 2)
compare("net5x5, petsc direct", serial, petscPar, 2, "1")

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
with open(os.path.join(par, "log.foamToVTK"), "w") as f:
    rc = subprocess.call(["foamToVTK", "-case", par, "-latestTime"],
                         stdout=f, stderr=subprocess.STDOUT)
check(rc == 0 and os.path.isdir(os.path.join(par, "VTK")),
      "net5x5: foamToVTK on the reconstructed case, exit %d" % rc)

# Restart of the decomposed run from t = 0.5
restart = os.path.join(bc.RUN, "parallel_net5x5_restart")
shutil.rmtree(restart, ignore_errors=True)
shutil.copytree(par, restart, ignore=shutil.ignore_patterns(
    "postProcessing", "VTK"))
for d in os.listdir(restart):
    if d.startswith("processor"):
        for t in bc.times(os.path.join(restart, d)):
            if float(t) > 0.5:
                shutil.rmtree(os.path.join(restart, d, t))
    elif d != "0" and d in bc.times(restart):
        shutil.rmtree(os.path.join(restart, d))
bc.set_entry(os.path.join(restart, "system", "controlDict"), "startFrom",
             "latestTime")
bc.run_parallel(restart, 2, log="log.restart", mesh=False)
d = state_difference(state(par + "/processor1", "1"),
                     state(restart + "/processor1", "1"))
check(d <= 1e-8, "net5x5: restart of the decomposed run from t = 0.5 ="
      " straight parallel run at t = 1 within %.1e (<= 1e-8)" % d)

# Line contact, one beam per rank
run_case("twistTwoBeams8pi", "lineContact/twistTwoBeams8pi", "twist8pi",
         [2], "0.5", [("system/controlDict", "endTime", "0.5"),
                      ("system/controlDict", "writeInterval", "50")])

# The strand: 7 beams on 2 and 3 ranks
run_case("sevenWireStrand", "strands/sevenWireStrand", "strand", [2, 3],
         "1")

# Surface contact: two cables on the seabed, one per rank
run_case("cableOnSeabed x 2", "surfaceContact/cableOnSeabed", "seabed",
         [2], "0.3", [("system/controlDict", "endTime", "0.3")],
         lambda c: duplicate_beam(c, "cable", "cable2", "start",
                                  (0, 5, 0)))


# Self-contact: two hairpins, one per rank
def two_hairpins(case):
    duplicate_beam(case, "beam", "beam2", "centre", (0.5, 0, 0))
    bc.set_entry(os.path.join(case, "constant", "beamProperties"), "self",
                 "(beam beam2)")


run_case("hairpin x 2", "selfContact/hairpin", "hairpin", [2], "1.8",
         [("system/controlDict", "endTime", "1.8")], two_hairpins)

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
serial, par = run_case("tutorial net20x20", "parallel/net20x20", "net20x20",
                       [2], "0.1", [("system/controlDict", "endTime", "0.1")],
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

alm = bc.prepare("lineContact/twistTwoBeams8pi", "parallel_alm")
path = os.path.join(alm, "constant", "beamProperties")
with open(path) as f:
    text = f.read()
text = re.sub(r"law\s+quadraticPenalty;\s*penalty\s+([^;]*);[^\n]*\n"
              r"\s*regularisation[^;]*;",
              r"law augmentedLagrangian; penalty \1; gapTolerance 1e-6;",
              text, count=1)
with open(path, "w") as f:
    f.write(text)
bc.write_decompose_dict(alm, 2)
bc.run(alm, ("beamMesh", "beamDecompose"))
subprocess.call(["decomposePar", "-force", "-case", alm],
                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
ok, rc = fails(bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case", alm],
               alm, "log.alm", ["Entry 'update'", "nested",
                                "not available in a parallel run",
                                "insideNewton"])
check(ok, "augmentedLagrangian with the nested update in parallel: exit %d,"
      " names 'update' and the valid insideNewton" % rc)

dyn = bc.prepare("dynamics/beamImpact", "parallel_dynamic")
bc.write_decompose_dict(dyn, 2)
bc.run(dyn, ("beamMesh", "beamDecompose"))
subprocess.call(["decomposePar", "-force", "-case", dyn],
                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
ok, rc = fails(bc.mpirun(2) + ["beamContactFoam", "-parallel", "-case", dyn],
               dyn, "log.dynamic", ["d2dt2Schemes", "dynamic runs are not"
                                    " available in a parallel run"])
check(ok, "a dynamic run in parallel: exit %d, names d2dt2Schemes" % rc)

check.done()
