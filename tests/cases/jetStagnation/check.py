"""Steady 2D slot jet on an immersed plate: stagnation pressure.

Slot b = 10 mm, U = 1 m/s (uniform), nu = 1e-4 (Re = 100), standoff 3 b
(inside the potential core), the top around the slot open to the ambient
(p0 = 0), side outlets p = 0. The plate (y < 0.01, the whole width) is an
immersed body (alphaSolid = 1, Usolid = 0). Bernoulli along the axis:
    p_stagnation = p_ambient + 1/2 rho U^2 = 0.5 m2/s2 (kinematic)
measured in the first fluid cell above the plate on the axis.
Mesh: 128 x 64 = 8192 cells of 0.625 mm (16 across the slot);
600 steps of 0.5 ms (Courant number 0.8), penaltyFactor 10.
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import last_match, checks, probes

run = sys.argv[1]
c = checks('jetStagnation')
U, rho = 1.0, 1.0

rows = probes(run, 'p')
t = [r[0] for r in rows]
pStag = [r[1] for r in rows]
c.close('stagnationPressure', pStag[-1], 0.5*rho*U**2, 0.10, unit=' m2/s2')

# Steady: the last 0.05 s
i0 = next(i for i, ti in enumerate(t) if ti >= t[-1] - 0.05)
drift = max(abs(p - pStag[-1]) for p in pStag[i0:])/pStag[-1]
c.true('steadyState', drift <= 0.01,
       f'max |p(t) - p(end)|/p(end) over the last 0.05 s = {drift:.3g} (tol 0.01)')

log = os.path.join(run, 'log.setImmersedBody')
err = last_match(log, r'conservation: relative error = ([-+0-9.eE]+)')
c.true('plateConservation', abs(err) <= 5e-3,
       f'|sum(alphaSolid V) - V_plate|/V_plate = {abs(err):.3g} (tol 0.005)')

slip = last_match(os.path.join(run, 'log.ibPimpleFoam'),
                  r'max \|Usolid - U\| in the solid \(alphaSolid > 0.99\) = ([-+0-9.eE]+)')
c.true('penaltySlip', slip/U <= 0.05,
       f'max |Usolid - U| in the plate / U = {slip/U:.3g} (tol 0.05)')
c.exit()
