#!/usr/bin/env python3
"""Turn an OpenFOAM `forces` function object's output into a reference history for
`wap compare`: columns t, CT, CL, CM (+ CT_pressure, CT_viscous), every --dt.

The coefficients follow the reference's definitions (../shared/peers/openfoam/README.md): a
2D case one cell thick of span `--span`, U = 1, rho = 1, chord 1, so q = 0.5 * span;
CT = -Fx / q, CL = Fy / q, and the moment about the moving pivot (x_p, h(t)) from the moment
about the origin, C_M = [Mz - (x_p Fy - h Fx)] / q. h(t) comes from a wap motion table
(`t x y angle`, its `y` column), or for a prescribed harmonic case from --harmonic AMP FREQ
(h = AMP sin(2 pi FREQ t)). A run restarted at T (scripts/openfoam_map_restart.sh) writes its
forces into postProcessing/forces/T/; every start-time folder is read and joined in time.

--pair-average first replaces the per-step coefficients by the means of consecutive steps (at
the mean time): a run whose forces alternate from one step to the next (an odd-even mode in
time, seen in G2 replays where its step falls to ~2.5e-4) would otherwise be aliased into
broadband noise by the resampling onto --dt; the pair mean removes that mode exactly and
changes a smooth history by O(dt^2).

Every run is checked for that mode before it is resampled: the step-to-step zigzag of C_L
(C_L at a step less the mean of its two neighbours), as rms over each unit of time, against the
rms of C_L about its mean. A smooth history gives well under 1 % (G1 replays 0.7 %); the mode
gives 10-20 %. Above 2 % the script names the window and warns, unless --pair-average is given.
The mode's cause, measured (docs/validation.md, nineteenth session): PISO with two pressure
correctors on G2; with `nCorrectors 3` in system/fvSolution it decays within ~50 steps and the
Courant-limited step is three times longer, so a new G2 run should use three.

The mesh of a replay moves by the table RUN_DIR/constant/motion.dat. Over the table's last
interval OpenFOAM's mesh motion goes wrong (a G6n run whose endTime had been raised to the
table's end doubled F_y over its last 0.002; docs/validation.md, thirty-fifth session), so force
samples later than 0.05 before the table's end are left out, with a warning that names the table.

Usage:
  openfoam_reference_csv.py RUN_DIR OUT.csv (--motion TABLE | --harmonic AMP FREQ)
                            [--pivot 0.1] [--span 0.1] [--dt 0.01] [--pair-average]
                            [--comment TEXT]
"""
import argparse
import math
import os
import re
import sys


def read_vectors(path):
    """Rows of (t, [numbers...]) from an OpenFOAM .dat file with '(x y z)' groups."""
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            nums = [float(v) for v in re.findall(r'[-+0-9.eE]+', line.replace('(', ' ').replace(')', ' '))]
            rows.append((nums[0], nums[1:]))
    return rows


def read_restarts(forces_dir):
    """force.dat and moment.dat rows of every start-time folder under forces_dir (a run
    restarted at T writes forces/T/), joined in time: a later start's rows replace the earlier
    start's from its first time on."""
    if not os.path.isdir(forces_dir):
        sys.exit('%s: no such folder (did the run write forces?)' % forces_dir)
    starts = []
    for name in os.listdir(forces_dir):
        try:
            starts.append((float(name), name))
        except ValueError:
            pass
    if not starts:
        sys.exit('%s: no start-time folders' % forces_dir)
    force, moment = [], []
    for _, name in sorted(starts):
        f = read_vectors(os.path.join(forces_dir, name, 'force.dat'))
        m = read_vectors(os.path.join(forces_dir, name, 'moment.dat'))
        if not f or not m:
            continue
        first = min(f[0][0], m[0][0])
        force = [r for r in force if r[0] < first] + f
        moment = [r for r in moment if r[0] < first] + m
    return force, moment


def read_motion(path):
    ts, hs = [], []
    with open(path) as fh:
        header = None
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            parts = line.split()
            if header is None:
                header = parts
                continue
            row = dict(zip(header, map(float, parts)))
            ts.append(row['t'])
            hs.append(row['y'])
    return ts, hs


# force samples within this much of the mesh-motion table's end are left out
TABLE_END_MARGIN = 0.05


def motion_table_end(run):
    """The last time of RUN/constant/motion.dat (rows '(t ((x y z) (rx ry rz)))'), or None
    where the run has no such table (a harmonic case moves by a formula)."""
    path = os.path.join(run, 'constant', 'motion.dat')
    if not os.path.isfile(path):
        return None, path
    last = None
    with open(path) as fh:
        for line in fh:
            m = re.match(r'\s*\(\s*([-+0-9.eE]+)\s*\(', line)
            if m:
                last = float(m.group(1))
    return last, path


