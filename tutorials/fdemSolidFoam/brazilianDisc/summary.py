"""Brazilian disc summary: load-displacement from loads.dat, the stress at
the disc centre from the last VTK file against Hondros' elastic solution
sigma_xx = 2P/(pi D t) (tension positive; t = 1 m in 2D), the indirect
tensile strength 2 P_peak/(pi D t).

Usage: python3 summary.py [case]   (prints one line per quantity)
"""
import glob
import math
import os
import sys

case = sys.argv[1] if len(sys.argv) > 1 else '.'
D, t = 10e-3, 1.0

def read_dat(path):
    rows, names = [], None
    for line in open(path):
        if line.startswith('#'):
            parts = line[1:].split()
            if parts and parts[0] == 'Time':
                names = parts
            continue
        if line.strip():
            rows.append([float(v) for v in line.split()])
    return names, rows

names, rows = read_dat(glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*/loads.dat'))[0])
iTop = names.index('top_Fy')
iTopU, iBotU = names.index('top_uy'), names.index('bottom_uy')
P = [-r[iTop] for r in rows]                     # compressive platen load [N/m]
closure = [r[iBotU] - r[iTopU] for r in rows]    # platen approach [m]
k = max(range(len(P)), key=lambda i: P[i])
print(f'peak load            {P[k]:.6g} N/m at platen closure {closure[k]*1e6:.4g} um (t = {rows[k][0]:.4g} s)')
print(f'indirect strength    {2*P[k]/(math.pi*D*t)/1e6:.4g} MPa = 2 P_peak/(pi D t)')
n = len(P)
i0, i1 = n // 3, n - 1
slope = (P[i1] - P[i0]) / (closure[i1] - closure[i0])
print(f'secant stiffness     {slope:.4g} N/m per m between t = {rows[i0][0]:.3g} and {rows[i1][0]:.3g} s')

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    print('centre stress        (python3-vtk9 not installed)')
    sys.exit(0)

last = sorted(glob.glob(os.path.join(case, 'VTK/fdemSolid/*.vtu')),
              key=lambda f: int(f.rsplit('_', 1)[1].split('.')[0]))[-1]
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(last)
r.Update()
g = r.GetOutput()
stress = vtk_to_numpy(g.GetCellData().GetArray('stress'))
cc = vtk.vtkCellCenters()
cc.SetInputData(g)
cc.Update()
xyz = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
near = [i for i in range(len(xyz)) if math.hypot(xyz[i][0], xyz[i][1]) < 0.1 * D]
sxx = sum(stress[i][0] for i in near) / len(near)
hondros = 2 * P[-1] / (math.pi * D * t)
print(f'centre sigma_xx      {sxx/1e6:.4g} MPa over {len(near)} elements within 0.1 D; '
      f'Hondros 2P/(pi D t) = {hondros/1e6:.4g} MPa; ratio {sxx/hondros:.4f}')
