"""Cavitation (ibPimpleFoam, immersedBodyProperties cavitation yes): a
plate of the water column's full width (10 mm; 2 mm thick, rho_s 2000)
resting on the column's bottom is thrown up at 5 m/s under 20 mm of
water open to the ambient at the top; the gap it leaves below it can be
reached by no water, so it can only fill with vapour, at the vapour
pressure p_v = minPressure = -1e5 Pa (gauge; the fdemSolid's default).

Checks (at the write times 0.2, 0.4, 0.6 and 0.8 ms; the gap from the
plate's bottom's mean displacement, loads.dat):
- vapourFillsTheGap: the vapour in the cells below the plate against the
  gap's volume while it opens and closes: within 10 % at 0.2 ms (the gap
  two cells: measured 7 %), 5 % at 0.4 and 0.6 ms (2 %, 0.2 %);
- condensesAsItCloses: at 0.8 ms the gap has closed to a tenth of a cell
  (the plate falls back): the vapour below it is within 0.05 mm of the
  gap (measured 0.067 against 0.064 mm: 1.5 mm condensed);
- heldAtVapour: the lowest fluid pressure at the write times within 1 %
  of p_v (measured 0.05 %);
- pullsWithout: without cavitation the incompressible water pulls with
  more than ten times p_v at 0.2 ms (measured 81 times: -8.1 MPa), the
  water sucked through the immersed plate into the gap;
- noSolidRefused: cavitation yes without a coupled fdemSolid stops with a
  FatalIOError naming the entry and what is allowed.
"""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', '..',
                                'etc', 'python'))
from foamCase import checks, rows  # noqa: E402
import fdemCase  # noqa: E402

run = sys.argv[1]
c = checks('cavitation')
pv = -1e5
width, h, nx, ny = 0.01, 0.5e-3, 20, 44
loads = rows(run, 'loads.dat')


def at(case, t):
    a = fdemCase.read_internal_field(os.path.join(case, t, 'alphaVapour')) \
        if os.path.exists(os.path.join(case, t, 'alphaVapour')) else None
    p = [1000 * x for x in fdemCase.read_internal_field(os.path.join(case, t, 'p'))]
    r = min(loads, key=lambda r: abs(r['Time'] - float(t)))
    return a, p, r['bottom_uy']


def below(a, gap):
    nRows = int(math.ceil(gap / h + 0.5))
    return sum(a[j * nx + i] for j in range(nRows) for i in range(nx)) * h * h / width


pMin = 0
for t, tol in (('0.0002', 0.10), ('0.0004', 0.05), ('0.0006', 0.05)):
    a, p, gap = at(run, t)
    c.close(f'vapourFillsTheGap{t}', below(a, gap), gap, tol, unit=' m')
    pMin = min(pMin, min(p))
a, p, gap = at(run, '0.0008')
pMin = min(pMin, min(p))
c.close('condensesAsItCloses', below(a, gap), gap, 0.05e-3, relative=False,
        unit=' m')
c.close('heldAtVapour', pMin, pv, 0.01, unit=' Pa')
pNo = min(1000 * x for x in fdemCase.read_internal_field(
    os.path.join(run, 'noCavitation', '0.0002', 'p')))
c.true('pullsWithout', pNo < 10 * pv,
       f'lowest pressure without cavitation at 0.2 ms {pNo:.3g} Pa '
       f'(need below {10 * pv:.3g} Pa)')
c.refused('noSolidRefused', os.path.join(run, 'noSolid'), 'log.ibPimpleFoam',
          ("entry 'cavitation' = yes", 'without a coupled fdemSolid',
           'allowed: cavitation no'), 'FOAM FATAL IO ERROR')
c.exit()