def interp(x, xs, ys):
    """Linear interpolation on increasing xs (clamped at the ends)."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    f = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] + f * (ys[hi] - ys[lo])


# a larger step-to-step zigzag of C_L, as a share of its rms, is taken for the odd-even mode
ZIGZAG_LIMIT = 0.02


def zigzag_check(ts, cl):
    """The largest one-unit window's rms of C_L's step-to-step zigzag, as a fraction of the
    rms of C_L about its mean; with the window's start. The first unit is left out: a start
    from rest or from mapped fields zigzags while it settles."""
    n = len(cl)
    if n < 3:
        return 0.0, ts[0] if ts else 0.0
    mean = sum(cl) / n
    spread = math.sqrt(sum((c - mean) ** 2 for c in cl) / n) or 1.0
    windows = {}
    for i in range(1, n - 1):
        if ts[i] < ts[0] + 1.0:
            continue
        z = cl[i] - 0.5 * (cl[i - 1] + cl[i + 1])
        key = math.floor(ts[i])
        s, k = windows.get(key, (0.0, 0))
        windows[key] = (s + z * z, k + 1)
    worst, start = 0.0, ts[0]
    for key, (s, k) in sorted(windows.items()):
        share = math.sqrt(s / k) / spread
        if k >= 10 and share > worst:
            worst, start = share, float(key)
    return worst, start


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run')
    ap.add_argument('out')
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument('--motion', help='wap motion table (t x y angle)')
    g.add_argument('--harmonic', nargs=2, type=float, metavar=('AMP', 'FREQ'))
    ap.add_argument('--pivot', type=float, default=0.1)
    ap.add_argument('--span', type=float, default=0.1)
    ap.add_argument('--dt', type=float, default=0.01)
    ap.add_argument('--pair-average', action='store_true',
                    help='mean of consecutive steps first (removes a step-to-step odd-even mode)')
    ap.add_argument('--comment', default='')
    a = ap.parse_args()

    force, moment = read_restarts(a.run.rstrip('/') + '/postProcessing/forces')
    n = min(len(force), len(moment))
    if n < 2:
        sys.exit('%s/postProcessing/forces: fewer than two force samples' % a.run)
    table_end, table = motion_table_end(a.run)
    if table_end is not None and force[n - 1][0] > table_end - TABLE_END_MARGIN:
        keep = sum(1 for r in force[:n] if r[0] <= table_end - TABLE_END_MARGIN)
        print('openfoam_reference_csv.py: warning: %s ends at t = %g, and the forces run to t = %g; '
              "the mesh motion is wrong over the table's last interval, so the %d samples after "
              't = %g are left out' % (table, table_end, force[n - 1][0], n - keep,
                                        table_end - TABLE_END_MARGIN), file=sys.stderr)
        n = keep
        if n < 2:
            sys.exit('%s: fewer than two force samples before t = %g'
                     % (a.run, table_end - TABLE_END_MARGIN))
    if a.motion:
        mt, mh = read_motion(a.motion)
        height = lambda t: interp(t, mt, mh)
    else:
        amp, freq = a.harmonic
        height = lambda t: amp * math.sin(2 * math.pi * freq * t)
    q = 0.5 * a.span
    ts, cols = [], []
    for (t, f), (_, m) in zip(force[:n], moment[:n]):
        fx, fy = f[0], f[1]
        fpx, fvx = f[3], f[6]
        mz = m[2]
        h = height(t)
        ts.append(t)
        cols.append((-fx / q, fy / q, (mz - (a.pivot * fy - h * fx)) / q, -fpx / q, -fvx / q))
    worst, start = zigzag_check(ts, [c[1] for c in cols])
    where = 'largest on [%g, %g]' % (start, start + 1)
    if worst > ZIGZAG_LIMIT and not a.pair_average:
        print('openfoam_reference_csv.py: warning: %s carries an odd-even mode in time: C_L zigzags '
              'from step to step by %.1f %% of its rms (%s); resample with --pair-average, or '
              'rerun with nCorrectors 3' % (a.run, 100 * worst, where), file=sys.stderr)
    else:
        print('openfoam_reference_csv.py: step-to-step zigzag of C_L: %.2f %% of its rms (%s)%s'
              % (100 * worst, where, '; removed by --pair-average' if worst > ZIGZAG_LIMIT else ''),
              file=sys.stderr)
    if a.pair_average:
        ts = [0.5 * (ts[i] + ts[i + 1]) for i in range(len(ts) - 1)]
        cols = [tuple(0.5 * (x + y) for x, y in zip(cols[i], cols[i + 1]))
                for i in range(len(cols) - 1)]
        n = len(ts)
    with open(a.out, 'w') as out:
        out.write('# OpenFOAM forces of %s, as coefficients (scripts/openfoam_reference_csv.py), '
                  '%slinearly interpolated onto %g%s\n'
                  % (a.run, 'means of consecutive steps, ' if a.pair_average else '', a.dt,
                     '; ' + a.comment if a.comment else ''))
        out.write('t,CT,CL,CM,CT_pressure,CT_viscous\n')
        k, t = 0, 0.0
        i = 0
        while t <= ts[-1] + 1e-12:
            while i + 1 < n and ts[i + 1] < t:
                i += 1
            if t >= ts[0]:
                j = min(i + 1, n - 1)
                f = 0.0 if ts[j] == ts[i] else (t - ts[i]) / (ts[j] - ts[i])
                row = [cols[i][c] + f * (cols[j][c] - cols[i][c]) for c in range(5)]
                out.write('%.4f,' % t + ','.join('%.6g' % v for v in row) + '\n')
            k += 1
            t = k * a.dt


if __name__ == '__main__':
    main()
