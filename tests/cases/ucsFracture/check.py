"""UCS with fracture (tutorials/fdemSolidFoam/ucs: Gildehaus, Table 1;
cohesive joints, contact; frictionless platens at 0.1 m/s; h = 0.2 mm).

Checks:
- E_eff (straight-line fit 20-60 % of the peak) against the series-spring
  estimate E'/(1 + 3 E'/k_n) = 18.06 GPa (E' = E/(1 - nu^2)): 5 % (the
  issue's tolerance); measured 18.05 GPa here, 18.03-18.11 GPa on every
  mesh (h = 0.14-0.4 mm) and speed (0.05-0.2 m/s) of the tutorial's
  tables, so also against 18.06 GPa within 1 %;
- UCS = 54.4 MPa measured on this mesh, band +-10 %: the reference is this
  mesh's value, not a mesh-converged one, because the peak scatters from
  mesh to mesh (54-66 MPa for h = 0.14-0.4 mm, unstructured meshes) more
  than it converges; the band absorbs a changed mesh from another gmsh
  version. The continuum Mohr-Coulomb value of the joints' c, phi is 52.9
  MPa (Table 1: 53 MPa), printed for comparison;
- past the peak: the stress at the end < 20 % of the peak;
- the energy balance at the peak: |balance| <= 1 % of the external work
  (measured 1e-5). After the collapse it is +24 % (printed, not asserted):
  an open issue of the fracture/contact energy bookkeeping, see the
  tutorial's README.
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, dat_rows

case = sys.argv[1]
c = checks('ucsFracture')
text = open(os.path.join(case, 'log.summary')).read()


def grab(pattern):
    m = re.search(pattern, text)
    return float(m.group(1)) if m else float('nan')


ucs = grab(r'peak axial stress\s+([0-9.eE+-]+) MPa')
E = grab(r'effective modulus\s+([0-9.eE+-]+) GPa')
Es = grab(r'series estimate\s+([0-9.eE+-]+) GPa')
end = grab(r'end of run\s+[0-9.eE+-]+ MPa = ([0-9.eE+-]+) %')
c.close('Eeff.seriesEstimate', E, Es, 0.05, unit=' GPa')
c.close('Eeff.measured', E, 18.06, 0.01, unit=' GPa')
mc = 2*17.5*math.cos(math.radians(23))/(1 - math.sin(math.radians(23)))
c.close('UCS', ucs, 54.4, 0.10, unit=' MPa')
print(f'    (continuum Mohr-Coulomb 2c cos(phi)/(1 - sin(phi)) = {mc:.4g} MPa; '
      f'Table 1: 53 MPa)')
c.true('postPeak', end < 20, f'stress at the end {end:.3g} % of the peak (< 20 %)')


pp = glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*'))[0]
loads = dat_rows(os.path.join(pp, 'loads.dat'))
tPeak = max(loads, key=lambda r: -r['top_Fy'])['Time']
en = dat_rows(os.path.join(pp, 'energy.dat'))
atPeak = min(en, key=lambda r: abs(r['Time'] - tPeak))
c.true('energyBalancePrePeak', abs(atPeak['balance']) <= 0.01*abs(atPeak['external']),
       f'at the peak (t = {tPeak:.4g} s): balance {atPeak["balance"]:.3g} J vs external '
       f'work {atPeak["external"]:.4g} J (tol 1 %)')
last = en[-1]
print(f'    (after the collapse: balance {last["balance"]:.3g} J = '
      f'{100*last["balance"]/last["external"]:.0f} % of the external work; not asserted, '
      f'see the tutorial README)')
c.exit()
