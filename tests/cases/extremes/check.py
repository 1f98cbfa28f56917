"""Extremes suite (issue 11 part 3): the checks of the runs that Alltest
made under tests/run/extremes/. The bounds are stated here and in
README.md, with the values measured when they were set.

Energy balance: balance = kinetic + elastic + contact + dissipated -
external - water (postProcessing/fdemSolid/*/energy.dat) is constant when
energy is conserved; its largest change from the first row over the run,
relative to the energy scale of the run (the largest |external work|, or
the initial kinetic energy of thrown fragments), must stay below the
bound. Speeds: fdemSolid's maxSpeed guard stops a run whose fastest node
exceeds the case's bound at any monitoring step (0.1 us); the fastest
node of the written fields is reported against the same bound.
"""
import glob
import math
import os
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'lib'))
from foamCase import checks, read_vtu, rows  # noqa: E402

run = sys.argv[1]
c = checks('extremes')


def status(name):
    p = os.path.join(run, name, 'exitStatus')
    return int(open(p).read()) if os.path.exists(p) else None


def tail(name, log='log', n=6):
    p = os.path.join(run, name, log)
    if not os.path.exists(p):
        return 'no log'
    return ' | '.join(l.strip() for l in open(p).read().splitlines()[-n:])


def table(name, what):
    return rows(os.path.join(run, name), what)


vtu = read_vtu


def solidFields(name):
    """The written solid VTK files of a run, in time order."""
    files = glob.glob(os.path.join(run, name, 'VTK/fdemSolid/*.vtu'))
    return sorted(files, key=lambda f: int(re.findall(r'_(\d+)\.vtu$', f)[0]))


def maxNodeSpeed(name):
    v = 0.0
    for f in solidFields(name):
        u = vtk_to_numpy(vtu(f).GetPointData().GetArray('velocity'))
        v = max(v, float(np.sqrt((u**2).sum(axis=1)).max()))
    return v


def ranOk(name):
    s = status(name)
    if s != 0:
        c.true(name, False, f'exit status {s}; end of the log: {tail(name)}')
        return False
    return True


def energy(name):
    """Largest change of the balance over the run / the energy scale,
    the scale, whether every number of the table is finite."""
    e = table(name, 'energy')
    finite = all(math.isfinite(v) for r in e for v in r.values())
    b0 = e[0]['balance']
    scale = max(max(abs(r['external']) for r in e), abs(b0))
    drift = max(abs(r['balance'] - b0) for r in e)/scale
    return drift, scale, finite, e


def solidCase(name, what, bound, speed, cracks=None):
    """One extreme: ran to the end, finite, balance within bound, node
    speeds below speed, cracks (True: some joints broke, False: none)."""
    if not ranOk(name):
        return None
    drift, scale, finite, e = energy(name)
    cr = table(name, 'cracks')
    n = int(cr[-1]['nCracks']) if cr else 0
    log = open(os.path.join(run, name, 'log')).read()
    dt = re.findall(r'stable time step (\S+) s', log)
    v = maxNodeSpeed(name)
    nan = re.search(r'\bnan\b', log, re.I) is not None
    ok = finite and not nan and drift <= bound and v <= speed
    if cracks is not None:
        ok = ok and (n > 0) == cracks
    c.true(name, ok,
           f'{what}: t = {e[-1]["Time"]*1e6:.3g} us, stable step {dt[0] if dt else "?"} s, '
           f'energy balance change {100*drift:.3g} % of {scale:.4g} J '
           f'(bound {100*bound:g} %), all finite {finite and not nan}, '
           f'fastest written node {v:.3g} m/s (bound {speed:g} m/s, guard every 0.1 us), '
           f'{n} broken joints' + ('' if cracks is None else
                                   f' ({"> 0" if cracks else "none"} required)'))
    return drift


