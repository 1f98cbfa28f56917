"""Plane Poiseuille flow: ibPimpleFoam against the analytic profile and
against stock pimpleFoam on the same case.

Analytic (channel height H, mean velocity Ubar, viscosity nu):
    u(y) = 6 Ubar (y/H)(1 - y/H),   dp/dx = 12 nu Ubar / H^2
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import read_internal_field, last_match, checks

ib, stock = sys.argv[1], sys.argv[2]
H, Ubar, nu, nCells = 1.0, 1.0, 0.1, 40
c = checks('poiseuille')

U = read_internal_field(os.path.join(ib, '8', 'U'))
y = [(i + 0.5) * H / nCells for i in range(nCells)]
exact = [6 * Ubar * yi / H * (1 - yi / H) for yi in y]
err = max(abs(u[0] - e) for u, e in zip(U, exact)) / max(exact)
c.true('profile', err < 5e-3,
       f'max |u - u_exact| / u_max = {err:.3g} over {nCells} cells (tol 5e-3)')

gradP = last_match(os.path.join(ib, 'log.ibPimpleFoam'),
                   r'pressure gradient = ([-+0-9.eE]+)')
c.close('pressureGradient', gradP, 12 * nu * Ubar / H**2, 5e-3)

Us = read_internal_field(os.path.join(stock, '8', 'U'))
diff = max(abs(a[0] - b[0]) for a, b in zip(U, Us))
c.true('sameAsPimpleFoam', diff <= 1e-12,
       f'max |U_ib - U_pimpleFoam| = {diff:.3g} m/s (tol 1e-12)')
c.exit()
