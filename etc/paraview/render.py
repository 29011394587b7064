"""One picture of a Shizuku case with ParaView (run by the shizukuRender wrapper, under pvbatch or
pvpython):

    render.py CASE_DIR --field NAME --out FILE.png [--time last|T] [--range MIN MAX] [--view xy|xz|3d]

Opens CASE_DIR/VTK/<case>.pvd (or the folder's only .pvd), shows the particles as Point Gaussian
discs of about the particle spacing, colours the fluid by NAME (a vector by its magnitude) with
a colour bar titled with the unit from the file's FieldUnits, and shows wall particles (the
materials a `type: walls` entry of constant/physics names) in grey. Exits 1 naming what is wrong.
"""
import argparse
import glob
import os
import re
import sys

from paraview import servermanager, simple

# Signed fields (components, divergence) get a diverging map centred on zero; the rest Viridis.
DIVERGING, SEQUENTIAL = "Cool to Warm", "Viridis (matplotlib)"


def fail(message):
    print("shizukuRender: " + message, file=sys.stderr)
    sys.exit(1)


def arguments():
    ap = argparse.ArgumentParser(prog="shizukuRender", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--field", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--time", default="last", help="'last' (default) or a time: the nearest output")
    ap.add_argument("--range", nargs=2, type=float, metavar=("MIN", "MAX"))
    ap.add_argument("--view", choices=["xy", "xz", "3d"], help="default: xy for 1D/2D, 3d for 3D")
    return ap.parse_args()


def series(case):
    named = os.path.join(case, "VTK", os.path.basename(os.path.abspath(case)) + ".pvd")
    if os.path.isfile(named):
        return named
    found = sorted(glob.glob(os.path.join(case, "VTK", "*.pvd")))
    if len(found) != 1:
        fail("%s: expected one VTK/*.pvd, found %d (has the case been run?)" % (case, len(found)))
    return found[0]


def wall_materials(case):
    """Material names of the case's walls effects: `material: NAME` in a `type: walls` entry."""
    try:
        with open(os.path.join(case, "constant", "physics")) as f:
            text = f.read()
    except OSError:
        return []
    text = "\n".join(line.split("#")[0] for line in text.splitlines())
    names = []
    for entry in re.split(r"\n(?=\S)", text):  # one top-level entry, inline or as a block
        if re.search(r"type:\s*walls\b", entry):
            names += re.findall(r"material:\s*([\w.-]+)", entry)
    return sorted(set(names))


def string_array(field_data, name):
    a = field_data.GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a is not None else []


def first_block(data):
    if data.IsA("vtkMultiBlockDataSet") or data.IsA("vtkPartitionedDataSetCollection"):
        it = data.NewIterator()
        it.InitTraversal()
        return it.GetCurrentDataObject()
    return data


def pick_time(reader, wanted):
    times = reader.TimestepValues
    times = [times] if isinstance(times, float) else list(times or [0.0])
    if wanted == "last":
        return times[-1]
    try:
        t = float(wanted)
    except ValueError:
        fail("--time must be 'last' or a number, not '%s'" % wanted)
    return min(times, key=lambda s: abs(s - t))


