"""What the parallel tests share (tests/regression/parallel.py,
parallelFeatures.py): cases run serially and on N ranks with the same
changes, and their comparison: steps, Newton iterations, every residual
(17 digits: the newtonSolver debug switch) within TOL of the step's first,
the contacts.dat rows, the other postProcessing files whole, the beamState
of a time; for dynamic runs also the
energy.dat rows and the fields U, Omega, W of the processors (in rank
order: the serial cell order). Standard library only."""

import os
import re
import shutil
import subprocess
import beamcase as bc

TOL = 1e-10

# The number columns of contacts.dat and energy.dat compared, in groups
# whose largest value is the scale of each (a vector's components: one
# that is round-off next to the others is not measured against itself)
CONTACT_COLUMNS = ["xiA", "xiB", "gap", "force", "fx", "fy", "fz", "ftx",
                   "fty", "ftz"]
CONTACT_GROUPS = [[0], [1], [2], [3, 4, 5, 6], [7, 8, 9]]
# The smallest scale of a group: xi's range is [-1, 1] (a closest point
# near a cell centre carries the round-off of the cell's length, not of
# its own small value)
CONTACT_FLOORS = [1.0, 1.0, 0.0, 0.0, 0.0]
ENERGY_GROUPS = [[0, 1, 2], [3, 4, 5], [6, 7, 8]]


def column_difference(a, b, groups, floors=None):
    """Largest difference of the rows a, b (lists of numbers), each
    relative to the largest magnitude in its group of columns over a (1
    if that is 0), at least the group's floor."""
    worst = 0.0
    for i, g in enumerate(groups):
        scale = max([abs(r[k]) for r in a for k in g]
                    + [floors[i] if floors else 0.0]) or 1.0
        worst = max([worst] + [abs(x[k] - y[k])/scale
                               for x, y in zip(a, b) for k in g])
    return worst


# newton.dat's columns that are round-off of a converged state (the log's
# residuals are compared per iteration, against the step's first)
NEWTON_NOISE = ("residual", "correction")
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def quantity(kind, name):
    """The quantity of a column of a postProcessing table, whose largest
    value over the run is its scale: the name without its beam and end
    (beam1_start_Wx: W) and without a vector's component (fx: f), per
    kind of file (lineForce/<time>/<beams>.dat: lineForce)."""
    q = name.split("_")[-1]
    if len(q) > 1 and q[-1] in "xyz":
        q = q[:-1]
    return (kind, q)


