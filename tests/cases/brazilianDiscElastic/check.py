"""Elastic Brazilian disc through fdemSolidFoam (2D plane strain, D = 10 mm,
Gildehaus E = 19.5 GPa, coarse mesh h = 0.5 mm, platens at 0.1 m/s).

Checks:
- centre stress sigma_xx against Hondros' 2P/(pi D t) (t = 1 m), P from the
  platen reaction in loads.dat: 5 % (the issue's tolerance);
- the two platen reactions balance (quasi-static): 5 % of P;
- energy balance in energy.dat: |balance| <= 1 % of the external work;
- the VTK series lists every write;
- E = -1 is refused: non-zero exit, message naming the file, entry, value;
- a solid deltaT of twice the stable step is refused likewise;
- missingSolidStops: an fdemSolid that cannot be built (its properties
  file missing) stops fdemSolidFoam, naming it (OpenFOAM alone warns and
  runs the time loop without it, exit 0);
- badThreadsRefused: threads 0 is refused, naming the entry, the value
  and what is allowed;
- restartRefused: startFrom latestTime on a write time without the
  solid's state (<time>/fdemSolid/state removed) is refused, naming the
  time and the missing file.
"""
import glob
import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, dat_rows

run = sys.argv[1]
case = os.path.join(run, 'disc')
c = checks('brazilianDiscElastic')
D = 10e-3

out = subprocess.run(['/usr/bin/python3', os.path.join(case, 'summary.py'), case],
                     capture_output=True, text=True)
text = out.stdout
m = re.search(r'centre sigma_xx\s+([-0-9.e+]+) MPa .* = ([-0-9.e+]+) MPa; ratio', text)
if not m:
    c.true('centreStress', False, 'summary.py printed no centre stress: ' + text + out.stderr)
else:
    c.close('centreStress', float(m.group(1)), float(m.group(2)), 0.05, unit=' MPa')


loads = dat_rows(glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*/loads.dat'))[0])[-1]
P = -loads['top_Fy']
c.true('reactionBalance', abs(loads['top_Fy'] + loads['bottom_Fy']) <= 0.05 * P,
       f'top {loads["top_Fy"]:.5g} N/m, bottom {loads["bottom_Fy"]:.5g} N/m '
       f'(|sum| <= 5 % of {P:.5g})')

energy = dat_rows(glob.glob(os.path.join(case, 'postProcessing/fdemSolid/*/energy.dat'))[0])[-1]
c.true('energyBalance', abs(energy['balance']) <= 0.01 * abs(energy['external']),
       f'kinetic + elastic + dissipated - external = {energy["balance"]:.3g} J '
       f'vs external work {energy["external"]:.4g} J (tol 1 %)')

pvd = open(os.path.join(case, 'VTK', 'fdemSolid.pvd')).read()
nListed = len(re.findall(r'<DataSet', pvd))
nFiles = len(glob.glob(os.path.join(case, 'VTK', 'fdemSolid', '*.vtu')))
c.true('vtkSeries', nListed == nFiles == 7,
       f'{nListed} data sets listed, {nFiles} files (7 expected: t = 0 and 6 writes)')

bad = os.path.join(run, 'badE')
status = int(open(os.path.join(bad, 'exitStatus')).read())
log = open(os.path.join(bad, 'log.fdemSolidFoam')).read()
ok = status != 0 and "entry 'E' = -1" in log and 'fdemProperties' in log and '> 0' in log
c.true('badInputRefused', ok,
       f'exit status {status}; message names file, entry, value, allowed range: {ok}')

bad = os.path.join(run, 'badDeltaT')
status = int(open(os.path.join(bad, 'exitStatus')).read())
log = open(os.path.join(bad, 'log.fdemSolidFoam')).read()
ok = status != 0 and "entry 'deltaT'" in log and 'above the stable time step' in log
c.true('unstableStepRefused', ok,
       f'deltaT = 2 x stable step: exit status {status}, refused naming the entry and the stable step: {ok}')

c.refused('missingSolidStops', os.path.join(run, 'noSolid'), 'log.fdemSolidFoam',
          ('could not be built', 'fdemPropertiesMissing'))
c.refused('badThreadsRefused', os.path.join(run, 'badThreads'), 'log.fdemSolidFoam',
          ("'threads' = 0", 'allowed auto or a number >= 1'), 'FOAM FATAL IO ERROR')
c.refused('restartRefused', os.path.join(run, 'restart'), 'log.fdemSolidFoam',
          ('start time 3e-05', "'startFrom'", 'fdemSolid/state', 'is missing',
           'allowed: a start at time 0'), 'FOAM FATAL IO ERROR')
c.exit()
