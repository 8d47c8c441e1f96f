#!/usr/bin/env python3
"""The stability limit of the O-grid's koren3 scheme under Adams-Bashforth 2, measured.

koren3 is nonlinear (Koren's limiter on the kappa = 1/3 face value), so the von Neumann scan
that fixes the unlimited schemes' limits (tests/flow/test_ogrid.cpp) does not apply to it.
This runs the scheme as solver/flow/ogrid_flow.cpp writes it (face value
up + 0.5 sign(d_up) min(2|d_down|, (|d_up| + 2|d_down|)/3, 2|d_up|) where d_up d_down > 0,
else the upwind value), on periodic 1D and 2D advection with AB2 steps, from rough and smooth
starts, at a sequence of CFL numbers (in 2D the sum over both directions, at two splits),
and prints the largest |u| seen: bounded (<= the initial maximum: no new extrema), an
overshoot, or inf (blew up). The unlimited third-order scheme is run beside it as a check of
the method (its linear limit is 0.58).

Usage: koren3_ab2_limit.py        (about a minute)
"""
import numpy as np


def face(u, axis, limited=True):
    """Face value at i+1/2 for flow towards +axis."""
    m1, c, p1 = np.roll(u, 1, axis), u, np.roll(u, -1, axis)
    d_up, d_down = c - m1, p1 - c
    if not limited:
        return c + (d_up + 2 * d_down) / 6
    a, b = np.abs(d_up), np.abs(d_down)
    slope = np.minimum(np.minimum(2 * b, (a + 2 * b) / 3), 2 * a)
    return c + np.where(d_up * d_down > 0, 0.5, 0.0) * np.copysign(slope, d_up)


def rhs(u, cfls, limited):
    r = np.zeros_like(u)
    for axis, c in enumerate(cfls):
        f = face(u, axis, limited)
        r -= c * (f - np.roll(f, 1, axis))
    return r


def peak(u0, cfls, transits, limited=True):
    u = u0.copy()
    r_old = rhs(u, cfls, limited)
    u = u + r_old  # a forward-Euler start
    worst = 0.0
    for _ in range(int(transits * u0.shape[0] / max(cfls))):
        r = rhs(u, cfls, limited)
        u = u + 1.5 * r - 0.5 * r_old
        r_old = r
        worst = max(worst, float(np.abs(u).max()))
        if not np.isfinite(worst) or worst > 1e6:
            return np.inf
    return worst


def main():
    rng = np.random.default_rng(17)
    n = 256
    x = np.arange(n) / n
    starts = {
        "square": np.where((x > 0.25) & (x < 0.6), 1.0, 0.0),
        "noise": rng.uniform(-1, 1, n),
        "sine": np.sin(2 * np.pi * x) + 0.5 * np.sin(14 * np.pi * x),
    }
    print("1D, 40 transits; largest |u| (initial: square 1, noise 1, sine 1.40)")
    print("cfl    " + "".join(f"{k:>10}" for k in starts) + "   unlimited/noise")
    for cfl in [0.35, 0.40, 0.45, 0.50, 0.55, 0.58, 0.62]:
        row = [peak(u0, [cfl], 40) for u0 in starts.values()]
        plain = peak(starts["noise"], [cfl], 40, limited=False)
        print(f"{cfl:.2f} " + "".join(f"{v:10.4g}" for v in row) + f"   {plain:10.4g}")
    m = 64
    X, Y = np.meshgrid(np.arange(m) / m, np.arange(m) / m, indexing="ij")
    square = np.where((abs(X - 0.4) < 0.2) & (abs(Y - 0.5) < 0.15), 1.0, 0.0)
    noise = rng.uniform(-1, 1, (m, m))
    print("2D, 20 transits; CFL summed over both directions; largest |u| (initial 1)")
    for split in [0.5, 0.25]:
        for cfl in [0.40, 0.45, 0.50, 0.55]:
            cfls = [cfl * split, cfl * (1 - split)]
            print(f"split {split:.2f} cfl {cfl:.2f}: square {peak(square, cfls, 20):.4g}, "
                  f"noise {peak(noise, cfls, 20):.4g}")


if __name__ == "__main__":
    main()