def postprocessing_difference(serial, par):
    """The files of serial's postProcessing/ (every subdirectory) but
    contacts.dat (compared by its rows): (number of files, of rows,
    whether par has each with the same comment lines (their numbers, of
    the diverged iterates of a cut-back, not compared), rows, words and
    times, and the other files (surfaces' .vtk) the same text; the largest
    difference of a number relative to the largest value of its quantity
    over the run (a force component next to the others, a small force of
    one beam: the round-off is that of the run's forces); newton.dat's
    residual and correction not compared)."""
    top = os.path.join(serial, "postProcessing")
    tables = []
    same = True
    for d, _, names in sorted(os.walk(top)):
        for name in sorted(names):
            if name == "contacts.dat":
                continue
            rel = os.path.relpath(os.path.join(d, name), top)
            other = os.path.join(par, "postProcessing", rel)
            if not os.path.isfile(other):
                same = False
                continue
            with open(os.path.join(top, rel)) as f:
                a = f.read().splitlines()
            with open(other) as f:
                b = f.read().splitlines()
            if not name.endswith(".dat"):
                same = same and a == b
                continue
            mask = lambda lines: [NUMBER.sub("#", x) for x in lines
                                  if x.startswith("#")]
            ra = [x.split() for x in a if x and not x.startswith("#")]
            rb = [x.split() for x in b if x and not x.startswith("#")]
            if mask(a) != mask(b) or len(ra) != len(rb) \
               or any(len(x) != len(y) or x[0] != y[0]
                      for x, y in zip(ra, rb)):
                same = False
                continue
            # (the column names: the first comment line with a word per
            # column)
            header = [x.lstrip("#").split() for x in a if x.startswith("#")
                      and len(x.lstrip("#").split()) == len(ra[0] if ra
                                                            else [])]
            header = header[0] if header else []
            kind = rel.split(os.sep)[0] if os.sep in rel and \
                rel.split(os.sep)[0] != "0" else name
            tables.append((kind, name, header, ra, rb))
    scales = {}
    for kind, name, header, ra, rb in tables:
        for k, h in enumerate(header):
            for r in ra:
                try:
                    v = abs(float(r[k]))
                except ValueError:
                    continue
                q = quantity(kind, h)
                scales[q] = max(scales.get(q, 0.0), v)
    worst = 0.0
    rows = 0
    for kind, name, header, ra, rb in tables:
        rows += len(ra)
        for k in range(len(ra[0]) if ra else 0):
            h = header[k] if k < len(header) else str(k)
            if name == "newton.dat" and h in NEWTON_NOISE:
                continue
            scale = scales.get(quantity(kind, h), 0.0) or 1.0
            for x, y in zip(ra, rb):
                try:
                    u, v = float(x[k]), float(y[k])
                except ValueError:
                    same = same and x[k] == y[k]
                    continue
                worst = max(worst, abs(u - v)/scale)
    return len(tables), rows, same, worst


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


def compare(check, label, serial, par, ranks, time, converged_only=False,
            exact=True):
    """The checks of one case: steps, iterations, residuals, contacts,
    the other postProcessing files, final state. converged_only: the
    residuals of the solves that were cut back (the same in both runs) are
    not compared (printed). exact false (a distributed solver, which
    eliminates in another order): the numbers of the other postProcessing
    files are printed, not compared (end forces, reactions, line forces:
    the round-off of a force is that of the section's stiffness times a
    strain, which a run's own forces do not measure; the state they follow
    from is compared)."""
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
        worst = column_difference([[r[h] for h in CONTACT_COLUMNS]
                                   for r in rs],
                                  [[r[h] for h in CONTACT_COLUMNS]
                                   for r in rp], CONTACT_GROUPS,
                                  CONTACT_FLOORS)
        check(same and worst <= TOL,
              "%s, %d ranks: contacts.dat the same %d rows (active"
              " contacts, beams, cells) %s, numbers within %.1e (<= %g)"
              % (label, ranks, len(rs), same, worst, TOL))
    files, rows, same, worst = postprocessing_difference(serial, par)
    check(files > 0 and same and (worst <= TOL or not exact),
          "%s, %d ranks: the other %d postProcessing files (%d rows) with"
          " the same comment lines, rows, words and times %s, numbers"
          " within %.1e of their quantity's largest %s"
          % (label, ranks, files, rows, same, worst,
             "(<= %g)" % TOL if exact else "(not compared: round-off)"))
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


def run_schur(check, label, tutorial, name, serial, time, entries=(),
              edit=None, converged_only=False, ranks=2):
    """The case on ranks ranks (default 2) with linearSolver
    schurComplement (the distributed substructuring solve) against the
    serial blockLU run."""
    c = bc.prepare(tutorial, "parallel_%s_schur%d" % (name, ranks), entries)
    if edit:
        edit(c)
    use_solver(c, "schurComplement")
    debug_switch(c)
    bc.run_parallel(c, ranks)
    compare(check, label + ", schurComplement", serial, c, ranks, time,
            converged_only, exact=False)
    return c


