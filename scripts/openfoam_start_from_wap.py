#!/usr/bin/env python3
"""Start an OpenFOAM replay case at time T from a wap O-grid run's flow, so that the two solvers
can be compared from one common state (docs/validation.md, "Thirty-fourth session").

CASE/T must hold the mesh at its pose at T (openfoam_map_restart.sh RUN CASE T moves it there
before it calls this script) and CASE/0/C the cell centres of the mesh at rest (`postProcess
-func writeCellCentres -time 0`, ascii). The wap run (a prescribed-motion O-grid run whose last
checkpoint is at T, as `time.t_end = T` leaves it) is sampled at every cell by `wap sample`, at
full resolution, and its lab velocity becomes CASE/T/U's internalField; the boundary entries
stay as they are. p is left to OpenFOAM's first pressure solve, which also removes what the
interpolation puts through the wall.

The cells are placed in the body frame, not the lab: the rest mesh of the peers'
make_replay_case.py is the body at theta = 0, h = 0 with the nose at x = 0, so a cell centre at
x is at x - pivot in wap's body frame (pivot from RUN/case.toml), and wap places it with its own
pose. wap's last step ends a few 1e-6 after T; in the lab frame that offset would put the
first cells (8e-6 off the wall at the nose) inside wap's body. The script checks that the run's
motion table starts at rest (theta = 0, y = 0 at its first row), refuses a run whose time is more
than 1e-4 from T, and one where a cell falls outside wap's flow.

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
    case_file = os.path.join(a.run, 'case.toml')
    try:
        with open(case_file, 'rb') as f:
            case = tomllib.load(f)
        pivot = float(case['body']['pivot'])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError) as e:
        sys.exit(f'{case_file}: no body.pivot ({e})')
    table = case.get('motion', {}).get('file', '')
    if table:
        if not os.path.isabs(table):
            table = os.path.join(a.run, table)
        try:
            rows = (l.split() for l in open(table) if l.strip() and not l.startswith('#'))
            first = next(r for r in rows if r[0] != 't')  # (after a header line, if any)
            _, _, y0, angle0 = map(float, first[:4])
        except (OSError, StopIteration, ValueError) as e:
            sys.exit(f'{table} (motion.file of {case_file}): no first row t x y angle ({e})')
        if abs(y0) > 1e-7 or abs(angle0) > 1e-7:  # (1e-7 C: 1 % of the first cell)
            sys.exit(f'{table}: the motion starts at y = {y0}, angle = {angle0}, not at rest: '
                     f'the OpenFOAM rest mesh would not be the body frame')
    try:
        centres = foam_ascii.internal_field(
            os.path.join(a.case, '0', 'C'),
            ' (run postProcess -func writeCellCentres -time 0 with writeFormat ascii)')
    except foam_ascii.FoamFormatError as e:
        sys.exit(str(e))
    work = os.path.join(a.case, 'wap_start')  # the points and samples, kept for inspection
    os.makedirs(work, exist_ok=True)
    points = os.path.join(work, 'points.csv')
    samples = os.path.join(work, 'samples.csv')
    with open(points, 'w') as f:
        f.write('# OpenFOAM cell centres of %s at rest, in wap\'s body frame\nx,y\n' % a.case)
        for c in centres:
            f.write('%.17g,%.17g\n' % (c[0] - pivot, c[1]))
    done = subprocess.run([a.wap, 'sample', a.run, '--points', points, '--out', samples,
                           '--frame', 'body'],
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
        foam_ascii.write_internal_vectors(u_path, INTERNAL, [(u, v) for u, v, _ in rows],
                                          'no internalField of vectors found')
    except foam_ascii.FoamFormatError as e:
        sys.exit(str(e))
    umax = max((u * u + v * v) ** 0.5 for u, v, _ in rows)
    print(f'{u_path}: {len(rows)} cells from {a.run} at t = {t_wap:.10g} (|U| up to {umax:.4g})')


if __name__ == '__main__':
    main()
