"""Restart of the solid (fdemSolid writes its state at the case's write
times, <time>/fdemSolid/state, and reads it at a start from a later time).

The Brazilian disc with fracture (h = 0.5 mm; the first joints break at
101.5 us) in one go to 120 us against the same run stopped at 105 us and
restarted there. The step sequence is the same, so the answer must be the
same to the bit:
- sameState: the solid's states written at 120 us are byte for byte
  equal (positions, velocities, forces, energies, joint history, cracks,
  contact pairs and their history), since the solid advances one time
  step from its own time (the case's time after a restart is OpenFOAM's,
  read from the directory's name, so not the same to the bit);
- sameCracks: cracks.dat and energy.dat at 120 us read the same (the
  restarted run's tables in postProcessing/fdemSolid/0.000105/, a new
  folder from the start time, as OpenFOAM's writeFile does), and joints
  broke after the restart (the fracture went on through it);
- seriesContinues: the restarted run's VTK series lists the frames of the
  one-go run, at the same times, none twice;
- killedRestarts: the run writing every 2 steps killed (kill -9) once it
  had written 30, 60 and 90 of its 120 write times: each was killed, every write time it left but
  the newest holds a state, its VTK series lists only files that are
  there and whole, its .dat tables are whole but perhaps their last line;
  restarted from the write time before the newest, it ends in the one-go
  run's state to the bit;
- truncatedRefused: a state cut short (a file written half) stops the run
  with a FatalError that says so;
- otherMeshRefused: the state of another mesh (h 1 mm) stops it, naming
  the element counts.
"""
import glob
import os
import re
import struct
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import checks, dat_rows

run = sys.argv[1]
c = checks('restart')
one, two = os.path.join(run, 'oneGo'), os.path.join(run, 'restarted')



def solid_state(case):
    """The solid's part of the state at 120 us: up to fdemSolid's own
    section (its VTK frame times are the case's, which OpenFOAM restarts
    from the time directory's name: they differ at round-off)"""
    path = os.path.join(case, '0.00012', 'fdemSolid', 'state')
    if not os.path.isfile(path):
        return b''
    data = open(path, 'rb').read()
    return data[:data.rfind(struct.pack('<Q', 9) + b'fdemSolid')]


b1, b2 = solid_state(one), solid_state(two)
same = len(b1) > 0 and b1 == b2
c.true('sameState', same,
       f"the solid's state at 120 us: one go {len(b1)} B, restarted at 105 us "
       f"{len(b2)} B, byte for byte equal: {same}")


def last(case, start, name):
    return dat_rows(os.path.join(case, 'postProcessing', 'fdemSolid', start, name))[-1]


cr1, cr2 = last(one, '0', 'cracks.dat'), last(two, '0.000105', 'cracks.dat')
en1, en2 = last(one, '0', 'energy.dat'), last(two, '0.000105', 'energy.dat')
atRestart = [r for r in dat_rows(os.path.join(one, 'postProcessing', 'fdemSolid',
                                                '0', 'cracks.dat'))
             if abs(r['Time'] - 1.05e-4) < 1e-10][0]
c.true('sameCracks', cr1 == cr2 and en1 == en2 and cr1['nCracks'] > atRestart['nCracks'],
       f"at 120 us: broken joints {cr1['nCracks']:.0f} (one go) vs {cr2['nCracks']:.0f} "
       f"(restarted; {atRestart['nCracks']:.0f} at the restart), kinetic "
       f"{en1['kinetic']:.17g} vs {en2['kinetic']:.17g} J, balance {en1['balance']:.6g} vs "
       f"{en2['balance']:.6g} J (need equal, and more broken than at 105 us)")


def series(case):
    text = open(os.path.join(case, 'VTK', 'fdemSolid.pvd')).read()
    return [(float(t), f) for t, f in
            re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


f1, f2 = series(one), series(two)
t2 = [t for t, _ in f2]
t1 = [t for t, _ in f1]
ok = len(t1) == len(t2) and all(abs(a - b) <= 1e-9*max(abs(a), 1e-12)
                                for a, b in zip(t1, t2)) and \
    all(b > a for a, b in zip(t2, t2[1:])) and \
    all(os.path.isfile(os.path.join(two, 'VTK', f)) for _, f in f2)
c.true('seriesContinues', ok,
       f"VTK frames: one go {len(f1)}, restarted {len(f2)} (same times, none twice, "
       f"all on disk: {ok})")

# Killed runs
notes, good = [], True
for k in (30, 60, 90):
    killed = os.path.join(run, f'killed{k}')
    status = int(open(os.path.join(killed, 'exitStatus')).read())
    times = open(os.path.join(killed, 'writeTimes')).read().split()
    states = [os.path.isfile(os.path.join(killed, t, 'fdemSolid', 'state'))
              for t in times]
    listed = series(killed)
    whole = all(os.path.isfile(os.path.join(killed, 'VTK', f)) and
                open(os.path.join(killed, 'VTK', f), 'rb').read().rstrip()
                .endswith(b'</VTKFile>') for _, f in listed)
    tables = True
    for name in ('energy.dat', 'cracks.dat'):
        path = glob.glob(os.path.join(killed, 'postProcessing', 'fdemSolid', '0', name))
        if not path:
            tables = False
            continue
        rows = [l for l in open(path[0]) if l.strip() and not l.startswith('#')]
        width = len(rows[0].split()) if rows else 0
        tables = tables and all(len(r.split()) == width for r in rows[:-1])
    restarted = solid_state(killed + 'Restart')
    ok = status == 137 and len(times) >= 2 and all(states[:-1]) and whole and \
        tables and restarted == b1 and len(b1) > 0
    good = good and ok
    notes.append(f"after {k} writes: exit {status}, {len(times)} write times ({sum(states)} with "
                 f"a state), {len(listed)} VTK frames whole {whole}, tables {tables}, "
                 f"restarted from {times[-2] if len(times) > 1 else '-'} s: end state "
                 f"{'the same' if restarted == b1 else 'DIFFERENT'}")
c.true('killedRestarts', good, '; '.join(notes))

c.refused('truncatedRefused', os.path.join(run, 'truncated'), 'log.fdemSolidFoam',
          ('the state ends early',), 'FOAM FATAL ERROR')
c.refused('otherMeshRefused', os.path.join(run, 'otherMesh'), 'log.fdemSolidFoam',
          ('elements', 'in the state', 'in this run'), 'FOAM FATAL ERROR')
c.exit()