def spacing(data, dim):
    """Median particle spacing (m / rho)^(1/D), or the mean distance along the data's extent."""
    pd = data.GetPointData()
    mass, density = pd.GetArray("Mass"), pd.GetArray("Density")
    n = data.GetNumberOfPoints()
    if mass is not None and density is not None and n > 0:
        values = sorted((mass.GetValue(i) / density.GetValue(i)) ** (1.0 / dim)
                        for i in range(0, n, max(1, n // 2000)) if density.GetValue(i) > 0)
        if values:
            return values[len(values) // 2]
    b = data.GetBounds()
    extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-300)
    return extent / max(1.0, n ** (1.0 / dim))


def colour_bar_title(data, field):
    for entry in string_array(data.GetFieldData(), "FieldUnits"):
        name, _, unit = entry.partition(" [")
        unit = unit.rstrip("]")
        if name == field and unit:
            return "%s [%s]" % (field, unit)
    return field


def main():
    args = arguments()
    pvd = series(args.case)
    reader = simple.PVDReader(FileName=pvd)
    t = pick_time(reader, args.time)
    reader.UpdatePipeline(t)
    data = first_block(servermanager.Fetch(reader))
    if data is None or data.GetNumberOfPoints() == 0:
        fail("%s: no particles at t = %g" % (pvd, t))
    array = data.GetPointData().GetArray(args.field)
    if array is None:
        present = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
        fail("%s: no point array '%s' (present: %s)" % (pvd, args.field, ", ".join(present)))
    b = data.GetBounds()
    extents = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    dim = max(1, sum(1 for e in extents if e > 0))
    view_name = args.view or ("3d" if dim == 3 else "xy")
    # Discs of half the spacing touch; at least 1/400 of the extent (3 pixels) so that a 1D tube
    # or a fine 2D case still shows particles rather than a blank.
    radius = max(0.5 * spacing(data, dim), max(extents) / (150 if dim == 1 else 400))

    material_names = string_array(data.GetFieldData(), "MaterialNames")
    walls = [material_names.index(w) for w in wall_materials(args.case) if w in material_names]
    fluid = reader
    view = simple.CreateView("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    if walls:
        flag = simple.Calculator(Input=reader, AttributeType="Point Data", ResultArrayName="IsWall",
                                 Function=" or ".join("(Material == %d)" % w for w in walls))
        fluid = simple.Threshold(Input=flag, Scalars=["POINTS", "IsWall"], LowerThreshold=0, UpperThreshold=0.5)
        solid = simple.Threshold(Input=flag, Scalars=["POINTS", "IsWall"], LowerThreshold=0.5, UpperThreshold=1)
        wall_display = simple.Show(solid, view)
        wall_display.SetRepresentationType("Point Gaussian")
        wall_display.GaussianRadius = radius
        wall_display.ShaderPreset = "Plain circle"
        simple.ColorBy(wall_display, None)
        wall_display.AmbientColor = wall_display.DiffuseColor = [0.55, 0.55, 0.55]
        if view_name == "3d":  # walls around the fluid would hide it: see through them
            wall_display.Opacity = 0.05

    display = simple.Show(fluid, view)
    display.SetRepresentationType("Point Gaussian")
    display.GaussianRadius = radius
    display.ShaderPreset = "Plain circle"
    vector = array.GetNumberOfComponents() > 1
    simple.ColorBy(display, ("POINTS", args.field, "Magnitude") if vector else ("POINTS", args.field))
    lut = simple.GetColorTransferFunction(args.field)
    if vector:
        lut.VectorMode = "Magnitude"
    low, high = args.range if args.range else array.GetRange(-1 if vector else 0)
    if high <= low:
        high = low + max(abs(low) * 1e-6, 1e-300)
    signed = not vector and low < 0 < high and not args.range
    if signed:
        low, high = -max(-low, high), max(-low, high)
    lut.ApplyPreset(DIVERGING if signed else SEQUENTIAL, True)
    lut.RescaleTransferFunction(low, high)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = simple.GetScalarBar(lut, view)
    bar.Title = colour_bar_title(data, args.field)
    bar.ComponentTitle = "magnitude" if vector else ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%-#.3g"
    bar.Visibility = 1
    if view_name != "3d":
        bar.Orientation = "Horizontal"
        bar.WindowLocation = "Lower Center"

    # Image shape follows the data's extent in the view's plane (a 1D tube gives a wide strip);
    # 2D views keep a band at the bottom for the horizontal colour bar.
    width = 1200
    if view_name == "3d":
        height = 900
    else:
        across, up = {"xy": (0, 1), "xz": (0, 2)}[view_name]
        w, h = extents[across] + 4 * radius, extents[up] + 4 * radius
        bar_band = 150
        height = int(min(1000, max(360, width * h / max(w, 1e-300) + bar_band)))
    view.ViewSize = [width, height]
    camera = view.GetActiveCamera()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    distance = 4 * max(max(extents), 1e-300)
    normal = {"xy": (0, 0, 1), "xz": (0, -1, 0), "3d": (1, -1, 0.8)}[view_name]
    camera.SetFocalPoint(centre)
    camera.SetPosition([c + distance * n for c, n in zip(centre, normal)])
    camera.SetViewUp(0, 1, 0) if view_name == "xy" else camera.SetViewUp(0, 0, 1)
    if view_name == "3d":
        simple.ResetCamera(view)
        camera.Zoom(0.85)  # the discs reach beyond the points' bounds
    else:
        view.CameraParallelProjection = 1
        # Half the view's height in world units: the data's height or width, whichever fills the
        # image first, plus the colour bar's band below; the focal point moves down by that band.
        world_per_pixel = 1.05 * max(h / max(height - bar_band, 1), w / width)
        camera.SetParallelScale(0.5 * height * world_per_pixel)
        shift = [0.5 * bar_band * world_per_pixel * v for v in ((0, 1, 0) if view_name == "xy" else (0, 0, 1))]
        camera.SetFocalPoint([c - d for c, d in zip(centre, shift)])
        camera.SetPosition([c - d + distance * n for c, d, n in zip(centre, shift, normal)])
    view.ViewTime = t
    simple._DisableFirstRenderCameraReset()  # keep the camera set above
    simple.Render(view)
    simple.SaveScreenshot(args.out, view, ImageResolution=[width, height])
    print("shizukuRender: %s at t = %g -> %s" % (args.field, t, args.out))


if __name__ == "__main__":
    main()
