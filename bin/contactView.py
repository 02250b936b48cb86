"""beamContact: ParaView view of a case with contact (ParaView 5.10 or newer;
written for Debian 12's 5.11).

    cd <case> && paraview --script=$BEAMCONTACT_DIR/bin/contactView.py
    pvbatch $BEAMCONTACT_DIR/bin/contactView.py [--case DIR] [--png FILE]
            [--time T] [--arrow FRACTION] [--view X,Y,Z] [--zoom F]
            [--size WIDTHxHEIGHT]

Opens VTK/<case>.vtm.series of the case folder (the current folder unless
--case is given; foamToVTK writes it, the tutorials' Allrun runs foamToVTK)
and shows, at the last written time (or --time T):

- the deformed tubes (the internal mesh), coloured by the magnitude of the
  displacement W (m);
- the contact forces as arrows: a Glyph at the centre of every cell whose
  contactForce (N, the force on that beam) is non-zero, oriented along and
  scaled by contactForce. A contact pushes the two beams apart: its force
  reaches the cells through the weights of the Hermite centreline, so a
  point at a cell centre gives one arrow on each beam, a point between two
  centres up to four (the two nearest cells and, small and opposite, their
  outer neighbours). The scale is fixed over all times: the largest force
  at the shown time gets an arrow of FRACTION (default 0.15) of the largest
  extent of the tubes; the label in the upper left corner gives that force
  and its length.

The camera looks obliquely from above, "above" being the axis along which
the tubes are thinnest at the first time (y or z in the tutorials), from
the direction (1, 0.6, 0.8) in (first other axis, second other axis, up), in
parallel projection, fitted to the box of the tubes and arrows; --view gives
another direction (from the centre of the tubes to the camera), --zoom a
magnification.

In the ParaView GUI (paraview --script=...) the pipeline (reader,
ExtractBlock, Calculator |contactForce|, Threshold > 0, CellCenters, Glyph)
is left in the Pipeline Browser to change as usual; the time can be changed
in the toolbar (the arrow scale stays). With pvbatch the view is written to
a PNG: the file given by --png, or <case>_paraview.png in the case folder.
pvbatch needs an X display on Debian's ParaView: run it under xvfb-run
(apt-get install xvfb) on a machine without one. A case without
contactForce (no contact dictionary) shows the tubes only."""

import argparse
import glob
import math
import os
import sys

from paraview import servermanager
from paraview.simple import (
    AnnotateTime, Calculator, CellCenters, ColorBy, ExtractBlock,
    GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
    GetScalarBar,
    Glyph, Hide, LoadPalette, OpenDataFile, Render, RenameSource,
    SaveScreenshot, SetActiveSource, Show, Text, Threshold)


def options():
    """The command-line options; the GUI passes none (sys.argv == [''])."""
    parser = argparse.ArgumentParser(
        prog="contactView.py",
        description="ParaView view of a beamContact case: tubes coloured by "
        "|W|, contact forces as arrows.")
    parser.add_argument("--case", default=os.getcwd(),
                        help="case folder (default: the current folder)")
    parser.add_argument("--png", help="write the view to this PNG file "
                        "(pvbatch default: <case>_paraview.png in the case)")
    parser.add_argument("--time", type=float,
                        help="time to show (default: the last written)")
    parser.add_argument("--arrow", type=float, default=0.15,
                        help="arrow length of the largest contact force, as "
                        "a fraction of the largest extent of the tubes "
                        "(default 0.15)")
    parser.add_argument("--view", help="direction from the centre to the "
                        "camera, X,Y,Z (default: obliquely from above, up "
                        "along the smallest extent at the first time)")
    parser.add_argument("--zoom", type=float, default=1.0,
                        help="magnification over the fitted view "
                        "(default 1)")
    parser.add_argument("--size", default="1200x800",
                        help="PNG size WIDTHxHEIGHT (default 1200x800)")
    args, _ = parser.parse_known_args([a for a in sys.argv[1:] if a])
    return args


def series_file(case):
    """VTK/<case>.vtm.series in case (or the only .vtm.series there, or in
    case itself when case is the VTK folder)."""
    name = os.path.basename(os.path.normpath(case))
    wanted = os.path.join(case, "VTK", name + ".vtm.series")
    if os.path.isfile(wanted):
        return wanted
    found = sorted(glob.glob(os.path.join(case, "VTK", "*.vtm.series"))) \
        or sorted(glob.glob(os.path.join(case, "*.vtm.series")))
    if len(found) == 1:
        return found[0]
    if not found:
        raise RuntimeError("contactView: no VTK/%s.vtm.series in %s: run "
                           "foamToVTK (the tutorials' Allrun does) or give "
                           "--case <case folder>" % (name, case))
    raise RuntimeError("contactView: several .vtm.series in %s: %s"
                       % (case, ", ".join(map(os.path.basename, found))))


def place(display, corner):
    """Put a text display in a corner ("Upper Left Corner"; without the
    spaces in older versions)."""
    for value in (corner, corner.replace(" ", "")):
        try:
            display.WindowLocation = value
            return
        except (ValueError, AttributeError, RuntimeError):
            pass


args = options()
case = os.path.abspath(args.case)
caseName = os.path.basename(case)
batch = servermanager.vtkProcessModule.GetProcessType() \
    == servermanager.vtkProcessModule.PROCESS_BATCH
png = args.png or (os.path.join(case, caseName + "_paraview.png")
                   if batch else None)
if png and batch:
    LoadPalette("WhiteBackground")

