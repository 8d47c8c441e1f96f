# Opens a wap run in ParaView (pvpython): every time step of fields.pvd loads, the arrays a
# ParaView user needs are there with sane ranges, a Stream Tracer on `velocity` gives lines, and
# the run's view.py saves a screenshot. Usage: pvpython paraview_check.py RUN KIND OUT.png
# (KIND: cartesian or ogrid; an O-grid run has no pressure field). Exits non-zero on failure.
import os
import re
import shutil
import subprocess
import sys
import time

from paraview.simple import PVDReader, StreamTracer

run, kind, shot = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


pvd = open(os.path.join(run, "fields.pvd")).read()
entries = pvd.count("<DataSet")
fields = PVDReader(FileName=os.path.join(run, "fields.pvd"))
steps = fields.TimestepValues
times = list(steps) if hasattr(steps, "__len__") else [steps]
check(len(times) == entries and entries >= 2, "%d time steps for %d files" % (len(times), entries))
want = ["velocity", "vorticity", "Q", "body_mask"] + (["p"] if kind == "cartesian" else [])
def output_at(proxy, t):
    # The reader's own output (pvpython runs a builtin session: no Fetch and its reduction)
    proxy.UpdatePipeline(t)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


for t in times:
    data = output_at(fields, t)
    pd = data.GetPointData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    missing = [n for n in want if n not in names]
    if missing:
        check(False, "t = %g: arrays %s missing (have %s)" % (t, missing, names))
        continue
    vel = pd.GetArray("velocity")
    if vel.GetNumberOfComponents() != 3:
        check(False, "t = %g: velocity has %d components" % (t, vel.GetNumberOfComponents()))
    speed = vel.GetMaxNorm()
    w = pd.GetArray("vorticity").GetRange()
    mask = pd.GetArray("body_mask").GetRange()
    tv = data.GetFieldData().GetArray("TimeValue")
    if not (0.5 < speed < 20.0):
        check(False, "t = %g: |velocity| max %g outside (0.5, 20)" % (t, speed))
    if not (abs(w[0]) < 1e4 and abs(w[1]) < 1e4):
        check(False, "t = %g: vorticity range %s" % (t, w))
    if mask != (0.0, 1.0):
        check(False, "t = %g: body_mask range %s (the body must be in the box)" % (t, mask))
    if tv is None or abs(tv.GetTuple1(0) - t) > 1e-9:
        check(False, "t = %g: TimeValue does not match the collection" % t)
check(not failures, "every time step: arrays %s, finite ranges, the body in the box" % want)
print("  last step: |velocity| max %.3f, vorticity [%.1f, %.1f]" % (speed, w[0], w[1]))

if kind == "ogrid":
    # the body files carry the wall's pressure, vorticity and arc length at its nodes
    body = PVDReader(FileName=os.path.join(run, "body.pvd"))
    bd = output_at(body, times[-1])
    bp = bd.GetPointData()
    have = [bp.GetArrayName(i) for i in range(bp.GetNumberOfArrays())]
    ok = all(n in have for n in ("p", "vorticity", "arc"))
    if ok:
        arc = bp.GetArray("arc").GetRange()
        ok = bp.GetArray("p").GetNumberOfTuples() == bd.GetNumberOfPoints() and arc[0] == 0.0 \
            and 1.9 < arc[1] < 2.1  # round the 25:2 ellipse of chord 1 (perimeter 2.02)
    check(ok, "the body's wall arrays %s at its %d points" % (have, bd.GetNumberOfPoints()))

# Stream Tracer on the velocity vector, seeded on a vertical line upstream of the body.
bounds = data.GetBounds()
tracer = StreamTracer(Input=fields, SeedType="Line")
tracer.Vectors = ["POINTS", "velocity"]
x_seed = bounds[0] + 0.05 * (bounds[1] - bounds[0])
tracer.SeedType.Point1 = [x_seed, bounds[2] + 0.1 * (bounds[3] - bounds[2]), 0.0]
tracer.SeedType.Point2 = [x_seed, bounds[3] - 0.1 * (bounds[3] - bounds[2]), 0.0]
tracer.SeedType.Resolution = 20
tracer.MaximumStreamlineLength = bounds[1] - bounds[0]
lines = output_at(tracer, times[-1])
check(lines.GetNumberOfLines() >= 10 and lines.GetNumberOfPoints() > 200,
      "Stream Tracer on velocity: %d lines, %d points"
      % (lines.GetNumberOfLines(), lines.GetNumberOfPoints()))
if lines.GetNumberOfPoints() > 0:
    b = lines.GetBounds()
    check(b[1] - b[0] > 0.5 * (bounds[1] - bounds[0]),
          "the streamlines cross the box (x from %.2f to %.2f)" % (b[0], b[1]))

# The run's own view script, off-screen.
view = os.path.join(run, "view.py")
check(os.path.exists(view), "the run wrote view.py")
if os.path.exists(view):
    # Debian's ParaView renders through X only: paraview_test.sh starts Xvfb when there is no
    # display; run alone, this falls back on xvfb-run (24-bit: its default 8-bit screen has no
    # GLX visual).
    cmd = ["pvpython", "--force-offscreen-rendering", view, "--screenshot", shot,
           "--size", "960", "540"]
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True)
    for attempt in range(2, 5):
        if r.returncode == 0 or "bad X server connection" not in r.stderr:
            break
        # the virtual X server refused a connection (seen under load, one call in a few, and
        # twice in a row once beside two long runs): an environment fault, not the script's;
        # said, and tried again after a pause, up to four times in all
        print("note  the X server refused pvpython's connection; try %d of 4" % attempt)
        time.sleep(2.0 * (attempt - 1))
        r = subprocess.run(cmd, capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(shot),
          "view.py --screenshot %s (rc %d)" % (shot, r.returncode))
    if r.returncode != 0:  # ParaView's own messages, without its stack trace
        frame = re.compile(r"^\s*\d+\s+0x")
        print("\n".join(l for l in r.stderr.splitlines() if not frame.match(l))[-2000:])
    if os.path.exists(shot):
        from paraview.vtk.vtkIOImage import vtkPNGReader
        png = vtkPNGReader()
        png.SetFileName(shot)
        png.Update()
        img = png.GetOutput()
        dims = img.GetDimensions()
        scalars = img.GetPointData().GetScalars()
        comps = scalars.GetNumberOfComponents()
        blue = red = grey = 0
        for k in range(0, dims[0] * dims[1], 7):
            c = [scalars.GetComponent(k, i) for i in range(3)]
            blue += c[2] > c[0] + 60
            red += c[0] > c[2] + 60
            grey += abs(c[0] - 89) < 12 and abs(c[1] - 89) < 12 and abs(c[2] - 89) < 12
        check(dims[0] == 960 and dims[1] == 540, "screenshot %dx%d" % (dims[0], dims[1]))
        check(blue > 20 and red > 20 and grey > 20,
              "the screenshot shows both signs of vorticity and the grey body "
              "(%d blue, %d red, %d grey samples)" % (blue, red, grey))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("ParaView check passed: " + run)
