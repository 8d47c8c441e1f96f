#!/usr/bin/env bash
# The validation scripts on synthetic runs whose answers are known: the replay table keeps
# every digit of irregular output times (the twelfth session's table rounded them to 1e-6,
# and the reference felt that as an acceleration noise), and the pitch-amplitude readings
# give the amplitude of a sinusoid by each definition, and the reference's forces are joined
# across a restart.
set -u
src=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }

# A run of 20 units at irregular steps (dt 1e-3 * (1 + 0.3 sin)), h = 0.5 sin(0.8 t),
# theta = 0.3 sin(2 pi t / 2.5): 8 pitch oscillations in its averaging period [5, 25].
python3 - "$tmp/run" <<'PY'
import json, math, os, sys
d = sys.argv[1]; os.makedirs(d)
t, rows = 0.0, []
while t < 25.0:
    t += 1e-3 * (1 + 0.3 * math.sin(37.0 * t))
    th = 0.3 * math.sin(2 * math.pi * t / 2.5)
    rows.append((t, 0.5 * math.sin(0.8 * t), -0.32 * math.sin(0.8 * t), th,
                 0.3 * 2 * math.pi / 2.5 * math.cos(2 * math.pi * t / 2.5)))
with open(d + '/timeseries.csv', 'w') as f:
    f.write('t,h,hdot,hddot,theta,thetadot,CT,CL,CM,cfl,iterations\n')
    for t, h, hdd, th, thd in rows:
        f.write('%.12g,%.12g,0,%.12g,%.12g,%.12g,0,0,0,0,1\n' % (t, h, hdd, th, thd))
json.dump({'period': 20.0, 'transient': 5.0, 'n_cycles': 1, 'CT_mean': 0.1, 'theta0': 0.3,
           'lev_theta0_opt': 0.31}, open(d + '/metrics.json', 'w'))
PY

python3 "$src/scripts/replay_kinematics.py" "$tmp/run" "$tmp/kin.csv" "$tmp/motion.txt" > "$tmp/k.log"
check "replay_kinematics exit 0" $?
python3 - "$tmp" <<'PY'
import csv, sys
d = sys.argv[1]
run = [r for r in csv.DictReader(open(d + '/run/timeseries.csv'))]
kin = [r for r in csv.DictReader(open(d + '/kin.csv'))]
first = kin[0]
ok = float(first['t']) == 0 and float(first['h']) == 0 and float(first['theta']) == 0
times = {r['t']: r for r in run}
# every other row is a row of the run, to all its digits, >= 0.002 apart (less than one
# step more)
ok = ok and all(r['t'] in times and r['h'] == times[r['t']]['h'] for r in kin[1:])
gaps = [float(b['t']) - float(a['t']) for a, b in zip(kin[1:], kin[2:])]
ok = ok and min(gaps) >= 0.002 - 1e-12 and max(gaps) < 0.002 + 1.3e-3 + 1e-9
mot = [l.split() for l in open(d + '/motion.txt') if l[0].isdigit()]
ok = ok and len(mot) > 2000 and all(len(m) == 4 and m[1] == '0' for m in mot)
sys.exit(0 if ok else 1)
PY
check "replay table: the rest state, then the run's own rows to every digit, 0.002 apart" $?

# openfoam_reference_csv.py on a restarted run: forces/0 to t = 1.2, forces/1 (the restart at
# t = 1) from 1 on, with different values; the join takes forces/1 from t = 1, and the
# coefficients are CT = -Fx/q, CL = Fy/q, CM = [Mz - (0.1 Fy - h Fx)]/q, q = 0.05.
python3 - "$tmp/of" <<'PY'
import os, sys
d = sys.argv[1]
for start, end, fx in (('0', 1.2, -0.01), ('1', 2.0, -0.02)):
    os.makedirs(d + '/postProcessing/forces/' + start)
    with open(d + '/postProcessing/forces/%s/force.dat' % start, 'w') as f, \
         open(d + '/postProcessing/forces/%s/moment.dat' % start, 'w') as m:
        f.write('# Time (total) (pressure) (viscous)\n')
        m.write('# Time (total) (pressure) (viscous)\n')
        t = float(start)
        while t <= end + 1e-9:
            f.write('%g (%g 0.03 0) (%g 0.03 0) (0 0 0)\n' % (t, fx, fx))
            m.write('%g (0 0 0.004) (0 0 0.004) (0 0 0)\n' % t)
            t += 0.005
with open(d + '/motion.txt', 'w') as f:
    f.write('t x y angle\n0 0 0.5 0\n3 0 0.5 0\n')
PY
python3 "$src/scripts/openfoam_reference_csv.py" "$tmp/of" "$tmp/of.csv" --motion "$tmp/of/motion.txt" > /dev/null
check "openfoam_reference_csv exit 0 on a restarted run" $?
python3 - "$tmp/of.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
at = lambda t: next(r for r in rows if abs(float(r['t']) - t) < 1e-9)
near = lambda a, b: abs(float(a) - b) < 1e-9
# before the restart Fx = -0.01: CT 0.2, CM (0.004 - (0.003 - 0.5 * -0.01)) / 0.05 = -0.08
ok = near(at(0.5)['CT'], 0.2) and near(at(0.5)['CL'], 0.6) and near(at(0.5)['CM'], -0.08)
# from the restart on Fx = -0.02 (not the first run's rows to 1.2): CT 0.4, CM -0.18
ok = ok and near(at(1.1)['CT'], 0.4) and near(at(1.1)['CM'], -0.18) and near(at(2.0)['CT'], 0.4)
sys.exit(0 if ok else (print(at(0.5), at(1.1)) or 1))
PY
check "openfoam_reference_csv joins a restart's forces from its start time" $?

# the same forces with a mesh-motion table (constant/motion.dat, OpenFOAM's tabulated rows) that
# ends at t = 1.8: the samples after 1.75 are left out with a warning naming the table; without
# a table (above) the history runs to 2.0
cp -r "$tmp/of" "$tmp/oft" && mkdir -p "$tmp/oft/constant" &&
  printf '2\n(\n(0.000000 ((0 0 0) (0 0 0)))\n(1.800000 ((0 0.5 0) (0 0 0)))\n)\n' > "$tmp/oft/constant/motion.dat"
