"""A fragment too small for the fluid mesh, carried as a particle
(Foam::fluidCoupling unresolvedCells 3): a free 0.5 mm square of rho_s
2000 thrown at 20 m/s through still water (rho_f 1000, nu 1e-6) in 0.5 mm
cells, above a fixed plate; no joints between them, so it is a detached
fragment from the start.

Checks:
- carriedOnceLeft: it is resolved (nUnresolved 0 in fragments.dat) until
  it has moved its size (0.5 mm, the edge of its elements' right
  simplex), carried from then on: the first carried row within one
  step's travel (0.05 mm) of 0.5 mm, every later row carried;
- leavesTheImmersedBody: carried, it is no longer mapped: the mapped
  solid volume (coupling.dat) is the plate's, 2e-8 m^3 (40 mm^2 x 0.5 mm
  of depth), within 1e-6; before, the plate's and the piece's,
  2.0125e-8, within 1e-4 (the moving piece's strain under the water's
  load: measured 7e-6);
- dragInStillWater: its speed under the carried drag against a body's
  in still water, dw/dt = -k w^2, k = rho_f C_d d/(2 m), C_d = 1 + 10
  Re^(-2/3) (White 1991, cylinder), d the diameter of a circle of its
  area, m its mass with its added mass (C_a 1): the drag coefficient
  seen, k_eff = (1/w1 - 1/w0)/(t1 - t0) over the carried phase, against
  the law's mean k over the same speeds, between 0.15 and 1 (the body's
  law is the ceiling in still water: the water the piece's own drag sets
  moving around it lowers its relative speed; measured 0.42, the known
  error of a particle the size of a cell, in the README);
- resolvedKeepsIt: with unresolvedCells 0 it stays in the immersed body
  to the end (no row carried, mapped volume 2.0125e-8 within 1e-4,
  measured 1.5e-5);
- restartKeepsItCarried, restartSameEnd: a run writing at 200 us too,
  restarted there while the piece is carried: every row after the
  restart carried, the mapped volume the plate's (within 1e-6), and the
  piece's displacement at 400 us the one-go run's within 1e-7 relative
  (the fluid restarts from fields written to 10 digits: measured equal
  to the digits written in y, 1.2e-9 relative in x);
- badUnresolvedRefused: unresolvedCells -1 stops with a FatalIOError
  naming the entry, the value and what is allowed.
"""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, rows  # noqa: E402

run = sys.argv[1]
c = checks('carriedFragment')

size, depth = 0.5e-3, 0.5e-3
Vplate, Vpiece = 0.02 * 0.002 * depth, size**2 * depth


def history(case):
    loads = rows(case, 'loads.dat')
    frag = {r['Time']: r for r in rows(case, 'fragments.dat')}
    cp = {r['Time']: r for r in rows(case, 'coupling.dat')}
    return [(r['Time'], r['pieceEdge_uy'], frag[r['Time']]['nUnresolved'],
             cp[r['Time']]['mappedVolume']) for r in loads
            if r['Time'] in frag and r['Time'] in cp]


h = history(run)
first = next(i for i, r in enumerate(h) if r[2] > 0)
c.close('carriedOnceLeft', h[first][1], size, 0.05e-3, relative=False,
        unit=' m')
c.true('carriedThereafter', all(r[2] == 1 for r in h[first:]),
       f'carried in {sum(r[2] == 1 for r in h[first:])} of '
       f'{len(h) - first} rows from t = {h[first][0]:.3g} s')
c.close('mappedWithIt', h[first - 1][3], Vplate + Vpiece, 1e-4)
c.close('leavesTheImmersedBody', h[-1][3], Vplate, 1e-6)

# Speeds by central differences of the piece's mean displacement
def speed(i):
    return (h[i + 1][1] - h[i - 1][1]) / (h[i + 1][0] - h[i - 1][0])

i0, i1 = first + 2, len(h) - 2
w0, w1 = speed(i0), speed(i1)
kEff = (1 / w1 - 1 / w0) / (h[i1][0] - h[i0][0])
rhoF, rhoS, nu, Ca = 1000.0, 2000.0, 1e-6, 1.0
d = math.sqrt(4 * size**2 / math.pi)
m = (rhoS + Ca * rhoF) * size**2


def k(w):
    Re = w * d / nu
    return rhoF * (1 + 10 * Re**(-2 / 3)) * d / (2 * m)

# The law's mean k between the two speeds (1/w is linear in t at fixed k)
n = 100
kLaw = sum(k(1 / (1 / w0 + (j + 0.5) / n * (1 / w1 - 1 / w0)))
           for j in range(n)) / n
ratio = kEff / kLaw
c.true('dragInStillWater', 0.15 <= ratio <= 1.0,
       f'{w0:.2f} -> {w1:.2f} m/s over {1e6 * (h[i1][0] - h[i0][0]):.0f} us: '
       f'k_eff {kEff:.1f} 1/m, the body law {kLaw:.1f} 1/m, ratio '
       f'{ratio:.3f} (allowed 0.15 to 1)')

r = history(os.path.join(run, 'resolved'))
c.true('resolvedKeepsIt', all(x[2] == 0 for x in r),
       f'carried rows with unresolvedCells 0: {sum(x[2] > 0 for x in r)}')
c.close('resolvedMapped', r[-1][3], Vplate + Vpiece, 1e-4)

# Restarted at 200 us while the piece is carried (its carried state and
# the fluid's reaction to it are in the solid's state): it stays out of
# the immersed body through the restart, and ends where the run in one go
# ends (the fluid restarts from fields written to 10 digits: measured
# equal to the digits written in y, 1.2e-9 relative in x)
g, rs = history(os.path.join(run, 'oneGo')), history(os.path.join(run, 'restarted'))
after = [x for x in rs if x[0] > 2e-4 + 1e-12]
c.true('restartKeepsItCarried',
       len(after) > 0 and all(x[2] == 1 and abs(x[3] - Vplate) <= 1e-6 * Vplate
                              for x in after),
       f'{len(after)} rows after the restart: carried in '
       f'{sum(x[2] == 1 for x in after)}, mapped volume the plate\'s (2e-8, '
       f'within 1e-6) in {sum(abs(x[3] - Vplate) <= 1e-6 * Vplate for x in after)}')
c.close('restartSameEnd', rs[-1][1], g[-1][1], 1e-7)

c.refused('badUnresolvedRefused', os.path.join(run, 'badUnresolved'),
          'log.ibPimpleFoam',
          ("entry 'unresolvedCells' = -1", 'allowed >= 0'),
          'FOAM FATAL IO ERROR')
c.exit()
