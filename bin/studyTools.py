"""Helpers for the study scripts of the contact tutorials (meshStudy,
almLoadUnload, linearCheck, compareALM, minSteps, penetrationStudy): copy
the case of the calling script into runs/<name> next to it, change
entries, run beamMesh and beamContactFoam there, read contacts.dat,
contactSummary.dat, newton.dat and the line forces
(postProcessing/lineForce/<time>/<beam>.dat), and plot with gnuplot.
Standard library only. The studies import it from $BEAMCONTACT_DIR/bin (or,
in the source tree, three folders up) and work from any copy of a case
once the project's environment is sourced (etc/openfoam.env); in the source
tree they source it themselves."""

import os
import re
import shutil
import subprocess
import sys

CASE = os.path.dirname(os.path.abspath(sys.argv[0]))
RUNS = os.path.join(CASE, "runs")


def top():
    """The project's top folder: $BEAMCONTACT_DIR or three folders up."""
    if os.environ.get("BEAMCONTACT_DIR"):
        return os.environ["BEAMCONTACT_DIR"]
    return os.path.abspath(os.path.join(CASE, "..", "..", ".."))


def ensure_environment():
    """Re-run the calling script in the project's environment if
    beamContactFoam is not on the PATH."""
    if shutil.which("beamContactFoam"):
        return
    env = os.path.join(top(), "etc", "openfoam.env")
    if os.environ.get("BEAMCONTACT_STUDY_ENV") or not os.path.isfile(env):
        sys.exit("%s: no beamContactFoam: source <beamContact>/etc/"
                 "openfoam.env first" % os.path.basename(sys.argv[0]))
    os.environ["BEAMCONTACT_STUDY_ENV"] = "1"
    cmd = 'source "%s" >/dev/null && exec "$0" "$@"' % env
    os.execvp("bash", ["bash", "-c", cmd, sys.executable] + sys.argv)


def prepare(name):
    """Copy 0/, constant/ (without polyMesh) and system/ of this case to
    runs/<name>, replacing an earlier copy; returns its path."""
    dst = os.path.join(RUNS, name)
    shutil.rmtree(dst, ignore_errors=True)
    os.makedirs(dst)
    for d in ("0", "constant", "system"):
        shutil.copytree(os.path.join(CASE, d), os.path.join(dst, d),
                        ignore=shutil.ignore_patterns("polyMesh"))
    return dst


def edit(case, path, pattern, replacement, count=0):
    """Regular-expression replacement in <case>/<path>; count = 0: all
    matches. Stops if nothing matches."""
    full = os.path.join(case, path)
    with open(full) as f:
        text = f.read()
    new, n = re.subn(pattern, replacement, text, count=count)
    if n == 0:
        raise KeyError("'%s' not found in %s" % (pattern, full))
    with open(full, "w") as f:
        f.write(new)


def set_entry(case, path, key, value):
    """Set every 'key value;' entry of <case>/<path> to value."""
    edit(case, path, r"(\n\s*%s\s+)[^;]*;" % re.escape(key),
         lambda m: m.group(1) + str(value) + ";")


def set_block(case, path, name, body):
    """Replace the body of every dictionary 'name { ... }' (without nested
    braces) of <case>/<path>."""
    edit(case, path, r"(\n(\s*)%s\s*\n\s*)\{[^{}]*\}" % re.escape(name),
         lambda m: m.group(1) + "{\n" + "".join(
             m.group(2) + "    " + line.strip() + "\n"
             for line in body.strip().splitlines()) + m.group(2) + "}")


def run(case, check=True):
    """beamMesh and beamContactFoam in case, output in log.<application>.
    Returns True if both succeed; with check, stops otherwise."""
    for app in ("beamMesh", "beamContactFoam"):
        with open(os.path.join(case, "log." + app), "w") as log:
            rc = subprocess.call([app, "-case", case], stdout=log,
                                 stderr=subprocess.STDOUT)
        if rc != 0:
            message = "%s failed in %s (exit %d): see log.%s" \
                % (app, case, rc, app)
            if check:
                sys.exit(message)
            print(message)
            return False
    return True


def table(case, name):
    """Rows of postProcessing/0/<name> as dicts keyed by the names of its
    '# time ...' header line; numbers as floats, words as strings."""
    path = os.path.join(case, "postProcessing", "0", name)
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# time"):
                header = line[1:].split()
            elif line.strip() and not line.startswith("#"):
                values = []
                for x in line.split():
                    try:
                        values.append(float(x))
                    except ValueError:
                        values.append(x)
                rows.append(dict(zip(header, values)))
    return rows


def steps(case):
    """Per converged step (newton.dat order): time, Newton iterations,
    sum of the contact forces, smallest gap (None without contact), number
    of contacts."""
    contacts = {}
    for r in table(case, "contacts.dat"):
        contacts.setdefault(round(r["time"], 9), []).append(r)
    out = []
    for r in table(case, "newton.dat"):
        c = contacts.get(round(r["time"], 9), [])
        out.append({"time": r["time"], "iterations": int(r["iterations"]),
                    "force": sum(x["force"] for x in c),
                    "gap": min(x["gap"] for x in c) if c else None,
                    "contacts": len(c)})
    return out