def run_case(check, label, tutorial, name, ranks, time, entries=(),
             edit=None, schur=False):
    """Serial and parallel runs of a tutorial (on each number of ranks),
    compared, and with schur also with schurComplement on each number of
    ranks; the serial and parallel cases."""
    serial, par = case_pair(tutorial, name, entries, edit)
    bc.run(serial)
    for n in ranks:
        bc.run_parallel(par, n)
        compare(check, label, serial, par, n, time)
    if schur:
        for n in ranks:
            run_schur(check, label, tutorial, name, serial, time, entries,
                      edit, ranks=n)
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


def processor_field(case, time, field):
    """Cell values of a field of all processors of a decomposed case in
    rank order (the serial cell order: whole beams, contiguous)."""
    out, rank = [], 0
    while os.path.isdir(os.path.join(case, "processor%d" % rank)):
        proc = os.path.join(case, "processor%d" % rank)
        values = bc.read_field(os.path.join(proc, time, field))
        values = values["internalField"]
        with open(os.path.join(proc, "constant", "polyMesh", "owner")) as f:
            n = int(re.search(r"nCells:\s*(\d+)", f.read()).group(1))
        out += values*n if len(values) == 1 else values
        rank += 1
    return out


def field_difference(a, b):
    """Largest difference of two lists of vectors relative to the largest
    component of a (at least 1e-300); infinite if their sizes differ."""
    if len(a) != len(b) or not a:
        return float("inf")
    scale = max(abs(c) for v in a for c in v) or 1e-300
    return max(abs(p - q) for u, v in zip(a, b)
               for p, q in zip(u, v))/scale


def energy_difference(a, b, start="0"):
    """Rows of postProcessing/<start>/energy.dat of two cases: (the same
    number of rows with the same times, the largest difference of the
    energies, p and h relative to the largest of each, the rows)."""
    _, ra = bc.per_step(a, "energy.dat", start)
    _, rb = bc.per_step(b, "energy.dat", start)
    same = len(ra) == len(rb) and all(x[0] == y[0] for x, y in zip(ra, rb))
    values = lambda rows: [[float(x) for x in r[1:]] for r in rows]
    return (same, column_difference(values(ra), values(rb), ENERGY_GROUPS),
            len(ra))


def compare_dynamic(check, label, serial, par, ranks, time):
    """compare(), and of a dynamic run the energy.dat rows and the fields
    W, U and Omega of the last time (each within TOL of its largest
    value)."""
    compare(check, label, serial, par, ranks, time)
    same, worst, n = energy_difference(serial, par)
    check(same and worst <= TOL and n > 0,
          "%s, %d ranks: energy.dat the same %d rows (times) %s, kinetic,"
          " strain, contact energy and momenta within %.1e of the largest"
          " energy, p, h (<= %g)" % (label, ranks, n, same, worst, TOL))
    diffs = {}
    for field in ("W", "U", "Omega"):
        a = bc.read_field(os.path.join(serial, time, field))["internalField"]
        diffs[field] = field_difference(a, processor_field(par, time, field))
    check(max(diffs.values()) <= TOL,
          "%s, %d ranks: the fields at t = %s of the processors = serial: W"
          " %.1e, U %.1e, Omega %.1e (<= %g)"
          % (label, ranks, time, diffs["W"], diffs["U"], diffs["Omega"],
             TOL))


def restart_case(par, name, t0):
    """A copy of the decomposed case par without the times after t0 and
    without postProcessing, set to start from its latest time."""
    restart = os.path.join(bc.RUN, name)
    shutil.rmtree(restart, ignore_errors=True)
    shutil.copytree(par, restart, ignore=shutil.ignore_patterns(
        "postProcessing", "VTK"))
    for d in os.listdir(restart):
        if d.startswith("processor"):
            for t in bc.times(os.path.join(restart, d)):
                if float(t) > float(t0):
                    shutil.rmtree(os.path.join(restart, d, t))
        elif d != "0" and d in bc.times(restart):
            shutil.rmtree(os.path.join(restart, d))
    bc.set_entry(os.path.join(restart, "system", "controlDict"), "startFrom",
                 "latestTime")
    return restart