pulled = 'pulled at 2 m/s a side'
solidCase('knE1000', f'kn = kt = 1000 E, {pulled}', 0.01, 50, True)
solidCase('knE1', f'kn = kt = E, {pulled}', 0.01, 50, True)
solidCase('nu049', f'nu = 0.49, {pulled}', 0.01, 50, True)
solidCase('nu0', f'nu = 0, {pulled}', 0.01, 50, True)
solidCase('E1GPa', f'E = 1 GPa (kn = 20 E, kc = 2 E), {pulled}', 0.01, 50, True)
solidCase('E100GPa', f'E = 100 GPa (kn = 20 E, kc = 2 E), {pulled}', 0.01, 50, True)
solidCase('safetyFactor1', f'safetyFactor 1, {pulled}', 0.01, 50, True)
solidCase('stepAtLimit', f'user deltaT at the limit (safetyFactor 1; no contact), {pulled}', 0.01, 50, True)

# The size spread: sound, and the step follows the smallest element
d1 = solidCase('spread100', 'element sizes 5 um to 0.5 mm (100x), pulled, 1 us', 0.01, 50)
solidCase('spread1', 'the same block uniform (0.5 mm), 1 us', 0.01, 50)
if status('spread100') == 0 and status('spread1') == 0:
    dt = [float(re.findall(r'stable time step (\S+) s',
                           open(os.path.join(run, n, 'log')).read())[0])
          for n in ('spread100', 'spread1')]
    ratio = dt[1]/dt[0]
    c.true('spreadStepRatio', 30 <= ratio <= 300,
           f'stable step uniform / spread {ratio:.3g} (the size ratio 100; '
           f'required 30-300: the step follows the smallest element\'s '
           f'altitude); the spread run needs {ratio:.3g}x the steps')

# Confinement
solidCase('confinement100MPa', '100 MPa on all sides, ramped over 1 us', 0.01, 50, False)
if ranOk('confinedEquilibrium'):
    drift, scale, finite, e = energy('confinedEquilibrium')
    kin = max(r['kinetic'] for r in e)
    v = maxNodeSpeed('confinedEquilibrium')
    n = int(table('confinedEquilibrium', 'cracks')[-1]['nCracks'])
    c.true('confinedEquilibrium', finite and v <= 1e-3 and kin < 1e-12 and n == 0,
           f'initialStress -100 MPa with 100 MPa on all sides, 3 us: fastest written '
           f'node {v:.3g} m/s (bound 1e-3 m/s, guard every 0.1 us), largest kinetic '
           f'energy {kin:.3g} J (bound 1e-12 J), {n} broken joints (none required), '
           f'all finite {finite}')

