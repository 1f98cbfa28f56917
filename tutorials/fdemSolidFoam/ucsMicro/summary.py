#!/usr/bin/python3
"""Porous grain-based UCS sample: the effective stiffness against the
inter-grain penalty weakening coefficient w (report 4.2.2.3, Fig. 26;
the report's fit to sample A: 7.95 GPa for w between 50 and 200).

Each runs/w<w>/ is a quasi-static run (load levels relaxed to their
static state). 2D plane strain, the sides free: at each level the axial
stress sigma = -F_top/W (F per metre, W = 4 mm), the axial strain
eps_y = (u_top - u_bottom)/H (H = 8 mm), the lateral strain
eps_x = (u_right - u_left)/W (the mean displacements of the side faces).
Fitted through the levels (least squares through the origin):
    E' = sigma/(-eps_y), nu' = eps_x/(-eps_y)  (plane strain's apparent values)
    nu = nu'/(1 + nu'), E = E' (1 - nu^2)     (the material's, plane strain)
Printed per run: E, nu, E', nu', the broken and damaged joints at the end
(none expected: the elastic range), and the w where E crosses 7.95 GPa
(log-linear between the runs). Writes pictures/stiffness.png.

Usage: summary.py [case]
"""
import glob
import math
import os
import re
import sys

import numpy as np

case = sys.argv[1] if len(sys.argv) > 1 else '.'
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402

W, H = 4e-3, 8e-3
E_REPORT = 7.95e9


def stiffness(run):
    """E, nu, E', nu', broken, damaged of one run."""
    c = fdemCase.table(run, 'loads')
    sigma = -c['top_Fy']/W
    epsY = (c['top_uy'] - c['bottom_uy'])/H
    epsX = (c['right_ux'] - c['left_ux'])/W
    keep = np.abs(epsY) > 0
    e, s, x = -epsY[keep], sigma[keep], epsX[keep]
    Ep = float(np.dot(e, s)/np.dot(e, e))
    nup = float(np.dot(e, x)/np.dot(e, e))
    nu = nup/(1 + nup)
    cr = fdemCase.table(run, 'cracks')
    return dict(E=Ep*(1 - nu*nu), nu=nu, Ep=Ep, nup=nup, levels=int(keep.sum()),
                strain=float(e.max()), broken=int(cr['nCracks'][-1]),
                damaged=int(cr['nDamaged'][-1]))


def results(case='.'):
    out = {}
    for run in glob.glob(os.path.join(case, 'runs', 'w*')):
        m = re.match(r'w([0-9.eE+-]+)$', os.path.basename(run))
        if not m:
            continue
        try:
            out[float(m.group(1))] = stiffness(run)
        except (RuntimeError, KeyError, IndexError):
            print(f'{run}: no load levels (not run, or running)')
    return dict(sorted(out.items()))


def crossing(r, target):
    """w where E falls through target, log-linear between the runs."""
    ws = list(r)
    for a, b in zip(ws, ws[1:]):
        Ea, Eb = r[a]['E'], r[b]['E']
        if (Ea - target)*(Eb - target) <= 0 and Ea != Eb:
            f = (target - Ea)/(Eb - Ea)
            return math.exp(math.log(a) + f*(math.log(b) - math.log(a)))
    return None


if __name__ == '__main__':
    r = results(case)
    settings = os.path.join(case, 'log.settings')
    if os.path.isfile(settings):
        print('settings:', open(settings).read().strip())
    print('| weakening w | E [GPa] | nu | E\' = sigma/eps (plane strain) [GPa] | nu\' | levels, strain | broken / damaged joints |')
    print('|---|---|---|---|---|---|---|')
    for w, v in r.items():
        print(f"| {w:g} | {v['E']/1e9:.2f} | {v['nu']:.3f} | {v['Ep']/1e9:.2f} | "
              f"{v['nup']:.3f} | {v['levels']}, {v['strain']:.2e} | "
              f"{v['broken']} / {v['damaged']} |")
    wx = crossing(r, E_REPORT) if len(r) > 1 else None
    print(f"E = {E_REPORT/1e9:.2f} GPa (the report's fit to sample A) at w = "
          + (f"{wx:.0f}" if wx else "- (not crossed)")
          + " (the report: between 50 and 200)")
    if len(r) > 1:
        try:
            import matplotlib
            matplotlib.use('Agg')
            import matplotlib.pyplot as plt
            os.makedirs(os.path.join(case, 'pictures'), exist_ok=True)
            fig, ax = plt.subplots(figsize=(5, 3.5))
            ws = list(r)
            ax.semilogx(ws, [r[w]['E']/1e9 for w in ws], 'o-', label='this model')
            ax.axhline(E_REPORT/1e9, color='k', ls='--', lw=0.8,
                       label='7.95 GPa (report, sample A)')
            ax.axvspan(50, 200, color='0.9', label='report: w 50-200')
            ax.set_xlabel('weakening coefficient w = kn intra / kn inter')
            ax.set_ylabel("effective Young's modulus E [GPa]")
            ax.legend(fontsize=8)
            fig.tight_layout()
            path = os.path.join(case, 'pictures', 'stiffness.png')
            fig.savefig(path, dpi=120)
            print('picture:', path)
        except Exception as exc:  # the numbers are the result; a picture is extra
            print('picture not made:', exc)