python3 "$src/scripts/openfoam_reference_csv.py" "$tmp/oft" "$tmp/oft.csv" --motion "$tmp/of/motion.txt" 2> "$tmp/oft.err" > /dev/null &&
  grep -q "warning: .*constant/motion.dat ends at t = 1.8" "$tmp/oft.err" &&
  [ "$(tail -1 "$tmp/oft.csv" | cut -d, -f1)" = "1.7500" ] &&
  [ "$(tail -1 "$tmp/of.csv" | cut -d, -f1)" = "2.0000" ]
check "openfoam_reference_csv leaves out the forces within 0.05 of the motion table's end" $?

# --pair-average on forces that alternate from step to step about a linear trend (Fy = 0.03 +
# 0.01 t +- 0.005, steps 0.004 apart: an odd-even mode): the pair means are the trend exactly,
# so CL = Fy/q = 0.6 + 0.2 t at every output time; without it the resampled CL keeps the mode.
python3 - "$tmp/oe" <<'PY'
import os, sys
d = sys.argv[1] + '/postProcessing/forces/0'
os.makedirs(d)
with open(d + '/force.dat', 'w') as f, open(d + '/moment.dat', 'w') as m:
    for k in range(501):
        t = 0.004 * k
        fy = 0.03 + 0.01 * t + (0.005 if k % 2 else -0.005)
        f.write('%.6f (0 %.12g 0) (0 %.12g 0) (0 0 0)\n' % (t, fy, fy))
        m.write('%.6f (0 0 0) (0 0 0) (0 0 0)\n' % t)
with open(sys.argv[1] + '/motion.txt', 'w') as f:
    f.write('t x y angle\n0 0 0 0\n3 0 0 0\n')
PY
python3 "$src/scripts/openfoam_reference_csv.py" "$tmp/oe" "$tmp/oe_pair.csv" --motion "$tmp/oe/motion.txt" --pair-average 2> "$tmp/oe_pair.err" > /dev/null &&
  python3 "$src/scripts/openfoam_reference_csv.py" "$tmp/oe" "$tmp/oe_raw.csv" --motion "$tmp/oe/motion.txt" 2> "$tmp/oe_raw.err" > /dev/null
check "openfoam_reference_csv --pair-average exit 0" $?
# the zigzag check: the raw resampling of the alternating forces warns, the pair-averaged one
# does not, and neither does the smooth restart history above
python3 "$src/scripts/openfoam_reference_csv.py" "$tmp/of" "$tmp/of2.csv" --motion "$tmp/of/motion.txt" 2> "$tmp/of2.err" > /dev/null
grep -q "warning: .* odd-even mode" "$tmp/oe_raw.err" && ! grep -q warning "$tmp/oe_pair.err" &&
  grep -q "zigzag of C_L" "$tmp/of2.err" && ! grep -q warning "$tmp/of2.err"
check "openfoam_reference_csv warns of an odd-even mode only where the forces zigzag" $?
python3 - "$tmp/oe_pair.csv" "$tmp/oe_raw.csv" <<'PY'
import csv, sys
rows = lambda p: [r for r in csv.DictReader(l for l in open(p) if not l.startswith('#'))]
err = lambda p: max(abs(float(r['CL']) - (0.6 + 0.2 * float(r['t']))) for r in rows(p)
                    if 0.01 <= float(r['t']) <= 1.99)
pair, raw = err(sys.argv[1]), err(sys.argv[2])
sys.exit(0 if pair < 1e-6 and raw > 0.05 else (print(pair, raw) or 1))
PY
check "openfoam_reference_csv --pair-average removes an odd-even mode exactly" $?

# stitch_reference.py: [0.2, 1) from A (CT 1, CL t, CM 2), [1, 2.5] from B (CT 5, CL -t, CM 3),
# onto 0.1; a gap between pieces and a file that does not cover its piece are refused
python3 - "$tmp" <<'PY'
import sys
d = sys.argv[1]
with open(d + '/st_a.csv', 'w') as f:
    f.write('# A\nt,CT,CL,CM\n' + ''.join('%g,1,%g,2\n' % (0.1 * k, 0.1 * k) for k in range(21)))
with open(d + '/st_b.csv', 'w') as f:
    f.write('t,CL,CT,CM,extra\n' + ''.join('%g,%g,5,3,0\n' % (0.5 + 0.25 * k, -(0.5 + 0.25 * k)) for k in range(11)))
PY
python3 "$src/scripts/stitch_reference.py" "$tmp/st.csv" --dt 0.1 --piece "0.2:1=$tmp/st_a.csv" --piece "1:2.5=$tmp/st_b.csv" &&
  python3 - "$tmp/st.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
at = lambda t: next(r for r in rows if abs(float(r['t']) - t) < 1e-9)
near = lambda a, b: abs(float(a) - b) < 1e-9
ok = len(rows) == 24 and near(rows[0]['t'], 0.2) and near(rows[-1]['t'], 2.5)
ok = ok and near(at(0.9)['CT'], 1) and near(at(0.9)['CL'], 0.9) and near(at(0.9)['CM'], 2)
ok = ok and near(at(1.0)['CT'], 5) and near(at(1.0)['CL'], -1.0) and near(at(2.5)['CM'], 3)
sys.exit(0 if ok else (print(len(rows), rows[0], rows[-1]) or 1))
PY
check "stitch_reference takes each piece from its own file, on one time grid" $?
! python3 "$src/scripts/stitch_reference.py" "$tmp/st2.csv" --piece "0.2:1=$tmp/st_a.csv" --piece "1.1:2=$tmp/st_b.csv" 2> "$tmp/st2.err" &&
  grep -q "without gaps" "$tmp/st2.err" &&
  ! python3 "$src/scripts/stitch_reference.py" "$tmp/st3.csv" --piece "0:1=$tmp/st_b.csv" 2> "$tmp/st3.err" &&
  grep -q "st_b.csv covers \[0.5, 3\], not its piece \[0, 1\]" "$tmp/st3.err"
