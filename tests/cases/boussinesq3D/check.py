"""boussinesq3D: the tetrahedral FDEM under a uniform circular load p on
a half-space (Boussinesq; Johnson, Contact Mechanics, 3.4), static:

    axis:     sigma_zz(z) = -p (1 - z^3/(a^2 + z^2)^(3/2))
    surface:  sigma_rr(r) = (1 - 2 nu) p a^2/(2 r^2)     (r > a, tension)

The stress is the one recovered at the mesh's vertices (the volume-
weighted mean of the tensors of the elements sharing a vertex), as
summary.py takes it for the water jets' margins.

- axisStress: max |sigma_zz - Boussinesq| over the axis vertices within
  z <= 4 a, below 0.1 p (the mesh: 4 elements across a; the body is
  10 a x 10 a, not a half-space: a few % of p at z = 4 a);
- surfaceTension: the mean sigma_rr of the top vertices with 2 a < r <
  3 a within 15 % of the mean of Boussinesq's at the same vertices (the
  vertices scatter by ~0.2 MPa, 0.02 p, each; measured 7.1 % at 20 us, 4.5 %
  at 40 us);
- static: kinetic energy below 1e-3 of the elastic at the end.
Printed, not asserted: the same mean over 1.2 a < r < 1.5 a, next to the
load's rim, where the recovered stress falls short of the (steep)
analytic one: a one-sided mean over the top layer (waterJet3D/README.md).
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks
sys.path.insert(0, os.path.join(os.environ['FOAM_TUTORIALS'], 'ibPimpleFoam',
                                'waterJet2D'))
from summary import read_vtu, table

case = sys.argv[1]
a, p, nu, top = 1e-3, 1e7, 0.265, 0.01
c = checks('boussinesq3D')

files = glob.glob(os.path.join(case, 'VTK', 'fdemSolid', '*.vtu'))
d = read_vtu(max(files, key=lambda f: int(f.split('_')[-1][:-4])))
P = np.array(d['Points'])
S = np.array(d['stress'])
conn = np.array([int(v) for v in d['connectivity']]).reshape(-1, 4)
X = P[conn]
V = np.abs(np.einsum('ij,ij->i', np.cross(X[:, 1] - X[:, 0], X[:, 2] - X[:, 0]),
                     X[:, 3] - X[:, 0]))/6
vertex = np.unique(np.round(P/1e-7).astype(np.int64), axis=0,
                   return_inverse=True)[1].ravel()
n = vertex.max() + 1
acc, w, X0 = np.zeros((n, 9)), np.zeros(n), np.zeros((n, 3))
for k in range(4):
    np.add.at(acc, vertex[conn[:, k]], S*V[:, None])
    np.add.at(w, vertex[conn[:, k]], V)
np.add.at(X0, vertex, P)
X0 /= np.bincount(vertex, minlength=n)[:, None]
T = (acc/w[:, None]).reshape(-1, 3, 3)
r = np.hypot(X0[:, 0], X0[:, 1])
z = top - X0[:, 2]

axis = np.where((r < 1e-6) & (z <= 4*a))[0]
exact = -p*(1 - z[axis]**3/(a*a + z[axis]**2)**1.5)
dev = np.abs(T[axis, 2, 2] - exact)/p
for i in np.argsort(z[axis]):
    print(f"    axis z = {z[axis][i]*1e3:5.2f} mm: sigma_zz {T[axis[i], 2, 2]/1e6:7.3f} MPa, "
          f"Boussinesq {exact[i]/1e6:7.3f} MPa")
c.true('axisStress', len(axis) >= 5 and dev.max() <= 0.1,
       f"max |sigma_zz - Boussinesq|/p over {len(axis)} axis vertices "
       f"(z <= 4 a) = {dev.max():.3g} (tol 0.1)")


def ring(r0, r1):
    s = np.where((z < 2e-5) & (r > r0) & (r < r1))[0]
    ct, st = X0[s, 0]/r[s], X0[s, 1]/r[s]
    srr = T[s, 0, 0]*ct*ct + T[s, 1, 1]*st*st + 2*T[s, 0, 1]*ct*st
    return srr.mean(), ((1 - 2*nu)*p*a*a/(2*r[s]**2)).mean(), len(s)


m, e, k = ring(2*a, 3*a)
c.close('surfaceTension', m, e, 0.15, unit=' Pa')
print(f"    surface 2a < r < 3a: {k} vertices, mean sigma_rr {m/1e6:.3f} MPa, "
      f"Boussinesq {e/1e6:.3f} MPa")
m, e, k = ring(1.2*a, 1.5*a)
print(f"    surface 1.2a < r < 1.5a (not asserted): {k} vertices, mean sigma_rr "
      f"{m/1e6:.3f} MPa, Boussinesq {e/1e6:.3f} MPa")
en = table(case, 'energy.dat')[-1]
c.true('static', en[1] <= 1e-3*en[2],
       f"kinetic/elastic at the end = {en[1]/en[2]:.3g} (tol 1e-3)")
c.exit()
