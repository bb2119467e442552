# A 3-D look at a chute DEM run, written by chute beside its VTK output
# (docs/dem/output-and-export.md §7). Opens, from the folder this script is in:
#   liner_loads.vtp (chute verify): the walls coloured by the liner pressure, or else
#   walls.vtp: the walls coloured by part;
#   particles.pvd: the particles as spheres of their radius, coloured by speed, at the last
#   snapshot (the time controls step through the run).
# The side walls and skirts are drawn see-through so that the hood, the spoon and the stream
# behind them show. Run it with one of
#   paraview --script=open_in_paraview.py          (the ParaView window)
#   pvpython open_in_paraview.py                   (a window, from a shell)
#   pvbatch open_in_paraview.py --screenshot view.png [--size 1600x1000]   (a picture, no window;
#                                                   a machine without a display: xvfb-run -a ...)
# from any working folder: the files are found beside the script. ParaView 5.9 or newer.
import os
import re
import sys

import paraview.simple as pv



def run_folder():
    """The folder of the run: this script's own. pvpython and pvbatch set __file__; the ParaView
    window's --script does not (5.11), so its command line is read (Linux); else the working
    folder."""
    try:
        return os.path.dirname(os.path.abspath(__file__))
    except NameError:
        pass
    try:
        with open("/proc/self/cmdline", "rb") as f:
            args = f.read().decode("utf-8", "replace").split("\0")
        for k, arg in enumerate(args):
            script = arg[len("--script="):] if arg.startswith("--script=") else (
                args[k + 1] if arg == "--script" and k + 1 < len(args) else None)
            if script and os.path.isfile(script):
                return os.path.dirname(os.path.abspath(script))
    except OSError:
        pass
    return os.getcwd()


RUN = run_folder()

# Parts seen through: they stand across the line of sight of the side view.
SEE_THROUGH = ("side_wall", "skirt")
SEE_THROUGH_OPACITY = 0.2
# Liner pressure on a log scale over three decades below the largest: an impact zone and a
# sliding bed differ by orders of magnitude; unloaded triangles are grey.
PRESSURE_DECADES = 3.0


def in_run(name):
    path = os.path.join(RUN, name)
    return path if os.path.isfile(path) else None


def part_names(vtp):
    """{index: "name (liner)"} from the comment chute writes at the top of a walls file."""
    with open(vtp, "rb") as f:
        head = f.read(8192).decode("utf-8", "replace")
    comment = re.search(r"<!--(.*?)-->", head, re.S)
    names = {}
    text = comment.group(1) if comment else ""
    for index, name in re.findall(r"(\d+): ([^;]+?)\s*(?=;|$)", text):
        names[int(index)] = name.strip()
    return names


def option(flag, default=None):
    return sys.argv[sys.argv.index(flag) + 1] if flag in sys.argv[:-1] else default


# Dark text on a white background (ParaView's own palette for print).
pv.LoadPalette("WhiteBackground")
view = pv.GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 1


def scalar_bar(lut, title, x):
    bar = pv.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [x, 0.1]
    bar.ScalarBarLength = 0.6
    bar.RangeLabelFormat = "%-#.3g"
    bar.Visibility = 1

walls_file = in_run("liner_loads.vtp") or in_run("walls.vtp")
particles_file = in_run("particles.pvd")
if not walls_file and not particles_file:
    raise SystemExit("open_in_paraview.py: no liner_loads.vtp, walls.vtp or particles.pvd in "
                     + RUN)

if walls_file:
    walls = pv.XMLPolyDataReader(registrationName=os.path.basename(walls_file),
                                 FileName=[walls_file])
    by_pressure = os.path.basename(walls_file) == "liner_loads.vtp"
    names = part_names(walls_file)
    colour_array = "part"
    if by_pressure:
        # A log scale has no place for zero: unloaded triangles are lifted to 1e-30 Pa, below
        # the range, where they take the below-range grey.
        colour_array = "liner_pressure_Pa"
        walls = pv.Calculator(registrationName="liner pressure", Input=walls)
        walls.AttributeType = "Cell Data"
        walls.ResultArrayName = colour_array
        walls.Function = "max(pressure_Pa, 1e-30)"
        lut = pv.GetColorTransferFunction(colour_array)
        lut.AutomaticRescaleRangeMode = "Never"
    else:
        lut = pv.GetColorTransferFunction("part")
        lut.InterpretValuesAsCategories = 1
        lut.ApplyPreset("KAAMS", True)
        annotations = []
        for index in sorted(names):
            annotations += [str(index), names[index]]
        lut.Annotations = annotations
    # One threshold per part, so that the side walls can be see-through.
    for index in sorted(names) or [None]:
        if index is None:
            piece, name = walls, "walls"
        else:
            name = names[index]
            piece = pv.Threshold(registrationName=name, Input=walls)
            piece.Scalars = ["CELLS", "part"]
            piece.LowerThreshold = index
            piece.UpperThreshold = index
        shown = pv.Show(piece, view)
        pv.ColorBy(shown, ("CELLS", colour_array))
        shown.LookupTable = lut
        if name.startswith(SEE_THROUGH):
            shown.Opacity = SEE_THROUGH_OPACITY
    if by_pressure:  # the range once every part is coloured (ColorBy rescales to its part)
        highest = max(walls.CellData[colour_array].GetRange()[1], 1.0)
        lut.ApplyPreset("Plasma (matplotlib)", True)
        lut.RescaleTransferFunction(highest * 10.0**-PRESSURE_DECADES, highest)
        lut.UseLogScale = 1
        lut.UseBelowRangeColor = 1
        lut.BelowRangeColor = [0.75, 0.75, 0.75]
    scalar_bar(lut, "liner pressure [Pa]" if by_pressure else "wall part", 0.89)

if particles_file:
    particles = pv.PVDReader(registrationName="particles", FileName=particles_file)
    times = list(particles.TimestepValues or [])
    last = times[-1] if times else 0.0
    # The last snapshot, set on the time keeper: setting the animation scene's time from a
    # --script hangs the ParaView 5.11 window (seen under Xvfb); the window steps through the
    # data's time steps by itself.
    pv.GetTimeKeeper().Time = last
    particles.UpdatePipeline(last)
    # Spheres of the particle's radius: the glyph sphere has diameter 1, scaled by 2 R.
    spheres = pv.Glyph(registrationName="particles as spheres", Input=particles,
                       GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = 12
    spheres.GlyphType.PhiResolution = 8
    shown = pv.Show(spheres, view)
    pv.ColorBy(shown, ("POINTS", "velocity", "Magnitude"))
    speed = pv.GetColorTransferFunction("velocity")
    speed.AutomaticRescaleRangeMode = "Never"
    speed.ApplyPreset("Cool to Warm", True)
    # From rest to the fastest particle of the snapshot shown.
    fastest = particles.PointData["velocity"].GetRange(-1)[1]
    speed.RescaleTransferFunction(0.0, max(fastest, 0.1))
    shown.LookupTable = speed
    scalar_bar(speed, "particle speed [m/s]", 0.02)

# The chute frame has y up and the profile in the x-y plane: look at it from the side (+z),
# turned a little so that the depth between the side walls shows, then fit the whole scene.
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [0.35, 0.25, 1.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera(False)
pv.Render(view)

screenshot = option("--screenshot")
if screenshot:
    width, height = (int(v) for v in option("--size", "1600x1000").split("x"))
    view.ViewSize = [width, height]  # text at its size in the picture, not scaled up
    pv.SaveScreenshot(screenshot, view, ImageResolution=[width, height])
    print("open_in_paraview.py: wrote " + screenshot)
