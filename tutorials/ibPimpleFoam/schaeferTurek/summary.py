"""Schaefer-Turek 2D-1: drag coefficient and pressure difference of the
immersed (ibPimpleFoam) and body-fitted (pimpleFoam) runs, against the
benchmark (cD = 5.5795, dp = 0.11752; cD = 2 F_D/(rho Ubar^2 D))."""
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402
rho, Ubar, D, depth = 1.0, 0.2, 0.1, 0.01
cDref, dpref = 5.5795, 0.11752


def last(path, pattern):
    found = re.findall(pattern, open(path).read())
    return found[-1] if found else None


def dp(case):
    last = fdemCase.probes(case, 'p')[-1]
    return last[1] - last[2]


def row(name, case, app, cD):
    log = os.path.join(case, 'log.' + app)
    cells = last(os.path.join(case, 'log.blockMesh'), r'nCells: (\d+)')
    time = last(log, r'ExecutionTime = ([0-9.eE+-]+) s')
    p = dp(case)
    print(f'{name:12s} {app:13s} {cells:>7s} cells {float(time):8.1f} s  '
          f'cD = {cD:.4f} ({100*(cD/cDref - 1):+.2f} %)  '
          f'dp = {p:.5f} ({100*(p/dpref - 1):+.2f} %)')


ib = os.path.join(here, 'immersed')
Fx = float(last(os.path.join(ib, 'log.ibPimpleFoam'),
                r'force = \(([-+0-9.eE]+) '))
row('immersed', ib, 'ibPimpleFoam', 2*Fx/(rho*Ubar**2*D))

bf = os.path.join(here, 'bodyFitted')
forces = [l for l in open(os.path.join(
    bf, 'postProcessing', 'forces', '0', 'force.dat')) if not l.startswith('#')]
Fx = float(re.findall(r'\(([-+0-9.eE]+) ', forces[-1])[0])/depth
row('bodyFitted', bf, 'pimpleFoam', 2*Fx/(rho*Ubar**2*D))
