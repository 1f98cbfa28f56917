"""Checks of the tutorials' pictures (tests/cases/pictures/Alltest).

For each expected PNG of the shortened brazilianDisc (disc/) and waterJet2D
(jet/): the file is a valid PNG (signature, IHDR, decodes), of a sane size
(300-4000 px wide, 200-4000 px high), and not blank: the standard deviation
of its grey levels (0-1) above 0.05, more than 3 % of its pixels not white,
and coloured pixels (max - min of R, G, B > 0.15) over 5 % of the image for
the fields (rock*, fluid*: measured 17-24 %) and over 0.1 % for the plots
(their curves: measured 0.19-2 %). Measured on a plot with its axes, grid
and labels but no curve: grey std 0.084, 2.8 % not white, 0 % coloured;
a white image has 0, 0, 0. Also: the pictures' log
lists each PNG, the top-level list names no picture as "not made" beyond
the expected one (the jet has no crack in 15 us: no first-crack picture),
and the pictures script on an empty case exits 0 and says why it made
nothing.
"""
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks                           # noqa: E402

import numpy as np                                    # noqa: E402
import matplotlib                                     # noqa: E402
matplotlib.use('Agg')
import matplotlib.image as mpimg                      # noqa: E402

run = sys.argv[1]
c = checks('pictures')

EXPECTED = {
    'disc': ['rockLast', 'rockFirstCrack', 'cracks', 'energy', 'loadDisplacement'],
    'jet': ['rockLast', 'cracks', 'energy', 'stagnationPressure', 'fluidLast'],
}
NOT_MADE_OK = {'disc': set(), 'jet': {'rockFirstCrack'}}


def png_size(path):
    with open(path, 'rb') as f:
        head = f.read(24)
    if head[:8] != b'\x89PNG\r\n\x1a\n' or head[12:16] != b'IHDR':
        return None
    return struct.unpack('>II', head[16:24])


for case, names in EXPECTED.items():
    log = os.path.join(run, case, 'log.python3.pictures')
    text = open(log).read() if os.path.exists(log) else ''
    for name in names:
        path = os.path.join(run, case, 'pictures', name + '.png')
        label = f'{case}.{name}'
        if not os.path.exists(path):
            c.true(label, False, f'{path} missing; pictures log: '
                   + ' | '.join(l.strip() for l in text.splitlines()
                                if 'not made' in l))
            continue
        size = png_size(path)
        try:
            img = mpimg.imread(path)
        except Exception as e:                        # noqa: BLE001
            c.true(label, False, f'not a readable PNG: {e}')
            continue
        rgb = img[..., :3] if img.ndim == 3 else img[..., None]
        grey = rgb.mean(axis=2)
        std = float(grey.std())
        inked = float(np.mean(grey < 0.97))
        coloured = float(np.mean(rgb.max(axis=2) - rgb.min(axis=2) > 0.15))
        minColoured = 0.05 if name.startswith(('rock', 'fluid')) else 0.001
        w, h = size if size else (0, 0)
        ok = (size is not None and 300 <= w <= 4000 and 200 <= h <= 4000
              and std > 0.05 and inked > 0.03 and coloured > minColoured
              and name + '.png' in text)
        c.true(label, ok, f'{w} x {h} px (300-4000 x 200-4000), grey std '
               f'{std:.3f} (> 0.05), {100*inked:.1f} % not white (> 3 %), '
               f'{100*coloured:.2f} % coloured (> {100*minColoured:g} %), '
               f'listed in log.python3.pictures: {name + ".png" in text}')
    notMade = {l.split()[0][:-4] for l in text.splitlines()
               if 'not made' in l and l.split() and l.split()[0].endswith('.png')}
    c.true(f'{case}.notMade', notMade <= NOT_MADE_OK[case],
           f'not made: {sorted(notMade) or "none"} (allowed: '
           f'{sorted(NOT_MADE_OK[case]) or "none"})')

empty = os.path.join(run, 'empty')
status = int(open(os.path.join(empty, 'exitStatus')).read())
text = open(os.path.join(empty, 'log.pictures')).read()
nNot = text.count('not made')
pngs = [f for f in os.listdir(os.path.join(empty, 'pictures'))] \
    if os.path.isdir(os.path.join(empty, 'pictures')) else []
c.true('emptyCase', status == 0 and nNot >= 3 and not pngs,
       f'exit status {status} (0), {nNot} pictures listed "not made" with the '
       f'reason (>= 3), {len(pngs)} PNG written (0)')
bad = os.path.join(run, 'badFidelity')
status = int(open(os.path.join(bad, 'exitStatus')).read())
text = open(os.path.join(bad, 'log.Allrun')).read()
c.true('unknownFidelityRefused',
       status != 0 and "Unknown fidelity level 'ultra'" in text and 'coarse standard fine' in text
       and not os.path.exists(os.path.join(bad, 'log.fdemSolidFoam')),
       f'./Allrun -fidelity ultra: exit status {status}, names the levels: {text.strip()[:120]}')
c.exit()
