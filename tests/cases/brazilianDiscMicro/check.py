"""Porous grain-based Brazilian disc (tutorials/fdemSolidFoam/
brazilianDiscMicro at h = 0.2 mm, grains 0.5 mm, 22 % porosity as void
grains, Table 4's parameters, platens at 1 m/s each, 140 um of closure),
against the same Voronoi disc without pores. The rate (10 times the
report's) only serves speed: it raises the peak (the tutorial's README:
+17 % at 0.5 m/s over 0.1 m/s), and every check below compares or
locates, none takes the peak's value.

    check.py --peak-time porousCase     prints the porous disc's peak time
    check.py porousCase denseCase       the checks

Checks (no number taken from a run; the tolerances' reasons):
- porosityWeakens: the dense disc carries more than the porous disc's peak
  load before the porous disc's peak time, so its peak is higher. Both are
  loaded alike (same grains, rate, jaws), the porous one has 22 % less
  solid and pores as notches: any porosity effect must lower the peak.
- split: the porous disc's platen load at the end (140 um of closure) is
  below 70 % of its peak: the disc has split, so the peak is a failure
  load, not a load still rising (70 %: a split disc keeps carrying on its
  halves' contact with the jaws, the drop need not be to zero).
- interGrainShare: the broken joints are at least 75 % inter-grain, and
  at least three times the inter-grain share of the mesh's joints. Table 4
  makes the inter-grain joints 4 times weaker in tension (12 vs 48 MPa)
  and 25 times in G_I, so fracture must run along grain boundaries (the
  report: grains very rarely broken); 75 % leaves room for the intra-grain
  joints that break where a crack has to cross a grain.
- firstCrackInside: the first broken joint lies in the central half of
  the loaded diameter's height, |y| < R/2 (not at a jaw), and within
  |x| < 0.4 R of it. Not closer: Hondros' tension across the loaded
  diameter falls to 85 % of its centre value at |x| = 0.2 R and to 52 %
  at 0.4 R, and a pore's notch concentrates stress by 2-3 times, so with
  pores the first joint can break up to ~0.4 R off the diameter (seed 2
  of the tutorial's tiny level: at (0.31, 0.25) R). It needs a few grains
  under each jaw (the +-10 deg arc is 1.7 mm, 3.5 grains of 0.5 mm): on
  0.625 mm grains at h = 0.25 mm the first joint broke under a jaw, where
  a porous rim touches the jaw on few grains.
- alongDiameter: at least half of the broken joints lie within
  |x| < 0.3 R of the loaded diameter, a band that is 38 % of the disc's
  area (0.3 R = 1.5 mm, three grains: the path through grain boundaries
  and pores wanders by about a grain, and a split disc's wedge has two
  cracks); and the band holds broken joints in each quarter of the
  diameter (y/R in [-1, -0.5), [-0.5, 0), [0, 0.5), [0.5, 1]): a crack
  from jaw to jaw through the centre.
- jointClasses: the solver's count of joints by class (its log) puts every
  joint in intraGrain or interGrain (none left to 'joints'), and the
  inter-grain share is the mesh's (counted here from the .msh: inner
  edges between two cell groups) to 1e-12.
- badClassBoth, badClassPhase: a joint class by phase given both
  'between' and 'within', and one between quartz and a phase no grain has
  (feldspar), are refused naming the cause.
"""
import glob
import math
import re
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'lib'))
from foamCase import checks, last_vtu, read_vtu, rows     # noqa: E402

D, R = 10e-3, 5e-3


def loads(case):
    r = rows(case, 'loads')
    return (np.array([x['Time'] for x in r]), -np.array([x['top_Fy'] for x in r]))


def cracks(case):
    g = read_vtu(last_vtu(case, 'fdemSolidCracks'))
    if g.GetNumberOfCells() == 0:
        return None
    cc = vtk.vtkCellCenters()
    cc.SetInputData(g)
    cc.Update()
    return (vtk_to_numpy(g.GetCellData().GetArray('time')),
            vtk_to_numpy(g.GetCellData().GetArray('interGrain')),
            vtk_to_numpy(cc.GetOutput().GetPoints().GetData())[:, :2]/R)


