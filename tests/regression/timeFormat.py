#!/usr/bin/env python3
"""All of OpenFOAM's time formats (system/controlDict timeFormat general,
fixed, scientific) and writeFormat binary, also on restart. The roll-up tutorial (40 steps,
written every 4) runs with each format to t = 1, then again from its
written time 0.5 (startFrom latestTime after the later times are
removed). Every run must end at t = 1 with the same end displacement as
the general-format straight run (1e-9 m: the same Newton states, read back
from fields written with 12 digits on restart), and the written time
directories must be named in the format (fixed, timePrecision 3: 0.500;
scientific: 5.000e-01)."""

import os
import shutil
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import beamcase as bc

check = bc.Check("timeFormat")
names = {"general": ("0", "0.5", "1"), "fixed": ("0.000", "0.500", "1.000"),
         "scientific": ("0.000e+00", "5.000e-01", "1.000e+00"),
         "binary": ("0", "0.5", "1")}
KEYS = ("cantilever_end_Wx", "cantilever_end_Wy", "cantilever_end_Wz")
straight = None

for fmt, (start, middle, end) in names.items():
    if fmt == "binary":
        entries = [("system/controlDict", "writeFormat", "binary")]
    else:
        entries = [("system/controlDict", "timeFormat", fmt),
                   ("system/controlDict", "timePrecision", "3"
                    if fmt != "general" else "6")]
    case = bc.prepare("beams/rollUp", "timeFormat_" + fmt, entries)
    bc.run(case)
    e = bc.ends(case, start)
    tip = [e[k][-1] for k in KEYS]
    if straight is None:
        straight = tip
    dirs = bc.times(case)
    named = middle in dirs and end in dirs
    for d in dirs:
        if float(d) > 0.5:
            shutil.rmtree(os.path.join(case, d))
    bc.set_entry(os.path.join(case, "system", "controlDict"), "startFrom",
                 "latestTime")
    bc.run(case, apps=("beamContactFoam",))
    r = bc.ends(case, middle)
    restarted = [r[k][-1] for k in KEYS]
    d1 = max(abs(a - b) for a, b in zip(tip, straight))
    d2 = max(abs(a - b) for a, b in zip(restarted, straight))
    check(named and e["time"][-1] == 1 and r["time"][-1] == 1
          and d1 < 1e-9 and d2 < 1e-9,
          "%s: directories %s and %s written: %s; end"
          " displacement vs the general straight run: %.1e m, restarted from"
          " %s: %.1e m (limit 1e-9)" % (
              "writeFormat binary" if fmt == "binary" else "timeFormat " + fmt,
              middle, end, named, d1, middle, d2))
check.done()
