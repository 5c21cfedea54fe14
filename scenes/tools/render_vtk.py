#!/usr/bin/python3
"""Draws one time of a run's vtk/ output off-screen with VTK's Python, as ParaView would show it.

    /usr/bin/python3 scenes/tools/render_vtk.py RUN_DIR/vtk/run.pvd --time 10 -o picture.png

The disks are circle glyphs scaled by their radius and coloured by speed (|velocity|, viridis-like, with a
colour bar), the wall elements are dark lines, and with --contacts the contact network of that time (if
the run wrote it) is drawn as lines whose grey shade follows the normal force. --window x0 y0 x1 y1 (m)
chooses what is shown (default: all the disks). Needs python3-vtk9 (Debian's, for /usr/bin/python3).

No display is needed. Debian's VTK 9.1 knows only X windows (no OSMesa or EGL window class), so without
DISPLAY the script draws into an OSMesa context (libosmesa6, in the install line) that it makes itself
through ctypes, given to vtkGenericOpenGLRenderWindow. VTK's GLEW asks glXGetProcAddress for OpenGL's
functions; a four-line shim, compiled with cc into a temporary folder and preloaded (the script runs itself
again with LD_PRELOAD), answers with OSMesa's instead. GLEW then reports "could not be initialized" for
GLX's own extensions, harmlessly: the picture is drawn by Mesa's llvmpipe.
"""
import argparse
import ctypes
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkGlyph3D
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkTextActor, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkRenderingOpenGL2 import vtkGenericOpenGLRenderWindow

OSMESA = "libOSMesa.so.8"
SHIM = r"""
typedef void (*fn)(void);
extern fn OSMesaGetProcAddress(const char*);
fn glXGetProcAddressARB(const unsigned char* name) { return OSMesaGetProcAddress((const char*)name); }
fn glXGetProcAddress(const unsigned char* name) { return OSMesaGetProcAddress((const char*)name); }
"""


def preload_osmesa_shim():
    """Runs this script again with the shim preloaded (once; the second run finds it in LD_PRELOAD)."""
    if "render_vtk_shim" in os.environ.get("LD_PRELOAD", ""):
        return
    folder = tempfile.mkdtemp(prefix="render_vtk_shim")
    source, shim = os.path.join(folder, "shim.c"), os.path.join(folder, "render_vtk_shim.so")
    with open(source, "w") as f:
        f.write(SHIM)
    subprocess.run(["cc", "-shared", "-fPIC", "-o", shim, source, "-lOSMesa"], check=True)
    env = dict(os.environ, LD_PRELOAD=shim)
    sys.exit(subprocess.run([sys.executable] + sys.argv, env=env).returncode)


def osmesa_window(width, height):
    """A render window drawing into an OSMesa context (OpenGL 3.2 core, as VTK 9 needs)."""
    lib = ctypes.CDLL(OSMESA)
    lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
    lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_int]
    # OSMESA_FORMAT RGBA, OSMESA_DEPTH_BITS 24, OSMESA_PROFILE core, version 3.2
    attrs = (ctypes.c_int * 11)(0x22, 0x1908, 0x30, 24, 0x33, 0x34, 0x36, 3, 0x37, 2, 0)
    context = lib.OSMesaCreateContextAttribs(attrs, None)
    buffer = (ctypes.c_ubyte * (width * height * 4))()
    if not context or not lib.OSMesaMakeCurrent(context, buffer, 0x1401, width, height):
        raise RuntimeError("no OSMesa context (libosmesa6)")
    window = vtkGenericOpenGLRenderWindow()
    window.SetSize(width, height)
    window.InitializeFromCurrentContext()
    window.SetIsCurrent(True)
    window.SetReadyForRendering(True)
    window._keep = (lib, context, buffer)  # alive as long as the window
    return window


def render_window(width, height):
    if os.environ.get("DISPLAY"):
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(width, height)
        return window
    return osmesa_window(width, height)


