"""UCS summary: axial stress-strain from loads.dat (stress = platen force /
width, strain = platen displacement / height; compression reported as
positive numbers here, the files keep tension positive), the peak stress
(UCS) and the effective Young's modulus from a straight-line fit between
20 % and 60 % of the peak (or of the last stress, before failure).

Usage: python3 summary.py [case]
"""
import glob
import os
import sys

case = sys.argv[1] if len(sys.argv) > 1 else '.'
W, H = 4e-3, 8e-3

names, rows = None, []
for line in open(glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*/loads.dat'))[0]):
    if line.startswith('#'):
        p = line[1:].split()
        if p and p[0] == 'Time':
            names = p
    elif line.strip():
        rows.append([float(v) for v in line.split()])
iF, iU = names.index('top_Fy'), names.index('top_uy')
stress = [-r[iF] / W for r in rows]              # axial compression [Pa]
strain = [-r[iU] / H for r in rows]
k = max(range(len(stress)), key=lambda i: stress[i])
peak = stress[k]
pts = [(e, s) for e, s in zip(strain[:k + 1], stress[:k + 1]) if 0.2 * peak <= s <= 0.6 * peak]
n = len(pts)
me = sum(p[0] for p in pts) / n
ms = sum(p[1] for p in pts) / n
E = sum((p[0] - me) * (p[1] - ms) for p in pts) / sum((p[0] - me) ** 2 for p in pts)
print(f'peak axial stress    {peak/1e6:.4g} MPa at axial strain {strain[k]*100:.4g} % (t = {rows[k][0]:.4g} s)')
print(f'effective modulus    {E/1e9:.4g} GPa (fit over {n} points between 20 and 60 % of the peak)')
