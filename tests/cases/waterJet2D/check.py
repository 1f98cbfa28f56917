"""waterJet2D, shortened: the report's trends for the three rocks of
Table 1 (3.4.2, 3.4.3), from each run's summary (summary.py results()).

Report: Gildehaus sandstone cracks and erodes; Dortmund sandstone comes
near minor damage; Icelandic basalt has no fragment removal; the first
crack is tensile, most cracks are tensile, ~20 % mixed mode, no pure
shear.

Checks (each on measured numbers, each can fail):
- gildehausCracks: Gildehaus has broken joints and detached material;
- basaltIntact: basalt has no broken joint (0 cracks);
- dortmundBelowGildehaus: Dortmund has fewer cracks than Gildehaus;
- firstCrackTensile: the first Gildehaus crack is tensile;
- tensileMost: tensile share of Gildehaus cracks >= 50 %;
- shearRare: pure shear share of Gildehaus cracks <= 10 %;
- <rock>ReachedEnd: each run reached endTime (a killed run fails);
- solidQuiet: the solid's energy balance (kinetic + elastic + dissipated
  - external work) within 5 % of the external work for every rock (the
  coupled run is sound up to endTime).
"""
import glob
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks

run = sys.argv[1]
sys.path.insert(0, os.path.join(run, 'gildehaus'))
from summary import results, table

c = checks('waterJet2D')
r = {rock: results(os.path.join(run, rock))
     for rock in ('gildehaus', 'dortmund', 'basalt')}
for rock, v in r.items():
    print(f"    {rock}: {v['cracks']} cracks ({v['tensile']} tensile, "
          f"{v['shear']} shear, {v['mixed']} mixed), {v['fragments']} fragments, "
          f"detached {v['detached']*1e6:.3g} mm2, first crack "
          f"{v['firstCrackMode']} at {(v['firstCrackTime'] or 0)*1e6:.1f} us, "
          f"peak stagnation {v['peakStagnation']/1e6:.1f} MPa, wall {v['wall']:.0f} s")

g, d, b = r['gildehaus'], r['dortmund'], r['basalt']
c.true('gildehausCracks', g['cracks'] > 0 and g['detached'] > 0,
       f"Gildehaus {g['cracks']} cracks, detached {g['detached']*1e6:.3g} mm2 "
       f"(need > 0 and > 0)")
c.true('basaltIntact', b['cracks'] == 0,
       f"basalt {b['cracks']} cracks (need 0)")
c.true('dortmundBelowGildehaus', d['cracks'] < g['cracks'],
       f"Dortmund {d['cracks']} cracks vs Gildehaus {g['cracks']} (need fewer)")
c.true('firstCrackTensile', g['firstCrackMode'] == 'tensile',
       f"first Gildehaus crack {g['firstCrackMode']} (need tensile)")
n = max(g['cracks'], 1)
c.true('tensileMost', g['cracks'] > 0 and g['tensile']/n >= 0.5,
       f"tensile {g['tensile']}/{g['cracks']} = {100*g['tensile']/n:.0f} % (need >= 50 %)")
c.true('shearRare', g['cracks'] > 0 and g['shear']/n <= 0.10,
       f"shear {g['shear']}/{g['cracks']} = {100*g['shear']/n:.0f} % (need <= 10 %)")
endTime = float(os.environ.get('endTime', '7.85e-5'))
for rock, v in r.items():
    c.true(f'{rock}ReachedEnd', v['time'] >= 0.995*endTime,
           f"solid time {v['time']*1e6:.2f} us vs endTime {endTime*1e6:.2f} us")
worst = 0.0
for rock in r:
    e = table(os.path.join(run, rock), 'energy.dat')[-1]
    worst = max(worst, abs(e[5])/max(abs(e[4]), 1e-30))
c.true('solidQuiet', worst <= 0.05,
       f"max |energy balance|/external work over the rocks = {worst:.3g} (tol 0.05)")
c.exit()