def files_at(pvd, time):
    """The collection's files (part -> path) at the listed time closest to `time`, and that time."""
    entries = [(float(d.get("timestep")), int(d.get("part")), d.get("file"))
               for d in ET.parse(pvd).getroot().iter("DataSet")]
    best = min({t for t, _, _ in entries}, key=lambda t: abs(t - time))
    folder = os.path.dirname(pvd)
    return best, {p: os.path.join(folder, f) for t, p, f in entries if t == best}


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def disk_actor(disks, top_speed):
    velocity = disks.GetPointData().GetArray("velocity")
    speed = vtkDoubleArray()
    speed.SetName("speed")
    for k in range(disks.GetNumberOfPoints()):
        vx, vy, _ = velocity.GetTuple3(k)
        speed.InsertNextValue((vx * vx + vy * vy) ** 0.5)
    disks.GetPointData().AddArray(speed)
    disks.GetPointData().SetActiveScalars("radius")
    circle = vtkRegularPolygonSource()
    circle.SetNumberOfSides(24)
    circle.SetRadius(1.0)
    glyphs = vtkGlyph3D()
    glyphs.SetInputData(disks)
    glyphs.SetSourceConnection(circle.GetOutputPort())
    glyphs.SetScaleModeToScaleByScalar()   # radius 1 circle scaled by the disk's radius
    glyphs.SetColorModeToColorByScalar()
    glyphs.SetInputArrayToProcess(0, 0, 0, 0, "radius")   # scale
    glyphs.SetInputArrayToProcess(3, 0, 0, 0, "speed")    # colour
    glyphs.ScalingOn()
    glyphs.SetScaleFactor(1.0)
    lut = vtkLookupTable()
    lut.SetHueRange(0.67, 0.0)
    lut.SetRange(0.0, top_speed)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(glyphs.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("speed")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(0.0, top_speed)
    actor = vtkActor()
    actor.SetMapper(mapper)
    return actor, lut


def line_actor(lines, colour, width, array=None):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(lines)
    if array:
        lut = vtkLookupTable()
        values = lines.GetCellData().GetArray(array).GetRange()
        lut.SetValueRange(0.85, 0.0)
        lut.SetSaturationRange(0.0, 0.0)
        lut.SetRange(0.0, values[1] or 1.0)
        lut.Build()
        mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectColorArray(array)
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(0.0, values[1] or 1.0)
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetLineWidth(width)
    return actor


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pvd")
    ap.add_argument("--time", type=float, default=0.0, help="s (the listed time closest to it)")
    ap.add_argument("-o", "--output", default="vtk_frame.png")
    ap.add_argument("--width", type=int, default=1600)
    ap.add_argument("--height", type=int, default=700)
    ap.add_argument("--window", type=float, nargs=4, metavar=("X0", "Y0", "X1", "Y1"))
    ap.add_argument("--contacts", action="store_true", help="draw the contact network too")
    ap.add_argument("--top-speed", type=float, default=0.0, help="m/s at the top of the colour bar (0: the largest)")
    args = ap.parse_args()
    if not os.environ.get("DISPLAY"):
        preload_osmesa_shim()

    time, files = files_at(args.pvd, args.time)
    disks = read(files[0])
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    velocity = disks.GetPointData().GetArray("velocity")
    top = args.top_speed or max(
        [(velocity.GetTuple3(k)[0] ** 2 + velocity.GetTuple3(k)[1] ** 2) ** 0.5
         for k in range(disks.GetNumberOfPoints())] + [1e-9])
    actor, lut = disk_actor(disks, top)
    renderer.AddActor(actor)
    if 1 in files:
        renderer.AddActor(line_actor(read(files[1]), (0.15, 0.15, 0.15), 3.0))
    if args.contacts and 2 in files:
        contacts = line_actor(read(files[2]), (0, 0, 0), 1.5, "normal_force")
        contacts.SetPosition(0, 0, 0.01)  # in front of the disks
        renderer.AddActor(contacts)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("speed (m/s)")
    bar.SetNumberOfLabels(5)
    bar.SetOrientationToHorizontal()
    bar.SetPosition(0.6, 0.03)
    bar.SetWidth(0.35)
    bar.SetHeight(0.1)
    for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        p.SetColor(0, 0, 0)
        p.ShadowOff()
    renderer.AddActor2D(bar)
    label = vtkTextActor()
    label.SetInput("t = %.2f s, %d disks (%s)" % (time, disks.GetNumberOfPoints(), os.path.basename(files[0])))
    label.GetTextProperty().SetColor(0, 0, 0)
    label.GetTextProperty().SetFontSize(22)
    label.SetPosition(60, args.height - 36)
    renderer.AddActor2D(label)

    window = render_window(args.width, args.height)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    b = args.window or [disks.GetBounds()[0] - 2, disks.GetBounds()[2] - 2,
                        disks.GetBounds()[1] + 2, disks.GetBounds()[3] + 2]
    cx, cy = 0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])
    camera.SetFocalPoint(cx, cy, 0.0)
    camera.SetPosition(cx, cy, 100.0)
    camera.SetViewUp(0, 1, 0)
    aspect = args.width / args.height
    camera.SetParallelScale(max(0.5 * (b[3] - b[1]), 0.5 * (b[2] - b[0]) / aspect))
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    png = vtkPNGWriter()
    png.SetFileName(args.output)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
    print("%s: t = %g s, %d disks" % (args.output, time, disks.GetNumberOfPoints()))


if __name__ == "__main__":
    main()
