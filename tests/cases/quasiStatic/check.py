"""Quasi-static column under its own weight (plane strain, W 2 mm, H 10 mm,
rho 2000 kg/m^3, Gildehaus E 19.5 GPa, elastic joints, rollers at the
bottom and on the left side), gravity a Function1 table 0 -> 1e4 m/s^2
over 10 us, two load levels of 5 us.

Exact: sigma_yy = -rho g (H - y), sigma_xx = sigma_xy = 0 (the rollers
leave the column free to widen); the bottom reaction is the weight
rho g H W per metre.

Checks, at each level (g = 5e3 and 1e4 m/s^2: the table's values):
- weight_<t>: the bottom reaction against rho g H W, 1e-3 relative
  (measured 8e-5, the relaxation's tolerance being 1e-5 of the force
  norms; the same ramp run dynamically gives 151 and 465 N/m against 200
  and 400: -25 % and +16 %, the column ringing with its period 4H/c ~ 12
  us);
- stress_<t>: the elements' sigma_yy against the exact value at their
  centroids (a constant-strain element carries a linear field's mean
  exactly), in 5 bins of y: every bin within 0.5 % of rho g H (measured
  0.03 %); sigma_xx within 0.5 % of rho g H (measured 0.18 %);
- energyBalance: |balance| <= 0.1 % of the external work (the loads' and
  the constraints' work along the static path).
"""
import glob
import os
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', '..', 'lib'))
from foamCase import checks, rows, series
import fdemCase
import numpy as np

run = sys.argv[1]
case = os.path.join(run, 'column')
c = checks('quasiStatic')
W, H, rho = 2e-3, 1e-2, 2000.0

loads = rows(case, 'loads')
frames = [f for _, f in series(case)]
for row, frame, g in zip(loads, frames[1:], (5e3, 1e4)):
    weight = rho * g * H * W
    c.close(f'weight_{row["Time"]:.3g}', row['bottom_Fy'], weight, 1e-3, unit=' N/m')
    grid = fdemCase.read_vtu(frame)
    cen = fdemCase.reference_points(grid)[fdemCase.simplices(grid)].mean(axis=1)
    syy, sxx = fdemCase.component('yy', grid), fdemCase.component('xx', grid)
    exact = -rho * g * (H - cen[:, 1])
    scale = rho * g * H
    bins = np.linspace(0, H, 6)
    worst = 0
    for b in range(5):
        m = (cen[:, 1] >= bins[b]) & (cen[:, 1] < bins[b + 1])
        worst = max(worst, abs(np.mean(syy[m]) - np.mean(exact[m])) / scale)
    sx = float(np.max(np.abs([np.mean(sxx[(cen[:, 1] >= bins[b]) & (cen[:, 1] < bins[b + 1])])
                              for b in range(5)]))) / scale
    c.true(f'stress_{row["Time"]:.3g}', worst <= 0.005 and sx <= 0.005,
           f'g = {g:g} m/s^2: sigma_yy per bin within {worst:.4f} of rho g H = {scale:.4g} Pa '
           f'(tol 0.005), |sigma_xx| {sx:.4f} (tol 0.005)')

e = rows(case, 'energy')[-1]
c.true('energyBalance', abs(e['balance']) <= 1e-3 * abs(e['external']),
       f'balance {e["balance"]:.3g} J vs external work {e["external"]:.4g} J (tol 0.1 %)')
c.exit()
