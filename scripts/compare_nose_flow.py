#!/usr/bin/env python3
"""The flow at the foil's nose in the body frame, wap runs beside OpenFOAM cases, at given times:
the figures of docs/validation.md that show where a leading-edge vortex is and what the wall
feels under it.

  fields: vorticity near the nose (one row per time, one column per solution), from wap's field
          files (fields/*.vtr, lab frame; the crop box and `ogrid.sample_dx` of the case must
          hold the nose at those times) and OpenFOAM's cell values;
  wall:   the wall pressure (each solution's own arc-length mean taken off: wap's vorticity-
          streamfunction solver has the wall pressure up to a constant) and the wall vorticity
          against the body-frame x, lower and upper side, from wap's body files (O-grid runs:
          body/*.vtp point data p, vorticity) and OpenFOAM's foil patch (p of the wall cells,
          the vorticity's patch value).

Body frame: pivot at the origin, chord along +x, the nose at x = -pivot. The pose at t is read
from the motion table (t x y angle rows, as cases/validation/replay_ss2_r1_f5_motion.txt): wap's
lab frame has the pivot at (x, y) of the table; OpenFOAM's, from the peers' make_replay_case.py,
at (x + pivot, y).

OpenFOAM cases need ascii fields with the cell centres and the vorticity at each time, made by
(in the case, with system/controlDict's writeFormat set to ascii):
  foamFormatConvert -time T1,T2; postProcess -func vorticity -time T1,T2;
  postProcess -func writeCellCentres -time T1,T2
(the cell volumes, V0, are the moving mesh's own: pimpleFoam writes them at each time)

Usage:
  compare_nose_flow.py fields OUT.png T1,T2 --of LABEL=CASE ... --wap LABEL=RUN ... [--motion M]
  compare_nose_flow.py wall OUT.png T1,T2 --of LABEL=CASE ... --wap LABEL=RUN ...
  compare_nose_flow.py circulation T1,T2 --of LABEL=CASE ... --wap LABEL=RUN ... [--box x0,x1,y0,y1]
  compare_nose_flow.py wall-min T1,T2[:x0:x1] --of LABEL=CASE ... --wap LABEL=RUN ...
                       [--side lower|upper] [--xrange x0,x1] [--markdown]
wall-min prints the most negative wall vorticity on one side of the foil (lower by default: where
a reversed-flow region behind the nose shows) between body-frame x0 and x1 (--xrange, or per time
as T:x0:x1, since the region moves aft), and where it is; --markdown prints one table row per
solution, one column per time, as docs/validation.md has them.
circulation prints the positive and negative circulation, the peak vorticity, the enstrophy and
the centre of the strongest counter-clockwise core (core+ x y) in a body-frame box outside the
foil (for fields sampled finely enough to resolve the wall's layer).
Needs numpy, matplotlib and VTK's Python module (Debian: python3-vtk9).
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

import foam_ascii

DEFAULT_MOTION = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'cases',
                              'validation', 'replay_ss2_r1_f5_motion.txt')
PIVOT, A, B = 0.1, 0.5, 0.04  # the shipped foil: pivot 0.1 C behind the nose, 25:2 ellipse
SPAN = 0.1                    # the OpenFOAM mesh's depth


class Motion:
    def __init__(self, path):
        rows = [l.split() for l in open(path) if l.strip() and not l.startswith('#')]
        d = np.array([[float(v) for v in r] for r in rows if not r[0].isalpha()])
        self.t, self.x, self.y, self.angle = d[:, 0], d[:, 1], d[:, 2], d[:, 3]

    def to_body(self, X, Y, t, pivot_shift):
        px = np.interp(t, self.t, self.x) + pivot_shift
        py = np.interp(t, self.t, self.y)
        th = np.interp(t, self.t, self.angle)
        c, s = np.cos(th), np.sin(th)
        dx, dy = X - px, Y - py
        return c * dx + s * dy, -s * dx + c * dy


def foam_internal(path):
    return np.array(foam_ascii.internal_field(path))


def foam_patch(path, patch='foil'):
    return np.array(foam_ascii.patch_field(path, patch))


def time_dir(case, t):
    for name in ('%g' % t, '%.1f' % t, '%s' % t):
        if os.path.isdir(os.path.join(case, name)):
            return os.path.join(case, name)
    raise FileNotFoundError('%s has no time folder %g' % (case, t))


def foam_cells(case, t, motion):
    d = time_dir(case, t)
    C = foam_internal(os.path.join(d, 'C'))
    w = foam_internal(os.path.join(d, 'vorticity'))[:, 2]
    area = foam_internal(os.path.join(d, 'V0')) / SPAN
    bx, by = motion.to_body(C[:, 0], C[:, 1], t, PIVOT)
    return bx, by, w, area, t


def foam_wall(case, t, motion):
    d = time_dir(case, t)
    Cf = foam_patch(os.path.join(d, 'C'))
    w = foam_patch(os.path.join(d, 'vorticity'))[:, 2]
    p = foam_internal(os.path.join(d, 'p'))
    mesh = os.path.join(case, 'constant', 'polyMesh')
    sf, nf = foam_ascii.patch_faces(os.path.join(mesh, 'boundary'), 'foil')
    cells = np.array(foam_ascii.label_list(os.path.join(mesh, 'owner'))[sf:sf + nf], dtype=int)
    bx, by = motion.to_body(Cf[:, 0], Cf[:, 1], t, PIVOT)
    order = np.argsort(np.arctan2(by, bx - (A - PIVOT)))
    bx, by, p, w = bx[order], by[order], p[cells][order], w[order]
    seg = np.hypot(np.diff(np.r_[bx, bx[0]]), np.diff(np.r_[by, by[0]]))
    ds = 0.5 * (seg + np.r_[seg[-1], seg[:-1]])
    return bx, by, p - np.sum(p * ds) / np.sum(ds), w, t


def wap_file(run, t, kind):
    root = ET.parse(os.path.join(run, kind + '.pvd')).getroot()
    best = min(root.iter('DataSet'), key=lambda e: abs(float(e.get('timestep')) - t))
    shown = float(best.get('timestep'))
    if abs(shown - t) > 1e-3:  # the panel's title says which; a run still going lacks later files
        print(f'{run}: no {kind} file at t = {t:g}; the nearest is t = {shown:g}', file=sys.stderr)
    return shown, os.path.join(run, best.get('file'))


def wap_cells(run, t, motion):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from vortex_track import read_field  # (imports VTK: only wap runs need it)
    shown, path = wap_file(run, t, 'fields')
    x, y, w, inside = read_field(path)
    X, Y = np.meshgrid(x, y)
    bx, by = motion.to_body(X, Y, shown, 0.0)
    area = np.full(X.shape, (x[1] - x[0]) * (y[1] - y[0]))
    return bx, by, np.where(inside, np.nan, w), area, shown


def wap_wall(run, t, motion):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    shown, path = wap_file(run, t, 'body')
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if g.GetPointData().GetArray('p') is None:
        raise SystemExit('%s has no wall data (an O-grid run of this version writes it)' % path)
    P = vtk_to_numpy(g.GetPoints().GetData())
    p = vtk_to_numpy(g.GetPointData().GetArray('p'))
    w = vtk_to_numpy(g.GetPointData().GetArray('vorticity'))
    bx, by = motion.to_body(P[:, 0], P[:, 1], shown, 0.0)
    return bx, by, p, w, shown


def solutions(args):
    out = [(l, c, 'of') for l, c in (s.split('=', 1) for s in args.of)]
    return out + [(l, c, 'wap') for l, c in (s.split('=', 1) for s in args.wap)]


def outside_foil(bx, by):
    return ((bx - (A - PIVOT)) / A) ** 2 + (by / B) ** 2 > 1.0


def plot_fields(args, motion, times):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    x0, x1, y0, y1 = args.box
    cols = solutions(args)
    # rows as tall as the box's aspect needs (a long box along the chord would otherwise leave
    # most of each row blank), with room for the title and the ticks
    row = min(2.6, 3.6 * (y1 - y0) / (x1 - x0) + 0.7)
    fig, axes = plt.subplots(len(times), len(cols),
                             figsize=(3.6 * len(cols), row * len(times) + 0.4), squeeze=False)
    s = np.linspace(0, 2 * np.pi, 400)
    vmax = args.vmax
    for r, t in enumerate(times):
        for c, (label, path, kind) in enumerate(cols):
            ax = axes[r][c]
            if kind == 'of':
                bx, by, w, _, shown = foam_cells(path, t, motion)
                k = (bx > x0 - 0.02) & (bx < x1 + 0.02) & (by > y0 - 0.02) & (by < y1 + 0.02)
                ax.tricontourf(bx[k], by[k], np.clip(w[k], -vmax, vmax), cmap='RdBu_r',
                               levels=np.linspace(-vmax, vmax, 41), extend='both')
            else:
                bx, by, w, _, shown = wap_cells(path, t, motion)
                ax.pcolormesh(bx, by, np.clip(w, -vmax, vmax), cmap='RdBu_r', vmin=-vmax,
                              vmax=vmax, shading='auto')
            ax.fill(A - PIVOT + A * np.cos(s), B * np.sin(s), color='0.6')
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_aspect('equal')
            ax.set_title('%s, t = %.3f' % (label, shown), fontsize=9)
            ax.tick_params(labelsize=7)
    fig.suptitle('vorticity, body frame (colour range +-%g)' % vmax, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print('wrote', args.out)


def plot_wall(args, motion, times):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2 * len(times), 2, figsize=(12, 4.2 * len(times)), squeeze=False)
    for r, t in enumerate(times):
        for label, path, kind in solutions(args):
            bx, by, p, w, shown = (foam_wall if kind == 'of' else wap_wall)(path, t, motion)
            for side, sel in ((0, by < 0), (1, by >= 0)):
                k = sel & (bx < args.box[1])
                o = np.argsort(bx[k])
                axes[2 * r][side].plot(bx[k][o], p[k][o], lw=1, label='%s (%.3f)' % (label, shown))
                axes[2 * r + 1][side].plot(bx[k][o], w[k][o], lw=1, label=label)
        for side, name in ((0, 'lower'), (1, 'upper')):
            axes[2 * r][side].set_title('t = %g: wall pressure (its mean off), %s side' % (t, name),
                                        fontsize=9)
            axes[2 * r + 1][side].set_title('t = %g: wall vorticity, %s side' % (t, name),
                                            fontsize=9)
            axes[2 * r + 1][side].set_ylim(-args.wall_vmax, args.wall_vmax)
            for q in (0, 1):
                axes[2 * r + q][side].grid(alpha=0.3)
                axes[2 * r + q][side].set_xlabel('x, body frame (nose at -%g)' % PIVOT)
        axes[2 * r][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print('wrote', args.out)


def circulation(args, motion, times):
    x0, x1, y0, y1 = args.box
    print('box x %g..%g, y %g..%g (body frame)' % (x0, x1, y0, y1))
    for t in times:
        for label, path, kind in solutions(args):
            bx, by, w, area, shown = (foam_cells if kind == 'of' else wap_cells)(path, t, motion)
            bx, by, w, area = bx.ravel(), by.ravel(), w.ravel(), area.ravel()
            k = (bx > x0) & (bx < x1) & (by > y0) & (by < y1) & np.isfinite(w) & outside_foil(bx, by)
            wk, ak, xk, yk = w[k], area[k], bx[k], by[k]
            print('t %.3f %-16s Gamma+ %7.4f  Gamma- %7.4f  max |w| %6.0f  enstrophy %7.2f'
                  '  core+ %s' %
                  (shown, label, np.sum(np.maximum(wk, 0) * ak), np.sum(np.minimum(wk, 0) * ak),
                   np.max(np.abs(wk)), np.sum(wk * wk * ak), positive_core(xk, yk, wk, ak)))


def wall_minima(args, motion, windows):
    """Per solution, per (t, x0, x1): (shown t, min wall vorticity, its body-frame x) on the
    chosen side between x0 and x1."""
    rows = []
    for label, path, kind in solutions(args):
        cells, walls = [], {}  # one read of each time's wall, however many windows use it
        for t, x0, x1 in windows:
            if t not in walls:
                walls[t] = (foam_wall if kind == 'of' else wap_wall)(path, t, motion)
            bx, by, _, w, shown = walls[t]
            side = by < 0 if args.side == 'lower' else by >= 0
            k = side & (bx > x0) & (bx < x1)
            if not np.any(k):
                raise SystemExit('compare_nose_flow.py: %s has no %s wall point between x = %g '
                                 'and %g at t = %g' % (label, args.side, x0, x1, t))
            i = np.flatnonzero(k)[np.argmin(w[k])]
            cells.append((shown, w[i], bx[i]))
        rows.append((label, cells))
    return rows


def wall_min(args, motion, windows):
    rows = wall_minima(args, motion, windows)
    if args.markdown:
        print('| solution | ' + ' | '.join('t = %g (x %g..%g)' % w for w in windows) + ' |')
        print('|---|' + '---|' * len(windows))
        for label, cells in rows:
            print('| %s | ' % label + ' | '.join('%.0f at %.3f' % (w, x) for _, w, x in cells) +
                  ' |')
        return
    for label, cells in rows:
        for (t, x0, x1), (shown, w, x) in zip(windows, cells):
            print('t %.3f %-16s %s side, x %g..%g: min wall vorticity %8.1f at x %.4f' %
                  (shown, label, args.side, x0, x1, w, x))


def positive_core(x, y, w, area):
    """Where the box's strongest counter-clockwise vortex is: the centroid of the vorticity at
    or above half its positive peak (so a weaker blob or a wall layer beside it barely pulls it),
    body frame. Following it from one time to the next gives the vortex's path and speed."""
    if w.size == 0 or np.max(w) <= 0:
        return '- -'
    core = w >= 0.5 * np.max(w)
    weight = w[core] * area[core]
    return '%.4f %.4f' % (np.sum(weight * x[core]) / np.sum(weight),
                          np.sum(weight * y[core]) / np.sum(weight))


