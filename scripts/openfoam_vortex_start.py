#!/usr/bin/env python3
"""Put wap's `[vortex]` initial flow into an OpenFOAM case: U = (U_inf, 0) plus a Lamb-Oseen
vortex at every cell centre of CASE/0/U, so that the reference starts from the flow a wap case
with the same `[vortex]` keys starts from (cases/validation/vortex_wall.toml; docs/validation.md,
"Twenty-ninth session").

The vortex's azimuthal velocity is G / (2 pi r) (1 - exp(-r^2 / r0^2)): vorticity
G / (pi r0^2) exp(-r^2 / r0^2), counter-clockwise for G > 0, as wap's `vortex.circulation` and
`vortex.radius`. Neither solver's start satisfies the wall conditions: OpenFOAM's first pressure
solve removes the flow through the wall (wap solves the streamfunction with the wall for its
vorticity, the same potential-flow correction), and both make the no-slip layer in their first
steps.

The cell centres come from `postProcess -func writeCellCentres -time 0` with the case's
writeFormat ascii (CASE/0/C). Coordinates are OpenFOAM's: the peers' make_replay_case.py puts
the nose at x = 0, wap's lab frame at x = -pivot, so a wap vortex at x is at x + pivot here.

Usage:
  openfoam_vortex_start.py CASE --x X --y Y --circulation G --radius R0 [--u-inf 1]
"""
import argparse
import math
import re
import sys

import foam_ascii

UNIFORM = re.compile(r'internalField\s+uniform\s+\([^)]*\)\s*;')


def cell_centres(path):
    try:
        points = foam_ascii.internal_field(
            path, ' (run postProcess -func writeCellCentres -time 0 with writeFormat ascii)')
    except foam_ascii.FoamFormatError as e:
        sys.exit(str(e))
    if not points or not all(isinstance(p, tuple) and len(p) >= 2 for p in points):
        sys.exit(f'{path}: its internalField is not a list of vectors')
    return [p[:2] for p in points]


def velocity(x, y, a):
    dx, dy = x - a.x, y - a.y
    r2 = dx * dx + dy * dy
    if r2 == 0.0:
        return a.u_inf, 0.0
    f = a.circulation / (2.0 * math.pi * r2) * (1.0 - math.exp(-r2 / (a.radius * a.radius)))
    return a.u_inf - f * dy, f * dx


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('case')
    ap.add_argument('--x', type=float, required=True)
    ap.add_argument('--y', type=float, required=True)
    ap.add_argument('--circulation', type=float, required=True)
    ap.add_argument('--radius', type=float, required=True)
    ap.add_argument('--u-inf', type=float, default=1.0)
    a = ap.parse_args()
    if not a.radius > 0:
        sys.exit(f'--radius: {a.radius} is not positive')
    centres = cell_centres(f'{a.case}/0/C')
    u_path = f'{a.case}/0/U'
    try:
        foam_ascii.write_internal_vectors(u_path, UNIFORM, [velocity(x, y, a) for x, y in centres],
                                          'its internalField is not uniform (already written?)')
    except foam_ascii.FoamFormatError as e:
        sys.exit(str(e))
    print(f'{u_path}: {len(centres)} cells, vortex {a.circulation:g} at ({a.x:g}, {a.y:g}), '
          f'r0 {a.radius:g}')


if __name__ == '__main__':
    main()
