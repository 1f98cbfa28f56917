#!/usr/bin/python3
"""Pictures of the porous grain-based Brazilian disc run (sample A), PNG in <case>/pictures/:

    rockLast.png          the disc coloured by sigma1 (tension +) with the
                          cracks by mode, at the last write
    rockFirstCrack.png    the same at the first write after the first
                          broken joint
    cracks.png            cracks by mode against time
    energy.png            energy terms against time
    loadDisplacement.png  platen load P against the platen closure, the
                          peak and the indirect strength 2 P/(pi D t)
    sampleA.png           the crack pattern at the last write over the
                          grains (broken joints by mode; inter-grain solid,
                          intra-grain dotted) beside the load per thickness
                          against closure with sample A's peak (Table 3:
                          0.337 kN / 6.85 mm = 49.2 kN/m)

    pictures.py [case]    (default: this directory)

The drawing is etc/python/fdemPictures.py. A picture that cannot be made
is listed with the reason; the script always exits 0.
"""
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR')
                                or os.path.join(here, '..', '..', '..'),
                                'etc', 'python'))
try:
    import fdemPictures
except Exception as e:                                # noqa: BLE001
    print(f'pictures: none made: {type(e).__name__}: {e} (etc/python/'
          f'fdemPictures.py of $FDEM_PROJECT_DIR: . etc/bashrc sets it)')
    sys.exit(0)

case = sys.argv[1] if len(sys.argv) > 1 else '.'
D, t = 10e-3, 1.0                  # disc diameter [m], thickness (2D: 1 m)
tA, PA = 6.85e-3, 0.337            # sample A (Table 3): thickness [m], peak [kN]
load = fdemPictures.brazilian_load(
    D, t, extra=lambda P: f'\n({P*tA:.3f} kN at t = 6.85 mm; sample A: '
                          f'{PA/tA:.1f} kN/m,\n0.337 kN, 3.133 MPa)')


def sampleA(path, case):
    """Crack pattern over the grains, and the load curve against sample A."""
    import numpy as np
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    fp = fdemPictures
    frames = fp.series(case, 'fdemSolid')
    t, f = frames[-1]
    g = fp.read_vtu(f)
    view = fp.View(False)
    polys, owners = fp.polygons(g, view)
    grain = fp.cell_array(g, 'group')
    c = fp.read_vtu(fp.nearest(fp.series(case, 'fdemSolidCracks'), t)[1])
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 5.6),
                                 gridspec_kw=dict(width_ratios=(1, 1.15)))
    shade = 0.62 + 0.33*((grain[owners]*0.618034) % 1.0) if grain is not None \
        else np.full(len(polys), 0.85)
    a0.add_collection(PolyCollection(polys, facecolors=[(v, v, v) for v in shade],
                                     edgecolors='none'))
    counts = {1: 0, 2: 0, 3: 0}
    nInter = 0
    if c.GetNumberOfCells():
        seg, mode, _, _ = fp.crack_segments(c, view)
        inter = fp.cell_array(c, 'interGrain')
        nInter = int(inter.sum())
        for m in (1, 2, 3):
            counts[m] = int(np.sum(mode == m))
            for sel, ls in ((inter > 0.5, 'solid'), (inter <= 0.5, 'dotted')):
                sg = [x for x, k, q in zip(seg, mode, sel) if k == m and q]
                if sg:
                    a0.add_collection(LineCollection(sg, colors=fp.MODES[m][1],
                                                     linewidths=1.8, linestyles=ls, zorder=4))
    a0.autoscale()
    a0.set_aspect('equal')
    a0.set_xlabel('x [mm]')
    a0.set_ylabel('y [mm]')
    n = sum(counts.values())
    a0.set_title(f'broken joints at {t*1e6:.1f} us: {counts[1]} tensile, {counts[2]} shear, '
                 f'{counts[3]} mixed;\n{nInter} of {n} inter-grain (solid; intra-grain dotted); '
                 f'grains grey, pores white', fontsize=9)
    L = fp.table(case, 'loads.dat')
    X, Y = 1e6*(L['bottom_uy'] - L['top_uy']), -1e-3*L['top_Fy']
    k = int(np.argmax(Y))
    a1.plot(X, Y, color='#1f4e9c', lw=1.6, label='this run (plane strain, per metre)')
    a1.plot(X[k], Y[k], 'o', color='#c00000')
    a1.axhline(PA/tA, color='#c00000', ls='--', lw=1.2,
               label=f'sample A peak: 0.337 kN / 6.85 mm = {PA/tA:.1f} kN/m (3.133 MPa)')
    a1.annotate(f'peak {Y[k]:.1f} kN/m = {Y[k]*tA:.3f} kN at t = 6.85 mm,\n'
                f'2P/(pi D t) = {2e3*Y[k]/(math.pi*D)/1e6:.2f} MPa, at {X[k]:.1f} um',
                (X[k], Y[k]), textcoords="offset points", xytext=(-10, 12), ha="right",
                fontsize=8, color='#c00000')
    a1.set_ylim(min(0, Y.min()), 1.15*max(Y.max(), PA/tA))
    a1.set_xlabel('platen closure [um]')
    a1.set_ylabel('platen load P [kN/m]')
    a1.set_title('load against platen closure', fontsize=10)
    a1.grid(alpha=0.3)
    a1.legend(fontsize=8, loc='upper left')
    fig.tight_layout()
    fp._finish(fig, path)


def scene():
    fdemPictures.solidScene(case, load=load)
    pics = fdemPictures.Pictures(case)
    pics.make('sampleA', 'the crack pattern over the grains and the load curve '
              'against sample A', sampleA, case)
    pics.report()


sys.exit(fdemPictures.main(scene))
