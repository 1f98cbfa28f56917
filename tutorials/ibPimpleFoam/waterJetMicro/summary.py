#!/usr/bin/python3
"""The microscale jets' cases side by side and against the report (4.3.3:
by 140 us, Case 1 280 tensile + 40 mixed cracks, 12 % mixed; Case 2 28 +
16, 39 % mixed; the report's model is 3D, a CT-based cylinder, so its
counts are not this slice's: the comparison is the ratio of the two cases
and the mixed shares).

Per case (./case1, ./case2, those that ran), from postProcessing/fdemSolid
and the cracks' VTK: the cracks started (joints past the failure
criterion, broken or softening: the report's count, as waterJet2D's
summary) by mode (1 tensile, 2 shear, 3 mixed) and their mixed share; the
broken joints, likewise, their inter-grain share and where they are (|x|,
depth beneath the top); fragments, detached and eroded area, the first
broken joint. Then the ratios case1 / case2.

    summary.py [case ...]      (default: case1 case2)
"""
import os
import sys

import numpy as np

import fdemCase

# tensile, shear, mixed cracks and the mixed share the report states
REPORT = {'case1': (280, 0, 40, 12), 'case2': (28, 0, 16, 39)}
TOP = 0.020     # the sample's top [m] (Allrun: 5 mm high on y = 15 mm)


def last(rows, key):
    return rows[-1][key] if rows and key in rows[-1] else 0.0


def crack_positions(case):
    """(|x|, depth, interGrain, mode) of the broken joints in the last
    cracks VTK (the joints' midpoints where they were at the start)"""
    try:
        g = fdemCase.read_vtu(fdemCase.last_vtu(case, 'fdemSolidCracks'))
    except RuntimeError:
        return None
    if g.GetNumberOfCells() == 0:
        return np.zeros((0, 4))
    P = fdemCase.reference_points(g)
    cells = fdemCase.simplices(g)
    mid = P[cells].mean(axis=1)
    inter = fdemCase.cell_array(g, 'interGrain')
    mode = fdemCase.cell_array(g, 'mode')
    return np.column_stack([np.abs(mid[:, 0]), TOP - mid[:, 1],
                            inter if inter is not None else np.zeros(len(mid)),
                            mode if mode is not None else np.zeros(len(mid))])


def first_broken(case):
    for r in fdemCase.rows(case, 'cracks'):
        if r.get('nCracks', 0) > 0:
            return r['Time']
    return None


def summarise(case):
    cr = fdemCase.rows(case, 'cracks')
    fr = fdemCase.rows(case, 'fragments')
    out = dict(case=case, time=last(cr, 'Time'))
    for k in ('nTensile', 'nShear', 'nMixed', 'nCracks', 'nDamaged',
              'nDamagedTensile', 'nDamagedShear', 'nDamagedMixed'):
        out[k] = int(last(cr, k))
    n = out['nCracks']
    out['mixed'] = out['nMixed']/n if n else 0.0
    out['started'] = [out[a] + out[b] for a, b in (('nTensile', 'nDamagedTensile'),
                                                  ('nShear', 'nDamagedShear'),
                                                  ('nMixed', 'nDamagedMixed'))]
    ns = sum(out['started'])
    out['nStarted'] = ns
    out['startedMixed'] = out['started'][2]/ns if ns else 0.0
    out['first'] = first_broken(case)
    out['fragments'] = int(last(fr, 'nFragments'))
    out['detached'] = last(fr, 'detachedVolume')
    out['eroded'] = last(fr, 'erodedVolume')
    pos = crack_positions(case)
    out['pos'] = pos
    return out


def main(cases):
    res = [summarise(c) for c in cases
           if os.path.isdir(os.path.join(c, 'postProcessing', 'fdemSolid'))]
    if not res:
        sys.exit('summary.py: no case has run (postProcessing/fdemSolid)')
    print('Microscale water jets (report 4.3), a 2D slice; areas per metre thickness')
    print('| case | t [us] | cracks started: tensile / shear / mixed | mixed share | the report (3D) | '
          'broken: tensile / shear / mixed | broken inter-grain | broken within |x| (rms), depth (max) | '
          'first broken | fragments, detached, eroded |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for r in res:
        rep = REPORT.get(r['case'])
        reps = (f'{rep[0]} / {rep[1]} / {rep[2]}, {rep[3]} %' if rep else '-')
        pos = r['pos']
        if pos is not None and len(pos):
            inter = f'{100*pos[:, 2].mean():.0f} %'
            where = (f'{1e3*pos[:, 0].max():.2f} ({1e3*np.sqrt((pos[:, 0]**2).mean()):.2f}) mm, '
                     f'{1e3*pos[:, 1].max():.2f} mm')
        else:
            inter, where = '-', '-'
        first = f'{1e6*r["first"]:.1f} us' if r['first'] is not None else '-'
        st = r['started']
        print(f'| {r["case"]} | {1e6*r["time"]:.1f} | {st[0]} / {st[1]} / {st[2]} '
              f'| {100*r["startedMixed"]:.0f} % | {reps} '
              f'| {r["nTensile"]} / {r["nShear"]} / {r["nMixed"]} | {inter} | {where} | {first} '
              f'| {r["fragments"]}, {1e6*r["detached"]:.3g} mm^2, {1e6*r["eroded"]:.3g} mm^2 |')
    by = {r['case']: r for r in res}
    if 'case1' in by and 'case2' in by:
        a, b = by['case1'], by['case2']
        ratio = a['nStarted']/b['nStarted'] if b['nStarted'] else float('inf')
        print(f'confinement: cracks started case1 / case2 = {a["nStarted"]} / {b["nStarted"]} = '
              f'{ratio:.3g} (the report: 320 / 44 = 7.3); their mixed share '
              f'{100*a["startedMixed"]:.0f} % -> {100*b["startedMixed"]:.0f} % (the report: 12 % -> 39 %); '
              f'broken {a["nCracks"]} / {b["nCracks"]}')


if __name__ == '__main__':
    main(sys.argv[1:] or ['case1', 'case2'])
