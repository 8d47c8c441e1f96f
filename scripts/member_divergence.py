#!/usr/bin/env python3
"""How perturbed members of one WAP case part from a base run, and where their mean thrust
comes apart (issue 14: a passive SS3 run's one-period mean C_T moved by 12.6 % when only its
initial angle theta(0) moved by 1e-6 rad; docs/validation.md, twenty-fifth session).

BASE and each MEMBER are finished run directories of the same case (metrics.json and
timeseries.csv), as `wap study` with `initial_angles` writes them (docs/study.md). The time
axis is cut into bins of --bin units. For each member it reports

  - per bin, the largest |theta_member - theta_base| and |C_M member - C_M base| (the member
    interpolated linearly onto the base's own, irregular, step times);
  - the first time |delta theta| exceeds --split (default 1e-3 rad): where the runs part;
  - the mean C_T of each bin in each run (its own steps, trapezoidal), and each bin's share
    of the difference of the averaging period's means, (mean_member - mean_base) * width /
    (n_cycles T): the shares of the bins in the averaging window add up to the difference of
    the runs' CT_mean as their metrics.json gives it (to the trapezoid's accuracy);
  - the bin of largest share, and what share of the whole difference it carries.

Usage: member_divergence.py BASE MEMBER [MEMBER ...] [--bin W] [--split RAD] [--figure PNG]
                            [--json]
The figure (needs matplotlib) has |delta theta| per bin on a log axis above the bin means of
C_T of every run. Needs numpy (Debian: python3-numpy python3-matplotlib).
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_files  # noqa: E402


def fail(msg):
    sys.exit('member_divergence.py: ' + msg)


def read_run(run):
    import numpy as np
    try:
        m = run_files.read_metrics(run, numbers=('period', 'transient', 'CT_mean'))
        cols = run_files.read_columns(run, ('theta', 'CT', 'CM'))
    except run_files.RunFileError as err:
        fail(str(err))
    if len(cols['t']) < 2:
        fail('%s: needs two or more rows at increasing times' % os.path.join(run, 'timeseries.csv'))
    return {'run': run, 't': np.array(cols['t']), 'theta': np.array(cols['theta']),
            'CT': np.array(cols['CT']), 'CM': np.array(cols['CM']), 'metrics': m,
            'window': run_files.averaging_window(m)}


def bin_mean(t, y, lo, hi):
    """Time average of y over [lo, hi] from samples (t, y), trapezoidal, ends interpolated."""
    import numpy as np
    inside = (t > lo) & (t < hi)
    tt = np.concatenate(([lo], t[inside], [hi]))
    yy = np.concatenate(([np.interp(lo, t, y)], y[inside], [np.interp(hi, t, y)]))
    return float(np.sum(0.5 * (yy[1:] + yy[:-1]) * np.diff(tt)) / (hi - lo))


def compare(base, member, width, split):
    import numpy as np
    t = base['t']
    t_end = min(t[-1], member['t'][-1])
    keep = t <= t_end
    d_theta = np.abs(np.interp(t[keep], member['t'], member['theta']) - base['theta'][keep])
    d_cm = np.abs(np.interp(t[keep], member['t'], member['CM']) - base['CM'][keep])
    tk = t[keep]
    parted = np.nonzero(d_theta > split)[0]
    lo_w, hi_w = base['window']
    span = hi_w - lo_w
    bins = []
    edge = 0.0
    while edge < t_end - 1e-12:
        hi = min(edge + width, t_end)
        sel = (tk >= edge) & (tk <= hi)
        b = {'t0': edge, 't1': hi,
             'max_dtheta': float(d_theta[sel].max()) if sel.any() else float('nan'),
             'max_dCM': float(d_cm[sel].max()) if sel.any() else float('nan'),
             'CT_base': bin_mean(base['t'], base['CT'], edge, hi),
             'CT_member': bin_mean(member['t'], member['CT'], edge, hi)}
        # the bin's share of the averaging period's difference, from its part inside the window
        a, c = max(edge, lo_w), min(hi, hi_w)
        b['share'] = 0.0
        if c > a:
            b['share'] = (bin_mean(member['t'], member['CT'], a, c) -
                          bin_mean(base['t'], base['CT'], a, c)) * (c - a) / span
        bins.append(b)
        edge = hi
    diff = member['metrics']['CT_mean'] - base['metrics']['CT_mean']
    top = max(bins, key=lambda b: abs(b['share']))
    return {
        'member': member['run'],
        'CT_mean': member['metrics']['CT_mean'],
        'CT_difference': diff,
        'CT_relative': diff / base['metrics']['CT_mean'] if base['metrics']['CT_mean'] else None,
        'theta0': member['metrics'].get('theta0'),
        'split_time': float(tk[parted[0]]) if len(parted) else None,
        'sum_of_shares': sum(b['share'] for b in bins),
        'largest_share': {'t0': top['t0'], 't1': top['t1'], 'share': top['share'],
                          'fraction': top['share'] / diff if diff else None},
        'bins': bins,
    }


def figure(path, base, results, width):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    # the base first and wider, so that a member that never leaves it still shows on top
    b0 = results[0]['bins']
    ax2.step([b['t0'] for b in b0], [b['CT_base'] for b in b0], where='post', color='C0',
             lw=3.0, label=os.path.basename(os.path.normpath(base['run'])) + ' (base)')
    for k, r in enumerate(results):
        c = 'C%d' % (k + 1)
        label = os.path.basename(os.path.normpath(r['member']))
        x = [b['t0'] + 0.5 * (b['t1'] - b['t0']) for b in r['bins']]
        ax1.semilogy(x, [max(b['max_dtheta'], 1e-16) for b in r['bins']], '.-', color=c,
                     label=label)
        ax2.step([b['t0'] for b in r['bins']], [b['CT_member'] for b in r['bins']], where='post',
                 color=c, lw=1.2, label=label)
    for ax in (ax1, ax2):
        for edge in base['window']:
            ax.axvline(edge, color='0.6', lw=0.8, ls='--')
    ax1.set_ylabel('max |theta - theta_base| per %g units (rad)' % width)
    ax2.set_ylabel('mean C_T per %g units' % width)
    ax2.set_xlabel('t U/C')
    ax1.legend(fontsize=8)
    ax2.legend(fontsize=8)
    ax1.set_title('Perturbed members against the base run (dashed: averaging window)')
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('base')
    p.add_argument('members', nargs='+')
    p.add_argument('--bin', type=float, default=0.5, help='bin width in time units')
    p.add_argument('--split', type=float, default=1e-3, help='|delta theta| where runs part')
    p.add_argument('--figure', help='PNG to write')
    p.add_argument('--json', action='store_true', help='print JSON instead of text')
    a = p.parse_args()
    if not a.bin > 0:
        fail('--bin must be positive')
    if not a.split > 0:
        fail('--split must be positive')
    base = read_run(a.base)
    results = [compare(base, read_run(m), a.bin, a.split) for m in a.members]
    if a.figure:
        figure(a.figure, base, results, a.bin)
    if a.json:
        print(json.dumps({'base': a.base, 'CT_mean': base['metrics']['CT_mean'],
                          'theta0': base['metrics'].get('theta0'), 'members': results},
                         indent=1))
        return
    print('base %s: CT_mean %.6g, theta0 %.4g' % (a.base, base['metrics']['CT_mean'],
                                                   base['metrics'].get('theta0', float('nan'))))
    for r in results:
        ls = r['largest_share']
        split = 'never' if r['split_time'] is None else 't = %.2f' % r['split_time']
        rel = '' if r['CT_relative'] is None else ' (%+.1f %%)' % (100 * r['CT_relative'])
        frac = '' if ls['fraction'] is None else ', %.0f %% of the difference' % (
            100 * ls['fraction'])
        print('%s: CT_mean %.6g%s, theta0 %.4g; |dtheta| > %g rad from %s; largest share '
              '%+.4g in [%g, %g]%s (shares add to %+.4g)' % (
                  r['member'], r['CT_mean'], rel, r['theta0'], a.split, split, ls['share'],
                  ls['t0'], ls['t1'], frac, r['sum_of_shares']))


if __name__ == '__main__':
    main()
