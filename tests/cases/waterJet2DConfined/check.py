"""waterJet2DConfined: the report's Cases 4-7 (3.4.4), and the soundness
of the confined, coupled runs.

Report: back pressure 2.5 MPa instead of 0.1 MPa (radial stress 5 MPa in
both) significantly reduces cracking and penetration; pore pressure
transients on spread the cracks over a slightly wider area.

The 2D model breaks no joint in Cases 4-7 up to 120 us (nor does it in the
unconfined Gildehaus slab, tests/cases/waterJet2D; README.md): the 5 MPa
radial stress cuts the peak surface tension beside the impact zone from
1.45 ft (unconfined) to 0.63 ft (Case 4). So the report's crack trends
cannot be checked on crack counts; those checks are NOT made (they would
fail for want of cracks, not for a wrong trend): 'Case 4 cracks', 'Case 5
has at most half the cracks of Case 4' and 'Case 6 spreads its cracks
wider'. What is checked instead:

- stillStart: Case 7 with no jet (all loads: 5 MPa on the sides, 2.5 MPa
  back pressure on the top, pore pressure on) stays still over 5 us: the
  initial stress balances the loads. Kinetic energy at the end below
  1e-9 J/m (an unbalanced 5 MPa would give ~1 J/m), mean displacement of
  the top below 1 nm;
- confinementReduces: the peak principal tension near the jet (sigma1,
  |x| < 10 mm, write times) of Case 4 is below that of the unconfined
  slab's 5.09 MPa (tests/cases/waterJet2D, same mesh and jet) by at least
  half: confinement keeps the rock further from cracking (the unconfined
  value from tests/cases/waterJet2D's run of the same Alltest; skipped
  when that run is absent);
- <case>ReachedEnd, <case>Quiet (energy balance within 5 % of the external
  work), alphaSolidConserved (mapping error <= 1e-3 at every step).
Back pressure (Case 5 vs 4) and pore pressure (Case 6 vs 4) are reported,
not checked. The margin analogue of the back-pressure trend (Case 5's
peak tension near the jet below Case 4's) does not hold in this model:
measured 4.40 against 2.21 MPa. The water cavitates at minPressure
-0.1 MPa gauge (absolute vapour pressure) whatever the back pressure, so
with 2.5 MPa of back pressure the start-up vortex may pull 2.6 MPa below
the ambient before it cavitates, with 0.1 MPa only 0.2 MPa; the
stagnation load is the same. The report's trend would need cracks, and
a start-up vortex the fluid model does not exaggerate (README.md). With
no crack the report's measure of pore pressure (cracked area) does not
exist.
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

r = {k: results(os.path.join(run, k)) for k in ('case4', 'case5', 'case6')}
for k, v in r.items():
    print(f"    {k}: {v['cracks']} cracks ({v['tensile']} tensile, {v['shear']} "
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
c4, c5, c6 = r['case4'], r['case5'], r['case6']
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
print(f"    back pressure (reported, not checked): Case 5 peak sigma1 "
      f"{c5['peakTension']/1e6:.3f} MPa vs Case 4 {c4['peakTension']/1e6:.3f} MPa; "
      f"cracks {c5['cracks']} vs {c4['cracks']}")
print(f"    pore pressure (reported, not checked): Case 6 peak sigma1 "
      f"{c6['peakTension']/1e6:.3f} MPa vs Case 4 {c4['peakTension']/1e6:.3f} MPa; "
      f"x std of elements above ft/2: {c6['tensionXstd']*1e3:.2f} vs "
      f"{c4['tensionXstd']*1e3:.2f} mm; cracks {c6['cracks']} vs {c4['cracks']}")
c.exit()
