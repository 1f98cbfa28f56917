"""Checks of tests/cases/parallelCoupled: the coupled solver on 2 ranks
against the serial run.

The fluid's linear solvers stop at their tolerances (waterJet2D: p 1e-6),
and their round-off differs between 1 and 2 ranks, so the answers differ
by what the tolerance leaves, not to the bit (with p and U solved to
1e-13 the fluid force on the rock after 30 steps agreed to 9 digits,
README "Parallel runs"). Measured at 80 us: cracks started 270 serial,
271 on 2 ranks, 269 serial with p to 1e-7; peak stagnation 52.83 /
52.84 / 52.84 MPa. Hence the tolerances below:

- waterJet2D at 60 us: cracksStarted within 3 % (+1), peakStagnation
  within 0.2 %, the fluid force on the rock over the run (rms of its
  difference / rms of the serial one) within 1e-3, reachedEnd, the energy
  balance within 1e-3 of the external work on 2 ranks; the solid's VTK
  written once (the case's VTK/, as many frames as the serial run's) and
  the tables by the master (as many rows).
- restartDecomposed: restarted on 2 ranks from the 45 us write time vs
  the one-go run on 2 ranks: kinetic energy rel <= 1e-8 over the first
  steps (to 47 us), <= 1e-4 at 60 us; cracks started equal.
- otherDecompositionRefused: the processors' states of that run under
  another decomposition (simple, halves in x) stop with a FatalError
  naming the processor and the decomposition; serialRestartRefused: the
  reconstructed case restarted serial (the state is in processor*/).
- carried fragment across processors: the piece's displacement within
  1e-6 (rel) of the serial run's to 120 us (below the boundary), within
  1e-3 at the end (the fluid's reaction spread over rings of cells that
  end at the boundary: measured 1.3e-4), carried in as many rows, and it
  crossed y = 10 mm, the boundary of the two processors' parts.
"""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, rows  # noqa: E402

run = sys.argv[1]
sys.path.insert(0, os.path.join(run, 'serial'))
from summary import results, table  # noqa: E402
from jetChecks import energy_balance  # noqa: E402

c = checks('parallelCoupled')
endTime = 6e-5
s = results(os.path.join(run, 'serial'))
p = results(os.path.join(run, 'parallel'))
for name, v in (('serial', s), ('2 ranks', p)):
    print(f"    {name}: t {v['time']*1e6:.2f} us, {v['started']} cracks started, "
          f"peak stagnation {v['peakStagnation']/1e6:.3f} MPa, peak sigma1 "
          f"{v['peakTension']/1e6:.3f} MPa, wall {v['wall']:.0f} s")

c.true('reachedEnd', p['time'] >= 0.995*endTime and s['time'] >= 0.995*endTime,
       f"solid time serial {s['time']*1e6:.2f} us, 2 ranks {p['time']*1e6:.2f} us "
       f"(endTime {endTime*1e6:.0f} us)")
dStarted = abs(p['started'] - s['started'])
c.true('cracksStarted', s['started'] > 0 and dStarted <= 0.03*s['started'] + 1,
       f"2 ranks {p['started']}, serial {s['started']} (allowed 3 % + 1: "
       f"{0.03*s['started'] + 1:.1f})")
c.close('peakStagnation', p['peakStagnation'], s['peakStagnation'], 2e-3)

# The fluid force on the rock, step by step (coupling.dat Fy)
fs = {round(r[0]*1e10): r[3] for r in table(os.path.join(run, 'serial'), 'coupling.dat')}
fp = {round(r[0]*1e10): r[3] for r in table(os.path.join(run, 'parallel'), 'coupling.dat')}
common = sorted(set(fs) & set(fp))
rmsS = math.sqrt(sum(fs[t]**2 for t in common)/len(common))
rmsD = math.sqrt(sum((fs[t] - fp[t])**2 for t in common)/len(common))
c.true('fluidForce', len(common) == len(fs) and rmsD <= 1e-3*rmsS,
       f"Fy over {len(common)} of {len(fs)} steps: rms difference "
       f"{rmsD/rmsS:.3g} of the serial rms {rmsS:.4g} N/m (tol 1e-3)")
bal = energy_balance(run, 'parallel')
c.true('energyBalance', bal <= 1e-3,
       f"|balance|/external work {bal:.3g} on 2 ranks (tol 1e-3)")

