"""The water hammer: compressible water (ibPimpleFoam, speedOfSound c)
pushed at v = 1 m/s at one end of a channel, open at the other.

Analytic (linear acoustics): a compression front travels at c; behind it
the water moves at v and its pressure is Joukowsky's rho c v (kinematic:
c v = 1482 m^2/s^2, 1.482 MPa), until the front's reflection from the
open end (inverted) comes back, at 101 us at the probe 0.05 m in.
Checked:
- plateau: the mean pressure behind the front at both probes (0.025 and
  0.05 m) is c v within 0.5 % (implicit Euler at acoustic Courant 0.2
  smears the front over a few cells but keeps its height);
- arrival: the front reaches half its height at x/c within 1 %;
- incompressible: with speedOfSound 0 the water moves as one plug and
  there is no hammer: |p| below 1 % of c v at the same times;
- badSpeedRefused: speedOfSound -1482 stops with a FatalIOError naming the
  entry and what is allowed.
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import probes, checks

run = sys.argv[1]
c0, v, xs = 1482.0, 1.0, (0.025, 0.05)
c = checks('waterHammer')
rows = probes(os.path.join(run, 'compressible'))
for k, x in enumerate(xs):
    tArrive = x/c0
    plateau = [r[k + 1] for r in rows if tArrive + 10e-6 <= r[0] <= 9.0e-5]
    mean = sum(plateau)/len(plateau)
    c.close(f'plateau{k}', mean, c0*v, 5e-3, unit=' m2/s2')
    half = 0.5*c0*v
    t = None
    for a, b in zip(rows, rows[1:]):
        if a[k + 1] < half <= b[k + 1]:
            t = a[0] + (half - a[k + 1])/(b[k + 1] - a[k + 1])*(b[0] - a[0])
            break
    c.true(f'arrival{k}', t is not None and abs(t/tArrive - 1) <= 0.01,
           f'half height at x = {x} m at t = {t} s against x/c = {tArrive:.6g} s'
           f' (rel. {abs(t/tArrive - 1) if t else float("nan"):.3g}, tol 0.01)')
rows = probes(os.path.join(run, 'incompressible'))
late = [abs(r[k + 1]) for r in rows if 2e-5 <= r[0] <= 9.0e-5 for k in range(2)]
c.true('incompressible', max(late) < 0.01*c0*v,
       f'max |p| {max(late):.3g} m2/s2 against c v = {c0*v:g} (tol 1 %)')
c.refused('badSpeedRefused', os.path.join(run, 'badSpeed'), 'log.ibPimpleFoam',
          ("entry 'speedOfSound' = -1482", 'immersedBodyProperties', 'allowed'),
          banner='FOAM FATAL IO ERROR')
c.exit()
