#!/usr/bin/env python3
"""beamContactFoam -help describes the solver (argList notes): what it
solves, that it is serial, its input and output files; -parallel is
refused by OpenFOAM's option check (argList::noParallel) with exit 1 and
'Invalid option: -parallel', before anything is read."""

import os
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("help")
p = subprocess.run(["beamContactFoam", "-help"], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True)
text = " ".join(p.stdout.split())
words = ["Simo-Reissner", "Serial only", "constant/beamProperties", "0/W",
         "0/Theta", "system/fvSolution", "beamEnds.dat", "reactions.dat",
         "newton.dat", "contacts.dat", "foamLog", "beamMesh"]
missing = [w for w in words if w not in text]
check(p.returncode == 0 and not missing,
      "beamContactFoam -help: exit %d, names %d of %d: %s (missing %s)"
      % (p.returncode, len(words) - len(missing), len(words),
         ", ".join(words), missing))

p = subprocess.run(["beamContactFoam", "-parallel"], cwd=bc.TOP,
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   universal_newlines=True)
check(p.returncode == 1 and "Invalid option: -parallel" in p.stdout,
      "beamContactFoam -parallel: exit %d, 'Invalid option: -parallel': %s"
      % (p.returncode, "Invalid option: -parallel" in p.stdout))
check.done()