reader = OpenDataFile(series_file(case))
RenameSource(caseName, reader)
times = reader.TimestepValues
try:
    times = [float(t) for t in times] or [0.0]
except TypeError:                           # a single time
    times = [float(times)]
time = times[-1] if args.time is None else \
    min(times, key=lambda t: abs(t - args.time))

view = GetActiveViewOrCreate("RenderView")
if png:
    # render at the size of the image (else the fonts are scaled up)
    width, height = (int(x) for x in args.size.lower().split("x"))
    view.ViewSize = [width, height]
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = time
view.ViewTime = time

# The tubes: the internal mesh (the patches would hide it)
tubes = ExtractBlock(Input=reader, Selectors=["/Root/internal"])
RenameSource("tubes", tubes)
tubes.UpdatePipeline(time)
cellArrays = tubes.CellData.keys()
pointArrays = tubes.PointData.keys()
tubesDisplay = Show(tubes, view)
association = "POINTS" if "W" in pointArrays else "CELLS"
if "W" in pointArrays or "W" in cellArrays:
    ColorBy(tubesDisplay, (association, "W", "Magnitude"))
    tubesDisplay.RescaleTransferFunctionToDataRange(False, True)
    tubesDisplay.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(GetColorTransferFunction("W"), view)
    bar.Title = "W magnitude (m)"
    bar.ComponentTitle = ""
Hide(reader, view)

# Bounds of the tubes at the shown time: the arrow scale
bounds = tubes.GetDataInformation().GetBounds()
extents = [bounds[2*i + 1] - bounds[2*i] for i in range(3)]
size = max(extents) or 1.0

label = "%s: tubes coloured by the magnitude of W" % caseName
if "contactForce" in cellArrays:
    magnitude = Calculator(Input=tubes, AttributeType="Cell Data",
                           ResultArrayName="contactForceMagnitude",
                           Function="mag(contactForce)")
    RenameSource("|contactForce|", magnitude)
    magnitude.UpdatePipeline(time)
    largest = magnitude.CellData["contactForceMagnitude"].GetRange()[1]
    # non-zero only: values >= the smallest positive double
    loaded = Threshold(Input=magnitude,
                       Scalars=["CELLS", "contactForceMagnitude"])
    loaded.ThresholdMethod = "Above Upper Threshold"
    loaded.UpperThreshold = 1e-300
    RenameSource("contactForce > 0", loaded)
    centres = CellCenters(Input=loaded)
    centres.VertexCells = 1
    RenameSource("cell centres", centres)
    scale = args.arrow*size/largest if largest > 0 else 1.0
    arrows = Glyph(Input=centres, GlyphType="Arrow")
    arrows.GlyphType.TipRadius = 0.06
    arrows.GlyphType.ShaftRadius = 0.015
    arrows.OrientationArray = ["POINTS", "contactForce"]
    arrows.ScaleArray = ["POINTS", "contactForce"]
    arrows.VectorScaleMode = "Scale by Magnitude"
    arrows.ScaleFactor = scale
    arrows.GlyphMode = "All Points"
    RenameSource("contact force arrows", arrows)
    arrowsDisplay = Show(arrows, view)
    ColorBy(arrowsDisplay, None)
    arrowsDisplay.AmbientColor = arrowsDisplay.DiffuseColor = \
        [0.1, 0.1, 0.1] if batch else [1.0, 1.0, 0.2]
    if largest > 0:
        label += ("\narrows: contact forces, length proportional to the "
                  "force:\n%.4g N (the largest cell value at t = %g) = "
                  "%.3g m" % (largest, time, largest*scale))
    else:
        label += "\nno contact force at t = %g" % time
title = Text(Text=label)
RenameSource("label", title)
titleDisplay = Show(title, view)
titleDisplay.FontSize = 14 if batch else 12
titleDisplay.Justification = "Left"
place(titleDisplay, "Upper Left Corner")
clock = AnnotateTime(Format="t = {time:g}")
clockDisplay = Show(clock, view)
place(clockDisplay, "Lower Left Corner")
SetActiveSource(tubes)

Render(view)        # the first render resets the camera: before ours

# Camera: up along the axis of the smallest extent of the tubes at the first
# time (the direction of the loads in the tutorials), looking down obliquely
# from between the other two (a direction that shows the contacts of all
# three pointContact tutorials)
tubes.UpdatePipeline(times[0])
first = tubes.GetDataInformation().GetBounds()
tubes.UpdatePipeline(time)
up = min(range(3), key=lambda i: first[2*i + 1] - first[2*i])
a, b = [i for i in range(3) if i != up]
direction = [0.0, 0.0, 0.0]
direction[a], direction[b], direction[up] = 1.0, 0.6, 0.8
if args.view:
    direction = [float(x) for x in args.view.split(",")]
norm = math.sqrt(sum(d*d for d in direction))
centre = [0.5*(bounds[2*i] + bounds[2*i + 1]) for i in range(3)]
view.CameraFocalPoint = centre
view.CameraPosition = [c + 3*size*d/norm for c, d in zip(centre, direction)]
viewUp = [0.0, 0.0, 0.0]
viewUp[up] = 1.0
view.CameraViewUp = viewUp
view.CameraParallelProjection = 1
view.OrientationAxesVisibility = 1
view.ResetCamera(True)      # closest: fit the box of the tubes and arrows
view.CameraParallelScale = view.CameraParallelScale/args.zoom
Render(view)

if png:
    SaveScreenshot(png, view, ImageResolution=[width, height])
    print("contactView: wrote %s (%s at t = %g)" % (png, caseName, time))
