#!/usr/bin/env python3
"""Several beams in one case, and the circularArc entry sectionAngle.

1. Independence without contact. One case holds three beams that differ in
   everything beamProperties and the end conditions offer:
     tip       20 cells, straightLine along x with an explicit orientation
               d2 = z, tipLoad section and material (EI3 = 1 N m^2) with
               I2 = 3 I3, clamped, dead tip force (0 2 1) N (out of both
               principal planes);
     arc       13 cells, circularArc (the arcCantilever 45-degree bend, R =
               100 m), explicit A, I2, I3, J, E and G, clamped, dead
               out-of-plane tip force 300 N and dead tip moment 500 N m;
     follower  31 cells, straightLine with the default orientation, the
               followerLoad beam of Simo & Vu-Quoc scaled by 1/10 in length
               and radius (same E, G, same P L^2/EI, so the same
               dimensionless problem) at a fifth of its load (1340 N): follower
               tip force 268 N, clamped.
   20 load steps, t in [0, 1]. Each beam is also run alone in its own case
   (same time steps, same newton dictionary). Every column <beam>_* of
   beamEnds.dat, at every step, must agree between the two runs within the
   bounds below. Also checked: constant/polyMesh/boundary (two end patches
   per beam and the wall 'surface'), constant/polyMesh/cellZones (one zone
   per beam, named after it, with its cells), and foamToVTK on the result.
2. circularArc sectionAngle (rotation of d2, d3 about the tangent, degrees,
   default 0 where d3 is the plane normal). The arc cantilever (10 cells,
   10 steps) with I2 = 1/12, I3 = 1/4 m^4 under an out-of-plane dead tip
   force of 400 N: sectionAngle 90 must give the same end values as I2 and
   I3 swapped with sectionAngle 0; sectionAngle 0 (I2, I3 not swapped) must
   differ from sectionAngle 90 by far more than the bound (1000 x); an
   absent sectionAngle must equal 0.

Bounds (both compared runs converge every step to the same tolerances,
newton residualTolerance RES = 1e-5 and correctionTolerance COR = 1e-7):

* State. Newton stops when |R| < RES and the last correction
  max(|dw|, |dpsi|) < COR, both norms over all cells of all beams. The
  equations of different beams are not coupled (block-diagonal system), so
  in the three-beam case each beam runs through its own Newton iterates, but
  it goes on iterating until the slowest beam (and the combined |R|) has
  converged: it stops later than alone, never earlier. The remaining error
  of a run is below its last correction (< COR) when (checked below for
  every step of every run) either the corrections still at least halve
  (last/previous <= 0.5: the rest of the series sums to less than the last
  one), or the last correction is below COR/10, at the round-off floor
  where the iterates only jitter by the size of the correction (even a
  contraction of 0.9 would leave 9 x COR/10 < COR). So each run is within
  COR of the discrete solution of the step, and two runs within
  delta = 2 COR of each other (per beam: in the 2-norm over its cells, so
  for every cell).
* W (m) of an end node, half a cell beyond the end cell: the cell's
  displacement plus the half-cell arm (h/2)|r'| turned by the end rotation,
  |r'| < 2: |dW| <= delta (1 + h).
* Theta (rad): the end rotation is the end cell's rotation times the
  half-cell rotation (derivative P, |P| = 1/(1 - O(h|m|/(2 EI))), below
  1.002 here), through the log map (derivative (|Theta|/2)/sin(|Theta|/2)
  < 1.6 for |Theta| < 3 rad, checked below): |dTheta| <= 2 delta.
* n (N) on an end face: at a free end the applied force (dead: identical in
  both runs; follower: turned by the end rotation, |dn| <= |F| 2 delta); at
  the clamp the end force plus the sum of the N cell force residuals,
  |sum| <= sqrt(N) RES per run (the residual after the last correction is
  below the one measured before it): |dn| <= 2 sqrt(N) RES (+ 2 delta |F|
  for a follower force).
* m (N m): at the clamp the end moment (applied, identical), plus the lever
  (r_end - r_clamp) x n_end (lever change <= delta (1 + h) times |F|; for a
  follower force also the lever < 2 L times its change 2 delta |F|), plus
  the moment residuals and the force residuals times levers < 2 L:
  |dm| <= 2 sqrt(N) (1 + 2L) RES + delta |F| (1 + h) (+ 4 L delta |F|
  for a follower force).
* Output: beamEnds.dat has 12 significant digits: 1e-11 of the value for
  two rounded numbers, added to every bound.
The same bounds serve part 2 (two runs of equations that are the same up to
the order of the section axes). They are not fitted: the measured
differences, printed next to them, are far smaller; a coupling of the beams
or a section axis turned the wrong way would exceed them by orders of
magnitude (sectionAngle 0 vs 90: tips metres apart). The beams must deform
strongly (tip displacement > 0.1 L, well into the geometrically nonlinear
range), so that the comparison covers the nonlinear equations."""

