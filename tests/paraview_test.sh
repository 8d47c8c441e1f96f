#!/usr/bin/env bash
# ParaView opens wap's runs (issue: ParaView out of the box): a short WAP run (inertial,
# Cartesian), a short heave-frame WAP run and a short generic run (the Re = 100 cylinder on
# the Cartesian grid, the prescribed foil on the O-grid) are opened in pvpython, every time
# step and array checked, a Stream Tracer run on `velocity`, and each run's view.py saves a
# screenshot. Needs pvpython (Debian: python3-paraview, which conflicts with libvtk9-dev's
# python3-vtk9: .ci/run installs it after the build) and, with no display, Xvfb (Debian's
# ParaView renders through X only). Without pvpython: skipped, said loudly (exit 77, which
# ctest reports as skipped).
# Usage: WAP=build/wap [WAP_ARTEFACTS=dir] paraview_test.sh SOURCE_DIR
set -euo pipefail
src=${1:?source dir}
wap=${WAP:-$src/build/wap}
if ! command -v pvpython > /dev/null; then
  echo "SKIPPED: pvpython not found: the ParaView test needs Debian's python3-paraview" \
       "(.ci/run installs it after the build; it conflicts with libvtk9-dev)"
  exit 77
fi
work=$(mktemp -d)
xvfb_pid=
trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2> /dev/null; rm -rf "$work"' EXIT
cd "$work"
# Debian's ParaView renders through X only. With no display, one virtual X server (24-bit: the
# default 8-bit screen has no GLX visual) for the whole test, up before pvpython starts
# (xvfb-run per call raced: "bad X server connection" one time in three).
if [ -z "${DISPLAY:-}" ] && command -v Xvfb > /dev/null; then
  for n in $(seq 90 140); do [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] || break; done
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 100); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
  [ -e "/tmp/.X11-unix/X$n" ] || { echo "Xvfb did not start:"; cat "$work/xvfb.log"; exit 1; }
  export DISPLAY=":$n"
fi
cat > wap.toml <<'TOML'
name = "SS2_paraview"
[sea_state]
hs_wind = 1.5
[pitch]
f_ratio = 5.0
[simulation]
preset = "coarse"
dx = 0.05
ramp_time = 0.5
t_end = 2.0
fields_every = 0.5
TOML
sed -e 's/^t_end = .*/t_end = 2.0/' -e "s/^frame = .*//" wap.toml > heave.toml
printf 'frame = "heave"\n' >> heave.toml
sed -i 's/SS2_paraview/SS2_paraview_heave/' heave.toml
sed -e 's/^t_end = 150.0/t_end = 3.0/' -e 's/^average_from = 100.0/average_from = 0.0/' \
  "$src/cases/validation/cylinder_re100.toml" > cylinder.toml
sed -e 's/^around = 256/around = 96/' -e 's/^wall_spacing = 1e-3/wall_spacing = 5e-3/' \
  -e 's/^t_end = 15.0/t_end = 1.0/' -e 's/^average_from = 5.0/average_from = 0.0/' \
  "$src/cases/validation/heave_pitch_foil.toml" > foil.toml
for c in wap heave cylinder foil; do
  "$wap" run "$c.toml" --out "run_$c" > "run_$c.log" 2>&1 || { cat "run_$c.log"; exit 1; }
done
status=0
for c in wap:cartesian heave:cartesian cylinder:cartesian foil:ogrid; do
  name=${c%%:*}
  echo "== $name"
  pvpython --force-offscreen-rendering "$src/tests/paraview_check.py" "run_$name" "${c##*:}" \
    "$work/paraview_$name.png" || status=1
  [ -n "${WAP_ARTEFACTS:-}" ] && cp "$work/paraview_$name.png" "$WAP_ARTEFACTS/" 2> /dev/null || true
done
exit $status
