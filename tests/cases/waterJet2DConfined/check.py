"""waterJet2DConfined, shortened: the report's Cases 4-7 (3.4.4).

Report: back pressure 2.5 MPa instead of 0.1 MPa (radial stress 5 MPa in
both) significantly reduces cracking and penetration; pore pressure
transients on spread the cracks over a slightly wider area.

Checks:
- stillStart: Case 7 with no jet (all loads: 5 MPa on the sides, 2.5 MPa
  back pressure on the top, pore pressure on) stays still over 5 us: the
  initial stress balances the loads. Kinetic energy at the end below
  1e-9 J/m (an unbalanced 5 MPa would give ~1 J/m), mean displacement of
  the top below 1 nm;
- confinedCracks: Case 4 cracks (the reference for the two trends);
- backPressureReduces: Case 5 (2.5 MPa) has at most half the cracks of
  Case 4 (0.1 MPa);
- porePressureSpreads: Case 6 (pore on) spreads its cracks at least as
  wide in x as Case 4 (standard deviation of the broken joints' x).
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks

run = sys.argv[1]
sys.path.insert(0, os.path.join(run, 'case4'))
from summary import results, table

c = checks('waterJet2DConfined')

e = table(os.path.join(run, 'still'), 'energy.dat')[-1]
c.true('stillReachedEnd', e[0] >= 0.999*5e-6, f"solid time {e[0]*1e6:.2f} us vs 5 us")
loads = table(os.path.join(run, 'still'), 'loads.dat')[-1]
# loads.dat: time, then per group (bottom, top, sides) ux uy uz Fx Fy Fz
topUy = loads[1 + 6 + 1]
c.true('stillStart', e[1] <= 1e-9 and abs(topUy) <= 1e-9,
       f"no jet, 5 us: kinetic {e[1]:.3g} J/m (tol 1e-9), top mean uy "
       f"{topUy:.3g} m (tol 1e-9)")

r = {k: results(os.path.join(run, k)) for k in ('case4', 'case5', 'case6')}
for k, v in r.items():
    print(f"    {k}: {v['cracks']} cracks ({v['tensile']} tensile, {v['shear']} "
          f"shear, {v['mixed']} mixed), x std {v['crackXstd']*1e3:.2f} mm, "
          f"span {v['crackXmin']*1e3:.2f} .. {v['crackXmax']*1e3:.2f} mm, "
          f"detached {v['detached']*1e6:.3g} mm2, wall {v['wall']:.0f} s")
for k, v in r.items():
    c.true(f'{k}ReachedEnd', v['time'] >= 0.995*7.85e-5,
           f"solid time {v['time']*1e6:.2f} us vs endTime 78.50 us")
c4, c5, c6 = r['case4'], r['case5'], r['case6']
c.true('confinedCracks', c4['cracks'] > 0,
       f"Case 4 {c4['cracks']} cracks (need > 0)")
c.true('backPressureReduces', c5['cracks'] <= 0.5*c4['cracks'] and c4['cracks'] > 0,
       f"Case 5 {c5['cracks']} vs Case 4 {c4['cracks']} cracks (need <= half)")
c.true('porePressureSpreads',
       c6['cracks'] > 0 and c6['crackXstd'] >= c4['crackXstd'],
       f"Case 6 x spread {c6['crackXstd']*1e3:.3g} mm vs Case 4 "
       f"{c4['crackXstd']*1e3:.3g} mm (need >=)")
c.exit()
