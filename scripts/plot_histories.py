#!/usr/bin/env python3
"""Plot force histories of reference CSVs and wap runs over one or more time windows, one panel
per window and quantity: the figures of docs/validation.md that set several solutions side by
side (`wap compare --figure` draws one run against one reference).

Each series is LABEL=PATH[@T0]: PATH is a reference CSV (a `t,CT,CL,CM,...` header after `#`
comments, as scripts/openfoam_reference_csv.py writes) or a wap run directory (its
timeseries.csv; C_T = -C_D there); @T0 drops the series' samples before T0 (a restart's first
0.3 units, say). Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib).

Usage:
  plot_histories.py OUT.png --series LABEL=PATH[@T0] ... [--window A:B ...] [--quantity CM ...]
                    [--mark T] [--title TEXT]

Prints, for every series and window, the mean and rms of each quantity, so that a figure's
numbers can be checked without opening it.
"""
import argparse
import os
import sys


def load(path):
    import numpy as np
    if os.path.isdir(path):
        path = os.path.join(path, 'timeseries.csv')
        run = True
    else:
        run = False
    try:
        with open(path) as fh:
            lines = [ln for ln in fh if ln.strip() and not ln.startswith('#')]
    except OSError as err:
        sys.exit('plot_histories.py: cannot read %s: %s' % (path, err))
    if not lines:
        sys.exit('plot_histories.py: %s holds no data' % path)
    head = lines[0].strip().split(',')
    if 't' not in head:
        sys.exit('plot_histories.py: %s: no "t" column in its header' % path)
    try:
        data = np.array([[float(x) for x in ln.split(',')[:len(head)]] for ln in lines[1:]])
    except ValueError as err:
        sys.exit('plot_histories.py: %s: %s' % (path, err))
    cols = {h: data[:, i] for i, h in enumerate(head)}
    if run and 'CT' not in cols and 'CD' in cols:
        cols['CT'] = -cols['CD']
    return cols


def parse_series(text):
    if '=' not in text:
        sys.exit('plot_histories.py: --series wants LABEL=PATH[@T0], got "%s"' % text)
    label, path = text.rsplit('=', 1)  # a label may hold '=' ("t = 10"), a path rarely
    t0 = None
    if '@' in path:
        path, t0s = path.rsplit('@', 1)
        try:
            t0 = float(t0s)
        except ValueError:
            sys.exit('plot_histories.py: --series %s: "%s" after @ is not a time' % (text, t0s))
    return label, path, t0


def in_window(t, lo, hi, t0):
    """The samples of [lo, hi], less those before the series' own start t0 (None: none cut)."""
    m = (t >= lo) & (t <= hi)
    return m if t0 is None else m & (t >= t0)


def parse_window(text):
    try:
        a, b = (float(x) for x in text.split(':'))
    except ValueError:
        sys.exit('plot_histories.py: --window wants A:B with A < B, got "%s"' % text)
    if not a < b:
        sys.exit('plot_histories.py: --window wants A:B with A < B, got "%s"' % text)
    return a, b


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('out')
    ap.add_argument('--series', action='append', required=True, help='LABEL=PATH[@T0]')
    ap.add_argument('--window', action='append', help='A:B (default: the first series span)')
    ap.add_argument('--quantity', action='append', choices=['CT', 'CL', 'CM', 'theta'],
                    help='default CM; theta needs wap runs (their pitch angle)')
    ap.add_argument('--mark', type=float, action='append', default=[],
                    help='a vertical dotted line at this time')
    ap.add_argument('--title', default='')
    a = ap.parse_args()
    windows = [parse_window(w) for w in a.window] if a.window else None
    series = []
    for s in a.series:
        label, path, t0 = parse_series(s)
        series.append((label, load(path), t0))
    quantities = a.quantity or ['CM']
    for label, cols, _ in series:
        for q in quantities:
            if q not in cols:
                sys.exit('plot_histories.py: series "%s" has no %s column' % (label, q))
    if not a.window:
        t = series[0][1]['t']
        windows = [(float(t[0]), float(t[-1]))]

    import numpy as np
    for (lo, hi) in windows:
        for label, cols, t0 in series:
            m = in_window(cols['t'], lo, hi, t0)
            if not m.any():
                continue
            stats = ', '.join('%s mean %.4f rms %.4f' % (q, cols[q][m].mean(),
                                                        np.sqrt((cols[q][m] ** 2).mean()))
                              for q in quantities)
            print('[%g, %g] %s: %s' % (lo, hi, label, stats))

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = len(windows) * len(quantities)
    fig, axs = plt.subplots(rows, 1, figsize=(11, 2.6 * rows + 0.6), squeeze=False)
    k = 0
    for (lo, hi) in windows:
        for q in quantities:
            ax = axs[k][0]
            k += 1
            for i, (label, cols, t0) in enumerate(series):
                m = in_window(cols['t'], lo, hi, t0)
                if m.any():
                    ax.plot(cols['t'][m], cols[q][m], color='k' if i == 0 else 'C%d' % (i - 1),
                            lw=1.1 if i == 0 else 0.9, label=label)
            for t in a.mark:
                if lo <= t <= hi:
                    ax.axvline(t, color='0.4', lw=0.6, ls=':')
            ax.set_xlim(lo, hi)
            ax.set_ylabel(q)
            ax.grid(alpha=0.3)
    axs[0][0].legend(fontsize=8, ncol=2, loc='best')
    axs[-1][0].set_xlabel('t')
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print('wrote %s' % a.out)


if __name__ == '__main__':
    main()