check "stitch_reference refuses a gap between pieces and a file short of its piece" $?

# the shipped finest-per-window reference of the replay is what stitch_reference makes of its
# pieces file (the data rows, to every digit)
ref="$src/cases/validation/reference"
python3 "$src/scripts/stitch_reference.py" "$tmp/finest.csv" --dt 0.01 \
  --pieces-file "$ref/replay_ss2_r1_f5_openfoam_finest.pieces" &&
  cmp -s <(grep -v '^#' "$tmp/finest.csv") <(grep -v '^#' "$ref/replay_ss2_r1_f5_openfoam_finest.csv")
check "the replay's finest reference is remade from its pieces file" $?

python3 "$src/scripts/pitch_amplitude_readings.py" "$tmp/run" > "$tmp/r.csv"
check "pitch_amplitude_readings exit 0" $?
python3 - "$tmp/r.csv" <<'PY'
import csv, sys
r = next(csv.DictReader(open(sys.argv[1])))
near = lambda k, v, tol: abs(float(r[k]) - v) <= tol
ok = near('theta0_paper', 0.3, 1e-4) and near('theta0_oscillation', 0.3, 1e-4) \
    and near('theta0_rms', 0.3, 3e-3) and int(r["oscillations"]) in (6, 7, 8)
sys.exit(0 if ok else (print(r) or 1))
PY
check "pitch amplitude of 0.3 sin: 0.3 by the paper's, the oscillations' and the rms reading" $?

python3 "$src/scripts/pitch_amplitude_readings.py" "$tmp/nothing" > /dev/null 2>&1
[ $? -ne 0 ]; check "pitch_amplitude_readings: a missing run is an error" $?


# grid_convergence.py: three runs at the O-grid's 256, 384 and 512 round node counts (unequal
# refinement ratios) whose C_T follows 0.1 + 0.5 h^1.7 exactly (h = N^-1/2) and whose theta0
# alternates (oscillatory): the observed order 1.7 and the limit 0.1 must come back, theta0
# must be called oscillatory, and the last C_T change judged against the 3 % tolerance.
python3 - "$tmp/gc" <<'PY'
import json, os, sys
for i, (n, th) in enumerate([(64768, 0.30), (125568, 0.33), (207872, 0.32)]):
    d = '%s/g%d' % (sys.argv[1], i); os.makedirs(d)
    json.dump({'status': 'finished', 'cells': n, 'CT_mean': 0.1 + 0.5 * n ** -0.85,
               'theta0': th}, open(d + '/metrics.json', 'w'))
PY
python3 "$src/scripts/grid_convergence.py" --json "$tmp/gc/g2" "$tmp/gc/g0" "$tmp/gc/g1" > "$tmp/gc.json"
check "grid_convergence exit 0" $?
python3 - "$tmp/gc.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ct, th = r['quantities']['CT_mean'], r['quantities']['theta0']
c = ct['celik']
first = 0.1 + 0.5 * 125568 ** -0.85
ok = [g['cells'] for g in r['grids']] == [64768, 125568, 207872] \
    and abs(c['p'] - 1.7) < 1e-6 and abs(c['extrapolated'] - 0.1) < 1e-9 \
    and abs(ct['changes'][1] - ((0.1 + 0.5 * 207872 ** -0.85) / first - 1)) < 1e-12 \
    and ct['last_change_within'] == (abs(ct['changes'][1]) < 0.03) \
    and th['celik']['kind'] == 'oscillatory' and 'p' not in th['celik'] \
    and th['last_change_within'] is False
sys.exit(0 if ok else (print(r) or 1))
PY
check "grid_convergence: order 1.7 and the limit of an exact sequence; an oscillating one named" $?
python3 "$src/scripts/grid_convergence.py" "$tmp/gc/g0" "$tmp/gc/g0" > /dev/null 2>&1
[ $? -ne 0 ]; check "grid_convergence: two runs of the same resolution are an error" $?
python3 "$src/scripts/grid_convergence.py" --tol CT_mean=3 "$tmp/gc/g0" "$tmp/gc/g1" > /dev/null 2>&1
[ $? -ne 0 ]; check "grid_convergence: a tolerance outside (0, 1) is an error" $?
# plot_histories.py: a reference CSV with C_M = sin t and a run with C_D = -0.5 (C_T = 0.5); the
# printed window statistics are checked (rms of sin over two whole periods, 2001 samples:
# 0.7069). The figure needs numpy and matplotlib, which the set-up does not install; bad input
# is an error without them.
python3 "$src/scripts/plot_histories.py" "$tmp/p.png" --series "a=$tmp/run" --window 3:2 \
  > /dev/null 2>&1
[ $? -ne 0 ]; check "plot_histories: a window with A >= B is an error" $?
if python3 -c "import numpy, matplotlib" 2> /dev/null; then
  python3 - "$tmp" <<'PY'
import math, os, sys
d = sys.argv[1]
with open(d + '/sine.csv', 'w') as f:
    f.write('# a comment\nt,CT,CL,CM\n')
    for i in range(2001):
        t = 4 * math.pi * i / 2000
        f.write('%.9f,0.1,0,%.9f\n' % (t, math.sin(t)))
os.makedirs(d + '/prun', exist_ok=True)
with open(d + '/prun/timeseries.csv', 'w') as f:
    f.write('t,CD,CL,CM\n')
    for i in range(101):
        f.write('%.4f,-0.5,0,0.25\n' % (0.1 * i))
PY
  python3 "$src/scripts/plot_histories.py" "$tmp/p.png" --series "ref=$tmp/sine.csv" \
    --series "run=$tmp/prun@2" --window 0:12.566370614 --quantity CM --quantity CT > "$tmp/p.txt"
  check "plot_histories exit 0" $?
  grep -q "ref: CM mean -\?0.0000 rms 0.70[67][0-9]*, CT mean 0.1000" "$tmp/p.txt" \
    && grep -q "run: CM mean 0.2500 rms 0.2500, CT mean 0.5000" "$tmp/p.txt" && [ -s "$tmp/p.png" ]
  check "plot_histories: window statistics of sin t and of a run's C_T = -C_D, and a figure" $?
