"""waterJet3D: the soundness of the 3D coupled run, the exactOverlap reuse
against the exact mapping, and what the 3D model shows of the report's
trends (3.4.2, 3.4.3), from each run's summary (summary.py results()).

Runs (Alltest): Gildehaus sandstone and Icelandic basalt to 65 us (the
peak stagnation pressure at ~60 us), fluid 0.25 mm in the jet box, rock
0.5 mm under the jet; Gildehaus to 5 us with remapDisplacement 0 (exact)
and 0.01 (the tutorial's).

- <rock>ReachedEnd: each run reached its endTime;
- stagnation: the peak stagnation pressure on the rock (axis probe) within
  25 % of rho Umax^2/2 = 51.2 MPa: the jet's core (Umax 320 m/s) is
  intact at 3 nozzle diameters; the tolerance is the mesh's (4 cells per
  nozzle radius: the inlet's face centres carry at most 310 m/s and the
  core diffuses over the 6 mm; README.md: 41.8 MPa = 0.82 on the
  tutorial's mesh);
- solidQuiet: the solid's energy balance within 5 % of the external work;
- alphaSolidConserved: the mapped solid volume matches the solid's to 1e-6
  at every step (the reuse scales each element's pieces to its current
  volume: conservation holds to round-off);
- remapAlpha: alphaSolid with reuse within dim x remapDisplacement = 0.03
  of the exact mapping's in every cell at 5 us;
- remapForce: the fluid force on the rock (coupling.dat) with reuse within
  1e-3 of the exact mapping's at 5 us;
- gildehausNearest: Gildehaus' peak sigma1/ft above basalt's (the report:
  Gildehaus cracks, basalt does not); sigma1 of the stress recovered at
  the mesh's vertices (summary.py), the same with 0.5 and 0.3 mm
  tetrahedra under the jet (0.63 ft for Gildehaus), not the largest
  element's, which samples the elements' scatter (0.83 and 1.67 ft). The
  ranking is this rock mesh's: with 0.6 mm under the jet, or 4 mm away
  from it, basalt's recovered margin is the larger (README.md: the 3D
  margins lie within each other's mesh scatter); the test guards this
  mesh's answer against change, not a converged ranking;
- basaltBelowFt: basalt's recovered peak sigma1 stays below its ft;
- basaltIntact: basalt has no broken joint;
- badRemapRefused: remapDisplacement -0.5 is refused (non-zero exit, a
  FatalIOError naming the entry, the value and what is allowed).
Not checked: the report's crack counts (in the 3D model no joint breaks,
and Gildehaus' recovered peak tension stays at 0.63 ft: README.md, "What
the runs show").
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, read_internal_field

run = sys.argv[1]
sys.path.insert(0, os.path.join(os.environ['FOAM_TUTORIALS'], 'ibPimpleFoam',
                                'waterJet2D'))
from summary import results, table
from jetChecks import reached_end, energy_balance, worst_mapping_error

c = checks('waterJet3D')
r = {rock: results(os.path.join(run, rock)) for rock in ('gildehaus', 'basalt')}
for rock, v in r.items():
    print(f"    {rock}: {v['cracks']} cracks, {v['damaged']} damaged joints "
          f"({v['damagedTensile']} tensile, {v['damagedShear']} shear, "
          f"{v['damagedMixed']} mixed), peak sigma1 {v['peakTension']/1e6:.2f} MPa "
          f"= {v['tensionRatio']:.2f} ft at {v['peakTensionTime']*1e6:.0f} us, "
          f"r {v['peakTensionX']*1e3:.2f} mm; recovered "
          f"{v['recoveredTension']/1e6:.2f} MPa = {v['recoveredRatio']:.2f} ft; "
          f"peak stagnation "
          f"{v['peakStagnation']/1e6:.1f} MPa, wall {v['wall']:.0f} s")

reached_end(c, r, 6.5e-5)
g, b = r['gildehaus'], r['basalt']
c.close('stagnation', g['peakStagnation'], 0.5*1000*320**2, 0.25, unit=' Pa')

worst = max(energy_balance(run, rock) for rock in r)
worstMap = worst_mapping_error(run, r)
c.true('solidQuiet', worst <= 0.05,
       f"max |energy balance|/external work = {worst:.3g} (tol 0.05)")
c.true('alphaSolidConserved', worstMap <= 1e-6,
       f"max |mapped - solid volume|/solid volume over the steps = "
       f"{worstMap:.3g} (tol 1e-6)")

exact, reuse = (os.path.join(run, 'remap' + m) for m in ('0', '0.01'))
aE = read_internal_field(os.path.join(exact, '5e-06', 'alphaSolid'))
aR = read_internal_field(os.path.join(reuse, '5e-06', 'alphaSolid'))
dev = max(abs(x - y) for x, y in zip(aE, aR))
c.true('remapAlpha', len(aE) == len(aR) and dev <= 0.03,
       f"max |alpha(reuse) - alpha(exact)| at 5 us = {dev:.3g} (tol 3 x 0.01)")
fE, fR = (table(d, 'coupling.dat')[-1] for d in (exact, reuse))
mag = lambda row: (row[2]**2 + row[3]**2 + row[4]**2)**0.5
dF = ((fE[2] - fR[2])**2 + (fE[3] - fR[3])**2 + (fE[4] - fR[4])**2)**0.5
c.true('remapForce', dF <= 1e-3*mag(fE),
       f"|F(reuse) - F(exact)|/|F(exact)| at 5 us = {dF/mag(fE):.3g} (tol 1e-3)")

c.true('gildehausNearest', g['recoveredRatio'] > b['recoveredRatio'],
       f"recovered sigma1/ft: Gildehaus {g['recoveredRatio']:.3f}, basalt "
       f"{b['recoveredRatio']:.3f} (need Gildehaus larger)")
c.true('basaltBelowFt', 0 < b['recoveredRatio'] < 1,
       f"basalt recovered peak sigma1/ft = {b['recoveredRatio']:.3f} (need < 1)")
c.true('basaltIntact', b['cracks'] == 0, f"basalt {b['cracks']} cracks (need 0)")
for name, text in (('badRemap', ("'remapDisplacement' = -0.5", 'allowed >= 0')),):
    bad = os.path.join(run, name)
    status = int(open(os.path.join(bad, 'exitStatus')).read())
    log = open(os.path.join(bad, 'log.ibPimpleFoam')).read()
    ok = status != 0 and 'FOAM FATAL IO ERROR' in log and all(t in log for t in text)
    c.true(name + 'Refused', ok,
           f"exit status {status}; FatalIOError names entry, value, allowed: {ok}")
c.exit()
