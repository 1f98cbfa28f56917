#!/usr/bin/python3
"""Pictures of the confined water-jet cases (Cases 4-7), PNG:

    <case>/pictures/*.png      each case's own, made by its Allrun (the
                               waterJet2D pictures: the rock by sigma1 and
                               the cracks by mode, the fluid around it,
                               cracks, energies, stagnation pressure)
    pictures/cracks.png        the cracks started (broken + damaged joints)
                               of the cases that ran, against time
    pictures/stagnationPressure.png  their stagnation pressure against time

    pictures.py                (run from this directory; lists them all)

The drawing is etc/python/fdemPictures.py. A picture that cannot be made
is listed with the reason; the script always exits 0.
"""
import glob
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR')
                                or os.path.join(here, '..', '..', '..'),
                                'etc', 'python'))
try:
    import fdemPictures as fp
    from matplotlib import pyplot as plt
except Exception as e:                                # noqa: BLE001
    print(f'pictures: none made: {type(e).__name__}: {e} (etc/python/'
          f'fdemPictures.py of $FDEM_PROJECT_DIR: . etc/bashrc sets it)')
    sys.exit(0)

LABEL = {'case4': 'case 4: pb 0.1 MPa, no pore pressure',
         'case5': 'case 5: pb 2.5 MPa, no pore pressure',
         'case6': 'case 6: pb 0.1 MPa, pore pressure',
         'case7': 'case 7: pb 2.5 MPa, pore pressure'}
cases = [c for c in sorted(LABEL) if os.path.isdir(os.path.join(here, c, 'postProcessing'))]


def compare(path, series, ylabel, title):
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    n = 0
    for c in cases:
        try:
            t, y = series(os.path.join(here, c))
        except Exception:                             # noqa: BLE001
            continue
        ax.plot(t*1e6, y, lw=1.4, label=LABEL[c])
        n += 1
    if not n:
        plt.close(fig)
        raise RuntimeError('no case has the data')
    ax.set_xlabel('time [us]')
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc='upper left')
    fig.tight_layout()
    fp._finish(fig, path)


def started(case):
    c = fp.table(case, 'cracks.dat')
    return c['Time'], c['nCracks'] + c.get('nDamaged', 0*c['nCracks'])


def stagnation(case):
    t, p = fp.stagnation_series(case)
    return t, p/1e6


def main():
    if not cases:
        print('pictures: none made: no case has run (case4 ... case7)')
        return
    pics = fp.Pictures(here)
    pics.make('cracks', 'cracks started (broken + damaged) against time, the cases '
              'side by side', compare, started, 'cracks started (broken + damaged '
              'joints) [-]', 'Cases 4-7: cracks started')
    pics.make('stagnationPressure', 'stagnation pressure against time, the cases '
              'side by side', compare, stagnation, 'stagnation pressure on the rock '
              '[MPa]', 'Cases 4-7: pressure on the axis (rho p + back pressure)')
    pics.report()
    for c in cases:
        png = sorted(glob.glob(os.path.join(here, c, 'pictures', '*.png')))
        print(f'{c}: {len(png)} pictures in {os.path.join(here, c, "pictures")}: '
              + ', '.join(os.path.basename(p) for p in png))


sys.exit(fp.main(main))
