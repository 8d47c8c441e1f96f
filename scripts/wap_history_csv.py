#!/usr/bin/env python3
"""A wap run's force history as a reference-style CSV (t, CT, CL, CM, with a '#' comment line),
resampled onto a uniform step: the form `wap compare` and plot_histories.py read, in which wap
histories are kept as data in cases/validation/reference/ (runs on /tmp do not survive a
machine; docs/validation.md says which histories were kept and why).

C_T = -C_D of the run's timeseries.csv; every column is interpolated linearly onto
t0, t0 + dt, ... up to the run's last row (t0: --from, or the run's first row rounded up to
dt). Before the first row, the first row's values are used (at most one dt before it: a run
started from another at T writes its first row one step after T). Values are written with 6 significant digits, times with 4 decimals.

Usage:
  wap_history_csv.py RUN OUT.csv --comment TEXT [--from T0] [--dt 0.005]
"""
import argparse
import bisect
import math
import sys

import run_files


def interpolate(ts, ys, t):
    k = bisect.bisect_left(ts, t)
    if k == 0:
        return ys[0]
    if k >= len(ts):
        return ys[-1]
    w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
    return ys[k - 1] + w * (ys[k] - ys[k - 1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('run')
    ap.add_argument('out')
    ap.add_argument('--comment', required=True, help='what the history is (the first line)')
    ap.add_argument('--from', dest='t0', type=float, default=None)
    ap.add_argument('--dt', type=float, default=0.005)
    a = ap.parse_args()
    if not (a.dt > 0 and math.isfinite(a.dt)):
        sys.exit(f'wap_history_csv.py: --dt {a.dt} is not a positive number')
    try:
        h = run_files.read_columns(a.run, ('CD', 'CL', 'CM'))
    except run_files.RunFileError as e:
        sys.exit(f'wap_history_csv.py: {e}')
    t = h['t']
    if len(t) < 2:
        sys.exit(f'wap_history_csv.py: {a.run}/timeseries.csv has fewer than two rows')
    t0 = a.t0 if a.t0 is not None else math.ceil(t[0] / a.dt - 1e-9) * a.dt
    # (a run started from another at T has its first row one step after T: the first value
    # stands for T, as the rows of a run that starts at rest stand for their own times)
    if not t[0] - a.dt <= t0 <= t[-1]:
        sys.exit(f'wap_history_csv.py: --from {t0} is outside the run\'s times '
                 f'[{t[0]:g}, {t[-1]:g}]')
    n = int(math.floor((t[-1] - t0) / a.dt + 1e-9))
    with open(a.out, 'w') as f:
        f.write('# ' + a.comment.replace('\n', ' ') + '\n')
        f.write('t,CT,CL,CM\n')
        for k in range(n + 1):
            tk = t0 + k * a.dt
            f.write('%.4f,%.6g,%.6g,%.6g\n' % (tk, -interpolate(t, h['CD'], tk),
                                             interpolate(t, h['CL'], tk),
                                             interpolate(t, h['CM'], tk)))
    print(f'{a.out}: {n + 1} rows, t {t0:.4f} to {t0 + n * a.dt:.4f}')


if __name__ == '__main__':
    main()