else
  echo "skip plot_histories figure (no numpy/matplotlib)"
fi
# compare_nose_flow.py on a synthetic OpenFOAM case: lab-frame cells 0.01 apart, the foil's pose
# (pivot at x + 0.1, heave 0.3, pitch 0.2 rad) from a motion table, vorticity 5 in the body-frame
# box [0.1, 0.3] x [-0.2, -0.1] and -3 in [-0.05, 0.05] x [0.1, 0.2]: in a body-frame box round
# the first, Gamma+ = 5 x its cells' area (0.1 to the cells' rounding) and Gamma- = 0; a box
# round both sees both, and one beside them neither.
if python3 -c "import numpy" 2>/dev/null; then
  python3 - "$tmp/nose" <<'PY'
import math, os, sys
d = sys.argv[1]
os.makedirs(d + '/1')
with open(d + '/motion.txt', 'w') as f:
    f.write('# synthetic\nt x y angle\n0 0 0.3 0.2\n2 0 0.3 0.2\n')
c, s = math.cos(0.2), math.sin(0.2)
cells, vort = [], []
for j in range(200):
    for i in range(200):
        x, y = -0.5 + 0.01 * i, -0.7 + 0.01 * j
        bx, by = c * (x - 0.1) + s * (y - 0.3), -s * (x - 0.1) + c * (y - 0.3)
        w = 5.0 if 0.1 < bx < 0.3 and -0.2 < by < -0.1 else (
            -3.0 if -0.05 < bx < 0.05 and 0.1 < by < 0.2 else 0.0)
        cells.append((x, y))
        vort.append(w)
def write(name, values):
    with open('%s/1/%s' % (d, name), 'w') as f:
        f.write('FoamFile\n{\n    format ascii;\n}\ninternalField   nonuniform List<%s> \n%d\n(\n'
                % ('vector' if isinstance(values[0], tuple) else 'scalar', len(values)))
        for v in values:
            f.write('(%r %r %r)\n' % v if isinstance(v, tuple) else '%r\n' % v)
        f.write(')\n;\n')
write('C', [(x, y, 0.05) for x, y in cells])
write('vorticity', [(0.0, 0.0, w) for w in vort])
write('V0', [1e-5] * len(cells))
n5 = sum(1 for w in vort if w > 0)
open(d + '/expected', 'w').write('%r %r\n' % (5e-4 * n5, -3e-4 * sum(1 for w in vort if w < 0)))
PY
  n="$src/scripts/compare_nose_flow.py"
  python3 "$n" circulation 1 --of "syn=$tmp/nose" --motion "$tmp/nose/motion.txt" --box=0.08,0.32,-0.22,-0.08 > "$tmp/c1.txt" &&
    python3 "$n" circulation 1 --of "syn=$tmp/nose" --motion "$tmp/nose/motion.txt" --box=-0.1,0.35,-0.25,0.25 > "$tmp/c2.txt" &&
    python3 "$n" circulation 1 --of "syn=$tmp/nose" --motion "$tmp/nose/motion.txt" --box=0.35,0.6,-0.3,-0.05 > "$tmp/c3.txt"
  check "compare_nose_flow circulation exit 0" $?
  python3 - "$tmp" <<'PY'
import sys
d = sys.argv[1]
plus, minus = (float(v) for v in open(d + '/nose/expected').read().split())
def tokens(name):
    return [l for l in open(d + '/' + name) if l.startswith('t ')][0].split()
def read(name):
    line = tokens(name)
    return float(line[line.index('Gamma+') + 1]), float(line[line.index('Gamma-') + 1])
def core(name):
    line = tokens(name)
    return line[line.index('core+') + 1:line.index('core+') + 3]
g1, g2, g3 = read('c1.txt'), read('c2.txt'), read('c3.txt')
ok = abs(plus - 0.1) < 0.01 and abs(g1[0] - plus) < 1e-3 and g1[1] == 0.0
ok = ok and abs(g2[0] - plus) < 1e-3 and abs(g2[1] - minus) < 1e-3 and minus < -0.02
ok = ok and g3 == (0.0, 0.0)
# the positive block's centre, (0.2, -0.15) in the body frame, to the cells' rounding; a box
# with no positive vorticity has no core
k1, k2, k3 = core('c1.txt'), core('c2.txt'), core('c3.txt')
ok = ok and abs(float(k1[0]) - 0.2) < 0.006 and abs(float(k1[1]) + 0.15) < 0.006
ok = ok and k2 == k1 and k3 == ['-', '-']
print(plus, minus, g1, g2, g3, k1, k2, k3)
sys.exit(0 if ok else 1)
PY
  check "compare_nose_flow: circulation and core centre of body-frame blobs through the pose and the pivot shift" $?
  # wall-min on a synthetic foil patch: 400 wall faces on the 25:2 ellipse, posed as above;
  # wall vorticity -100 - 200 exp(-((x - 0.05)/0.01)^2) on the lower side (its minimum, -300, at
  # x = 0.05) and -20 - 30 exp(-((x - 0.3)/0.02)^2) on the upper (-50 at 0.3), body frame
  python3 - "$tmp/wall" <<'PY'
import math, os, sys
d = sys.argv[1]
os.makedirs(d + '/1')
os.makedirs(d + '/constant/polyMesh')
with open(d + '/motion.txt', 'w') as f:
    f.write('# synthetic\nt x y angle\n0 0 0.3 0.2\n2 0 0.3 0.2\n')
c, s = math.cos(0.2), math.sin(0.2)
n = 400
C, W = [], []
for k in range(n):
    phi = 2 * math.pi * (k + 0.5) / n
    bx, by = 0.4 + 0.5 * math.cos(phi), 0.04 * math.sin(phi)
    C.append((0.1 + c * bx - s * by, 0.3 + s * bx + c * by, 0.05))
    W.append(-100 - 200 * math.exp(-((bx - 0.05) / 0.01) ** 2) if by < 0 else
             -20 - 30 * math.exp(-((bx - 0.3) / 0.02) ** 2))
