#!/usr/bin/env python3
"""Grid convergence of a WAP run's results over a sequence of resolutions (issue 14, item 1:
"until mean C_T changes by less than 3 % and theta0 by less than 2 % on the last refinement").

Each RUN is a finished run directory of the same case at another resolution (metrics.json with
"cells", and timeseries.csv for the pitch-amplitude readings). The runs are ordered by their
cell count N; the representative spacing is h = N^(-1/2) (two dimensions), so a refinement
ratio is r = h_coarse / h_fine whatever the grid's shape.

For every quantity it prints the value on each grid, the change of each refinement relative to
the coarser grid (the convention of docs/validation.md), and whether the last change is within
its tolerance. With three or more grids it also applies the procedure of Celik et al. (2008,
J. Fluids Eng. 130, 078001) to the three finest: the observed order p from the fixed-point
iteration that allows unequal ratios r21 != r32, the Richardson-extrapolated value and the fine
grid's convergence index GCI = 1.25 e_a / (r21^p - 1). Where the last two changes have opposite
signs the convergence is oscillatory and no order is claimed; where p comes out below 0.5 or
above 6 it is printed but marked, because an extrapolation with it means little.

Quantities: CT_mean (metrics.json), theta0 (the paper's reading, metrics.json) and, where
timeseries.csv exists, theta0_oscillation and theta0_rms (scripts/pitch_amplitude_readings.py).

Usage: grid_convergence.py [--tol KEY=FRACTION ...] [--json] RUN RUN [RUN ...]
Defaults: --tol CT_mean=0.03 --tol theta0_oscillation=0.02 --tol theta0=0.02.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pitch_amplitude_readings  # noqa: E402
import run_files  # noqa: E402

QUANTITIES = ['CT_mean', 'theta0', 'theta0_oscillation', 'theta0_rms']
DEFAULT_TOL = {'CT_mean': 0.03, 'theta0': 0.02, 'theta0_oscillation': 0.02}


def read_run(run):
    m = run_files.read_metrics(run, positive=('cells',))
    values = {'CT_mean': m.get('CT_mean'), 'theta0': m.get('theta0')}
    if os.path.exists(os.path.join(run, 'timeseries.csv')):
        r = pitch_amplitude_readings.readings(run)
        values['theta0_oscillation'] = r['theta0_oscillation']
        values['theta0_rms'] = r['theta0_rms']
    values = {k: float(v) for k, v in values.items() if isinstance(v, (int, float))}
    cells = float(m['cells'])
    return {'run': run, 'cells': cells, 'h': cells ** -0.5, 'values': values}


def observed_order(f1, f2, f3, r21, r32):
    """Celik et al. (2008) on the three finest grids, 1 the finest. Returns a dict."""
    e21, e32 = f2 - f1, f3 - f2
    out = {'r21': r21, 'r32': r32}
    if e21 == 0 or e32 == 0:
        out['kind'] = 'exact' if e21 == 0 else 'undetermined'
        return out
    ratio = e32 / e21
    s = 1.0 if ratio > 0 else -1.0
    if s < 0:
        out['kind'] = 'oscillatory'
        return out
    p = abs(math.log(abs(ratio))) / math.log(r21)
    for _ in range(200):
        try:
            q = math.log((r21 ** p - s) / (r32 ** p - s))
        except (ValueError, ZeroDivisionError, OverflowError):
            out['kind'] = 'undetermined'
            return out
        p_new = abs(math.log(abs(ratio)) + q) / math.log(r21)
        if abs(p_new - p) < 1e-12:
            p = p_new
            break
        p = p_new
    else:
        out['kind'] = 'undetermined'
        return out
    out['p'] = p
    out['kind'] = 'monotone' if 0.5 <= p <= 6.0 else 'monotone, order outside [0.5, 6]'
    rp = r21 ** p
    out['extrapolated'] = (rp * f1 - f2) / (rp - 1.0)
    out['gci_fine'] = 1.25 * abs((f1 - f2) / f1) / (rp - 1.0)
    return out


def analyse(runs, tol):
    runs = sorted(runs, key=lambda r: r['cells'])
    result = {'grids': [{'run': r['run'], 'cells': int(r['cells'])} for r in runs],
              'quantities': {}}
    for q in QUANTITIES:
        if not all(q in r['values'] for r in runs):
            continue
        f = [r['values'][q] for r in runs]
        changes = [(f[i + 1] - f[i]) / f[i] if f[i] != 0 else float('nan')
                   for i in range(len(f) - 1)]
        entry = {'values': f, 'changes': changes}
        if q in tol and changes:
            entry['tolerance'] = tol[q]
            entry['last_change_within'] = abs(changes[-1]) < tol[q]
        if len(runs) >= 3:
            a, b, c = runs[-1], runs[-2], runs[-3]
            entry['celik'] = observed_order(f[-1], f[-2], f[-3], b['h'] / a['h'], c['h'] / b['h'])
        result['quantities'][q] = entry
    return result


def markdown(result):
    g = result['grids']
    lines = ['| quantity | ' + ' | '.join('%d cells' % x['cells'] for x in g) +
             ' | changes | last within | observed p | extrapolated | GCI fine |',
             '|---|' + '---|' * (len(g) + 5)]
    for q, e in result['quantities'].items():
        ch = ', '.join('%+.1f %%' % (100 * c) for c in e['changes'])
        within = ''
        if 'tolerance' in e:
            within = '%s (%.0f %%)' % ('yes' if e['last_change_within'] else 'no',
                                       100 * e['tolerance'])
        cel = e.get('celik', {})
        p = cel.get('kind', '')
        if 'p' in cel:
            p = '%.2f (%s)' % (cel['p'], cel['kind'])
        ext = '%.4g' % cel['extrapolated'] if 'extrapolated' in cel else ''
        gci = '%.1f %%' % (100 * cel['gci_fine']) if 'gci_fine' in cel else ''
        lines.append('| %s | %s | %s | %s | %s | %s | %s |' % (
            q, ' | '.join('%.4g' % v for v in e['values']), ch, within, p, ext, gci))
    return '\n'.join(lines)


def tolerance(text):
    key, _, value = text.partition('=')
    try:
        fraction = float(value)
    except ValueError:
        fraction = -1.0
    if key not in QUANTITIES or not 0 < fraction < 1:
        raise argparse.ArgumentTypeError('%s: KEY one of %s, FRACTION in (0, 1)'
                                         % (text, ', '.join(QUANTITIES)))
    return key, fraction


def main(argv):
    ap = argparse.ArgumentParser(description='Grid convergence of a run sequence (see the '
                                 'module docstring).')
    ap.add_argument('runs', nargs='+', metavar='RUN')
    ap.add_argument('--tol', type=tolerance, action='append', default=[],
                    metavar='KEY=FRACTION')
    ap.add_argument('--json', action='store_true')
    args = ap.parse_args(argv)
    if len(args.runs) < 2:
        ap.error('a sequence needs at least two runs')
    tol = dict(DEFAULT_TOL, **dict(args.tol))
    try:
        data = [read_run(r) for r in args.runs]
    except (OSError, KeyError, ValueError) as err:
        sys.exit('grid_convergence.py: %s' % err)
    cells = [d['cells'] for d in data]
    if len(set(cells)) != len(cells):
        sys.exit('grid_convergence.py: two runs have the same number of cells; a sequence needs '
                 'a different resolution for each run')
    result = analyse(data, tol)
    print(json.dumps(result, indent=2) if args.json else markdown(result))


if __name__ == '__main__':
    main(sys.argv[1:])