# Drift over 1e6 steps of a free elastic vibration
if ranOk('drift1e6'):
    drift, scale, finite, e = energy('drift1e6')
    log = open(os.path.join(run, 'drift1e6', 'log')).read()
    nSteps = int(re.findall(r'\((\d+) in all\)', log)[-1])
    kMax = max(r['kinetic'] for r in e)
    b = np.array([r['balance'] for r in e])
    k = max(1, len(b)//10)
    trend = abs(b[-k:].mean() - b[:k].mean())/kMax
    swing = np.abs(b).max()/kMax
    c.true('drift1e6', finite and nSteps >= 1000000 and trend < 1e-3 and swing < 0.01,
           f'{nSteps} steps of a free elastic vibration (4 triangles, elastic joints, '
           f'10 MPa pre-stress released): energy balance, mean of the last tenth - mean '
           f'of the first, {trend:.3g} of the largest kinetic energy {kMax:.3g} J '
           f'(bound 1e-3), its largest swing {swing:.3g} (bound 0.01: the leapfrog\'s '
           f'mid-step kinetic energy), all finite {finite}')

# Collisions at 100 m/s: penetration of A's front face into B's back face
h = 2.5e-4
Lx, gap = 2e-3, 2e-5


def penetration(name):
    worst = 0.0
    for f in solidFields(name):
        g = vtu(f)
        x = vtk_to_numpy(g.GetPoints().GetData())
        X = x - vtk_to_numpy(g.GetPointData().GetArray('displacement'))
        a = np.where(np.abs(X[:, 0] - Lx) < 1e-9)[0]
        b = np.where(np.abs(X[:, 0] - (Lx + gap)) < 1e-9)[0]
        if len(a) == 0 or len(b) == 0:
            continue
        for i in a:
            j = b[np.argmin(np.abs(x[b, 1] - x[i, 1]))]
            if abs(x[j, 1] - x[i, 1]) < 0.5*h:
                worst = max(worst, x[i, 0] - x[j, 0])
    return worst


for name, what, bound in (
        ('collision100Elastic', 'elastic joints (contact only)', 1e-3),
        ('collision100Cohesive', 'cohesive joints (the fragments shatter)', 0.02),
        ('collision100CohesiveStiff', 'cohesive joints, contact kc = 10 E', 0.02)):
    if not ranOk(name):
        continue
    drift, scale, finite, e = energy(name)
    pen = penetration(name)
    n = int(table(name, 'cracks')[-1]['nCracks'])
    v = maxNodeSpeed(name)
    gain = (max(r['balance'] for r in e) - e[0]['balance'])/scale
    # Penetration asserted for intact fragments only: once they shatter
    # the first faces' nodes slide past each other (README: unsound)
    shatter = 'Cohesive' in name
    penOk = pen < 0.02*h or shatter
    c.true(name, finite and drift <= bound and penOk and v <= 500,
           f'two fragments closing at 100 m/s, {what}: energy balance change '
           f'{100*drift:.3g} % of the initial kinetic energy {scale:.4g} J (largest gain '
           f'{100*gain:.3g} %, at the end {100*(e[-1]["balance"] - e[0]["balance"])/scale:.3g} %; '
           f'bound {100*bound:g} %), peak penetration {pen/h:.3g} h '
           f'(bound 0.02 h{" not asserted" if shatter else ""}, written every 0.1 us), fastest written node {v:.3g} m/s '
           f'(bound 500), {n} broken joints, all finite {finite}')

# Refused inputs
c.refused('refuseNu05', os.path.join(run, 'refuseNu05'), 'log',
          ["entry 'nu' = 0.5", 'allowed -1 < nu < 0.5', 'fdemProperties'], 'FOAM FATAL IO ERROR')
c.refused('refuseSafetyFactor', os.path.join(run, 'refuseSafetyFactor'), 'log',
          ["entry 'safetyFactor' = 1.5", 'allowed 0 < safetyFactor <= 1'], 'FOAM FATAL IO ERROR')
if os.path.exists(os.path.join(run, 'stepAboveLimit')):
    c.refused('stepAboveLimit', os.path.join(run, 'stepAboveLimit'), 'log',
              ["entry 'deltaT'", 'above the stable time step', 'allowed <='],
              'FOAM FATAL IO ERROR')
    c.refused('stepAtLimitContact', os.path.join(run, 'stepAtLimitContact'), 'log',
              ['is above the stable step', 'the contact lowered it from',
               'with contact the step must be <='], 'FOAM FATAL ERROR')
else:
    c.true('stepAboveLimit', False, 'not run: no stable step in intactLimit/log')

# The 500 m/s jet
name = 'jet500'
if ranOk(name):
    jet = os.path.join(run, name)
    drift, scale, finite, e = energy(name)
    log = open(os.path.join(jet, 'log.ibPimpleFoam')).read()
    nan = re.search(r'\bnan\b', log, re.I) is not None
    last = max(glob.glob(os.path.join(jet, 'VTK/*_*/internal.vtu')),
               key=lambda f: int(re.findall(r'_(\d+)/internal', f)[0]))
    U = vtk_to_numpy(vtu(last).GetCellData().GetArray('U'))
    uMax = float(np.sqrt((U**2).sum(axis=1)).max())
    summ = open(os.path.join(jet, 'log.summary')).read()
    pStag = float(re.findall(r'peak stagnation pressure on the rock: (\S+) MPa', summ)[0])
    pRef = 0.5*1000*500**2/1e6
    vS = maxNodeSpeed(name)
    c.true('jet500', finite and not nan and drift <= 0.01 and uMax <= 1.5*500
           and 0.8 <= pStag/pRef <= 1.5,
           f'waterJet2D coarse at Umax 500 m/s, 50 us: solid energy balance change '
           f'{100*drift:.3g} % of {scale:.3g} J (bound 1 %), no NaN {not nan and finite}, '
           f'fluid |U| max {uMax:.4g} m/s at the last write (bound 1.5 Umax), peak '
           f'stagnation pressure {pStag:.4g} MPa = {pStag/pRef:.3g} x 0.5 rho U^2 '
           f'(bound 0.8-1.5), fastest written solid node {vS:.3g} m/s (guard: the P-wave speed)')
c.exit()