def vec(v):
    return '(%r %r %r)' % v
def write(name, internal, patch):
    with open('%s/1/%s' % (d, name), 'w') as f:
        f.write('FoamFile\n{\n    format ascii;\n}\n')
        f.write('internalField   nonuniform List<%s> \n%d\n(\n%s\n)\n;\n' % (
            'vector' if isinstance(internal[0], tuple) else 'scalar', len(internal),
            '\n'.join(vec(v) if isinstance(v, tuple) else repr(v) for v in internal)))
        f.write('boundaryField\n{\n    foil\n    {\n        type calculated;\n')
        if patch:
            f.write('        value nonuniform List<vector> \n%d\n(\n%s\n)\n;\n' % (
                len(patch), '\n'.join(vec(v) for v in patch)))
        f.write('    }\n}\n')
write('C', C, C)
write('vorticity', [(0.0, 0.0, w) for w in W], [(0.0, 0.0, w) for w in W])
write('p', [0.0] * n, None)
open(d + '/constant/polyMesh/boundary', 'w').write(
    'FoamFile\n{\n    format ascii;\n}\n1\n(\n    foil\n    {\n        type wall;\n'
    '        nFaces %d;\n        startFace 0;\n    }\n)\n' % n)
open(d + '/constant/polyMesh/owner', 'w').write(
    'FoamFile\n{\n    format ascii;\n}\n%d\n(\n%s\n)\n' % (n, '\n'.join(map(str, range(n)))))
PY
  python3 "$n" wall-min 1,1:0.1:0.2 --of "syn=$tmp/wall" --motion "$tmp/wall/motion.txt" > "$tmp/w1.txt" &&
    python3 "$n" wall-min 1 --side upper --xrange=0,0.5 --of "syn=$tmp/wall" --motion "$tmp/wall/motion.txt" --markdown > "$tmp/w2.txt"
  check "compare_nose_flow wall-min exit 0" $?
  python3 - "$tmp" <<'PY'
import sys
d = sys.argv[1]
lines = [l.split() for l in open(d + '/w1.txt')]
w = [float(l[l.index('vorticity') + 1]) for l in lines]
x = [float(l[-1]) for l in lines]
# the dip, to the 0.005 wall spacing; a window aft of it takes its nearest edge (-100 to print)
ok = len(lines) == 2 and -300.5 < w[0] < -295 and abs(x[0] - 0.05) < 0.003
ok = ok and abs(x[1] - 0.1) < 0.005 and -100.5 < w[1] <= -100
row = [l for l in open(d + '/w2.txt') if l.startswith('| syn')][0]
value, at = row.split('|')[2].split(' at ')
ok = ok and -50.5 < float(value) < -49 and abs(float(at) - 0.3) < 0.005
print(lines, row)
sys.exit(0 if ok else 1)
PY
  check "compare_nose_flow wall-min: the lower and upper side's wall-vorticity minima, and where, through the pose" $?
  python3 "$n" wall-min 1:0.95:0.99 --of "syn=$tmp/wall" --motion "$tmp/wall/motion.txt" > "$tmp/w3.txt" 2>&1
  [ $? -ne 0 ] && grep -q "no lower wall point between x = 0.95 and 0.99" "$tmp/w3.txt"
  check "compare_nose_flow wall-min: a window with no wall in it is an error that names it" $?
else
  echo "skip compare_nose_flow (no numpy)"
fi

# member_divergence.py: a base run and a member whose theta parts as 1e-6 exp(t/3) (so
# |delta theta| passes 1e-3 rad at t = 3 ln 1000 = 20.72) and whose C_T is 1.0 higher on
# [40, 44] only. With 4-unit bins that bin carries the whole difference of the period means,
# 4/37.5, and the shares add up to the difference of the metrics' CT_mean.
if python3 -c "import numpy, matplotlib" 2> /dev/null; then
  python3 - "$tmp/md" <<'PY'
import json, math, os, sys
for name, member in (('base', False), ('member', True)):
    d = '%s/%s' % (sys.argv[1], name); os.makedirs(d)
    t, rows = 0.0, []
    while t < 75.0:
        t = min(75.0, t + 2e-3 * (1 + 0.3 * math.sin(37.0 * t)))
        th = 0.3 * math.sin(t) + (1e-6 * math.exp(t / 3) if member else 0.0)
        ct = 0.5 + 0.2 * math.sin(3 * t) + (1.0 if member and 40 <= t <= 44 else 0.0)
        rows.append('%.12g,0,0,0,%.12g,0,%.12g,0,%.12g,0,1' % (t, th, ct, 0.1 * math.cos(t)))
    with open(d + '/timeseries.csv', 'w') as f:
        f.write('t,h,hdot,hddot,theta,thetadot,CT,CL,CM,cfl,iterations\n' + '\n'.join(rows) + '\n')
    ct = 0.5 + 0.2 * (math.cos(112.5) - math.cos(225.0)) / (3 * 37.5) + (4 / 37.5 if member else 0)
    json.dump({'status': 'finished', 'period': 37.5, 'transient': 37.5, 'n_cycles': 1,
               'CT_mean': ct, 'theta0': 0.3}, open(d + '/metrics.json', 'w'))
PY
  python3 "$src/scripts/member_divergence.py" --bin 4 --json --figure "$tmp/md.png" \
    "$tmp/md/base" "$tmp/md/member" > "$tmp/md.json"
  check "member_divergence exit 0" $?
  python3 - "$tmp/md.json" "$tmp/md.png" <<'PY'
