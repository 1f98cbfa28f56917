"""The fluid in parallel: Schaefer-Turek 2D-1 with the immersed cylinder
(ibPimpleFoam, no solid), 9638 cells, 50 steps of 10 ms, run serial and
on 2 ranks after decomposePar with method metis and with scotch.

Checks (the numbers measured, see the README's "Parallel runs"):
- each decomposition is made by the method asked for (the project's
  metisDecomp/scotchDecomp, not Debian's dummies, which stop with "Attempted
  to use <metis> without the metisDecomp library loaded"), keeps every cell
  and is balanced: the largest subdomain at most 1 % above the average
  (measured: 0 % for both, 4819 + 4819 cells);
- the parallel answer is the serial one: the body's drag force (the
  momentum-exchange force, summed over the ranks) at every step within
  1e-7 relative, and the reconstructed U and p at the end within 1e-7 of
  Um and of the pressure's range. The linear solvers converge to 1e-9 (p)
  and 1e-10 (U) with relTol 0, so that the answers differ by what the
  solvers leave, which differs across processors (GAMG's agglomeration,
  the smoothers' sweeps): measured 2.8e-9 (force), 1.8e-10 (U), 6.6e-9
  (p), the same for both methods (on this mesh both cut at the same 61
  faces). A wrong exchange across the processor boundary would be 1e-3 or
  more;
- a case decomposed in 3 run on 2 ranks stops with OpenFOAM's FatalError
  naming both numbers.
"""
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import read_internal_field, checks

run = sys.argv[1]
c = checks('parallelFluid')
nCells, Um = 9638, 0.3
balanceTol, forceTol, fieldTol = 0.01, 1e-7, 1e-7


def forces(case):
    text = open(os.path.join(case, 'log.ibPimpleFoam')).read()
    return [float(f) for f in re.findall(r'force = \(([-+0-9.eE]+) ', text)]


def execTime(case):
    found = re.findall(r'ExecutionTime = ([0-9.eE+-]+) s',
                       open(os.path.join(case, 'log.ibPimpleFoam')).read())
    return float(found[-1]) if found else float('nan')


serial = os.path.join(run, 'serial')
Fs = forces(serial)
Us = read_internal_field(os.path.join(serial, '0.5', 'U'))
ps = read_internal_field(os.path.join(serial, '0.5', 'p'))
pRange = max(ps) - min(ps)

for method in ('metis', 'scotch'):
    case = os.path.join(run, method)
    log = open(os.path.join(case, 'log.decomposePar')).read()
    selected = f'Selecting decompositionMethod {method} [2]' in log
    cells = [int(n) for n in re.findall(r'Number of cells = (\d+)', log)]
    dirs = sorted(d for d in os.listdir(case) if d.startswith('processor'))
    ok = selected and len(cells) == 2 and sum(cells) == nCells and len(dirs) == 2
    imbalance = max(cells)/(sum(cells)/len(cells)) - 1 if cells else float('inf')
    c.true(f'{method}Decomposition', ok and imbalance <= balanceTol,
           f'method {method} selected: {selected}; cells per processor '
           f'{" + ".join(map(str, cells))} = {sum(cells)} of {nCells} in '
           f'{len(dirs)} processor dirs; largest {100*imbalance:.2g} % above '
           f'the average (tol {100*balanceTol:g} %)')

    Fp = forces(case)
    if len(Fp) != len(Fs) or not Fs:
        c.true(f'{method}SameForce', False,
               f'{len(Fp)} force lines on 2 ranks, {len(Fs)} serial')
    else:
        err = max(abs(a - b)/abs(b) for a, b in zip(Fp, Fs))
        c.true(f'{method}SameForce', err <= forceTol,
               f'drag {Fp[-1]:.10g} N/m on 2 ranks vs {Fs[-1]:.10g} serial; '
               f'max over the {len(Fs)} steps of |F_2 - F_1|/|F_1| = {err:.3g} '
               f'(tol {forceTol:g}); ExecutionTime {execTime(case):g} s vs '
               f'{execTime(serial):g} s serial')

    Up = read_internal_field(os.path.join(case, '0.5', 'U'))
    pp = read_internal_field(os.path.join(case, '0.5', 'p'))
    if len(Up) != len(Us) or len(pp) != len(ps):
        c.true(f'{method}SameFields', False,
               f'reconstructed {len(Up)} cells, serial {len(Us)}')
    else:
        eU = max(max(abs(a[i] - b[i]) for i in range(3)) for a, b in zip(Up, Us))/Um
        ep = max(abs(a - b) for a, b in zip(pp, ps))/pRange
        c.true(f'{method}SameFields', eU <= fieldTol and ep <= fieldTol,
               f'reconstructed at t = 0.5 s: max |U_2 - U_1|/Um = {eU:.3g}, '
               f'max |p_2 - p_1|/(p_max - p_min) = {ep:.3g} over {len(Us)} '
               f'cells (tol {fieldTol:g})')

c.refused('wrongNumberOfRanks', os.path.join(run, 'badNp'), 'log.ibPimpleFoam',
          ['specifies 3 processors but job was started with 2 processors'],
          banner='FOAM FATAL ERROR')
c.exit()
