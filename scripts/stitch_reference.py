#!/usr/bin/env python3
"""One reference history out of several, each over its own window: the finest reference that
covers each part of a long replay (docs/validation.md, thirty-sixth session).

The references of the replay were refined one window at a time (a finer grid started from a
coarser one's state shortly before a leading-edge event), so no single file is the best answer
over the whole replay. This takes each piece [T0, T1) from the file named for it, linearly
interpolated onto a common grid of step --dt, and writes t, CT, CL, CM for `wap compare`.

Pieces must follow each other without gaps (each T0 the previous T1), and each file must cover
its piece; the last piece is closed at its T1. A piece should start a few tenths after its
file's own (mapped) start, so that the start's transient is left out.

The pieces can also come from a file (--pieces-file): one `T0:T1=FILE` per line, FILE relative
to that file's folder, '#' starting a comment (the reason for each choice belongs there).

Usage:
  stitch_reference.py OUT.csv (--piece T0:T1=FILE ... | --pieces-file LIST) [--dt 0.01]
                      [--comment TEXT]
"""
import argparse
import os
import sys

from openfoam_reference_csv import interp  # linear, on increasing times

COLUMNS = ('CT', 'CL', 'CM')


def read(path):
    """(t, {column: values}) of a history CSV (header row starting 't', '#' lines skipped)."""
    try:
        lines = [l for l in open(path) if l.strip() and not l.startswith('#')]
    except OSError as e:
        sys.exit('stitch_reference.py: %s: %s' % (path, e.strerror))
    if not lines:
        sys.exit('stitch_reference.py: %s: no header row' % path)
    header = lines[0].strip().split(',')
    if header[0] != 't':
        sys.exit("stitch_reference.py: %s: the header must start with 't'" % path)
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        sys.exit('stitch_reference.py: %s: no %s column' % (path, ', '.join(missing)))
    idx = [header.index(c) for c in COLUMNS]
    ts, cols = [], {c: [] for c in COLUMNS}
    for n, line in enumerate(lines[1:], start=2):
        cells = line.strip().split(',')
        try:
            t = float(cells[0])
            values = [float(cells[i]) for i in idx]
        except (ValueError, IndexError):
            sys.exit('stitch_reference.py: %s: data row %d is not a row of numbers' % (path, n))
        if ts and t <= ts[-1]:
            sys.exit('stitch_reference.py: %s: data row %d: times must increase' % (path, n))
        ts.append(t)
        for c, v in zip(COLUMNS, values):
            cols[c].append(v)
    if len(ts) < 2:
        sys.exit('stitch_reference.py: %s: fewer than two rows' % path)
    return ts, cols


def parse_piece(text):
    try:
        window, path = text.split('=', 1)
        t0, t1 = (float(v) for v in window.split(':'))
    except ValueError:
        sys.exit("stitch_reference.py: --piece %s: expected T0:T1=FILE" % text)
    if not t1 > t0:
        sys.exit('stitch_reference.py: --piece %s: T1 must be greater than T0' % text)
    return t0, t1, path


def read_pieces_file(path):
    """The `T0:T1=FILE` lines of a pieces file, FILE made relative to the file's folder."""
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        sys.exit('stitch_reference.py: %s: %s' % (path, e.strerror))
    folder = os.path.dirname(os.path.abspath(path))
    pieces = []
    for n, line in enumerate(lines, start=1):
        line = line.split('#', 1)[0].strip()
        if not line:
            continue
        if '=' not in line:
            sys.exit('stitch_reference.py: %s:%d: expected T0:T1=FILE' % (path, n))
        window, name = line.split('=', 1)
        pieces.append(window.strip() + '=' + os.path.join(folder, name.strip()))
    if not pieces:
        sys.exit('stitch_reference.py: %s: no pieces' % path)
    return pieces


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('out')
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument('--piece', action='append', metavar='T0:T1=FILE')
    g.add_argument('--pieces-file', metavar='LIST')
    ap.add_argument('--dt', type=float, default=0.01)
    ap.add_argument('--comment', default='')
    a = ap.parse_args()
    if not a.dt > 0:
        sys.exit('stitch_reference.py: --dt must be positive')
    pieces = [parse_piece(p) for p in (a.piece or read_pieces_file(a.pieces_file))]
    for (_, prev_t1, _), (t0, _, path) in zip(pieces, pieces[1:]):
        if abs(t0 - prev_t1) > 1e-9:
            sys.exit('stitch_reference.py: the piece from %s starts at %g, the one before ends at '
                     '%g: pieces must follow each other without gaps or overlaps'
                     % (path, t0, prev_t1))
    data = []
    for t0, t1, path in pieces:
        ts, cols = read(path)
        if ts[0] > t0 + 1e-9 or ts[-1] < t1 - 1e-9:
            sys.exit('stitch_reference.py: %s covers [%g, %g], not its piece [%g, %g]'
                     % (path, ts[0], ts[-1], t0, t1))
        data.append((t0, t1, path, ts, cols))
    rows = []
    k = 0
    start, end = pieces[0][0], pieces[-1][1]
    while True:
        t = start + k * a.dt
        if t > end + 1e-9:
            break
        for i, (t0, t1, _, ts, cols) in enumerate(data):
            if t < t1 - 1e-9 or i == len(data) - 1:
                rows.append((t, [interp(t, ts, cols[c]) for c in COLUMNS]))
                break
        k += 1
    with open(a.out, 'w') as out:
        out.write('# stitched by scripts/stitch_reference.py onto %g: %s%s\n' % (
            a.dt, '; '.join('[%g, %g%s from %s' % (t0, t1, ']' if i == len(data) - 1 else ')',
                                                   os.path.basename(p) if a.pieces_file else p)
                            for i, (t0, t1, p, _, _) in enumerate(data)),
            '; ' + a.comment if a.comment else ''))
        out.write('t,' + ','.join(COLUMNS) + '\n')
        for t, values in rows:
            out.write('%.4f,' % t + ','.join('%.6g' % v for v in values) + '\n')


if __name__ == '__main__':
    main()
