"""Confinement: in-situ stress in equilibrium, and Skempton's B.

Cases (run by Alltest under tests/run/confinement/):
- block2D: 2D plane-strain block, initialStress (xx, yy, zz) = -(30, 10, 10)
  MPa, boundary pressures 30 MPa (x faces), 10 MPa (y faces), no ramp;
- box3D: the same in 3D (true triaxial 30:10:10 MPa, 10 MPa on z faces);
- disc2D: disc, radial pressure 5 MPa on the rim, in-plane -5 MPa, cohesive
  joints;
each after 100 us (thousands of solid steps, ~50 P-wave transits): max
nodal speed <= 1e-7 m/s (an unbalanced load of 30 MPa would give
sigma/(rho c_p) ~ 4 m/s; round-off leaves ~3e-9 m/s) and max displacement
<= 1e-12 m (the elastic
scale of the sample, sigma L/E, is 1.5e-5 m: 7 orders below), element
stress = initialStress within 1e-6 of the largest in-situ magnitude.
- skempton: undrained (biotUndrained, B = 0.8) 3D box, boundary pressures
  8, 5, 2 MPa (mean 5 MPa), ramped, damped to rest: pore pressure rise
  p - p0 against B times the mean total stress, per element and against
  the applied mean 5 MPa: 1 %.
- badB: B = 1.5 refused (non-zero exit, the message names the entry, the
  value and the allowed range).
"""
import glob
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, read_vtu  # noqa: E402
from foamCase import last_vtu as last_file  # noqa: E402

run = sys.argv[1]
c = checks('confinement')


def last_vtu(case):
    return read_vtu(last_file(case))


def field(g, name, cell=True):
    d = g.GetCellData() if cell else g.GetPointData()
    a = vtk_to_numpy(d.GetArray(name))
    if a.ndim == 2 and a.shape[1] == 9:      # tensor: to xx yy zz xy yz xz
        a = a[:, [0, 4, 8, 1, 5, 2]]
    return a


# Equilibrium cases: name, in-situ stress (xx yy zz xy yz xz) [Pa]
insitu = {
    'block2D': np.array([-30e6, -10e6, -10e6, 0, 0, 0]),
    'box3D': np.array([-30e6, -10e6, -10e6, 0, 0, 0]),
    'disc2D': np.array([-5e6, -5e6, 0, 0, 0, 0]),
}
vTol, uTol, sTol = 1e-7, 1e-12, 1e-6
for name, s0 in insitu.items():
    g = last_vtu(os.path.join(run, name))
    v = np.linalg.norm(field(g, 'velocity', False), axis=1).max()
    u = np.linalg.norm(field(g, 'displacement', False), axis=1).max()
    sig = field(g, 'stress')                 # xx yy zz xy yz xz
    ref = np.abs(s0).max()
    err = np.abs(sig - s0).max()/ref
    n = g.GetNumberOfCells()
    c.true(f'{name}.speed', v <= vTol,
           f'max nodal speed {v:.3g} m/s after 100 us, {n} elements (<= {vTol:g})')
    c.true(f'{name}.displacement', u <= uTol,
           f'max displacement {u:.3g} m (<= {uTol:g}; sigma L/E = 1.5e-5 m)')
    c.true(f'{name}.stress', err <= sTol,
           f'max |sigma - sigma0|/{ref/1e6:g} MPa = {err:.3g} over {n} elements '
           f'(<= {sTol:g})')

# Skempton: p - p0 = B sigma_mean (compression positive)
B, p0, Pmean = 0.8, 0.1e6, (8e6 + 5e6 + 2e6)/3
g = last_vtu(os.path.join(run, 'skempton'))
p = field(g, 'porePressure')
sig = field(g, 'stress')
smean = -(sig[:, 0] + sig[:, 1] + sig[:, 2])/3
dp = p - p0
elemErr = np.abs(dp - B*smean).max()/(B*Pmean)
c.true('skempton.elementwise', elemErr <= 0.01,
       f'max |(p - p0) - B sigma_mean|/(B 5 MPa) = {elemErr:.3g} over '
       f'{len(p)} elements (tol 0.01)')
c.close('skempton.mean', dp.mean(), B*Pmean, 0.01, unit=' Pa')
v = np.linalg.norm(field(g, 'velocity', False), axis=1).max()
c.true('skempton.atRest', v < 1e-4,
       f'max nodal speed {v:.3g} m/s at the end (< 1e-4: static)')

# Bad input
bad = os.path.join(run, 'badB')
status = int(open(os.path.join(bad, 'exitStatus')).read())
log = open(os.path.join(bad, 'log.fdemSolidFoam')).read()
ok = status != 0 and "'B' = 1.5" in log and '0 < B <= 1' in log \
    and 'FOAM FATAL IO ERROR' in log
c.true('badBRefused', ok,
       f'B = 1.5: exit status {status}; FatalIOError names entry, value, '
       f'allowed range: {ok}')
c.exit()
