"""Brazilian disc with fracture (tutorials/fdemSolidFoam/brazilianDisc at
h = 0.5 mm, 120 us; Gildehaus, Table 1; frictionless jaws on +-5 deg arcs
at 0.1 m/s each).

Checks (the numbers measured on this mesh, see the tutorial's README):
- indirect strength 2 P_peak/(pi D t) = 5.59 MPa measured; band +-10 % (the
  mesh generator may change the mesh from one gmsh version to another;
  the tutorial's mesh-sensitivity table has 5.59 / 4.89 / ... MPa for
  h = 0.5 / 0.25 / 0.125 mm);
- the first broken joints (the first 10 %) lie on the loaded diameter,
  |x| < 0.2 R, and in its central part |y| < R/2. Why R/2 and not R/3:
  for +-5 deg arcs Hondros' sigma_xx on the loaded diameter is within 3 %
  of its centre value over |y| < R/2, so any joint in there is "the
  centre" to within the mesh's scatter; the first joints break at
  |y| = 0.3-0.45 R on the meshes of the table;
- the failure is mostly tensile: tensile >= 50 % of the broken joints, and
  tensile + mixed >= 90 % (the report: mostly tensile, ~20 % mixed);
- the crack runs along the loaded diameter: >= 60 % of the broken joints
  within |x| < 0.2 R;
- the disc has split: the platen load at the end < 50 % of the peak.
"""
import glob
import math
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, last_vtu, read_vtu, rows  # noqa: E402

case = sys.argv[1]
c = checks('brazilianDiscFracture')
D, R = 10e-3, 5e-3

P = np.array([-r['top_Fy'] for r in rows(case, 'loads')])
k = int(P.argmax())
sigt = 2*P[k]/(math.pi*D*1.0)
c.close('indirectStrength', sigt/1e6, 5.59, 0.10, unit=' MPa')
c.true('split', P[-1] < 0.5*P[k],
       f'platen load at the end {P[-1]:.4g} N/m = {100*P[-1]/P[k]:.0f} % of the peak '
       f'{P[k]:.4g} N/m (< 50 %)')

g = read_vtu(last_vtu(case, 'fdemSolidCracks'))
n = g.GetNumberOfCells()
if n == 0:
    c.true('cracks', False, 'no broken joint')
    c.exit()
mode = vtk_to_numpy(g.GetCellData().GetArray('mode'))
when = vtk_to_numpy(g.GetCellData().GetArray('time'))
cc = vtk.vtkCellCenters()
cc.SetInputData(g)
cc.Update()
xy = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())[:, :2]/R
order = np.argsort(when, kind='stable')
first = order[:max(1, n//10)]
inCentre = int(sum(1 for i in first if abs(xy[i, 0]) < 0.2 and abs(xy[i, 1]) < 0.5))
pos = ', '.join(f'({xy[i, 0]:.2f}, {xy[i, 1]:.2f})' for i in first[:4])
c.true('firstCracksCentral', inCentre == len(first),
       f'{inCentre} of the first {len(first)} broken joints within |x| < 0.2 R, '
       f'|y| < R/2 (all required); first at (x, y)/R = {pos}')
nT, nS, nM = int(sum(mode == 1)), int(sum(mode == 2)), int(sum(mode == 3))
c.true('mostlyTensile', nT >= 0.5*n and nT + nM >= 0.9*n,
       f'{n} broken: {nT} tensile ({100*nT/n:.0f} %, >= 50 %), {nS} shear, {nM} mixed '
       f'(tensile + mixed {100*(nT + nM)/n:.0f} %, >= 90 %)')
band = int(sum(abs(xy[:, 0]) < 0.2))
c.true('alongDiameter', band >= 0.6*n,
       f'{band} of {n} broken joints within |x| < 0.2 R ({100*band/n:.0f} %, >= 60 %)')
c.exit()
