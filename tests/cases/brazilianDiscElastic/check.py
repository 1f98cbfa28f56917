"""Elastic Brazilian disc through fdemSolidFoam (2D plane strain, D = 10 mm,
Gildehaus E = 19.5 GPa, elastic joints), static answers from the
quasi-static mode (dynamic relaxation, tolerance 1e-4).

Checks:
- hondrosDiameter_<h>: Hondros' problem itself (a radial pressure on both
  arcs of +-5 deg, the disc held by nothing), meshes h = 0.5 and 0.25 mm:
  sigma_xx and sigma_yy along the whole loaded diameter, in 10 bins of
  the elements whose centroid lies within |x| < 0.5 mm, against the exact
  field averaged over the same elements (7-point rule per element,
  etc/python/brazilian.py). Errors in units of s0 = 2P/(pi D t), P the
  arcs' vertical resultant: central bins (|y| < 0.4 R) <= 0.04 (h 0.5 mm,
  measured 0.028) and <= 0.015 (h 0.25 mm, measured 0.0093); every bin,
  relative to max(|exact|, s0) (sigma_yy reaches -12 s0 near the arcs):
  <= 0.12 and <= 0.05 (measured 0.102, 0.041);
- hondrosConverges: both measures fall by a third or more from the coarse
  to the fine mesh (the element's constant stress: first order);
- neoHookeanSmallStrain: the coarse Hondros disc with the neo-Hookean
  stress law (materials/rock/model): its diameter bins differ from St
  Venant-Kirchhoff's by at most the largest strain (38 MPa / E =
  2e-3: the laws part at second order in the strain) of max(|exact|, s0),
  and do differ (> 1e-9: the law was switched);
- badMaterialModel: an unknown stress law is refused listing the laws;
  (The platens of the tutorial are not Hondros' load: a rigid jaw loads
  the arc's edges most; its centre sigma_xx is 0.95-0.96 s0 against
  Hondros' 0.97-0.98, a pair of edge loads giving 0.973: so no check of
  the platen run against Hondros. The former check of the centre mean
  against the point-load value passed by two errors cancelling: that
  mean of the exact field is 0.951 of the point value, and the dynamic
  instant it was taken at oscillated +-20 %.)
- reactionBalance: the two platen reactions of the static platen run
  balance to 1e-3 of P (dynamic runs: only on average);
- energyBalance: |balance| <= 0.1 % of the external work (the static
  path's work: trapezoid of the reactions and loads per level);
- holdFunction1: platen velocities as a Function1 table, 0.1 m/s for 10
  us and then 0: the platens stand at -1 um from 10 us on (1e-12 m) and
  the reaction holds (1e-3 relative);
- monitorPoint: a monitor on a gmsh Physical Point at the centre (embedded
  in the hold run's mesh): it stays within 1 % of the platen
  displacement (symmetric load, an unsymmetric mesh: measured 0.16 %;
  a point other than the centre moves up to the platens' 1 um); pointLoadRefused: a pressure on that
  point is refused (it needs facets);
- quasiStaticRestart: the static run restarted at 15 us gives the one-go
  run's loads at 30 us (1e-9 relative);
- badToleranceRefused, notStaticStops: quasiStatic tolerance 2 is refused
  naming the entry; maxIterations 10 stops the run naming the level, the
  residual and what to do, with the results up to it written;
- bad<Material|Joint|Contact|Bc|Top>Entry: a misspelt entry in a
  material, the joints, the contact, a boundary condition and at the top
  of fdemProperties is refused, naming it and the nearest keyword;
- hugeERefused, subStepOverflowRefused: E = 1e22 Pa (beyond matter) and
  a time step of 8.4e9 solid steps (beyond an int: it was a SIGFPE) are
  refused, naming the entry, the value and the bound;
- blowUpStopsInStep, blowUpWritten: a platen at 3000 m/s with 1 us time
  steps diverges within the first time step: stopped at the solid step
  where a node passes maxSpeed (step 5), results written, no SIGFPE;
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
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', '..', 'lib'))
sys.path.insert(0, os.path.join(here, '..', '..', '..', 'etc', 'python'))
from foamCase import checks, last_vtu, rows
import brazilian

run = sys.argv[1]
case = os.path.join(run, 'disc')
c = checks('brazilianDiscElastic')
D = 10e-3
R = D / 2
alpha = math.radians(5)


table = rows


errors = {}
for h, tolCentre, tolAll in (('5e-4', 0.04, 0.12), ('2.5e-4', 0.015, 0.05)):
    hc = os.path.join(run, 'hondros' + h)
    ld = table(hc, 'loads')[-1]
    P = 0.5 * (ld['bottom_Fy'] - ld['top_Fy'])
    s0 = 2 * P / (math.pi * D)
    rows = brazilian.diameter_profile(last_vtu(hc), P, R, alpha, strip=5e-4)
    centre = max(max(abs(r['fdem_xx'] - r['exact_xx']), abs(r['fdem_yy'] - r['exact_yy'])) / s0
                 for r in rows if abs(r['y']) < 0.4 * R)
    whole = max(max(abs(r['fdem_xx'] - r['exact_xx']) / max(abs(r['exact_xx']), s0),
                    abs(r['fdem_yy'] - r['exact_yy']) / max(abs(r['exact_yy']), s0))
                for r in rows)
    errors[h] = (centre, whole)
    prof = ' '.join(f'{r["y"]/R:+.1f}:{r["fdem_xx"]/s0:.3f}/{r["exact_xx"]/s0:.3f}' for r in rows)
    c.true(f'hondrosDiameter_{h}', centre <= tolCentre and whole <= tolAll and len(rows) == 10,
           f'{len(rows)} bins; central |error| {centre:.4f} s0 (tol {tolCentre}), every bin '
           f'{whole:.4f} of max(|exact|, s0) (tol {tolAll}); s0 = {s0/1e6:.4g} MPa; '
           f'y/R: sigma_xx/s0 FDEM/exact {prof}')
(cc, wc), (cf, wf) = errors['5e-4'], errors['2.5e-4']

hn = os.path.join(run, 'hondrosNeoHookean')
ldn = table(hn, 'loads')[-1]
Pn = 0.5 * (ldn['bottom_Fy'] - ldn['top_Fy'])
hs = os.path.join(run, 'hondros5e-4')
lds = table(hs, 'loads')[-1]
Ps = 0.5 * (lds['bottom_Fy'] - lds['top_Fy'])
sv = brazilian.diameter_profile(last_vtu(hs), Ps, R, alpha, strip=5e-4)
nh = brazilian.diameter_profile(last_vtu(hn), Pn, R, alpha, strip=5e-4)
s0 = 2 * Ps / (math.pi * D)
diff = max(max(abs(a['fdem_xx'] - b['fdem_xx']) / max(abs(a['exact_xx']), s0),
               abs(a['fdem_yy'] - b['fdem_yy']) / max(abs(a['exact_yy']), s0))
           for a, b in zip(sv, nh))
strain = 3.8e7 / 19.5e9
c.true('neoHookeanSmallStrain', len(nh) == len(sv) == 10 and 1e-9 < diff <= strain,
       f'diameter bins neoHookean against stVenantKirchhoff: largest difference {diff:.3g} of '
       f'max(|exact|, s0) (tol the strain {strain:.3g}, and > 1e-9)')
c.refused('badMaterialModel', os.path.join(run, 'badMaterialModel'), 'log.fdemSolidFoam',
          ("material 'rock'", "element material (entry 'model') 'hooke'",
           'allowed (neoHookean stVenantKirchhoff)'))
c.true('hondrosConverges', cf <= cc / 1.5 and wf <= wc / 1.5,
       f'h 0.5 -> 0.25 mm: central {cc:.4f} -> {cf:.4f} s0, every bin {wc:.4f} -> {wf:.4f} '
       '(each to 1/1.5 or less)')

loads = table(case, 'loads')
P = -loads[-1]['top_Fy']
c.true('reactionBalance', abs(loads[-1]['top_Fy'] + loads[-1]['bottom_Fy']) <= 1e-3 * P,
       f'top {loads[-1]["top_Fy"]:.6g} N/m, bottom {loads[-1]["bottom_Fy"]:.6g} N/m '
       f'(|sum| <= 1e-3 of {P:.5g})')

energy = table(case, 'energy')[-1]
c.true('energyBalance', abs(energy['balance']) <= 1e-3 * abs(energy['external']),
       f'kinetic + elastic + dissipated - external = {energy["balance"]:.3g} J '
       f'vs external work {energy["external"]:.4g} J (tol 0.1 %)')

hold = table(os.path.join(run, 'hold'), 'loads')
after = [r for r in hold if r['Time'] >= 1e-5 - 1e-12]
still = max(abs(r['top_uy'] + 1e-6) for r in after)
Fh = [-r['top_Fy'] for r in after]
spread = (max(Fh) - min(Fh)) / max(Fh)
c.true('holdFunction1', len(after) == 5 and still <= 1e-12 and spread <= 1e-3,
       f'{len(after)} writes from 10 us: top platen at -1 um to {still:.2g} m, reaction '
       f'{min(Fh):.6g}..{max(Fh):.6g} N/m (spread {spread:.2g}, tol 1e-3)')

drift = max(math.hypot(r['centre_ux'], r['centre_uy']) for r in hold)
c.true('monitorPoint', drift <= 1e-2 * 1e-6,
       f'the disc centre (a gmsh Physical Point, monitor) moves at most {drift:.3g} m '
       f'against the platens\' 1 um (tol 1 % of it: the load is symmetric, the mesh not)')
c.refused('pointLoadRefused', os.path.join(run, 'badPointLoad'), 'log.fdemSolidFoam',
          ("physical point 'centre'", 'needs facets', 'allowed on a point: fixed, velocity, monitor'))

rs = table(os.path.join(run, 'qsRestart'), 'loads')[-1]
dev = max(abs(rs[k] - loads[-1][k]) / max(abs(loads[-1][k]), 1e-30)
          for k in ('top_Fy', 'bottom_Fy', 'top_uy'))
c.true('quasiStaticRestart', abs(rs['Time'] - 3e-5) < 1e-12 and dev <= 1e-9,
       f'restarted at 15 us: loads at {rs["Time"]:.3g} s differ by {dev:.2g} relative (tol 1e-9)')

c.refused('badToleranceRefused', os.path.join(run, 'badTolerance'), 'log.fdemSolidFoam',
          ("entry 'tolerance' = 2", 'quasiStatic', 'allowed 0 < tolerance < 1'),
          'FOAM FATAL IO ERROR')
ns = os.path.join(run, 'notStatic')
c.refused('notStaticStops', ns, 'log.fdemSolidFoam',
          ('quasiStatic: the load level of time 5e-06 s is not static after maxIterations = 10',
           'out-of-balance force', 'allowed: more maxIterations', 'results up to here are written'))
c.true('notStaticWritten', os.path.isfile(os.path.join(ns, 'VTK', 'fdemSolid.pvd')),
       'the stopped run wrote its VTK series')

for name, key, near in (('badMaterialEntry', 'dampng', 'damping'),
                        ('badJointEntry', 'kN', 'kn'),
                        ('badContactEntry', 'modle', 'model'),
                        ('badBcEntry', 'rampTme', 'rampTime'),
                        ('badTopEntry', 'safetyFacter', 'safetyFactor')):
    c.refused(name, os.path.join(run, name), 'log.fdemSolidFoam',
              (f"unknown entry '{key}'", f"did you mean '{near}'", 'allowed:'),
              'FOAM FATAL IO ERROR')

c.refused('hugeERefused', os.path.join(run, 'badHugeE'), 'log.fdemSolidFoam',
          ("entry 'E' = 1e+22", 'allowed 0 < E <= 1e14 Pa'), 'FOAM FATAL IO ERROR')
c.refused('subStepOverflowRefused', os.path.join(run, 'badSubSteps'), 'log.fdemSolidFoam',
          ("entry 'deltaT' = 10", 'solid steps of', 'allowed at most 2147483647'),
          'FOAM FATAL IO ERROR')

bu = os.path.join(run, 'blowUp')
c.refused('blowUpStopsInStep', bu, 'log.fdemSolidFoam',
          ('the solution diverged at time', "in the solid's step", 'above maxSpeed',
           'results up to here are written'))
c.true('blowUpWritten', os.path.isfile(os.path.join(bu, 'VTK', 'fdemSolid.pvd'))
       and 'sigFpe::sigHandler' not in open(os.path.join(bu, 'log.fdemSolidFoam')).read(),
       'the diverged run wrote its VTK series, no floating point exception')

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
