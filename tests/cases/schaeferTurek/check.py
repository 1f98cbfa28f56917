"""Schaefer-Turek 2D-1 (Re = 20) with an immersed cylinder, and the
conservation of the solid -> fluid mapping.

Benchmark (Schaefer & Turek 1996, 2D-1): channel 2.2 x 0.41 m, cylinder
D = 0.1 at (0.2, 0.2), parabolic inflow Um = 0.3 m/s, nu = 1e-3, rho = 1:
    cD = 2 F_D/(rho Ubar^2 D) = 5.5795,  Ubar = 2/3 Um = 0.2 m/s
    dp = p(0.15, 0.2) - p(0.25, 0.2) = 0.11752 (kinematic = Pa at rho 1)
F_D: the momentum-exchange force logged by ibPimpleFoam (per metre).
Mesh: 23000 cells, 40 cells across D (h = 2.5 mm) in the box
[0.13, 0.27]^2, graded to 40 mm at the outlet; steady state by 600 steps
of 5 ms (Courant number 1), penaltyFactor 100.
"""
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import read_internal_field, last_match, checks, probes

run = sys.argv[1]
c = checks('schaeferTurek')
rho, Um, D = 1.0, 0.3, 0.1
Ubar = 2*Um/3

# Conservation of the mapping: sum(alphaSolid V) vs the solid's volume
for label, log, tol in (
        ('circleConservation', 'ib/log.setImmersedBody', 5e-3),
        ('translatedCircleConservation', 'translated/log.setImmersedBody', 5e-3),
        ('sphereConservation', 'mesh3D/log.setImmersedBody.sphere', 5e-3),
        ('boxConservation', 'mesh3D/log.setImmersedBody.box', 5e-3)):
    path = os.path.join(run, log)
    err = last_match(path, r'conservation: relative error = ([-+0-9.eE]+)')
    out = last_match(path, r'outside the mesh = ([-+0-9.eE]+)')
    solid = last_match(path, r'solid volume = ([-+0-9.eE]+)')
    c.true(label, abs(err) <= tol,
           f'|sum(alphaSolid V) - V_solid|/V_solid = {abs(err):.3g} '
           f'(tol {tol:g}; outside the mesh {abs(out)/solid:.2g})')

# The translated circle and the box move rigidly: Usolid is their velocity
for label, field, alpha, v in (
        ('translatedCircleUsolid', 'translated/0/Usolid',
         'translated/0/alphaSolid', (0.1, -0.05, 0)),
        ('boxUsolid', 'mesh3D/0/Usolid.box', 'mesh3D/0/alphaSolid',
         (0.3, 0.2, -0.1))):
    Us = read_internal_field(os.path.join(run, field))
    a = read_internal_field(os.path.join(run, alpha))
    err = max(max(abs(u[i] - v[i]) for i in range(3))
              for u, ai in zip(Us, a) if ai > 0)
    c.true(label, err <= 1e-10,
           f'max |Usolid - u_rigid| = {err:.3g} m/s (tol 1e-10)')

# Drag and pressure difference at steady state
log = os.path.join(run, 'ib', 'log.ibPimpleFoam')
text = open(log).read()
Fx = [float(f) for f in re.findall(r'force = \(([-+0-9.eE]+) ', text)]
cD = [2*f/(rho*Ubar**2*D) for f in Fx]
c.close('dragCoefficient', cD[-1], 5.5795, 0.05)
drift = abs(cD[-1] - cD[-101])/cD[-1]
c.true('steadyState', drift <= 5e-3,
       f'|cD(t) - cD(t - 0.5 s)|/cD = {drift:.3g} (tol 5e-3)')

last = probes(os.path.join(run, 'ib'), 'p')[-1]
dp = last[1] - last[2]
c.close('pressureDifference', dp, 0.11752, 0.05, unit=' m2/s2')

# Eq. (4)-(5): the penalty drives U to Usolid; div(u_hat) stays small
slip = last_match(log, r'max \|Usolid - U\| in the solid \(alphaSolid > 0.99\) = ([-+0-9.eE]+)')
c.true('penaltySlip', slip/Um <= 0.01,
       f'max |Usolid - U| in the solid / Um = {slip/Um:.3g} (tol 0.01)')
divMean = last_match(log, r'div\(u_hat\) max = [-+0-9.eE]+, volume average = ([-+0-9.eE]+)')
divMax = last_match(log, r'div\(u_hat\) max = ([-+0-9.eE]+)')
c.true('continuityUhat', divMean*D/Ubar <= 1e-3,
       f'mean |div(u_hat)| D/Ubar = {divMean*D/Ubar:.3g} (tol 1e-3; '
       f'max {divMax*D/Ubar:.3g}, in the interface cells)')
c.exit()