def meshInterShare(case):
    el = open(os.path.join(case, 'constant', 'disc.msh')).read().split('$Elements')[1].split('\n')
    edges = {}
    for l in el[2:2 + int(el[1])]:
        f = l.split()
        if f[1] == '2':
            v = [int(x) for x in f[5:8]]
            for a, b in ((v[0], v[1]), (v[1], v[2]), (v[2], v[0])):
                edges.setdefault((min(a, b), max(a, b)), []).append(int(f[3]))
    inner = [e for e in edges.values() if len(e) == 2]
    return sum(1 for e in inner if e[0] != e[1])/len(inner)


if sys.argv[1] == '--peak-time':
    t, P = loads(sys.argv[2])
    print(f'{t[int(P.argmax())]:.6g}')
    sys.exit(0)

porous, dense = sys.argv[1], sys.argv[2]
c = checks('brazilianDiscMicro')
t, P = loads(porous)
k = int(P.argmax())
td, Pd = loads(dense)
c.true('porosityWeakens', Pd.max() > P[k],
       f'dense disc {Pd.max()/1e3:.4g} kN/m by {td[int(Pd.argmax())]*1e6:.4g} us > porous peak '
       f'{P[k]/1e3:.4g} kN/m at {t[k]*1e6:.4g} us '
       f'(porous indirect strength {2*P[k]/(math.pi*D)/1e6:.3g} MPa)')
c.true('split', P[-1] < 0.7*P[k],
       f'porous platen load at the end {P[-1]/1e3:.4g} kN/m = {100*P[-1]/P[k]:.0f} % of the peak (< 70 %)')
log = open(os.path.join(porous, 'log.fdemSolidFoam')).read()
nj = re.search(r' (\d+) joints, ', log)
byClass = re.search(r'joints by class: joints (\d+), intraGrain (\d+), interGrain (\d+)', log)
if nj is None or byClass is None:
    c.true('jointClasses', False, 'no joint count or joints by class in log.fdemSolidFoam')
else:
    nJ = int(nj.group(1))
    n0, nIntra, nInter = (int(g) for g in byClass.groups())
    share = nInter/max(nJ, 1)
    c.true('jointClasses', n0 == 0 and nIntra + nInter == nJ
           and abs(share - meshInterShare(porous)) <= 1e-12,
           f'{nJ} joints: joints {n0}, intraGrain {nIntra}, interGrain {nInter} (share {share:.6f} '
           f'against the mesh\'s {meshInterShare(porous):.6f})')
c.refused('badClassBoth', os.path.join(os.path.dirname(porous), 'badClassBoth'), 'log.fdemSolidFoam',
          ("joint class", "both 'between' and 'within' given", 'allowed one'), 'FOAM FATAL IO ERROR')
c.refused('badClassPhase', os.path.join(os.path.dirname(porous), 'badClassPhase'), 'log.fdemSolidFoam',
          ("joint class 'boundaries'", "phase 'feldspar' is no material's", 'quartz'))
cr = cracks(porous)
if cr is None:
    c.true('cracks', False, 'no broken joint in the porous disc')
    c.exit()
when, inter, xy = cr
n = len(when)
share, meshShare = inter.sum()/n, meshInterShare(porous)
c.true('interGrainShare', share >= 0.75 and share >= 3*meshShare,
       f'{int(inter.sum())} of {n} broken joints inter-grain ({100*share:.0f} %, >= 75 % and >= 3 x '
       f'the mesh share {100*meshShare:.0f} %)')
i0 = int(np.argsort(when, kind='stable')[0])
c.true('firstCrackInside', abs(xy[i0, 0]) < 0.4 and abs(xy[i0, 1]) < 0.5,
       f'first broken joint at (x, y)/R = ({xy[i0, 0]:.2f}, {xy[i0, 1]:.2f}), t = {when[i0]*1e6:.4g} us '
       f'(|x| < 0.4, |y| < 0.5)')
inBand = np.abs(xy[:, 0]) < 0.3
quarters = [int(np.sum(inBand & (xy[:, 1] >= lo) & (xy[:, 1] < lo + 0.5 + (1e-9 if lo == 0.5 else 0))))
            for lo in (-1.0, -0.5, 0.0, 0.5)]
band = int(inBand.sum())
c.true('alongDiameter', band >= 0.5*n and min(quarters) > 0,
       f'{band} of {n} broken joints within |x| < 0.3 R ({100*band/n:.0f} %, >= 50 %; the band is 38 % '
       f'of the area); by quarter of the diameter from the bottom jaw {quarters} (each > 0)')
c.exit()