# Output: one VTK series in the case's VTK/, tables by the master
def frames(case):
    path = os.path.join(run, case, 'VTK', 'fdemSolid.pvd')
    return open(path).read().count('<DataSet') if os.path.isfile(path) else -1

inProcs = [d for d in ('processor0', 'processor1')
           if os.path.isdir(os.path.join(run, 'parallel', d, 'VTK'))]
nRows = (len(table(os.path.join(run, 'serial'), 'energy.dat')),
         len(table(os.path.join(run, 'parallel'), 'energy.dat')))
c.true('outputOnce', frames('parallel') == frames('serial') > 0 and not inProcs
       and nRows[0] == nRows[1],
       f"VTK frames {frames('parallel')} (serial {frames('serial')}), VTK in "
       f"processor directories {inProcs}; energy.dat rows {nRows[1]} (serial "
       f"{nRows[0]})")

# Decomposed restart against the one-go decomposed run
def by_time(case, name):
    return {round(r[0]*1e10): r for r in table(os.path.join(run, case), name)}

e1, e2 = by_time('parallel', 'energy.dat'), by_time('restart', 'energy.dat')
early = [t for t in e2 if t <= 4.7e5]
dEarly = max(abs(e1[t][1] - e2[t][1])/e1[t][1] for t in early) if early else 1
tEnd = max(e2)
dEnd = abs(e1[tEnd][1] - e2[tEnd][1])/e1[tEnd][1]
cr1 = table(os.path.join(run, 'parallel'), 'cracks.dat')[-1]
cr2 = table(os.path.join(run, 'restart'), 'cracks.dat')[-1]
c.true('restartDecomposed',
       len(early) >= 5 and dEarly <= 1e-8 and dEnd <= 1e-4
       and abs(tEnd*1e-10 - endTime) < 1e-9 and cr1[4] + cr1[-1] == cr2[4] + cr2[-1],
       f"restarted at 45 us on 2 ranks vs one go: kinetic energy rel "
       f"{dEarly:.3g} over the {len(early)} steps to 47 us (tol 1e-8), "
       f"{dEnd:.3g} at {tEnd*1e-4:.2f} us (tol 1e-4); cracks started "
       f"{cr2[4] + cr2[-1]:.0f} vs {cr1[4] + cr1[-1]:.0f} (need equal)")

c.refused('otherDecompositionRefused', os.path.join(run, 'otherDecomposition'),
          'log.ibPimpleFoam',
          ("was written by processor", "other cells",
           "restart with the mesh and decomposition it was written with"))
c.refused('serialRestartRefused', os.path.join(run, 'serialRestart'),
          'log.ibPimpleFoam',
          ("solid's state to restart from", "processor*/<time>/",
           "reconstructPar does not carry it"))

# The carried piece across the processors' boundary (loads.dat: the
# piece's mean displacement pieceEdge_uy; fragments.dat: nUnresolved).
# The fluid's reaction is spread over rings of cells around the piece,
# which end at a processor's boundary (the same force over fewer cells):
# measured, the runs agree to 2e-7 while the piece is 0.3 mm or more
# below the boundary (to 120 us) and drift apart to 1.3e-4 by the end
def carried(case):
    d = os.path.join(run, case)
    loads = {round(r['Time']*1e9): r['pieceEdge_uy'] for r in rows(d, 'loads.dat')}
    frag = rows(d, 'fragments.dat')
    return loads, sum(r['nUnresolved'] > 0 for r in frag)

(ls, ns), (lp, np_) = carried('carriedSerial'), carried('carriedParallel')
tEnd = max(ls)
before = [t for t in ls if t <= 120000 and t in lp and ls[t] > 0]
dBefore = max(abs(lp[t] - ls[t])/ls[t] for t in before)
us, up = ls[tEnd], lp.get(tEnd, float('nan'))
dEnd = abs(up - us)/abs(us)
yStart, yCut = 8e-3, 10e-3
c.true('carriedAcrossProcessors',
       ns > 0 and np_ == ns and dBefore <= 1e-6 and dEnd <= 1e-3
       and yStart < yCut < yStart + up,
       f"piece moved {up*1e3:.6f} mm on 2 ranks, {us*1e3:.6f} mm serial "
       f"(rel {dEnd:.3g}, tol 1e-3; to 120 us, below the boundary, "
       f"{dBefore:.3g}, tol 1e-6), from y {yStart*1e3:.0f} mm across the "
       f"processors' boundary at {yCut*1e3:.0f} mm; carried in {np_} rows "
       f"(serial {ns})")
c.exit()
