"""waterJet2DConfined: the report's Cases 4-7 (3.4.4), and the soundness
of the confined, coupled runs.

Report: Case 4 cracks; pore pressure transients on spread the cracks over
a slightly wider area beneath and to the side of the jet; back pressure
2.5 MPa instead of 0.1 MPa (radial stress 5 MPa in both) significantly
reduces cracking and penetration.

Cracks are the report's (summary.py: cracks started, joints past the
failure criterion, broken or softening); none breaks through in 120 us
(tests/cases/waterJet2D). Measured (default mesh, 120 us): Case 4 4
cracks (beside the jet, |x| ~ 6 mm, 0.24 mm deep), Case 5 20 (beside),
Case 6 98 (beneath the jet, |x| <= 2.8 mm, to 4.0 mm deep), Case 7 219
(|x| <= 3.6 mm, 7.1 mm deep), all tensile. With pore pressure on, the
jet's compression raises p (undrained, B = 0.85) under the impact, and
the joints fail on the effective stress sigma_n + alpha p (Terzaghi):
cracks start beneath the jet where the total stress is compressive.
Checked:

- stillStart: Case 7 with no jet (all loads: 5 MPa on the sides, 2.5 MPa
  back pressure on the top, pore pressure on) stays still over 5 us: the
  initial stress balances the loads. Kinetic energy at the end below
  1e-9 J/m (an unbalanced 5 MPa would give ~1 J/m), mean displacement of
  the top below 1 nm;
- case4Cracks: Case 4 starts cracks (the report's Fig. 13);
- poreWidens: pore pressure on starts cracks over a larger, deeper area
  at both back pressures: more cracks (Case 6 than 4, Case 7 than 5) and
  reaching deeper below the top (Case 6 than 4). The report's "slightly"
  is not checked: the model's effect is large (98 against 4);
- confinementReduces: the peak principal tension near the jet (sigma1,
  |x| < 10 mm, write times) of Case 4 is below that of the unconfined
  slab's 5.09 MPa (tests/cases/waterJet2D, same mesh and jet) by at least
  half: confinement keeps the rock further from cracking (the unconfined
  value from tests/cases/waterJet2D's run of the same Alltest; skipped
  when that run is absent);
- <case>ReachedEnd, <case>Quiet (energy balance within 5 % of the external
  work), alphaSolidConserved (mapping error <= 1e-3 at every step).
Back pressure is reported, not checked: the model goes the other way
(Case 5 20 cracks against Case 4's 4, Case 7 219 against Case 6's 98).
Pore pressure off, the water cavitates at minPressure -0.1 MPa gauge
(absolute vapour pressure) whatever the back pressure, so with 2.5 MPa
of back pressure the start-up vortex may pull 2.6 MPa below the ambient
before it cavitates, with 0.1 MPa only 0.2 MPa (the cracks of Cases 4, 5
lie under the vortex, beside the jet); pore pressure on, the rock is
saturated at the back pressure (p0 = pb) under the same total radial
stress, so its effective confinement is 5 - alpha pb MPa: 2.7 MPa at
2.5 MPa of back pressure. The report adds the back pressure onto the
fluid pressure with, as far as it says, neither (README.md).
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
     for k in ('case4', 'case5', 'case6', 'case7')}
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
c.true('case4Cracks', c4['started'] > 0,
       f"Case 4 {c4['started']} cracks started (need > 0)")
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
print(f"    back pressure (reported, not checked): cracks started Case 5 "
      f"{c5['started']} vs Case 4 {c4['started']}, Case 7 {c7['started']} vs "
      f"Case 6 {c6['started']}; peak sigma1 Case 5 {c5['peakTension']/1e6:.3f} MPa "
      f"vs Case 4 {c4['peakTension']/1e6:.3f} MPa")
c.exit()
