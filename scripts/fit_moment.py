#!/usr/bin/env python3
"""Fits C_M(t) = a sin(w t) + b cos(w t) + c over each whole period of a harmonic pitch run
(motion angle = A sin(w t)) and prints the added inertia a / (A w^2) and the damping
-b / (A w) per period. Usage: fit_moment.py TIMESERIES.csv AMPLITUDE FREQUENCY"""
import csv
import math
import sys


def solve3(m, v):
    """Gauss-Jordan on a 3x3 normal matrix (well conditioned over whole periods)."""
    a = [row[:] + [x] for row, x in zip(m, v)]
    for i in range(3):
        p = a[i][i]
        a[i] = [x / p for x in a[i]]
        for r in range(3):
            if r != i:
                q = a[r][i]
                a[r] = [x - q * y for x, y in zip(a[r], a[i])]
    return [row[3] for row in a]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, amp, freq = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    w = 2 * math.pi * freq
    rows = [(float(r["t"]), float(r["CM"])) for r in csv.DictReader(open(path))]
    period = 1 / freq
    for k in range(int(rows[-1][0] / period)):
        m = [[0.0] * 3 for _ in range(3)]
        v = [0.0] * 3
        for t, cm in rows:
            if k * period <= t < (k + 1) * period:
                x = (math.sin(w * t), math.cos(w * t), 1.0)
                for i in range(3):
                    v[i] += x[i] * cm
                    for j in range(3):
                        m[i][j] += x[i] * x[j]
        a, b, _ = solve3(m, v)
        print(f"period {k + 1}: added inertia {a / (amp * w * w):.4f}, damping {-b / (amp * w):.4f}")


if __name__ == "__main__":
    main()
