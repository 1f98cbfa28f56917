#!/usr/bin/python3
"""Porous grain-based Brazilian disc summary, against the report's sample A
(Table 3: D = 10.00 mm, t = 6.85 mm, peak 0.337 kN, 3.133 MPa).

The run is 2D plane strain: its load is per metre of thickness, P [N/m].
Sample A's peak per thickness is 0.337 kN / 6.85 mm = 49.2 kN/m; the run's
peak in kN for t = 6.85 mm is P t. Indirect strength 2 P/(pi D) (t = 1 m).

Printed: the mesh (elements, grains, joints and their inter-grain share,
porosity of the mesh), the peak load and closure, the strength, the
load-displacement slope, the broken joints by mode and by class (the
inter-grain share among the broken against that in the mesh), where the
cracks are (the first ones, the band along the loaded diameter), the
split, and one line "table" with the README table's entries.

Usage: summary.py [case]
"""
import glob
import math
import os
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1] if len(sys.argv) > 1 else '.'
D, tA, PA, sigA = 10e-3, 6.85e-3, 0.337e3, 3.133e6     # Table 3, sample A
# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402
R = D/2


def loads(case):
    """Time, platen load P [N/m] and platen closure [m], all start times in
    order (a restart's rows replace the overlapping ones)."""
    c = fdemCase.table(case, 'loads')
    return c['Time'], -c['top_Fy'], c['bottom_uy'] - c['top_uy']


def mesh(case):
    """Triangles (node ids, grain), node coordinates, inner edges with
    their two grains."""
    text = open(os.path.join(case, 'constant', 'disc.msh')).read()
    nl = text.split('$Nodes')[1].split('$EndNodes')[0].split('\n')
    xy = {}
    for l in nl[2:2 + int(nl[1])]:
        f = l.split()
        xy[int(f[0])] = (float(f[1]), float(f[2]))
    el = text.split('$Elements')[1].split('$EndElements')[0].split('\n')
    tris, edges = [], {}
    for l in el[2:2 + int(el[1])]:
        f = l.split()
        if f[1] != '2':
            continue
        g, v = int(f[3]), [int(x) for x in f[5:8]]
        tris.append((v, g))
        for a, b in ((v[0], v[1]), (v[1], v[2]), (v[2], v[0])):
            edges.setdefault((min(a, b), max(a, b)), []).append(g)
    return tris, xy, [e for e in edges.values() if len(e) == 2]


def cracks(case):
    g = fdemCase.read_vtu(fdemCase.last_vtu(case, 'fdemSolidCracks'))
    if g.GetNumberOfCells() == 0:
        return None
    arr = lambda n: vtk_to_numpy(g.GetCellData().GetArray(n))
    cc = vtk.vtkCellCenters()
    cc.SetInputData(g)
    cc.Update()
    xy = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())[:, :2]
    return dict(mode=arr('mode'), time=arr('time'), inter=arr('interGrain'), xy=xy)