def at(rows, t):
    """The row of time t."""
    for r in rows:
        if abs(r["time"] - t) < 1e-9*max(1.0, abs(t)):
            return r
    raise ValueError("no converged step at t = %g" % t)


def entry(case, path, key):
    """First value of 'key value;' in <case>/<path> (a string)."""
    with open(os.path.join(case, path)) as f:
        m = re.search(r"\n\s*%s\s+([^;]*);" % re.escape(key), f.read())
    if not m:
        raise KeyError("%s not found in %s" % (key, path))
    return m.group(1).strip()


def gnuplot(script, size="800,560"):
    """Run a gnuplot script after the terminal set-up of the tutorials'
    plot scripts (pngcairo if available, of the given size in pixels);
    returns False without gnuplot."""
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no plot")
        return False
    probe = subprocess.call(["gnuplot", "-e", "set terminal pngcairo"],
                            stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    term = "pngcairo size %s font 'DejaVu Sans,11'" % size if probe == 0 \
        else "png size %s" % size
    env = dict(os.environ)
    if not env.get("LC_ALL", env.get("LANG")):
        env["LC_ALL"] = "C.UTF-8"
    p = subprocess.run(["gnuplot"], input="set encoding utf8\n"
                       "set terminal %s\n%s" % (term, script), text=True,
                       env=env)
    return p.returncode == 0


def write_csv(path, rows, header=None):
    """Rows of numbers (None: empty) as CSV, after an optional header."""
    with open(path, "w") as f:
        if header:
            f.write(header + "\n")
        for r in rows:
            f.write(",".join("" if x is None else "%.12g" % x for x in r)
                    + "\n")


def written_times(case):
    """The times with line forces (postProcessing/lineForce/<time>), sorted."""
    d = os.path.join(case, "postProcessing", "lineForce")
    if not os.path.isdir(d):
        return []
    return sorted((t for t in os.listdir(d)), key=float)


def line_force(case, time, beam):
    """Rows (dicts s, fx, fy, fz, f, gap) of postProcessing/lineForce/
    <time>/<beam>.dat: the line force (N/m) and gap (m; searchDistance
    where there is no contact) per cell centre, s its reference arc
    length. time: a string as the folder's name, or a number."""
    d = os.path.join(case, "postProcessing", "lineForce")
    if not isinstance(time, str):
        time = min(written_times(case), key=lambda t: abs(float(t) - time))
    names, rows = None, []
    with open(os.path.join(d, time, beam + ".dat")) as f:
        for line in f:
            if line.startswith("# s"):
                names = line[1:].split()
            elif line.strip() and not line.startswith("#"):
                rows.append(dict(zip(names, map(float, line.split()))))
    return rows


def line_summary(rows, length, searchDistance):
    """Of the line force rows of a beam: its integral (N, midpoint rule
    over equal cells), the peaks (f, s) left and right of the middle, the
    trough (f, s) between them and the smallest gap of a cell in contact
    (None without contact)."""
    h = length/len(rows)
    left = max((r for r in rows if r["s"] < 0.5*length),
               key=lambda r: r["f"])
    right = max((r for r in rows if r["s"] > 0.5*length),
                key=lambda r: r["f"])
    between = [r for r in rows if left["s"] <= r["s"] <= right["s"]]
    trough = min(between, key=lambda r: r["f"])
    gaps = [r["gap"] for r in rows if r["gap"] < searchDistance]
    return {"integral": h*sum(r["f"] for r in rows),
            "peaks": ((left["f"], left["s"]), (right["f"], right["s"])),
            "trough": (trough["f"], trough["s"]),
            "minGap": min(gaps) if gaps else None}


def newton_stats(case):
    """Newton iterations per converged step of newton.dat: (mean, max,
    total, number of steps); None without any converged step."""
    its = [int(r["iterations"]) for r in table(case, "newton.dat")]
    if not its:
        return None
    return sum(its)/len(its), max(its), sum(its), len(its)


def wall_clock(case):
    """The solver's total wall-clock time (s) from log.beamContactFoam, or
    None (the run did not end normally)."""
    try:
        with open(os.path.join(case, "log.beamContactFoam")) as f:
            m = re.search(r"Wall-clock time:.*total ([0-9.eE+-]+) s", f.read())
    except IOError:
        return None
    return float(m.group(1)) if m else None


def failure(case):
    """The solver's fatal message (first lines) from log.beamContactFoam,
    or ''."""
    try:
        with open(os.path.join(case, "log.beamContactFoam")) as f:
            text = f.read()
    except IOError:
        return ""
    m = re.search(r"FOAM FATAL (?:IO )?ERROR:\s*\n(.*?)\n\s*\n", text, re.S)
    return " ".join(m.group(1).split()) if m else ""


def reference_file(name):
    """A reference CSV in $BEAMCONTACT_REFERENCE, the project's
    tests/reference or ../shared/reference next to the project, or None."""
    for d in (os.environ.get("BEAMCONTACT_REFERENCE"),
              os.path.join(top(), "tests", "reference"),
              os.path.join(top(), "..", "shared", "reference")):
        if d and os.path.isfile(os.path.join(d, name)):
            return os.path.join(d, name)
    return None
