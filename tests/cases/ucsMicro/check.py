"""Checks of tests/cases/ucsMicro (the ucsMicro tutorial on a small mesh,
two quasi-static load levels):

- patchE, patchNu: no pores, every joint's penalty 1000 E: the sample's
  E and nu (plane strain, from sigma/eps_y and eps_x/eps_y:
  summary.py) are the grains' 83.1 GPa and 0.17 to 1 % (the joints'
  compliance h/k_n a thousandth of the grains': what is left is the
  homogenisation's own error, a uniform stress state that linear
  triangles carry exactly);
- jointComplianceInSeries: the joints' compliance adds to the grains'
  in series, 1/E_eff = 1/E + k/k_n: k fitted to the patch run predicts
  the E of the same mesh with Table 4's intra-grain penalty (5 E) on
  every joint to 2 % (measured: k = 2.9, E 0.63 of the grains');
- weakeningLowersStiffness: porous (22 %), E falls as w = 1, 10, 100;
- poresLowerStiffness: no pores with w = 1 stiffer than 22 % pores;
- elastic: no joint broken or damaged in any run (the stiffness is the
  elastic one); nuBounded: 0 < nu < 0.5 in every run.
"""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks  # noqa: E402

run = sys.argv[1]
sys.path.insert(0, os.path.join(run, 'porous'))
from summary import results  # noqa: E402

c = checks('ucsMicro')
porous = results(os.path.join(run, 'porous'))
dense = results(os.path.join(run, 'dense'))
patch = results(os.path.join(run, 'patch'))
for name, r in (('porous', porous), ('dense', dense), ('patch', patch)):
    for w, v in r.items():
        print(f"    {name} w {w:g}: E {v['E']/1e9:.3f} GPa, nu {v['nu']:.4f} "
              f"(E' {v['Ep']/1e9:.3f} GPa, nu' {v['nup']:.4f}), {v['levels']} "
              f"levels to strain {v['strain']:.3g}, broken {v['broken']}, "
              f"damaged {v['damaged']}")

p = patch.get(1.0)
c.close('patchE', p['E'] if p else 0, 83.1e9, 0.01)
c.close('patchNu', p['nu'] if p else 0, 0.17, 0.01)
ws = sorted(porous)
E = [porous[w]['E'] for w in ws]
c.true('weakeningLowersStiffness',
       ws == [1.0, 10.0, 100.0] and all(a > b for a, b in zip(E, E[1:])),
       'porous E at w ' + ', '.join(f'{w:g}: {e/1e9:.3f} GPa' for w, e in zip(ws, E))
       + ' (need falling)')
# The joints' compliance adds to the grains' in series: 1/E_eff = 1/E +
# k/k_n, k fitted to the patch run (k_n = 1000 E) predicts the dense
# run's E with Table 4's intra-grain k_n = 415.5 GPa = 5 E
d = dense.get(1.0)
Eq, kPatch, kDense = 83.1e9, 83.1e12, 415.5e9
k = (1/p['E'] - 1/Eq)*kPatch if p else 0
predicted = 1/(1/Eq + k/kDense)
c.close('jointComplianceInSeries', d['E'] if d else 0, predicted, 0.02)
print(f"    the joints' compliance: k = {k:.3f} (1/E_eff = 1/E + k/k_n), "
      f"predicted E {predicted/1e9:.2f} GPa with k_n = 5 E")
c.true('poresLowerStiffness', d is not None and d['E'] > porous[1.0]['E'],
       f"w 1: no pores {d['E']/1e9:.3f} GPa, 22 % pores "
       f"{porous[1.0]['E']/1e9:.3f} GPa (need the first larger)")
allRuns = [v for r in (porous, dense, patch) for v in r.values()]
c.true('elastic', len(allRuns) == 5 and all(v['broken'] == 0 and v['damaged'] == 0
                                            for v in allRuns),
       f"{len(allRuns)} runs, broken {sum(v['broken'] for v in allRuns)}, damaged "
       f"{sum(v['damaged'] for v in allRuns)} (need 5 runs, none)")
c.true('nuBounded', all(0 < v['nu'] < 0.5 for v in allRuns),
       'nu ' + ', '.join(f"{v['nu']:.3f}" for v in allRuns))
c.exit()