def parse_windows(ap, text, default_range):
    """'T1,T2:x0:x1,...' into (t, x0, x1) triples; a bare T takes the --xrange."""
    try:
        x0, x1 = (float(v) for v in default_range.split(','))
        out = []
        for item in text.split(','):
            parts = [float(v) for v in item.split(':')]
            if len(parts) == 1:
                parts += [x0, x1]
            if len(parts) != 3 or parts[1] >= parts[2]:
                raise ValueError(item)
            out.append(tuple(parts))
        return out
    except ValueError as e:
        ap.error('wall-min: times are T or T:x0:x1 with x0 < x1, and --xrange is x0,x1 with '
                 'x0 < x1 (got %s)' % e)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('what', choices=['fields', 'wall', 'circulation', 'wall-min'])
    ap.add_argument('rest', nargs='+', help='[OUT.png] T1,T2,...')
    ap.add_argument('--of', action='append', default=[], metavar='LABEL=CASE')
    ap.add_argument('--wap', action='append', default=[], metavar='LABEL=RUN')
    ap.add_argument('--motion', default=DEFAULT_MOTION)
    ap.add_argument('--box', default='-0.15,0.35,-0.2,0.1', help='x0,x1,y0,y1 (body frame)')
    ap.add_argument('--vmax', type=float, default=80.0)
    ap.add_argument('--wall-vmax', type=float, default=400.0)
    ap.add_argument('--side', choices=['lower', 'upper'], default='lower')
    ap.add_argument('--xrange', default='-0.05,0.2', help='x0,x1 (body frame), wall-min')
    ap.add_argument('--markdown', action='store_true', help='wall-min as table rows')
    args = ap.parse_args()
    args.box = [float(v) for v in args.box.split(',')]
    if args.what in ('circulation', 'wall-min'):
        if len(args.rest) != 1:
            ap.error('%s takes the times only' % args.what)
        times_text = args.rest[0]
    else:
        if len(args.rest) != 2:
            ap.error('%s takes OUT.png and the times' % args.what)
        args.out, times_text = args.rest
    motion = Motion(args.motion)
    if args.what == 'wall-min':
        times = parse_windows(ap, times_text, args.xrange)
    else:
        times = [float(v) for v in times_text.split(',')]
    try:
        {'fields': plot_fields, 'wall': plot_wall, 'circulation': circulation,
         'wall-min': wall_min}[args.what](args, motion, times)
    except (foam_ascii.FoamFormatError, FileNotFoundError) as e:
        # an OpenFOAM time folder without the post-processed fields is the usual cause
        sys.exit(f'compare_nose_flow.py: {e}\n  (an OpenFOAM case needs, at each time: '
                 'postProcess -func writeCellCentres -time T and postProcess -func vorticity '
                 '-time T, with ascii fields, as the script\'s opening comment says)')


if __name__ == '__main__':
    main()
