#!/usr/bin/env python3
"""Readings of the pitch amplitude theta0 of a WAP run (issue 14, item 3: "the theta0
definition"), over each run's averaging window (after its transient, in periods of T):

  paper       (max - min) / 2 of theta within each period T, averaged over the periods: the
              paper's equation (crest to trough over the reconstruction period T = 37.5), and
              what wap's metrics.json calls theta0 -- printed from both, as a check;
  oscillation (max - min) / 2 within each pitch oscillation (between successive up-crossings of
              theta's mean), averaged over the oscillations: "cycle" read as one oscillation
              of the foil rather than one period of the sea;
  rms         sqrt(2) * rms(theta - mean): the amplitude of a sinusoid of the same energy.

The mean C_T does not depend on the reading; only theta0, and so its comparison with the LEV
model's theta0,opt, does.

Usage: pitch_amplitude_readings.py RUN [RUN...]   (prints one row per run, CSV)
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_files  # noqa: E402


def readings(run):
    m = run_files.read_metrics(run, numbers=('period', 'transient'))
    T = m['period']
    t0, t1 = run_files.averaging_window(m)
    n = int(m.get('n_cycles', 1))
    cols = run_files.read_columns(run, ('theta',), window=(t0, t1))
    t, th = cols['t'], cols['theta']
    if len(t) < 10:
        raise ValueError('%s: no samples in its averaging window [%g, %g]' % (run, t0, t1))
    per_period = []
    for k in range(n):
        seg = [x for tt, x in zip(t, th) if t0 + k * T <= tt <= t0 + (k + 1) * T]
        per_period.append(0.5 * (max(seg) - min(seg)))
    mean = sum(th) / len(th)
    rms = math.sqrt(sum((x - mean) ** 2 for x in th) / len(th))
    ups = [i for i in range(1, len(th)) if th[i - 1] < mean <= th[i]]
    osc = [0.5 * (max(th[a:b]) - min(th[a:b])) for a, b in zip(ups, ups[1:])]
    return {
        'run': run,
        'CT_mean': m.get('CT_mean', float('nan')),
        'theta0_metrics': m.get('theta0', float('nan')),
        'theta0_paper': sum(per_period) / len(per_period),
        'theta0_oscillation': sum(osc) / len(osc) if osc else float('nan'),
        'oscillations': len(osc),
        'theta0_rms': math.sqrt(2.0) * rms,
        'lev_theta0_opt': m.get('lev_theta0_opt', float('nan')),
    }


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    keys = ['run', 'CT_mean', 'theta0_metrics', 'theta0_paper', 'theta0_oscillation',
            'oscillations', 'theta0_rms', 'lev_theta0_opt']
    print(','.join(keys))
    for run in sys.argv[1:]:
        try:
            r = readings(run)
        except (OSError, KeyError, ValueError) as err:
            sys.exit('pitch_amplitude_readings.py: %s' % err)
        print(','.join(r[k] if isinstance(r[k], str) else ('%.4g' % r[k]) for k in keys))


if __name__ == '__main__':
    main()