import json, math, os, sys
r = json.load(open(sys.argv[1]))['members'][0]
ls = r['largest_share']
ok = abs(r['split_time'] - 3 * math.log(1000)) < 0.01 \
    and abs(r['CT_difference'] - 4 / 37.5) < 1e-12 \
    and (ls['t0'], ls['t1']) == (40, 44) and abs(ls['share'] - 4 / 37.5) < 2e-4 \
    and abs(ls['fraction'] - 1) < 2e-3 and abs(r['sum_of_shares'] - 4 / 37.5) < 2e-4 \
    and all(abs(b['share']) < 1e-9 for b in r['bins'] if b['t1'] <= 36) \
    and os.path.getsize(sys.argv[2]) > 10000
sys.exit(0 if ok else (print(r['split_time'], ls, r['sum_of_shares']) or 1))
PY
  check "member_divergence: where the runs part, and the one bin that carries the difference" $?
  python3 "$src/scripts/member_divergence.py" "$tmp/md/base" "$tmp/nothing" > /dev/null 2>&1
  [ $? -ne 0 ]; check "member_divergence: a missing member is an error" $?
  python3 "$src/scripts/member_divergence.py" --bin 0 "$tmp/md/base" "$tmp/md/member" > /dev/null 2>&1
  [ $? -ne 0 ]; check "member_divergence: a bin width of 0 is an error" $?
else
  echo "skip member_divergence (no numpy/matplotlib)"
fi

# run_files.py, the reading of a run directory that the three scripts above share: a run that
# did not finish, a key that is not a number and times that do not increase are each refused by
# every script that reads runs, with the file and the key named.
python3 - "$tmp/rf" "$tmp/run" <<'PY'
import json, os, shutil, sys
root, good = sys.argv[1], sys.argv[2]
m = json.load(open(good + '/metrics.json'))
def make(name, metrics, series=None):
    d = os.path.join(root, name); os.makedirs(d)
    json.dump(metrics, open(d + '/metrics.json', 'w'))
    if series is None:
        shutil.copy(good + '/timeseries.csv', d)
    else:
        open(d + '/timeseries.csv', 'w').write(series)
make('running', dict(m, status='running'))
make('badperiod', dict(m, period='37.5'))
make('boolcells', dict(m, cells=True))
lines = open(good + '/timeseries.csv').read().splitlines()
make('backwards', m, '\n'.join(lines[:50] + [lines[20]] + lines[50:]) + '\n')
PY
rf_refused() {  # script, run, text the error must hold
  python3 "$src/scripts/$1" "$2" "$2" > /dev/null 2> "$tmp/rf.err"
  [ $? -ne 0 ] && grep -q -- "$3" "$tmp/rf.err" && ! grep -q Traceback "$tmp/rf.err"
}
rf_refused pitch_amplitude_readings.py "$tmp/rf/running" 'status "running"' &&
  rf_refused grid_convergence.py "$tmp/rf/running" 'metrics.json: status "running"' &&
  rf_refused pitch_amplitude_readings.py "$tmp/rf/badperiod" 'key "period" must be a number' &&
  rf_refused grid_convergence.py "$tmp/rf/boolcells" 'key "cells" must be a number' &&
  rf_refused pitch_amplitude_readings.py "$tmp/rf/backwards" 'timeseries.csv: line 51: t = .* does not increase'
check "run_files: unfinished runs, non-numbers and times that do not increase are refused, named" $?
if python3 -c 'import numpy, matplotlib' 2> /dev/null; then
  rf_refused member_divergence.py "$tmp/rf/running" 'metrics.json: status "running"' &&
    rf_refused member_divergence.py "$tmp/rf/badperiod" 'key "period" must be a number'
  check "run_files: member_divergence refuses the same runs" $?
fi

# openfoam_vortex_start.py on a three-cell case: at the centre the free stream alone; at r0 to
# the right of a vortex of circulation 2 pi (r0 = 1) the speed is (1 - e^-1) upwards, added to
# U_inf; far away G/(2 pi r) = 0.01 at r = 100 above it, against the stream. A second run is
# refused (the field is no longer uniform), and so is a binary C.
mkdir -p "$tmp/ofv/0"
cat > "$tmp/ofv/0/C" << 'EOF'
internalField   nonuniform List<vector>
3
(
(0.5 0.25 0.05)
(1.5 0.25 0.05)
(0.5 100.25 0.05)
)
;
EOF
printf 'dimensions [0 1 -1 0 0 0 0];\ninternalField   uniform (2 0 0);\nboundaryField\n{\n}\n' > "$tmp/ofv/0/U"
python3 "$src/scripts/openfoam_vortex_start.py" "$tmp/ofv" --x 0.5 --y 0.25 --circulation 6.283185307179586 --radius 1 --u-inf 2 > /dev/null
check "openfoam_vortex_start exit 0" $?
python3 - "$tmp/ofv/0/U" << 'PY'
import math, re, sys
text = open(sys.argv[1]).read()
rows = [tuple(map(float, r.split())) for r in re.findall(r'\(([-0-9.e ]+)\)', text.split('List<vector>')[1])]
want = [(2, 0), (2, 1 - math.exp(-1)), (2 - 0.01, 0)]
ok = len(rows) == 3 and all(abs(r[0] - w[0]) < 1e-9 and abs(r[1] - w[1]) < 1e-9 for r, w in zip(rows, want))
ok = ok and 'boundaryField' in text and text.count('internalField') == 1
sys.exit(0 if ok else 1)
PY
check "openfoam_vortex_start writes the free stream plus the Lamb-Oseen velocity at each centre" $?
python3 "$src/scripts/openfoam_vortex_start.py" "$tmp/ofv" --x 0 --y 0 --circulation 1 --radius 1 > /dev/null 2> "$tmp/ofv.err"
[ $? -ne 0 ] && grep -q "not uniform" "$tmp/ofv.err" && ! grep -q Traceback "$tmp/ofv.err"
check "openfoam_vortex_start refuses a field it has already written" $?

