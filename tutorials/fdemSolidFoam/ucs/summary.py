"""UCS summary: axial stress-strain from loads.dat (stress = platen force /
width, strain = platen displacement / height; compression reported as
positive numbers here, the files keep tension positive), the peak stress
(UCS), the effective Young's modulus from a straight-line fit between 20 %
and 60 % of the peak (before the peak), against the series-spring estimate
E'/(1 + 3 E'/k_n) (E' = E/(1 - nu^2), plane strain, uniaxial stress), the
stress at the end (post-peak) and the cracks by failure mode.

Usage: python3 summary.py [case]
"""
import os
import re
import sys

case = sys.argv[1] if len(sys.argv) > 1 else '.'
W, H = 4e-3, 8e-3
# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402

rows = fdemCase.rows(case, 'loads')
stress = [-r['top_Fy'] / W for r in rows]              # axial compression [Pa]
strain = [(r['bottom_uy'] - r['top_uy']) / H for r in rows]
k = max(range(len(stress)), key=lambda i: stress[i])
peak = stress[k]
pts = [(e, s) for e, s in zip(strain[:k + 1], stress[:k + 1]) if 0.2 * peak <= s <= 0.6 * peak]
n = len(pts)
me = sum(p[0] for p in pts) / n
ms = sum(p[1] for p in pts) / n
E = sum((p[0] - me) * (p[1] - ms) for p in pts) / sum((p[0] - me) ** 2 for p in pts)
print(f'peak axial stress    {peak/1e6:.4g} MPa at axial strain {strain[k]*100:.4g} % (t = {rows[k]["Time"]:.4g} s)')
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

crow = fdemCase.rows(case, 'cracks')
if crow:
    last = crow[-1]
    print(f'cracks               {int(last["nCracks"])}: {int(last["nTensile"])} tensile, '
          f'{int(last["nShear"])} shear, {int(last["nMixed"])} mixed')
    first = next((r for r in crow if r['nCracks'] > 0), None)
    if first:
        print(f'first crack          t = {first["Time"]:.4g} s = {first["Time"]/rows[k]["Time"]:.3f} of the peak time')