import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("multiBeam")

STEPS = 20              # load steps of part 1
SECTION_STEPS = 10      # ... and of part 2
RES, COR = 1e-5, 1e-7   # newton residualTolerance (N), correctionTolerance
DELTA = 2*COR           # bound on the state difference of two runs
PRINT = 1e-11           # two values rounded to 12 significant digits
CONTRACTION = 0.5       # premise: last/previous Newton correction <= this
FLOOR = COR/10          # ... or the last correction below this

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
"""
CLAMP_W = "type fixedDisplacement; displacement constant (0 0 0);"
CLAMP_THETA = "type fixedRotation; rotation constant (0 0 0);"

# Beams: beamProperties entries, end conditions, length L (m) and the
# largest applied end force |F| (N) for the bounds
ARC = """type circularArc; centre (0 100 0); radius 100; normal (0 0 1);
            referenceDirection (1 0 0); startAngle -90; endAngle -45;"""
BEAMS = {
    "tip": dict(
        nCells=20, L=1.0, F=math.sqrt(5),
        centreline="""type straightLine; start (0 -20 0); direction (1 0 0);
            length 1; orientation (0 0 1);""",
        crossSection="radius 0.01; scaleI2 3;",
        material="E 1.2732395447351628e8; nu 0;",
        W={"start": CLAMP_W,
           "end": "type deadForce; force table ((0 (0 0 0)) (1 (0 2 1)));"},
        Theta={"start": CLAMP_THETA, "end": "type free;"}),
    "arc": dict(
        nCells=13, L=100*math.pi/4, F=300.0,
        centreline=ARC,
        crossSection="radius 0.5; A 1; I2 0.0833333333333333;"
                     " I3 0.0833333333333333; J 0.141;",
        material="E 1e7; G 5e6;",
        W={"start": CLAMP_W,
           "end": "type deadForce; force table ((0 (0 0 0)) (1 (0 0 300)));"},
        Theta={"start": CLAMP_THETA,
               "end": "type deadMoment; moment table ((0 (0 0 0))"
                      " (1 (500 0 0)));"}),
    "follower": dict(
        nCells=31, L=10.0, F=268.0,
        centreline="""type straightLine; start (0 -40 0); direction (1 0 0);
            length 10;""",
        crossSection="radius 0.065828153;",
        material="E 2.3731844e8; G 1.1865922e8;",
        W={"start": CLAMP_W,
           "end": "type followerForce; force table ((0 (0 0 0))"
                  " (1 (0 0 268)));"},
        Theta={"start": CLAMP_THETA, "end": "type free;"}),
}


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def make_case(name, beams, steps=STEPS):
    """Case name with the beams (dict name -> spec); run beamMesh and
    beamContactFoam; only the last time is written."""
    c = bc.prepare("beams/tipLoad", name,
                   [("system/controlDict", "endTime", "1"),
                    ("system/controlDict", "deltaT", repr(1.0/steps)),
                    ("system/controlDict", "writeInterval", str(steps)),
                    ("system/fvSolution", "residualTolerance", repr(RES)),
                    ("system/fvSolution", "correctionTolerance", repr(COR))])
    text = HEADER % ("dictionary", "constant", "beamProperties")
    text += "beams\n{\n"
    for b, d in beams.items():
        text += ("    %s\n    {\n        nCells %d;\n"
                 "        centreline { %s }\n"
                 "        crossSection { %s }\n"
                 "        material { %s }\n    }\n"
                 % (b, d["nCells"], d["centreline"], d["crossSection"],
                    d["material"]))
    write(os.path.join(c, "constant", "beamProperties"), text + "}\n")
    for field, dims in (("W", "[0 1 0 0 0 0 0]"),
                        ("Theta", "[0 0 0 0 0 0 0]")):
        text = HEADER % ("volVectorField", "0", field)
        text += "dimensions %s;\ninternalField uniform (0 0 0);\n" % dims
        text += "boundaryField\n{\n    surface { type free; }\n"
        for b, d in beams.items():
            for e in ("start", "end"):
                text += "    %s_%s { %s }\n" % (b, e, d[field][e])
        write(os.path.join(c, "0", field), text + "}\n")
    bc.run(c)
    return c


def contractions(case):
    """(last correction, last/previous correction) of every step, the
    correction being max(|dw|, |dpsi|) from the solver log."""
    steps = [[max(dw, dpsi) for _, dw, dpsi in s] for s in
             bc.newton_steps(os.path.join(case, "log.beamContactFoam"))]
    return [(s[-1], s[-1]/s[-2]) for s in steps]


def bounds(d):
    """Bounds on the difference of two converged runs of beam d, by the
    quantity (W, Theta, n, m) of beamEnds.dat."""
    N, L, F = d["nCells"], d["L"], d["F"]
    h = L/N
    follower = "followerForce" in d["W"]["end"]
    return {"W": DELTA*(1 + h),
            "Theta": 2*DELTA,
            "n": 2*math.sqrt(N)*RES + (2*DELTA*F if follower else 0),
            "m": 2*math.sqrt(N)*(1 + 2*L)*RES + DELTA*F*(1 + h)
                 + (4*L*DELTA*F if follower else 0)}


def compare(a, b, beam, d):
    """Worst difference per quantity between the <beam>_* columns of the
    beamEnds tables a and b at all steps, and whether all are within the
    bounds (+ output rounding). Returns (ok, {q: (worst, bound)})."""
    if a["time"] != b["time"]:
        return False, {}
    lim = bounds(d)
    worst, ok = {}, True
    for k in a:
        if not k.startswith(beam + "_"):
            continue
        q = k.split("_")[-1][:-1]
        for x, y in zip(a[k], b[k]):
            diff = abs(x - y)
            ok = ok and diff <= lim[q] + PRINT*max(abs(x), abs(y))
            worst[q] = max(worst.get(q, 0.0), diff)
    return ok and len(worst) == 4, {q: (worst[q], lim[q]) for q in worst}


def max_rotation(t):
    """Largest |Theta| of an end over all steps of table t."""
    ends = set(k[:-1] for k in t if "_Theta" in k)
    return max(math.sqrt(sum(t[k + x][i]**2 for x in "xyz"))
               for k in ends for i in range(len(t["time"])))


def summary(res):
    units = {"W": "m", "Theta": "rad", "n": "N", "m": "N m"}
    return ", ".join("%s %.1e %s (bound %.1e)" % (q, res[q][0], units[q],
                                                   res[q][1])
                     for q in ("W", "Theta", "n", "m") if q in res)


def polymesh(case, name):
    with open(os.path.join(case, "constant", "polyMesh", name)) as f:
        text = f.read()
    return text[text.index("}") + 1:]      # after the FoamFile header


# ---------------------------------------------------------------------------
# 1. Three beams in one case against each beam alone
# ---------------------------------------------------------------------------

alone = {}
ratios, rotations = [], []
for b, d in BEAMS.items():
    c = make_case("multiBeam_" + b, {b: d})
    alone[b] = bc.ends(c)
    ratios += contractions(c)
    rotations.append(max_rotation(alone[b]))
combined = make_case("multiBeam_all", BEAMS)
e = bc.ends(combined)
ratios += contractions(combined)
rotations.append(max_rotation(e))
its = {b: bc.newton(os.path.join(bc.RUN, "multiBeam_" + b))["iterations"]
       for b in BEAMS}
itsAll = bc.newton(combined)["iterations"]

for b, d in BEAMS.items():
    ok, res = compare(alone[b], e, b, d)
    extra = sum(x - y for x, y in zip(itsAll, its[b]))
    check(ok, "%s (%d cells) in the three-beam case vs alone, %d steps "
          "(%d extra Newton iterations in total): worst differences %s"
          % (b, d["nCells"], len(e["time"]), extra, summary(res)))
check(all(x >= max(its[b][i] for b in BEAMS) for i, x in enumerate(itsAll)),
      "three-beam case: Newton iterations per step %s >= those of the"
      " slowest beam alone" % "".join("%d " % x for x in itsAll).strip())
tipE = [e["%s_end_W%s" % (b, x)][-1] for b in BEAMS for x in "xyz"]
check(min(math.hypot(*tipE[3*i:3*i + 3])/BEAMS[b]["L"]
          for i, b in enumerate(BEAMS)) > 0.1,
      "the beams deform strongly: tip displacements / L %s"
      % ", ".join("%s %.2f" % (b, math.hypot(*tipE[3*i:3*i + 3])
                                / BEAMS[b]["L"])
                  for i, b in enumerate(BEAMS)))

# Mesh: patches and cell zones
boundary = polymesh(combined, "boundary")
patches = re.findall(r"\n\s*(\w+)\s*\{\s*type\s+(\w+);[^}]*?nFaces\s+(\d+);",
                     boundary)
want = [(b + "_" + x, "patch", "1") for b in BEAMS for x in ("start", "end")]
nCells = sum(d["nCells"] for d in BEAMS.values())
want.append(("surface", "wall", str(16*nCells)))
check(patches == want, "constant/polyMesh/boundary: (name, type, nFaces) %s"
      " (want the two end patches per beam with one face and the wall "
      "'surface' with 16 faces per cell)" % patches)

zones = re.findall(r"\n(\w+)\s*\{\s*type\s+cellZone;\s*cellLabels\s+"
                   r"List<label>\s*(\d+)\s*\(([^)]*)\)", polymesh(combined,
                                                                  "cellZones"))
first, ok, found = 0, True, []
for (z, n, labels), (b, d) in zip(zones, BEAMS.items()):
    cells = [int(x) for x in labels.split()]
    found.append("%s: %s cells %d..%d" % (z, n, cells[0], cells[-1]))
    ok = ok and z == b and int(n) == d["nCells"] == len(cells) \
        and cells == list(range(first, first + d["nCells"]))
    first += d["nCells"]
check(ok and len(zones) == len(BEAMS),
      "constant/polyMesh/cellZones: %s (want one per beam, named after it, "
      "its nCells consecutive cells in the beam order)" % "; ".join(found))

with open(os.path.join(combined, "log.foamToVTK"), "w") as log:
    rc = subprocess.call(["foamToVTK", "-case", combined], stdout=log,
                         stderr=subprocess.STDOUT)
# the last time: VTK/multiBeam_all_<time index>/internal.vtu
last = max((d for d in os.listdir(os.path.join(combined, "VTK"))
            if re.match(r"multiBeam_all_\d+$", d)),
           key=lambda d: int(d.rsplit("_", 1)[1]), default="none") \
    if os.path.isdir(os.path.join(combined, "VTK")) else "none"
vtu = os.path.join(combined, "VTK", last, "internal.vtu")
fields = []
if os.path.exists(vtu):
    with open(vtu, "rb") as f:
        head = f.read(200000)
    fields = sorted(set(re.findall(rb"Name='(\w+)'", head)) &
                    {b"W", b"Theta", b"beamForce", b"beamMoment"})
    fields = [x.decode() for x in fields]
    cellsVtk = re.search(rb"NumberOfCells='(\d+)'", head)
    cellsVtk = int(cellsVtk.group(1)) if cellsVtk else -1
else:
    cellsVtk = -1
check(rc == 0 and cellsVtk == nCells and len(fields) == 4,
      "foamToVTK: exit %d, VTK/%s/internal.vtu with %d cells (want %d) and"
      " fields %s" % (rc, last, cellsVtk, nCells, fields))

# ---------------------------------------------------------------------------
# 2. circularArc sectionAngle
# ---------------------------------------------------------------------------

I_A, I_B = "0.0833333333333333", "0.25"


def arc(name, I2, I3, angle=None):
    d = dict(BEAMS["arc"], nCells=10, F=400.0)
    d["crossSection"] = "radius 0.5; A 1; I2 %s; I3 %s; J 0.141;" % (I2, I3)
    if angle is not None:
        d["centreline"] = ARC + " sectionAngle %s;" % angle
    d["W"] = {"start": CLAMP_W,
              "end": "type deadForce; force table ((0 (0 0 0))"
                     " (1 (0 0 400)));"}
    d["Theta"] = {"start": CLAMP_THETA, "end": "type free;"}
    c = make_case("multiBeam_section_" + name, {"arc": d},
                  steps=SECTION_STEPS)
    ratios.extend(contractions(c))
    t = bc.ends(c)
    rotations.append(max_rotation(t))
    return t, d


turned, d = arc("90", I_A, I_B, 90)
swapped, _ = arc("swapped", I_B, I_A, 0)
plain, _ = arc("0", I_A, I_B, 0)
default, _ = arc("default", I_A, I_B)


def tip(t):
    return tuple(t["arc_end_W" + x][-1] for x in "xyz")


ok, res = compare(turned, swapped, "arc", d)
check(ok, "sectionAngle 90 (I2 = %s, I3 = %s) vs I2, I3 swapped with "
      "sectionAngle 0: tip displacement (%.6f, %.6f, %.6f) vs (%.6f, %.6f, "
      "%.6f) m; worst differences %s" % (I_A, I_B, *tip(turned),
                                         *tip(swapped), summary(res)))
gap = math.dist(tip(turned), tip(plain))
check(gap > 1e3*bounds(d)["W"],
      "sectionAngle 0 vs 90 (not swapped): tip displacement (%.4f, %.4f, "
      "%.4f) vs (%.4f, %.4f, %.4f) m, %.3f m apart (> 1000 x the bound %.1e"
      " m)" % (*tip(plain), *tip(turned), gap, bounds(d)["W"]))
ok, res = compare(default, plain, "arc", d)
check(ok, "sectionAngle absent vs 0: worst differences %s" % summary(res))

# Premise of the bounds
contracting = [r for c, r in ratios if r <= CONTRACTION]
floor = [c for c, r in ratios if r > CONTRACTION]
check(all(c < FLOOR for c in floor)
      and len(ratios) == 4*STEPS + 4*SECTION_STEPS,
      "premise: in all %d steps of the %d runs the last Newton correction "
      "is <= %.1f x the previous one (%d steps, worst ratio %.2e) or at the "
      "round-off floor < COR/10 = %.0e (%d steps, largest %.2e)"
      % (len(ratios), len(rotations), CONTRACTION, len(contracting),
         max(contracting), FLOOR, len(floor), max(floor + [0])))
check(max(rotations) < 3, "premise: largest end rotation |Theta| %.3f rad"
      " (< 3 rad, where the log map's derivative is < 1.6)" % max(rotations))
check.done()
