"""Two-way coupling: a steady 2D slot jet (width b = 10 mm, U = 1 m/s,
water rho = 1000) on a plate that is an FDEM solid.

Checks:
- the fluid force on the solid (coupling.dat, the surface traction summed
  over the wetted faces) against the jet's momentum flux rho U^2 b, which
  a jet turned parallel to a wide plate delivers to it: 15 % (the jet
  entrains ambient fluid and the plate is 8 b wide), averaged over the
  last third of the run;
- the mapped solid volume: the conservation of alphaSolid, 0.5 %;
- the coupled solid stays quiet: its kinetic energy at the end below 1 %
  of its elastic energy (no added-mass instability).
"""
import glob
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, dat_rows

run = sys.argv[1]
c = checks('jetOnSolid')

def table(name):
    return dat_rows(glob.glob(os.path.join(run, 'postProcessing/fdemSolid/*', name))[0])

cp = table('coupling.dat')
tail = cp[2 * len(cp) // 3:]
Fy = sum(r['Fy'] for r in tail) / len(tail)
rho, U, b = 1000.0, 1.0, 0.01
c.close('jetForce', -Fy, rho * U**2 * b, 0.15, unit=' N/m')
err = max(abs(r['mappingError']) for r in cp)
c.true('alphaConservation', err <= 5e-3,
       f'max |sum(alphaSolid V) - V_solid| / V_solid = {err:.3g} over {len(cp)} steps (tol 5e-3)')
en = table('energy.dat')[-1]
c.true('quietSolid', en['kinetic'] <= 0.01 * en['elastic'],
       f'kinetic {en["kinetic"]:.3g} J vs elastic {en["elastic"]:.3g} J at the end (tol 1 %)')
c.exit()
