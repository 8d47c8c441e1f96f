#!/usr/bin/env python3
"""Export a WAP run's pivot motion for a replay in another solver, from RUN/timeseries.csv:

  KIN.csv     t,h,theta (heave of the pivot, pitch in rad, CCW), a row about every --kin-dt,
              starting with the rest state (0, 0, 0): the input of a body-fitted replay
              (../shared/peers/replay/make_replay_case.py --kin KIN.csv);
  MOTION.txt  t x y angle every --motion-dt: a wap motion table (`motion.kind = "table"`) and
              the pivot heave that openfoam_reference_csv.py needs for the moment.

Every number is written with 12 significant digits, times included. Why this matters: the
replay generator fits a C2 cubic spline through KIN.csv and the reference then feels the
spline's second derivative as the foil's acceleration. The run's output times are irregular
(adaptive time step), so a time rounded to 1e-6 at a 0.002 spacing moves each sample by up to
|h'| * 5e-7, and the spline's h'' carries an error of order 6 * that / 0.002^2 -- for SS2
(|h'| up to 1.1) an h'' error of 0.18 rms, 20 % of h'' itself. The heave added mass
(pi a^2 per unit span, 0.4 C behind the pivot) turns it into a moment noise of ~0.1 rms, the
high-frequency C_M of the twelfth session's replay (docs/validation.md, thirteenth session).
--check prints the spline's h'' and theta'' against the run's own, so a table can be trusted
before a 1-hour reference run is spent on it.

Usage:
  replay_kinematics.py RUN KIN.csv MOTION.txt [--kin-dt 0.002] [--motion-dt 0.01]
                       [--label TEXT] [--check]
"""
import argparse
import csv
import math
import sys


def read_run(run):
    rows = [(0.0, 0.0, 0.0, 0.0, 0.0)]
    path = run + '/timeseries.csv'
    try:
        with open(path) as fh:
            for row in csv.DictReader(fh):
                rows.append((float(row['t']), float(row['h']), float(row['theta']),
                             float(row['hddot']), float(row['thetadot'])))
    except (OSError, KeyError, ValueError) as err:
        sys.exit('replay_kinematics.py: cannot read %s (t, h, theta, hddot, thetadot): %s'
                 % (path, err))
    if len(rows) < 3:
        sys.exit('replay_kinematics.py: %s holds fewer than two samples' % path)
    return rows


def thin(rows, spacing):
    out, last = [], -math.inf
    for row in rows:
        if row[0] - last >= spacing - 1e-12:
            out.append(row)
            last = row[0]
    return out


def check(kin, rows):
    """rms of the spline's h'' and theta'' minus the run's, over the run's interior."""
    try:
        import numpy as np
        from scipy.interpolate import CubicSpline
    except ImportError:
        print('--check needs numpy and scipy; skipped', file=sys.stderr)
        return
    k = np.array([r[:3] for r in kin])
    r = np.array(rows)
    t_end = r[-1, 0]
    tt = np.linspace(0.02 * t_end, 0.98 * t_end, 200000)
    hdd = CubicSpline(k[:, 0], k[:, 1])(tt, 2)
    thdd = CubicSpline(k[:, 0], k[:, 2])(tt, 2)
    hdd_run = np.interp(tt, r[:, 0], r[:, 3])
    thdd_run = np.interp(tt, r[1:, 0], np.diff(r[:, 4]) / np.diff(r[:, 0]))
    for name, a, b in (('hddot', hdd, hdd_run), ('thetaddot', thdd, thdd_run)):
        rms = math.sqrt(float(np.mean(b * b)))
        err = math.sqrt(float(np.mean((a - b) ** 2)))
        print('%-9s run rms %.4f, spline - run rms %.2e (%.2f %%)'
              % (name, rms, err, 100.0 * err / rms if rms > 0 else 0.0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run')
    ap.add_argument('kin')
    ap.add_argument('motion')
    ap.add_argument('--kin-dt', type=float, default=0.002)
    ap.add_argument('--motion-dt', type=float, default=0.01)
    ap.add_argument('--label', default='')
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    if not (a.kin_dt > 0 and a.motion_dt > 0):
        sys.exit('replay_kinematics.py: --kin-dt and --motion-dt must be > 0')
    rows = read_run(a.run)
    kin = thin(rows, a.kin_dt)
    with open(a.kin, 'w') as fh:
        fh.write('t,h,theta\n')
        for t, h, th, _, _ in kin:
            fh.write('%.12g,%.12g,%.12g\n' % (t, h, th))
    with open(a.motion, 'w') as fh:
        label = a.label or ('the pivot motion of ' + a.run)
        fh.write('# %s: pivot x, heave y and pitch angle (rad, counter-clockwise)\n' % label)
        fh.write('t x y angle\n')
        for t, h, th, _, _ in thin(rows, a.motion_dt):
            fh.write('%.12g 0 %.12g %.12g\n' % (t, h, th))
    print('%d rows -> %s (%d), %s' % (len(rows), a.kin, len(kin), a.motion))
    if a.check:
        check(kin, rows)


if __name__ == '__main__':
    main()
