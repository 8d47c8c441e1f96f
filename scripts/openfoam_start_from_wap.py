#!/usr/bin/env python3
"""Start an OpenFOAM replay case at time T from a wap O-grid run's flow, so that the two solvers
can be compared from one common state (docs/validation.md, "Thirty-fourth session").

CASE/T must hold the mesh at its pose at T and the cell centres there (CASE/T/C, ascii), which
`openfoam_map_restart.sh RUN CASE T` makes before it calls this script. The wap run (a
prescribed-motion O-grid run whose last checkpoint is at T, as `time.t_end = T` leaves it) is
sampled at every cell centre by `wap sample` at full resolution, and its lab velocity becomes
CASE/T/U's internalField; the boundary entries stay as they are. p is left to OpenFOAM's first
pressure solve, which also removes what the interpolation puts through the wall.

Coordinates: the peers' make_replay_case.py puts the nose at x = 0, wap's lab frame the pivot,
so a cell centre at x is at x - pivot in wap (pivot from RUN/case.toml). The script refuses a run
whose time is more than 1e-4 from T, or one where a cell centre falls outside wap's flow.

Usage:
  openfoam_start_from_wap.py CASE T RUN [--wap build/wap]
"""
import argparse
import os
import re
import subprocess
import sys
import tomllib

import foam_ascii

INTERNAL = re.compile(r'internalField\s+(uniform\s+\([^)]*\)|nonuniform\s+List<vector>\s*\d+\s*'
                      r'\((?:\s*\([^()]*\))*\s*\))\s*;', re.S)


def read_samples(path):
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                header = line.strip()
                continue
            if line.startswith('x,'):
                continue
            x, y, u, v, w, inside = line.split(',')
            rows.append((float(u), float(v), int(inside)))
    return header, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('case')
    ap.add_argument('time')
    ap.add_argument('run')
    ap.add_argument('--wap', default=os.environ.get('WAP', 'build/wap'))
    a = ap.parse_args()
    tdir = os.path.join(a.case, a.time)
    try:
        with open(os.path.join(a.run, 'case.toml'), 'rb') as f:
            pivot = float(tomllib.load(f)['body']['pivot'])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError) as e:
        sys.exit(f'{a.run}/case.toml: no body.pivot ({e})')
    try:
        centres = foam_ascii.internal_field(
            os.path.join(tdir, 'C'),
            ' (run postProcess -func writeCellCentres -time T with writeFormat ascii)')
    except foam_ascii.FoamFormatError as e:
        sys.exit(str(e))
    points = os.path.join(tdir, 'wap_points.csv')
    samples = os.path.join(tdir, 'wap_samples.csv')
    with open(points, 'w') as f:
        f.write('# OpenFOAM cell centres of %s at t = %s, in wap\'s lab frame\nx,y\n' %
                (a.case, a.time))
        for c in centres:
            f.write('%.17g,%.17g\n' % (c[0] - pivot, c[1]))
    done = subprocess.run([a.wap, 'sample', a.run, '--points', points, '--out', samples],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f'wap sample failed ({done.returncode}): {done.stderr.strip()}')
    header, rows = read_samples(samples)
    if len(rows) != len(centres):
        sys.exit(f'{samples}: {len(rows)} rows for {len(centres)} cells')
    t_wap = float(re.search(r'at t = ([-+0-9.eE]+)', header).group(1))
    if abs(t_wap - float(a.time)) > 1e-4:
        sys.exit(f'{a.run} is at t = {t_wap}, not {a.time}: run it with time.t_end = {a.time}')
    outside = sum(1 for r in rows if r[2] == 0)
    if outside:
        sys.exit(f'{outside} cell centres of {a.case} fall outside wap\'s flow (another body or '
                 f'far field?)')
    u_path = os.path.join(tdir, 'U')
    try:
        text = open(u_path).read()
    except OSError as e:
        sys.exit(f'{u_path}: {e.strerror}')
    if not INTERNAL.search(text):
        sys.exit(f'{u_path}: no internalField of vectors found')
    body = '\n'.join('(%.12g %.12g 0)' % (u, v) for u, v, _ in rows)
    field = f'internalField   nonuniform List<vector>\n{len(rows)}\n(\n{body}\n)\n;'
    open(u_path, 'w').write(INTERNAL.sub(lambda _: field, text, count=1))
    umax = max((u * u + v * v) ** 0.5 for u, v, _ in rows)
    print(f'{u_path}: {len(rows)} cells from {a.run} at t = {t_wap:.10g} (|U| up to {umax:.4g})')


if __name__ == '__main__':
    main()
