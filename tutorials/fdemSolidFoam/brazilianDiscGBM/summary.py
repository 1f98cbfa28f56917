"""Grain-based Brazilian disc summary: peak load and indirect tensile
strength 2 P_peak/(pi D t) (t = 1 m, 2D), and where the cracks are: the
share of inter-grain joints in the mesh against their share among the
broken joints, cracks by failure mode, the first cracks' positions.

Usage: python3 summary.py [case]
"""
import glob
import math
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1] if len(sys.argv) > 1 else '.'
D, t = 10e-3, 1.0
R = D/2
# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402

rows = fdemCase.rows(case, 'loads')
P = [-r['top_Fy'] for r in rows]
closure = [r['bottom_uy'] - r['top_uy'] for r in rows]
k = max(range(len(P)), key=lambda i: P[i])
print(f'peak load            {P[k]:.6g} N/m at platen closure {closure[k]*1e6:.4g} um (t = {rows[k]["Time"]:.4g} s)')
print(f'indirect strength    {2*P[k]/(math.pi*D*t)/1e6:.4g} MPa = 2 P_peak/(pi D t)')
i0 = next(i for i in range(len(P)) if P[i] > 0.2*P[k])
i1 = next(i for i in range(len(P)) if P[i] > 0.6*P[k])
print(f'slope                {(P[i1]-P[i0])/(closure[i1]-closure[i0]):.4g} N/m per m (20-60 % of the peak)')

# Joints of the mesh by class: inner edges between two triangles
lines = open(os.path.join(case, 'constant', 'disc.msh')).read().split('$Elements')[1].split('\n')
nEl = int(lines[1])
edges = {}
nTri = 0
for l in lines[2:2 + nEl]:
    f = l.split()
    if f[1] != '2':
        continue
    nTri += 1
    g = int(f[3])
    v = [int(x) for x in f[5:8]]
    for a, b in ((v[0], v[1]), (v[1], v[2]), (v[2], v[0])):
        edges.setdefault((min(a, b), max(a, b)), []).append(g)
inner = [e for e in edges.values() if len(e) == 2]
nInter = sum(1 for e in inner if e[0] != e[1])
grains = len(set(g for e in edges.values() for g in e))
print(f'mesh                 {nTri} elements, {grains} grains, {len(inner)} joints, '
      f'{nInter} inter-grain ({100*nInter/len(inner):.1f} %)')

g = fdemCase.read_vtu(fdemCase.last_vtu(case, 'fdemSolidCracks'))
n = g.GetNumberOfCells()
if n == 0:
    print('cracks               none')
    sys.exit(0)
mode = vtk_to_numpy(g.GetCellData().GetArray('mode'))
when = vtk_to_numpy(g.GetCellData().GetArray('time'))
inter = vtk_to_numpy(g.GetCellData().GetArray('interGrain'))
cc = vtk.vtkCellCenters()
cc.SetInputData(g)
cc.Update()
xyz = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
print(f'cracks               {n}: {sum(mode == 1)} tensile, {sum(mode == 2)} shear, '
      f'{sum(mode == 3)} mixed ({100*sum(mode == 3)/n:.0f} % mixed)')
print(f'inter-grain cracks   {int(inter.sum())} of {n} ({100*inter.sum()/n:.1f} %; '
      f'{100*nInter/len(inner):.1f} % of the joints are inter-grain)')
pk = rows[k]['Time']
before = when <= pk
print(f'by the peak          {int(before.sum())} broken, {int(inter[before].sum())} inter-grain')
order = np.argsort(when)
i0 = order[0]
print(f'first crack          at (x, y)/R = ({xyz[i0][0]/R:.2f}, {xyz[i0][1]/R:.2f}), t = {when[i0]:.4g} s, '
      f'{"inter" if inter[i0] else "intra"}-grain')
first = order[:max(1, n//10)]
print(f'first 10 % of cracks {sum(1 for i in first if abs(xyz[i][1]) < R/2 and abs(xyz[i][0]) < 0.2*R)} '
      f'of {len(first)} within |x| < 0.2 R, |y| < R/2')
band = sum(1 for i in range(n) if abs(xyz[i][0]) < 0.2*R)
print(f'along the diameter   {band} of {n} cracks within |x| < 0.2 R of the loaded diameter')
