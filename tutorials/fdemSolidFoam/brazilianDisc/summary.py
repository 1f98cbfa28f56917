"""Brazilian disc summary: load-displacement from loads.dat, the stress at
the disc centre from the last VTK file against Hondros' elastic solution
sigma_xx = 2P/(pi D t) (tension positive; t = 1 m in 2D), the indirect
tensile strength 2 P_peak/(pi D t).

Usage: python3 summary.py [case]   (prints one line per quantity)
"""
import math
import os
import sys

case = sys.argv[1] if len(sys.argv) > 1 else '.'
D, t = 10e-3, 1.0
# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402

rows = fdemCase.rows(case, 'loads')
P = [-r['top_Fy'] for r in rows]                           # compressive platen load [N/m]
closure = [r['bottom_uy'] - r['top_uy'] for r in rows]      # platen approach [m]
k = max(range(len(P)), key=lambda i: P[i])
print(f'peak load            {P[k]:.6g} N/m at platen closure {closure[k]*1e6:.4g} um (t = {rows[k]["Time"]:.4g} s)')
print(f'indirect strength    {2*P[k]/(math.pi*D*t)/1e6:.4g} MPa = 2 P_peak/(pi D t)')
n = len(P)
i0, i1 = n // 3, n - 1
slope = (P[i1] - P[i0]) / (closure[i1] - closure[i0])
print(f'secant stiffness     {slope:.4g} N/m per m between t = {rows[i0]["Time"]:.3g} and {rows[i1]["Time"]:.3g} s')

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    print('centre stress        (python3-vtk9 not installed)')
    sys.exit(0)

g = fdemCase.read_vtu(fdemCase.last_vtu(case))
stress = fdemCase.cell_array(g, 'stress')
cc = vtk.vtkCellCenters()
cc.SetInputData(g)
cc.Update()
xyz = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
near = [i for i in range(len(xyz)) if math.hypot(xyz[i][0], xyz[i][1]) < 0.1 * D]
sxx = sum(stress[i][0] for i in near) / len(near)
hondros = 2 * P[-1] / (math.pi * D * t)
# Like with like: Hondros' field of the arcs (+-5 deg) averaged over the
# same elements (etc/python/brazilian.py; its mean within 0.1 D is 0.95 of
# the point value). A dynamic instant oscillates about the static field
try:
    import brazilian
    import numpy as np
    tri = fdemCase.reference_points(g)[fdemCase.simplices(g)][near][:, :, :2]
    area = brazilian.triangle_areas(tri)
    exact = brazilian.element_means(tri, P[-1], D / 2, math.radians(5))[0]
    arc = f'; Hondros\' arc field over the same elements {np.sum(area*exact)/np.sum(area)/1e6:.4g} MPa'
except ImportError:
    arc = ' (etc/python/brazilian.py of $FDEM_PROJECT_DIR not found: . etc/bashrc sets it)'
print(f'centre sigma_xx      {sxx/1e6:.4g} MPa over {len(near)} elements within 0.1 D; '
      f'point value 2P/(pi D t) = {hondros/1e6:.4g} MPa; ratio {sxx/hondros:.4f}{arc}')

# Cracks: where they start and whether they follow the loaded diameter (y)
if os.path.exists(os.path.join(case, 'VTK', 'fdemSolidCracks.pvd')):
    g = fdemCase.read_vtu(fdemCase.last_vtu(case, 'fdemSolidCracks'))
    n = g.GetNumberOfCells()
    if n == 0:
        print('cracks               none')
    else:
        mode = vtk_to_numpy(g.GetCellData().GetArray('mode'))
        when = vtk_to_numpy(g.GetCellData().GetArray('time'))
        cc = vtk.vtkCellCenters()
        cc.SetInputData(g)
        cc.Update()
        xyz = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
        order = sorted(range(n), key=lambda i: when[i])
        R = D / 2
        first = order[:max(1, n // 10)]
        print(f'cracks               {n}: {sum(mode == 1)} tensile, {sum(mode == 2)} shear, '
              f'{sum(mode == 3)} mixed ({100*sum(mode == 3)/n:.0f} % mixed)')
        i0 = order[0]
        print(f'first crack          at (x, y)/R = ({xyz[i0][0]/R:.2f}, {xyz[i0][1]/R:.2f}), t = {when[i0]:.4g} s')
        central = sum(1 for i in first if abs(xyz[i][1]) < R / 2 and abs(xyz[i][0]) < 0.2 * R)
        third = sum(1 for i in first if abs(xyz[i][1]) < R / 3 and abs(xyz[i][0]) < 0.2 * R)
        print(f'first 10 % of cracks {central} of {len(first)} within |x| < 0.2 R, |y| < R/2 '
              f'({third} within |y| < R/3)')
        pk = rows[k]['Time']
        print(f'by the peak          {sum(1 for i in range(n) if when[i] <= pk)} broken joints '
              f'(the first breaks at {when[i0]/pk:.3f} of the peak time)')
        band = sum(1 for i in range(n) if abs(xyz[i][0]) < 0.2 * R)
        print(f'along the diameter   {band} of {n} cracks within |x| < 0.2 R of the loaded diameter')