mkdir -p "$tmp/ofb/0"
printf 'internalField   nonuniform List<vector> 1(\xff\xfe\x00\x01);\n' > "$tmp/ofb/0/C"
printf 'internalField   uniform (1 0 0);\n' > "$tmp/ofb/0/U"
python3 "$src/scripts/openfoam_vortex_start.py" "$tmp/ofb" --x 0 --y 0 --circulation 1 --radius 1 > /dev/null 2> "$tmp/ofb.err"
[ $? -ne 0 ] && grep -q "0/C: not ascii" "$tmp/ofb.err" && ! grep -q Traceback "$tmp/ofb.err"
check "openfoam_vortex_start refuses a binary C, naming it" $?

# foam_ascii's mesh lists: a bare labelList (owner) and a patch's face range (boundary), as
# blockMesh writes them; a list shorter than its size and a missing patch are errors naming the file.
mkdir -p "$tmp/ofm"
printf 'FoamFile\n{\n    class       labelList;\n    note        "nCells:3";\n}\n\n6\n(\n0\n0\n1\n2\n2\n1\n)\n' > "$tmp/ofm/owner"
printf 'FoamFile\n{\n    class       polyBoundaryMesh;\n}\n2\n(\n    farfield\n    {\n        type            patch;\n        nFaces          2;\n        startFace       2;\n    }\n    foil\n    {\n        type            wall;\n        inGroups        List<word> 1(wall);\n        nFaces          2;\n        startFace       4;\n    }\n)\n' > "$tmp/ofm/boundary"
printf 'FoamFile\n{\n}\n4\n(\n0\n1\n)\n' > "$tmp/ofm/short"
PYTHONPATH="$src/scripts" python3 - "$tmp/ofm" <<'PY'
import sys
import foam_ascii
d = sys.argv[1]
own = foam_ascii.label_list(d + '/owner')
sf, nf = foam_ascii.patch_faces(d + '/boundary', 'foil')
ok = own == [0, 0, 1, 2, 2, 1] and (sf, nf) == (4, 2) and own[sf:sf + nf] == [2, 1]
ok = ok and foam_ascii.patch_faces(d + '/boundary', 'farfield') == (2, 2)
for call in (lambda: foam_ascii.label_list(d + '/short'),
             lambda: foam_ascii.patch_faces(d + '/boundary', 'inlet')):
    try:
        call()
        ok = False
    except foam_ascii.FoamFormatError as e:
        ok = ok and d in str(e)
sys.exit(0 if ok else 1)
PY
check "foam_ascii reads an owner list and a patch's faces, and names the file of a bad one" $?

# openfoam_start_from_wap.py on a three-cell case, with a stand-in for `wap sample` that answers
# u = x, v = y of the points it is given (wap's body frame) and in_flow = 0 where y > 50: the
# cells' U must be their rest-mesh centres moved by the run's pivot (x - 0.1), the boundary
# entries untouched; a run at another time, a centre outside wap's flow and a motion table that
# does not start at rest are refused.
mkdir -p "$tmp/ofw/0" "$tmp/ofw/13.9" "$tmp/wrun/checkpoint"
printf 'name = "r"\n[body]\npivot = 0.1\n' > "$tmp/wrun/case.toml"
printf 'internalField   nonuniform List<vector>\n3\n(\n(0.5 0.25 0.05)\n(1.5 -0.75 0.05)\n(-2 3 0.05)\n)\n;\n' > "$tmp/ofw/0/C"
printf 'dimensions [0 1 -1 0 0 0 0];\ninternalField   uniform (1 0 0);\nboundaryField\n{\n    foil { type movingWallVelocity; value uniform (0 0 0); }\n}\n' > "$tmp/ofw/13.9/U"
cat > "$tmp/fake_wap" << 'SH'
#!/usr/bin/env bash
# a stand-in for: wap sample RUN --points P --out S (the run's time from $FAKE_T)
python3 - "$4" "$6" "${FAKE_T:-13.9000001}" << 'PY'
import sys
pts = [l.strip().split(',') for l in open(sys.argv[1]) if not l.startswith(('#', 'x'))]
with open(sys.argv[2], 'w') as f:
    f.write('# wap sample of r at t = %s; pivot at (0, 0), angle 0 rad\nx,y,u,v,omega,in_flow\n' % sys.argv[3])
    for x, y in pts:
        f.write('%s,%s,%s,%s,0,%d\n' % (x, y, x, y, 0 if float(y) > 50 else 1))
PY
SH
chmod +x "$tmp/fake_wap"
python3 "$src/scripts/openfoam_start_from_wap.py" "$tmp/ofw" 13.9 "$tmp/wrun" --wap "$tmp/fake_wap" > /dev/null
check "openfoam_start_from_wap exit 0" $?
python3 - "$tmp/ofw/13.9/U" << 'PY'
import re, sys
text = open(sys.argv[1]).read()
inner = text.split('List<vector>')[1].split('boundaryField')[0]
rows = [tuple(map(float, r.split())) for r in re.findall(r'\(([-0-9.e ]+)\)', inner)]
want = [(0.4, 0.25), (1.4, -0.75), (-2.1, 3)]
ok = len(rows) == 3 and all(abs(r[0] - w[0]) < 1e-12 and abs(r[1] - w[1]) < 1e-12 for r, w in zip(rows, want))
ok = ok and 'movingWallVelocity' in text and text.count('internalField') == 1
sys.exit(0 if ok else 1)
PY
check "openfoam_start_from_wap writes wap's velocity at each centre, moved by the pivot" $?
python3 "$src/scripts/openfoam_start_from_wap.py" "$tmp/ofw" 13.9 "$tmp/wrun" --wap "$tmp/fake_wap" > /dev/null
check "openfoam_start_from_wap replaces its own field when run again" $?
FAKE_T=13.95 python3 "$src/scripts/openfoam_start_from_wap.py" "$tmp/ofw" 13.9 "$tmp/wrun" --wap "$tmp/fake_wap" > /dev/null 2> "$tmp/ofw.err"
[ $? -ne 0 ] && grep -q "is at t = 13.95, not 13.9" "$tmp/ofw.err" && ! grep -q Traceback "$tmp/ofw.err"
check "openfoam_start_from_wap refuses a run at another time" $?
sed -i 's/(-2 3 0.05)/(-2 60 0.05)/' "$tmp/ofw/0/C"
python3 "$src/scripts/openfoam_start_from_wap.py" "$tmp/ofw" 13.9 "$tmp/wrun" --wap "$tmp/fake_wap" > /dev/null 2> "$tmp/ofw.err"
[ $? -ne 0 ] && grep -q "1 cell centres of .* fall outside" "$tmp/ofw.err" && ! grep -q Traceback "$tmp/ofw.err"
check "openfoam_start_from_wap refuses a centre outside wap's flow" $?
printf '# a table\nt x y angle\n0 0 0 0.35\n1 0 0.1 0.3\n' > "$tmp/wrun/motion.txt"
printf 'name = "r"\n[body]\npivot = 0.1\n[motion]\nfile = "motion.txt"\n' > "$tmp/wrun/case.toml"
sed -i 's/(-2 60 0.05)/(-2 3 0.05)/' "$tmp/ofw/0/C"
python3 "$src/scripts/openfoam_start_from_wap.py" "$tmp/ofw" 13.9 "$tmp/wrun" --wap "$tmp/fake_wap" > /dev/null 2> "$tmp/ofw.err"
[ $? -ne 0 ] && grep -q "motion.txt: the motion starts at y = 0.0, angle = 0.35, not at rest" "$tmp/ofw.err" && ! grep -q Traceback "$tmp/ofw.err"
check "openfoam_start_from_wap refuses a motion that does not start at rest" $?

