"""Two-way coupling: a steady 2D slot jet (width b = 10 mm, U = 1 m/s,
water rho = 1000) on a plate that is an FDEM solid.

Checks:
- the fluid force on the solid (coupling.dat, the surface traction summed
  over the wetted faces) against the jet's momentum flux rho U^2 b, which
  a jet turned parallel to a wide plate delivers to it: 15 % (the jet
  entrains ambient fluid and the plate is 8 b wide), averaged over the
  last third of the run;
- newtonThirdLaw: the force the solid receives (coupling.dat, the
  sampled traction) and the force the fluid loses to it (the solver's
  momentum exchange, the penalty integral, plus the push of the pressure
  inside the body on the walls it rests on: "on the wetted surface" in
  the log, Foam::immersedBodyForce) agree within 2 % over the last third
  (measured 0.5 %);
- the mapped solid volume: the conservation of alphaSolid, 0.5 %;
- the coupled solid stays quiet: its kinetic energy at the end below 1 %
  of its elastic energy (no added-mass instability);
- strongConverges: strongly coupled (couplingScheme strong, IQN-ILS,
  tolerance 1e-3), every step ends converged within maxIterations;
- strongSameForce: its force over the last third within 1 % of the
  explicit run's (the steady jet does not depend on the scheme).
- badRelaxationRefused, badMethodRefused: strongCouplingCoeffs with
  relaxation 1.5 or method newton stop with a FatalIOError naming the
  entry, the value and what is allowed.
- misspeltCoeffRefused, misspeltEntryRefused, misspeltImmersedRefused:
  a misspelt entry of strongCouplingCoeffs (relaxtion), of fdemSolid
  (minPresure) or of immersedBodyProperties (penaltyFacter) stops the run
  with a FatalIOError naming it, the nearest allowed entry and the list;
- badMinPressureRefused, badBackPressureRefused: a cavitation floor of
  1 GPa (above the back pressure) stops the run with a FatalIOError
  naming the entry, the value and what is allowed; a back pressure nan
  with OpenFOAM's own (the file, the entry's line, "word 'nan'");
- missingSolidStops: an fdemSolid that cannot be built (its properties
  file missing) stops ibPimpleFoam with a FatalError naming it;
- outsideRefused, inInletRefused: the plate moved 40 mm in x (half of it
  outside the fluid mesh) or up through the inlet's exit plane stops at
  the start with a FatalError naming the share outside or the patch,
  and what is allowed;
- restartRefused: a start from a write time (startFrom latestTime) whose
  solid state (<time>/fdemSolid/state) is missing is refused with a
  FatalIOError naming the time and the missing file.
"""
import glob
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, rows  # noqa: E402

run = sys.argv[1]
c = checks('jetOnSolid')

def table(name, case=run):
    return rows(case, name)

cp = table('coupling.dat')
tail = cp[2 * len(cp) // 3:]
Fy = sum(r['Fy'] for r in tail) / len(tail)
rho, U, b = 1000.0, 1.0, 0.01
c.close('jetForce', -Fy, rho * U**2 * b, 0.15, unit=' N/m')
wetted = [float(l.split('(')[1].split()[1])
          for l in open(os.path.join(run, 'log.ibPimpleFoam'))
          if l.startswith('immersedBody: on the wetted surface')]
tailW = wetted[2 * len(wetted) // 3:]
c.close('newtonThirdLaw', Fy, sum(tailW) / len(tailW), 0.02, unit=' N/m')
err = max(abs(r['mappingError']) for r in cp)
c.true('alphaConservation', err <= 5e-3,
       f'max |sum(alphaSolid V) - V_solid| / V_solid = {err:.3g} over {len(cp)} steps (tol 5e-3)')
en = table('energy.dat')[-1]
c.true('quietSolid', en['kinetic'] <= 0.01 * en['elastic'],
       f'kinetic {en["kinetic"]:.3g} J vs elastic {en["elastic"]:.3g} J at the end (tol 1 %)')
st = table('coupling.dat', os.path.join(run, 'strong'))
its = [r['nIterations'] for r in st]
worst = max(r['residual'] for r in st)
c.true('strongConverges', worst <= 1e-3 and max(its) < 20,
       f'{len(st)} steps: {sum(its)} solid passes ({sum(its)/len(st):.2f} a step, '
       f'at most {max(its)}), worst last residual {worst:.3g} (tol 1e-3)')
tailS = st[2 * len(st) // 3:]
FyS = sum(r['Fy'] for r in tailS) / len(tailS)
c.close('strongSameForce', FyS, Fy, 0.01, unit=' N/m')
c.refused('badRelaxationRefused', os.path.join(run, 'badRelaxation'), 'log.ibPimpleFoam',
          ("'relaxation' = 1.5", 'allowed 0 < relaxation <= 1'), 'FOAM FATAL IO ERROR')
c.refused('badMethodRefused', os.path.join(run, 'badMethod'), 'log.ibPimpleFoam',
          ("'method' = newton", 'allowed aitken, IQNILS'), 'FOAM FATAL IO ERROR')
c.refused('misspeltCoeffRefused', os.path.join(run, 'misspeltCoeff'), 'log.ibPimpleFoam',
          ("unknown entry 'relaxtion'", "did you mean 'relaxation'", 'allowed:'),
          'FOAM FATAL IO ERROR')
c.refused('misspeltEntryRefused', os.path.join(run, 'misspeltEntry'), 'log.ibPimpleFoam',
          ("unknown entry 'minPresure'", "did you mean 'minPressure'", 'allowed:'),
          'FOAM FATAL IO ERROR')
c.refused('badMinPressureRefused', os.path.join(run, 'badMinPressure'), 'log.ibPimpleFoam',
          ("entry 'minPressure' = ", 'at or below backPressure'),
          'FOAM FATAL IO ERROR')
c.refused('badBackPressureRefused', os.path.join(run, 'badBackPressure'), 'log.ibPimpleFoam',
          ('backPressure', "expected scalar value", "word 'nan'"),
          'FOAM FATAL IO ERROR')
c.refused('misspeltImmersedRefused', os.path.join(run, 'misspeltImmersed'),
          'log.ibPimpleFoam',
          ("unknown entry 'penaltyFacter'", "did you mean 'penaltyFactor'",
           'immersedBodyProperties'), 'FOAM FATAL IO ERROR')
c.refused('missingSolidStops', os.path.join(run, 'noSolid'), 'log.ibPimpleFoam',
          ('could not be built', 'fdemPropertiesMissing'))
c.refused('restartRefused', os.path.join(run, 'restart'), 'log.ibPimpleFoam',
          ('start time', "'startFrom'", 'fdemSolid/state', 'is missing',
           'allowed: a start at time 0'), 'FOAM FATAL IO ERROR')
c.refused('outsideRefused', os.path.join(run, 'outside'), 'log.ibPimpleFoam',
          ('lies partly outside the fluid mesh', '% outside',
           'allowed: a solid within the fluid mesh'))
c.refused('inInletRefused', os.path.join(run, 'inInlet'), 'log.ibPimpleFoam',
          ("covers the inflow of patch 'inlet'", 'inflow faces',
           'allowed: a solid clear of every inlet'))
c.exit()
