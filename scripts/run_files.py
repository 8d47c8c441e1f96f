"""Reading a finished wap run directory (docs/run.md, "The run directory"): its metrics.json and the
columns of its timeseries.csv, with errors that name the file and the key. Shared by the
scripts that read runs (grid_convergence.py, member_divergence.py, pitch_amplitude_readings.py)
so that they agree on what a usable run is.

Errors are raised as RunFileError (a ValueError) whose text starts with the file's path; each
script prefixes its own name and exits.
"""
import json
import math
import os


class RunFileError(ValueError):
    pass


def read_metrics(run, numbers=(), positive=()):
    """metrics.json of RUN as a dict. Only a finished run counts (a missing "status" is taken
    as finished, as older runs wrote none). Every key in NUMBERS must hold a number and every
    key in POSITIVE a positive number."""
    path = os.path.join(run, 'metrics.json')
    try:
        with open(path) as fh:
            m = json.load(fh)
    except (OSError, ValueError) as err:
        raise RunFileError('%s: %s' % (path, err))
    if not isinstance(m, dict):
        raise RunFileError('%s: not a JSON object' % path)
    if m.get('status', 'finished') != 'finished':
        raise RunFileError('%s: status "%s"; only finished runs count' % (path, m.get('status')))
    for key in tuple(numbers) + tuple(positive):
        value = m.get(key)
        # bool is an int in Python, and true is not a number of cells
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            raise RunFileError('%s: key "%s" must be a number' % (path, key))
        if key in positive and not value > 0:
            raise RunFileError('%s: key "%s" must be a positive number, not %g'
                               % (path, key, value))
    return m


def averaging_window(metrics):
    """[t0, t1] of the averaging period: after the transient, n_cycles periods of T."""
    t0 = float(metrics['transient'])
    return t0, t0 + int(metrics.get('n_cycles', 1)) * float(metrics['period'])


def read_columns(run, columns, window=None):
    """The named COLUMNS of RUN/timeseries.csv as lists of floats, in the file's order, keeping
    the rows with WINDOW[0] <= t <= WINDOW[1] when a window is given. Rows shorter than the
    header (a run stopped while writing) are left out; the times must increase through the
    whole file, inside the window or not."""
    path = os.path.join(run, 'timeseries.csv')
    columns = tuple(c for c in columns if c != 't')
    try:
        with open(path) as fh:
            head = fh.readline().strip().split(',')
            missing = [c for c in ('t',) + columns if c not in head]
            if missing:
                raise RunFileError('%s: no "%s" column in its header' % (path, missing[0]))
            it = head.index('t')
            idx = [head.index(c) for c in columns]
            out = {c: [] for c in ('t',) + columns}
            last = -math.inf
            for number, line in enumerate(fh, start=2):
                cells = line.strip().split(',')
                if len(cells) < len(head):
                    continue
                try:
                    t = float(cells[it])
                    values = [float(cells[i]) for i in idx]
                except ValueError as err:
                    raise RunFileError('%s: line %d: %s' % (path, number, err))
                if not t > last:
                    raise RunFileError('%s: line %d: t = %g does not increase' % (path, number, t))
                last = t
                if window is not None and not window[0] <= t <= window[1]:
                    continue
                out['t'].append(t)
                for c, v in zip(columns, values):
                    out[c].append(v)
    except OSError as err:
        raise RunFileError('%s: %s' % (path, err))
    return out
