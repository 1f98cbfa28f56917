"""waterJet2DConfined: the report's Cases 4-7 (3.4.4), and the soundness
of the confined, coupled runs.

Report: Case 4 cracks; pore pressure transients on spread the cracks over
a slightly wider area beneath and to the side of the jet; back pressure
2.5 MPa instead of 0.1 MPa (radial stress 5 MPa in both) significantly
reduces cracking and penetration, "as the increased back pressure acts
like an increased axial confining pressure".

The cases use the report's treatment (the tutorial's defaults): the back
pressure a constant added onto the fluid's load, the water pulling at most
0.1 MPa below it (cavitation ambient), pore-pressure transients from zero
(eq. 9; poreStart zero). Cracks are the report's (summary.py: cracks
started, joints past the failure criterion, broken or softening); none
breaks through in 120 us (tests/cases/waterJet2D). The water enters the
damaged joints (waterJet2D's crack flow, on by default); pore pressure on
is biotUndrained (pore=undrained). Measured (default mesh, 120 us), all
tensile: Case 4 2 (beside the jet, |x| ~ 6 mm, 0.24 mm deep), Case 5 1,
Case 6 134 (beneath the jet, |x| <= 3.0 mm, to 4.7 mm deep), Case 7 100;
Case 5 with the vapour bound 17. With pore
pressure on, the jet's compression raises p (undrained, B = 0.85) under
the impact and the joints fail on the effective stress sigma_n + alpha p
(Terzaghi): cracks start beneath the jet where the total stress is
compressive. Checked:

- stillStart: Case 7 with no jet (all loads: 5 MPa on the sides, 2.5 MPa
  back pressure on the top, pore pressure on) stays still over 5 us: the
  initial stress balances the loads. Kinetic energy at the end below
  1e-9 J/m (an unbalanced 5 MPa would give ~1 J/m), mean displacement of
  the top below 1 nm;
- case4Cracks: Case 4 starts cracks (the report's Fig. 13);
- backPressureReduces: 2.5 MPa of back pressure starts fewer cracks than
  0.1 MPa, pore pressure off (Case 5 than 4) and on (Case 7 than 6);
- poreWidens: pore pressure on starts cracks over a larger, deeper area
  at both back pressures: more cracks (Case 6 than 4, Case 7 than 5) and
  reaching deeper below the top (Case 6 than 4). The report's "slightly"
  is not checked: the model's effect is large (134 against 2);
- vapourBoundPulls: with the water pulling down to the absolute vapour
  pressure (cavitation vapour, minPressure -0.1 MPa gauge) instead, the
  2.5 MPa of back pressure lets the start-up vortex pull 2.6 MPa below the
  ambient and Case 5 starts more cracks than with the ambient bound: the
  back-pressure trend rests on how the water cavitates (README.md);
- confinementReduces: the peak principal tension near the jet (sigma1,
  |x| < 10 mm, write times) of Case 4 is below that of the unconfined
  slab's 5.09 MPa (tests/cases/waterJet2D, same mesh and jet) by at least
  half: confinement keeps the rock further from cracking (the unconfined
  value from tests/cases/waterJet2D's run of the same Alltest; skipped
  when that run is absent);
- <case>ReachedEnd, <case>Quiet (energy balance within 5 % of the external
  work), alphaSolidConserved (mapping error <= 1e-3 at every step).
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks

run = sys.argv[1]
sys.path.insert(0, os.path.join(run, 'case4'))
from summary import results, table
from jetChecks import reached_end, energy_balance, worst_mapping_error

c = checks('waterJet2DConfined')

e = table(os.path.join(run, 'still'), 'energy.dat')[-1]
c.true('stillReachedEnd', e[0] >= 0.999*5e-6, f"solid time {e[0]*1e6:.2f} us vs 5 us")
loads = table(os.path.join(run, 'still'), 'loads.dat')[-1]
# loads.dat: time, then per group (bottom, top, sides) ux uy uz Fx Fy Fz
topUy = loads[1 + 6 + 1]
c.true('stillStart', e[1] <= 1e-9 and abs(topUy) <= 1e-9,
       f"no jet, 5 us: kinetic {e[1]:.3g} J/m (tol 1e-9), top mean uy "
       f"{topUy:.3g} m (tol 1e-9)")

r = {k: results(os.path.join(run, k))
     for k in ('case4', 'case5', 'case6', 'case7', 'case5vapour')}
for k, v in r.items():
    print(f"    {k}: {v['started']} cracks started ({v['startedTensile']} tensile, "
          f"{v['startedShear']} shear, {v['startedMixed']} mixed) within "
          f"|x| <= {v['startedOffMax']*1e3:.2f} mm (rms {v['startedOffRms']*1e3:.2f} mm), "
          f"{v['startedDepthMax']*1e3:.2f} mm deep")
    print(f"    {k}: {v['cracks']} broken ({v['tensile']} tensile, {v['shear']} "
          f"shear, {v['mixed']} mixed), detached {v['detached']*1e6:.3g} mm2, "
          f"peak sigma1 near the jet {v['peakTension']/1e6:.2f} MPa = "
          f"{v['tensionRatio']:.2f} ft at {v['peakTensionTime']*1e6:.0f} us, x "
          f"{v['peakTensionX']*1e3:.2f} mm, {v['peakTensionDepth']*1e3:.2f} mm deep; "
          f"peak stagnation {v['peakStagnation']/1e6:.1f} MPa, wall {v['wall']:.0f} s")
reached_end(c, r, 1.2e-4)
for k in r:
    bal = energy_balance(run, k)
    c.true(f'{k}Quiet', bal <= 0.05,
           f"|energy balance|/external work = {bal:.3g} (tol 0.05)")
worstMap = worst_mapping_error(run, r)
c.true('alphaSolidConserved', worstMap <= 1e-3,
       f"max |mapped - solid area|/solid area over the steps = {worstMap:.3g} (tol 1e-3)")
c4, c5, c6, c7 = r['case4'], r['case5'], r['case6'], r['case7']
c5v = r['case5vapour']
c.true('case4Cracks', c4['started'] > 0,
       f"Case 4 {c4['started']} cracks started (need > 0)")
c.true('backPressureReduces',
       c5['started'] < c4['started'] and c7['started'] < c6['started'],
       f"cracks started, back pressure 2.5 vs 0.1 MPa: Case 5 {c5['started']} vs "
       f"Case 4 {c4['started']}, Case 7 {c7['started']} vs Case 6 {c6['started']} "
       f"(need fewer)")
c.true('vapourBoundPulls', c5v['started'] > c5['started'],
       f"Case 5 cracks started: water pulling to the vapour pressure "
       f"{c5v['started']} vs 0.1 MPa below the ambient {c5['started']} (need more)")
c.true('poreWidens',
       c6['started'] > c4['started'] and c7['started'] > c5['started']
       and c6['startedDepthMax'] > c4['startedDepthMax'],
       f"cracks started, pore on vs off: Case 6 {c6['started']} vs Case 4 "
       f"{c4['started']}, Case 7 {c7['started']} vs Case 5 {c5['started']} "
       f"(need more); deepest Case 6 {c6['startedDepthMax']*1e3:.2f} mm vs Case 4 "
       f"{c4['startedDepthMax']*1e3:.2f} mm (need deeper)")
# The unconfined slab of the same Alltest run (tests/cases/waterJet2D runs
# first); without it the check is skipped, not faked
unconfinedDir = os.path.join(os.environ['FDEM_PROJECT_DIR'], 'tests', 'run',
                             'waterJet2D', 'gildehaus')
if os.path.isdir(os.path.join(unconfinedDir, 'postProcessing')):
    unconfined = results(unconfinedDir)['peakTension']
    c.true('confinementReduces', c4['peakTension'] <= 0.5*unconfined,
           f"peak sigma1 near the jet: Case 4 {c4['peakTension']/1e6:.2f} MPa vs "
           f"unconfined {unconfined/1e6:.2f} MPa (need <= half)")
else:
    print('SKIP waterJet2DConfined.confinementReduces: no unconfined run in '
          + unconfinedDir)
c.exit()
