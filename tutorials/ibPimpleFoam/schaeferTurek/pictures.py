#!/usr/bin/python3
"""Pictures of the Schaefer-Turek runs, PNG in pictures/:

    fluidImmersed.png     velocity magnitude and pressure around the
                          immersed cylinder (ibPimpleFoam) at the last write
    fluidBodyFitted.png   the same for the body-fitted cylinder (pimpleFoam)
    drag.png              the drag coefficient cD = 2 F_x/(rho Ubar^2 D)
                          of both against time, and the benchmark's 5.5795

    pictures.py           (run from this directory)

The drawing is etc/python/fdemPictures.py. A picture that cannot be made
is listed with the reason; the script always exits 0.
"""
import glob
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR')
                                or os.path.join(here, '..', '..', '..'),
                                'etc', 'python'))
try:
    import numpy as np
    import fdemPictures as fp
    from matplotlib import pyplot as plt
    from matplotlib.patches import Circle
except Exception as e:                                # noqa: BLE001
    print(f'pictures: none made: {type(e).__name__}: {e} (etc/python/'
          f'fdemPictures.py of $FDEM_PROJECT_DIR: . etc/bashrc sets it)')
    sys.exit(0)

rho, Ubar, D, depth = 1.0, 0.2, 0.1, 0.01       # as summary.py
centre, cDref = (0.2, 0.2), 5.5795


def cylinder(ax):
    ax.add_patch(Circle(centre, D/2, fc='#c8c8c8', ec='k', lw=0.8, zorder=4))


def fluid(path, case, title):
    times = fp.fluid_times(case)
    if not times or times[-1] <= 0:
        raise RuntimeError(f'{case}: no fluid write after t = 0')
    fp.fluid_picture(path, case, times[-1], title, pScale=1.0,
                     pLabel='p/rho [m^2/s^2] (kinematic)', rho=1.0,
                     outline=cylinder, length=(1.0, 'm'))


def drag(path):
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    n = 0
    log = os.path.join(here, 'immersed', 'log.ibPimpleFoam')
    if os.path.exists(log):
        t, F = None, []
        for line in open(log):
            m = re.match(r'^Time = ([-+0-9.eE]+)', line)
            if m:
                t = float(m.group(1))
            m = re.search(r'immersedBody: solid volume = .*?force = \(([-+0-9.eE]+) ', line)
            if m and t is not None:
                F.append((t, float(m.group(1))))
        if F:
            F = np.array(F)
            ax.plot(F[:, 0], 2*F[:, 1]/(rho*Ubar**2*D), label='immersed (ibPimpleFoam)')
            n += 1
    for f in sorted(glob.glob(os.path.join(here, 'bodyFitted', 'postProcessing',
                                            'forces', '*', 'force.dat'))):
        rows = []
        for line in open(f):
            if line.startswith('#'):
                continue
            v = re.findall(r'[-+0-9.eE]+', line)
            if len(v) >= 2:
                rows.append((float(v[0]), float(v[1])/depth))
        if rows:
            F = np.array(rows)
            ax.plot(F[:, 0], 2*F[:, 1]/(rho*Ubar**2*D), label='body-fitted (pimpleFoam)')
            n += 1
    if not n:
        plt.close(fig)
        raise RuntimeError('no force history (immersed/log.ibPimpleFoam, '
                           'bodyFitted/postProcessing/forces)')
    ax.axhline(cDref, color='k', ls='--', lw=0.8, label=f'benchmark {cDref}')
    ax.set_ylim(0.8*cDref, 1.2*cDref)
    ax.set_xlabel('time [s]')
    ax.set_ylabel('drag coefficient cD = 2 F_x/(rho Ubar^2 D) [-]')
    ax.set_title('Schaefer-Turek 2D-1: drag against time', fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fp._finish(fig, path)


def main():
    pics = fp.Pictures(here)
    pics.make('fluidImmersed', 'velocity and pressure, immersed cylinder, last write',
              fluid, os.path.join(here, 'immersed'), 'immersed (ibPimpleFoam)')
    pics.make('fluidBodyFitted', 'velocity and pressure, body-fitted cylinder, '
              'last write', fluid, os.path.join(here, 'bodyFitted'),
              'body-fitted (pimpleFoam)')
    pics.make('drag', 'drag coefficient against time, both', drag)
    pics.report()


sys.exit(fp.main(main))
