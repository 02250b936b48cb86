#!/usr/bin/env python3
"""The complete minimal case of README.md ("A complete minimal case") runs
as written: every file is taken from the README's code blocks (a line
`<path>`: followed by an indented block), beamMesh and beamContactFoam run
on them unchanged, and foamToVTK reads the result (the controlDict's libs
entry). The steel cantilever (L = 1 m, R = 10 mm, E = 210 GPa, P = 100 N
asked for in one step) must reach t = 1 with the tip deflection within
0.5 % of PL^3/(3EI) = 0.02021 m (measured: 0.08 % smaller, from the 2 %
deflection, the shear term PL/(kGA) = 0.02 % and 20 cells)."""

import math
import os
import re
import shutil
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("readmeCase")
with open(os.path.join(bc.TOP, "README.md")) as f:
    text = f.read()
section = text[text.index("### A complete minimal case"):]
section = section[:section.index("\n### ", 5)]

files = {}
lines = section.split("\n")
for i, line in enumerate(lines):
    m = re.match(r"^`([\w/]+)`.*:$", line)
    if m and "/" in m.group(1):
        block = []
        for l in lines[i + 2:]:
            if l.startswith("    ") or not l.strip():
                block.append(l[4:])
            else:
                break
        files[m.group(1)] = "\n".join(block).strip() + "\n"

case = os.path.join(bc.RUN, "readmeCase")
shutil.rmtree(case, ignore_errors=True)
for path, content in files.items():
    os.makedirs(os.path.join(case, os.path.dirname(path)), exist_ok=True)
    with open(os.path.join(case, path), "w") as f:
        f.write(content)
expected = {"constant/beamProperties", "0/W", "0/Theta", "system/controlDict",
            "system/fvSolution", "system/fvSchemes"}
check(set(files) == expected, "README case files: %s" % sorted(files))

bc.run(case, apps=("beamMesh", "beamContactFoam", "foamToVTK"))
e = bc.ends(case)
E, r, L, P = 2.1e11, 0.01, 1.0, 100.0
exact = P*L**3/(3*E*math.pi*r**4/4)
w = -e["cantilever_end_Wy"][-1]
check(e["time"][-1] == 1 and abs(w - exact) < 5e-3*exact,
      "t = %g: tip deflection %.5e m, PL^3/3EI = %.5e m (%+.2f %%, limit"
      " 0.5 %%); foamToVTK wrote %s" % (e["time"][-1], w, exact,
                                       100*(w - exact)/exact,
                                       os.path.isdir(os.path.join(case,
                                                                  "VTK"))))
check.done()