def main():
    t, P, cl = loads(case)
    k = int(P.argmax())
    tris, xy, inner = mesh(case)
    area = sum(0.5*abs((xy[v[1]][0] - xy[v[0]][0])*(xy[v[2]][1] - xy[v[0]][1])
                       - (xy[v[2]][0] - xy[v[0]][0])*(xy[v[1]][1] - xy[v[0]][1]))
               for v, _ in tris)
    phi = 1 - area/(math.pi*R*R)
    grains = len(set(g for _, g in tris))
    nInter = sum(1 for e in inner if e[0] != e[1])
    print(f'mesh                 {len(tris)} elements, {grains} grains, porosity {phi:.3f}, '
          f'{len(inner)} joints, {nInter} inter-grain ({100*nInter/len(inner):.1f} %)')
    wall = 0.0
    for log in glob.glob(os.path.join(case, 'log.fdemSolidFoam*')):
        m = re.findall(r'wall time ([0-9.eE+-]+) s', open(log).read())
        wall += float(m[-1]) if m else 0.0
    if wall:
        print(f'run time             {wall:.0f} s (fdemSolidFoam, one thread)')
    Pk = P[k]
    sig = 2*Pk/(math.pi*D*1.0)
    print(f'peak load            {Pk/1e3:.4g} kN/m at platen closure {cl[k]*1e6:.4g} um '
          f'(t = {t[k]*1e6:.4g} us); sample A: {PA/tA/1e3:.4g} kN/m')
    print(f'peak for t = 6.85 mm {Pk*tA/1e3:.4g} kN against 0.337 kN (ratio {Pk*tA/PA:.2f})')
    print(f'indirect strength    {sig/1e6:.4g} MPa = 2 P/(pi D t) against 3.133 MPa')
    i0 = int(np.argmax(P > 0.2*Pk))
    i1 = int(np.argmax(P > 0.6*Pk))
    if cl[i1] > cl[i0]:
        print(f'slope                {(P[i1]-P[i0])/(cl[i1]-cl[i0]):.4g} N/m per m (20-60 % of the peak)')
    print(f'at the end           {P[-1]/1e3:.4g} kN/m = {100*P[-1]/Pk:.0f} % of the peak '
          f'(closure {cl[-1]*1e6:.4g} um)')
    below = np.nonzero(P[k:] < 0.5*Pk)[0]
    tSplit = t[k + below[0]] if len(below) else None
    if tSplit is not None:
        print(f'split                the load below 50 % of the peak at closure '
              f'{cl[k + below[0]]*1e6:.4g} um (t = {tSplit*1e6:.4g} us)')
    else:
        print('split                not yet: the load stays above 50 % of the peak')
    c = cracks(case)
    if c is None:
        print('cracks               none')
        return
    n, mode, inter, when, cxy = len(c['mode']), c['mode'], c['inter'], c['time'], c['xy']/R
    print(f'cracks               {n}: {sum(mode == 1)} tensile, {sum(mode == 2)} shear, '
          f'{sum(mode == 3)} mixed ({100*sum(mode == 3)/n:.0f} % mixed)')
    share = inter.sum()/n
    print(f'inter-grain cracks   {int(inter.sum())} of {n} ({100*share:.1f} %; '
          f'{100*nInter/len(inner):.1f} % of the joints are inter-grain)')
    before = when <= t[k]
    print(f'by the peak          {int(before.sum())} broken, {int(inter[before].sum())} inter-grain')
    order = np.argsort(when, kind='stable')
    i0 = order[0]
    print(f'first crack          at (x, y)/R = ({cxy[i0][0]:.2f}, {cxy[i0][1]:.2f}), '
          f't = {when[i0]*1e6:.4g} us, {"inter" if inter[i0] else "intra"}-grain')
    first = order[:max(1, n//10)]
    nc = sum(1 for i in first if abs(cxy[i][0]) < 0.2 and abs(cxy[i][1]) < 0.5)
    print(f'first 10 % of cracks {nc} of {len(first)} within |x| < 0.2 R, |y| < R/2')
    band = int(sum(abs(cxy[:, 0]) < 0.2))
    print(f'along the diameter   {band} of {n} cracks within |x| < 0.2 R of the loaded diameter')
    if tSplit is not None:
        s = when <= tSplit
        b3 = int(sum(abs(cxy[s, 0]) < 0.3))
        print(f'by the split         {int(s.sum())} broken, {b3} within |x| < 0.3 R, '
              f'{int(sum(abs(cxy[s, 1]) < 0.5))} within |y| < R/2')
    print(f'table                | {len(tris)} | {grains} | {phi:.3f} | '
          f'{wall:.0f} s | {Pk/1e3:.1f} kN/m, {Pk*tA/1e3:.3f} kN | '
          f'{sig/1e6:.2f} MPa | {100*share:.0f} % ({100*nInter/len(inner):.0f} % in the mesh) | '
          f'first 10 %: {nc}/{len(first)} central, {100*band/n:.0f} % within |x| < 0.2 R |')


main()
