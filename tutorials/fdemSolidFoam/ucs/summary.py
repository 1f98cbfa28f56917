"""UCS summary: axial stress-strain from loads.dat (stress = platen force /
width, strain = platen displacement / height; compression reported as
positive numbers here, the files keep tension positive), the peak stress
(UCS), the effective Young's modulus from a straight-line fit between 20 %
and 60 % of the peak (before the peak), against the series-spring estimate
E'/(1 + 3 E'/k_n) (E' = E/(1 - nu^2), plane strain, uniaxial stress), the
stress at the end (post-peak) and the cracks by failure mode.

Usage: python3 summary.py [case]
"""
import glob
import os
import re
import sys

case = sys.argv[1] if len(sys.argv) > 1 else '.'
W, H = 4e-3, 8e-3


def read_dat(path):
    names, rows = None, []
    for line in open(path):
        if line.startswith('#'):
            p = line[1:].split()
            if p and p[0] == 'Time':
                names = p
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    return names, rows


pp = glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*'))[0]
names, rows = read_dat(os.path.join(pp, 'loads.dat'))
iF, iU = names.index('top_Fy'), names.index('top_uy')
iB = names.index('bottom_uy')
stress = [-r[iF] / W for r in rows]              # axial compression [Pa]
strain = [(r[iB] - r[iU]) / H for r in rows]
k = max(range(len(stress)), key=lambda i: stress[i])
peak = stress[k]
pts = [(e, s) for e, s in zip(strain[:k + 1], stress[:k + 1]) if 0.2 * peak <= s <= 0.6 * peak]
n = len(pts)
me = sum(p[0] for p in pts) / n
ms = sum(p[1] for p in pts) / n
E = sum((p[0] - me) * (p[1] - ms) for p in pts) / sum((p[0] - me) ** 2 for p in pts)
print(f'peak axial stress    {peak/1e6:.4g} MPa at axial strain {strain[k]*100:.4g} % (t = {rows[k][0]:.4g} s)')
print(f'effective modulus    {E/1e9:.4g} GPa (fit over {n} points between 20 and 60 % of the peak)')

# Series-spring estimate from constant/fdemProperties (first material)
text = open(os.path.join(case, 'constant', 'fdemProperties')).read()
def num(key, t):
    m = re.search(r'\b' + key + r'\s+([-0-9.eE+]+)\s*;', t)
    return float(m.group(1)) if m else None
mat = text[text.index('materials'):]
Em, nu = num('E', mat), num('nu', mat)
kn = num('kn', text[text.index('joints'):])
Ep = Em / (1 - nu * nu)
Es = Ep / (1 + 3 * Ep / kn)
print(f'series estimate      {Es/1e9:.4g} GPa = E\'/(1 + 3 E\'/kn), E\' = {Ep/1e9:.4g} GPa; '
      f'ratio {E/Es:.4f}')
print(f'end of run           {stress[-1]/1e6:.4g} MPa = {100*stress[-1]/peak:.0f} % of the peak '
      f'at axial strain {strain[-1]*100:.4g} %')

cr = os.path.join(pp, 'cracks.dat')
if os.path.exists(cr):
    cn, crow = read_dat(cr)
    last = crow[-1]
    print(f'cracks               {int(last[4])}: {int(last[1])} tensile, {int(last[2])} shear, '
          f'{int(last[3])} mixed')
    first = next((r for r in crow if r[4] > 0), None)
    if first:
        print(f'first crack          t = {first[0]:.4g} s = {first[0]/rows[k][0]:.3f} of the peak time')