# wap_history_csv.py on a run whose forces are linear in t at irregular steps (C_D = 2t,
# C_L = 1 - t, C_M = t/2, first row just after t = 1, as a run started from another's flow):
# on 0.01 from t = 1 the values are exact (C_T = -C_D), the first row's stands for t = 1, and the
# grid stops at the last row; a run without C_M is refused, naming the file and the column.
mkdir -p "$tmp/whc"
python3 - "$tmp/whc" << 'PY'
import math, sys
with open(sys.argv[1] + '/timeseries.csv', 'w') as f:
    f.write('t,x,y,angle,vx,vy,omega,CD,CL,CM,cfl\n')
    t = 1.0
    while t < 1.2:
        t += 3e-3 * (1 + 0.5 * math.sin(50 * t))
        f.write('%.12g,0,0,0,0,0,0,%.12g,%.12g,%.12g,0.3\n' % (t, 2 * t, 1 - t, t / 2))
PY
python3 "$src/scripts/wap_history_csv.py" "$tmp/whc" "$tmp/whc.csv" --from 1 --dt 0.01 --comment "a test" > /dev/null
check "wap_history_csv exit 0" $?
python3 - "$tmp/whc.csv" "$tmp/whc/timeseries.csv" << 'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
first = [float(x) for x in open(sys.argv[2]).read().splitlines()[1].split(',')]
last_t = float(open(sys.argv[2]).read().splitlines()[-1].split(',')[0])
ok = lines[0] == '# a test' and lines[1] == 't,CT,CL,CM'
rows = [[float(x) for x in l.split(',')] for l in lines[2:]]
ok = ok and rows[0][0] == 1.0 and abs(rows[0][1] + first[7]) < 1e-5 and abs(rows[0][3] - first[9]) < 1e-5
for t, ct, cl, cm in rows[1:]:
    ok = ok and abs(ct + 2 * t) < 1e-5 and abs(cl - (1 - t)) < 1e-5 and abs(cm - t / 2) < 1e-5
ok = ok and rows[-1][0] <= last_t < rows[-1][0] + 0.01 and len(rows) > 15
sys.exit(0 if ok else 1)
PY
check "wap_history_csv resamples C_T = -C_D, C_L and C_M onto the grid, exact for linear forces" $?
sed -i 's/,CM,cfl/,CX,cfl/' "$tmp/whc/timeseries.csv"
python3 "$src/scripts/wap_history_csv.py" "$tmp/whc" "$tmp/whc2.csv" --comment x > /dev/null 2> "$tmp/whc.err"
[ $? -ne 0 ] && grep -q 'timeseries.csv: no "CM" column' "$tmp/whc.err" && ! grep -q Traceback "$tmp/whc.err"
check "wap_history_csv refuses a run without C_M, naming the file" $?

# openfoam_map_restart.sh refuses a target whose motion table ends less than 0.05 past its
# endTime (past the table the mesh motion is wrong), before it runs anything of OpenFOAM; a
# table that runs far enough passes that check (and then stops at the next: the target's time
# folder exists already).
mkdir -p "$tmp/mr/src/13.85" "$tmp/mr/tgt/0" "$tmp/mr/tgt/system" "$tmp/mr/tgt/constant"
printf 'stopAt          endTime;\nendTime         14.5;\n' > "$tmp/mr/tgt/system/controlDict"
printf '7\n(\n(0.000000 ((0 0 0) (0 0 0)))\n(14.500000 ((0 0.1 0) (0 0 1)))\n(14.530000 ((0 0.1 0) (0 0 1)))\n)\n' \
  > "$tmp/mr/tgt/constant/motion.dat"
bash "$src/scripts/openfoam_map_restart.sh" "$tmp/mr/src" "$tmp/mr/tgt" 13.85 > /dev/null 2> "$tmp/mr.err"
[ $? -ne 0 ] && grep -q "motion.dat ends at t = 14.530000, and system/controlDict's endTime is 14.5" "$tmp/mr.err"
check "openfoam_map_restart refuses a run that would pass its motion table's end" $?
sed -i 's/^(14.530000/(14.600000/' "$tmp/mr/tgt/constant/motion.dat"
mkdir -p "$tmp/mr/tgt/13.85"
bash "$src/scripts/openfoam_map_restart.sh" "$tmp/mr/src" "$tmp/mr/tgt" 13.85 > /dev/null 2> "$tmp/mr.err"
[ $? -ne 0 ] && grep -q "13.85 exists already" "$tmp/mr.err" && ! grep -q "motion.dat ends" "$tmp/mr.err"
check "openfoam_map_restart accepts a motion table 0.1 past endTime" $?

exit $fail
