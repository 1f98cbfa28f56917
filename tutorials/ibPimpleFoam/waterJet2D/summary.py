#!/usr/bin/python3
"""Summary of a water-jet run (waterJet2D, waterJet2DConfined, waterJet3D).

    summary.py [case]      (default: this directory)

Prints: the cracks started (joints past the failure criterion, broken or
softening: the report's crack count) by mode, the first one's mode and
time and where they are; the broken joints by mode (1 tensile, 2 shear,
3 mixed) and the mixed-mode share, fragments and the detached volume
(area per metre in 2D), the
spread of the broken joints (x range, depth below the top), the peak
stagnation pressure on the rock (probe on the axis, first fluid cell above
the rock; rho_f p + backPressure) and the run time. Also importable:
results(case) returns the numbers as a dict (used by the case tests).
"""
import glob
import os
import re
import sys


# The project's readers (etc/python, on PYTHONPATH after . etc/bashrc)
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR', ''), 'etc', 'python'))
import fdemCase  # noqa: E402


def table(case, name):
    """Rows (lists of floats, in the columns' order) of
    postProcessing/fdemSolid/<t>/<name>, all start times (fdemCase.rows)."""
    return [list(r.values()) for r in fdemCase.rows(case, name)]


def read_vtu(path):
    """Points, cells and arrays of a .vtu as lists (fdemCase.vtu_arrays)"""
    return fdemCase.vtu_arrays(path)


def last_cracks_vtu(case):
    files = glob.glob(os.path.join(case, 'VTK', 'fdemSolidCracks', '*.vtu'))
    if not files:
        return None

    def key(f):
        n = re.findall(r'(\d+)\.vtu$', f)
        return int(n[0]) if n else -1
    return read_vtu(max(files, key=key))


def geometry(P):
    """(up, off): the index of the coordinate that points up (2D: y, 3D:
    z) and the distance from the jet's axis (2D: |x|, 3D: the radius of
    the point from the z axis) of the points P."""
    if any(abs(p[2]) > 0 for p in P):
        return 2, lambda p: (p[0]**2 + p[1]**2)**0.5
    return 1, lambda p: abs(p[0])


def recovered_sigma1(d, up, off, rMax=0.010):
    """Peak sigma1 of the stress recovered at the mesh's vertices (the
    volume-weighted mean of the stress tensors of the elements that share
    a vertex; the elements own their nodes, which coincide to the
    displacement there) within rMax of the axis: (sigma1, off, depth
    below the top). The elements' own peak samples their scatter (one
    element, mesh-dependent in 3D: waterJet3D/README.md); the recovered
    one converges with the mesh."""
    import numpy as np
    P = np.array(d['Points'])
    S = np.array(d['stress'])
    offs = np.array([int(o) for o in d['offsets']])
    nv = int(offs[0])
    conn = np.array([int(c) for c in d['connectivity']]).reshape(-1, nv)
    X = P[conn]
    if nv == 4:
        V = np.abs(np.einsum('ij,ij->i', np.cross(X[:, 1] - X[:, 0],
                                                   X[:, 2] - X[:, 0]),
                             X[:, 3] - X[:, 0]))/6
    else:
        a, b = X[:, 1] - X[:, 0], X[:, 2] - X[:, 0]
        V = np.abs(a[:, 0]*b[:, 1] - a[:, 1]*b[:, 0])/2
    vertex = np.unique(np.round(P/1e-7).astype(np.int64), axis=0,
                       return_inverse=True)[1].ravel()
    n = vertex.max() + 1
    acc, w, X0 = np.zeros((n, 9)), np.zeros(n), np.zeros((n, 3))
    for k in range(nv):
        np.add.at(acc, vertex[conn[:, k]], S*V[:, None])
        np.add.at(w, vertex[conn[:, k]], V)
    np.add.at(X0, vertex, P)
    X0 /= np.bincount(vertex, minlength=n)[:, None]
    T = (acc/w[:, None]).reshape(-1, 3, 3)
    T = 0.5*(T + T.transpose(0, 2, 1))
    if nv == 3:
        s1 = np.linalg.eigvalsh(T[:, :2, :2])[:, -1]
    else:
        s1 = np.linalg.eigvalsh(T)[:, -1]
    dist = np.abs(X0[:, 0]) if up == 1 else np.hypot(X0[:, 0], X0[:, 1])
    near = np.where(dist < rMax)[0]
    if len(near) == 0:
        return 0.0, 0.0, 0.0
    i = near[np.argmax(s1[near])]
    return float(s1[i]), float(X0[i, 0] if up == 1 else dist[i]), \
        float(X0[:, up].max() - X0[i, up])


def started_extent(d, up):
    """Where the cracks started in solid frame d (damage is irreversible:
    the last frame has them all): the elements with damage > 0 (their
    largest joint damage), their off-axis extent (2D |x|, 3D r; largest
    and root-mean-square) and depth below the top: the "cracked area";
    and the depth beneath the jet (within 10 mm of the axis); and the
    area (3D: volume) of those elements, in all and within 10 mm of the
    axis: the cracked zone, which converges with the mesh where the count
    of joints in it grows with their density (bench/fidelity)."""
    import numpy as np
    out = dict(startedOffMax=0.0, startedOffRms=0.0, startedDepthMax=0.0,
               startedDepthJet=0.0, startedArea=0.0, startedAreaJet=0.0)
    if not d.get('damage'):
        return out
    P = np.array(d['Points'])
    nv = int(d['offsets'][0])
    E = P.reshape(-1, nv, 3)
    C = E.mean(axis=1)
    edges = E[:, 1:, :] - E[:, :1, :]
    if nv == 3:
        size = 0.5*np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1)
    else:
        size = np.abs(np.linalg.det(edges))/6
    off = np.abs(C[:, 0]) if up == 1 else np.hypot(C[:, 0], C[:, 1])
    hit = np.array(d['damage']) > 0
    if hit.any():
        out.update(startedOffMax=float(off[hit].max()),
                   startedOffRms=float(np.sqrt(np.mean(off[hit]**2))),
                   startedDepthMax=float(P[:, up].max() - C[hit, up].min()))
        jet = hit & (off <= 0.01)
        out['startedArea'] = float(size[hit].sum())
        out['startedAreaJet'] = float(size[jet].sum())
        if jet.any():
            out['startedDepthJet'] = float(P[:, up].max() - C[jet, up].min())
    return out


def control(case, key, default=0.0, dictionary=('system', 'controlDict')):
    text = open(os.path.join(case, *dictionary)).read()
    m = re.search(r'\b' + key + r'\s+([-+0-9.eE]+)\s*;', text)
    return float(m.group(1)) if m else default


def fluid_density(case):
    """The fluid density: rho of constant/transportProperties (1000)."""
    return control(case, 'rho', 1000, ('constant', 'transportProperties'))


def results(case='.'):
    r = {}
    cr = table(case, 'cracks.dat')
    t, nT, nS, nM, n, share = cr[-1][:6] if cr else (0, 0, 0, 0, 0, 0)
    r.update(time=t, tensile=int(nT), shear=int(nS), mixed=int(nM),
             cracks=int(n), mixedShare=share)
    # Damaged joints (past the peak strength, softening, not broken; the
    # columns after mixedShare, where the run wrote them)
    dmg = cr[-1][6:10] if cr and len(cr[-1]) >= 10 else (0, 0, 0, 0)
    r.update(damagedTensile=int(dmg[0]), damagedShear=int(dmg[1]),
             damagedMixed=int(dmg[2]), damaged=int(dmg[3]))
    firstD = next((row for row in cr if len(row) >= 10 and row[9] > 0), None)
    r['firstDamageTime'] = firstD[0] if firstD else None
    # Cracks started: joints past the failure criterion, broken or
    # softening (damage is irreversible, so damaged + broken). This is the
    # report's crack count: its first crack (3.4.3, Fig. 10) is the element
    # whose stress first met the criterion, a joint where a discrete
    # fracture forms; breaking through takes the opening G_I/(f_t I_z)
    # more. Mode of the first: the columns of the first row that has one
    r.update(startedTensile=r['tensile'] + r['damagedTensile'],
             startedShear=r['shear'] + r['damagedShear'],
             startedMixed=r['mixed'] + r['damagedMixed'])
    r['started'] = r['startedTensile'] + r['startedShear'] + r['startedMixed']
    firstS = next((row for row in cr if row[4] + (row[9] if len(row) >= 10
                                                   else 0) > 0), None)
    r['firstStartedTime'] = firstS[0] if firstS else None
    r['firstStartedMode'] = None
    if firstS:
        m = [firstS[k] + (firstS[k + 5] if len(firstS) >= 10 else 0) > 0
             for k in (1, 2, 3)]
        r['firstStartedMode'] = ('tensile', 'shear', 'mixed')[m.index(True)]
    first = next((row for row in cr if row[4] > 0), None)
    r['firstCrackTime'] = first[0] if first else None
    r['firstCrackMode'] = (('tensile', 'shear', 'mixed')[
        [first[1] > 0, first[2] > 0, first[3] > 0].index(True)]
        if first else None)
    fr = table(case, 'fragments.dat')
    r['fragments'] = int(fr[-1][1]) if fr else 1
    r['detached'] = fr[-1][2] if fr else 0.0
    r['eroded'] = fr[-1][3] if fr and len(fr[-1]) > 3 else 0.0
    r['carriedOut'] = fr[-1][4] if fr and len(fr[-1]) > 4 else 0.0

    # Where the first broken joints are: the first cracks frame (write
    # times) that has any: their |x| range and depth below the top
    r['firstCracksFrame'] = None
    files = glob.glob(os.path.join(case, 'VTK', 'fdemSolidCracks', '*.vtu'))
    files.sort(key=lambda f: int((re.findall(r'(\d+)\.vtu$', f) or ['-1'])[0]))
    yTop = None
    for f in files:
        d = read_vtu(f)
        P = d.get('Points')
        if not P:
            continue
        up, off = geometry(P)
        if yTop is None:
            s0 = glob.glob(os.path.join(case, 'VTK', 'fdemSolid', '*_0.vtu'))
            yTop = max(p[up] for p in read_vtu(s0[0])['Points']) if s0 else 0.0
        ax = [off(p) for p in P]
        dep = [yTop - p[up] for p in P]
        r['firstCracksFrame'] = dict(time=d.get('TimeValue', [0.0])[0],
                                     n=len(d.get('offsets', [])),
                                     absXmin=min(ax), absXmax=max(ax),
                                     depthMin=min(dep), depthMax=max(dep))
        break

    # Where the broken joints are: midpoints of the crack lines
    r['crackXmin'] = r['crackXmax'] = r['crackDepth'] = r['crackXstd'] = 0.0
    vtu = last_cracks_vtu(case)
    if vtu and vtu.get('Points') and vtu.get('connectivity'):
        P, conn = vtu['Points'], [int(c) for c in vtu['connectivity']]
        offs = [int(o) for o in vtu['offsets']]
        mids, s = [], 0
        for e in offs:
            pts = [P[i] for i in conn[s:e]]
            mids.append(tuple(sum(p[k] for p in pts)/len(pts) for k in range(3)))
            s = e
        if mids:
            up, off = geometry(mids)
            xs = [m[0] if up == 1 else off(m) for m in mids]
            ys = [m[up] for m in mids]
            xm = sum(xs)/len(xs)
            r['crackXmin'], r['crackXmax'] = min(xs), max(xs)
            r['crackXstd'] = (sum((x - xm)**2 for x in xs)/len(xs))**0.5
            r['crackDepth'] = max(ys) - min(ys) if len(ys) > 1 else 0.0
            r['crackYmin'] = min(ys)

    # Peak tension in the rock near the jet (|x| < 10 mm, 3D r < 10 mm: away from the
    # corners a confining side pressure loads): the largest principal
    # stress sigma1 (tension positive) over the solid's VTK frames (the
    # write times), its place and time, and its ratio to the rock's tensile
    # strength ft (the margin to cracking); x spread (std) of the elements
    # above ft/2 there
    r.update(peakTension=0.0, peakTensionTime=0.0, peakTensionX=0.0,
             peakTensionDepth=0.0, ft=0.0, tensionRatio=0.0, tensionXstd=0.0)
    props = os.path.join(case, 'constant', 'fdemProperties')
    if os.path.exists(props):
        m = re.search(r'#include\s+"(rocks/\w+)"', open(props).read())
        rf = os.path.join(case, 'constant', m.group(1)) if m else ''
        if rf and os.path.exists(rf):
            m = re.search(r'\bft\s+([-+0-9.eE]+)\s*;', open(rf).read())
            r['ft'] = float(m.group(1)) if m else 0.0
    xsOver = []
    r.update(startedOffMax=0.0, startedOffRms=0.0, startedDepthMax=0.0,
             startedDepthJet=0.0, startedArea=0.0, startedAreaJet=0.0)
    lastFrame = -1.0
    r.update(recoveredTension=0.0, recoveredTensionTime=0.0,
             recoveredTensionX=0.0, recoveredTensionDepth=0.0,
             recoveredRatio=0.0)
    for f in glob.glob(os.path.join(case, 'VTK', 'fdemSolid', '*.vtu')):
        d = read_vtu(f)
        s1, P = d.get('sigma1'), d.get('Points')
        if not s1 or not P:
            continue
        if d.get('stress'):
            upR, offR = geometry(P)
            sr, xr, dr = recovered_sigma1(d, upR, offR)
            if sr > r['recoveredTension']:
                r.update(recoveredTension=sr,
                         recoveredTensionTime=d.get('TimeValue', [0.0])[0],
                         recoveredTensionX=xr, recoveredTensionDepth=dr)
        conn = [int(c) for c in d['connectivity']]
        offs = [int(o) for o in d['offsets']]
        up, off = geometry(P)
        r['offAxis'] = 'x' if up == 1 else 'r'
        yTop = max(p[up] for p in P)
        t = d.get('TimeValue', [0.0])[0]
        if t > lastFrame:
            lastFrame = t
            r.update(started_extent(d, up))
        b = 0
        for e, o in enumerate(offs):
            if s1[e] > 0.5*r['ft'] > 0 or s1[e] > r['peakTension']:
                pts = [P[i] for i in conn[b:o]]
                c = [sum(p[k] for p in pts)/len(pts) for k in range(3)]
                x = c[0] if up == 1 else off(c)
                if abs(x) >= 0.010:
                    b = o
                    continue
                y = c[up]
                if s1[e] > 0.5*r['ft'] > 0:
                    xsOver.append(x)
                if s1[e] > r['peakTension']:
                    r.update(peakTension=s1[e], peakTensionTime=t,
                             peakTensionX=x, peakTensionDepth=yTop - y)
            b = o
    if r['ft'] > 0:
        r['tensionRatio'] = r['peakTension']/r['ft']
        r['recoveredRatio'] = r['recoveredTension']/r['ft']
    if xsOver:
        xm = sum(xsOver)/len(xsOver)
        r['tensionXstd'] = (sum((x - xm)**2 for x in xsOver)/len(xsOver))**0.5

    # Peak stagnation pressure: probe 0 (axis, first fluid cell above rock)
    rho = fluid_density(case)
    pBack = control(case, 'backPressure', 0)
    r['backPressure'] = pBack
    pk, tk = 0.0, 0.0
    for v in fdemCase.probes(case, 'p'):
        if v[1] > pk:
            pk, tk = v[1], v[0]
    r['peakStagnation'] = rho*pk + pBack
    r['peakStagnationTime'] = tk

    # Run time: the solver's last ClockTime, and the solid's wall share
    log = os.path.join(case, 'log.ibPimpleFoam')
    r['wall'] = r['cpu'] = r['solidWall'] = 0.0
    if os.path.exists(log):
        text = open(log).read()
        ct = re.findall(r'ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s', text)
        if ct:
            r['cpu'], r['wall'] = float(ct[-1][0]), float(ct[-1][1])
        sw = re.findall(r'wall time ([0-9.eE+-]+) s: solid ([0-9.eE+-]+)'
                        r'(?:, fluid forces ([0-9.eE+-]+), mapping ([0-9.eE+-]+))?', text)
        if sw:
            r['solidWall'] = float(sw[-1][1])
            r['couplingWall'] = sum(float(v) for v in sw[-1][2:] if v)
        r['fluidSteps'] = len(re.findall(r'^Time = ', text, re.M))
        ss = re.findall(r'sub-steps \((\d+) in all\)', text)
        r['solidSteps'] = int(ss[-1]) if ss else 0
    return r


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else '.'
    r = results(case)
    n = max(r['cracks'], 1)
    a = r.get('offAxis', 'x')
    ax = '|x|' if a == 'x' else 'r'

    print(f"Water jet on rock: {os.path.basename(os.path.abspath(case))}, "
          f"t = {r['time']*1e6:.1f} us")
    ns = max(r['started'], 1)
    print(f"  cracks started (joints past the failure criterion, broken or "
          f"softening; the report's count): {r['started']}: tensile "
          f"{r['startedTensile']} ({100*r['startedTensile']/ns:.0f} %), shear "
          f"{r['startedShear']} ({100*r['startedShear']/ns:.0f} %), mixed "
          f"{r['startedMixed']} ({100*r['startedMixed']/ns:.0f} %)"
          + (f"; first {r['firstStartedMode']} at "
             f"{r['firstStartedTime']*1e6:.1f} us; within {ax} <= "
             f"{r['startedOffMax']*1e3:.2f} mm (rms {r['startedOffRms']*1e3:.2f}"
             f" mm), {r['startedDepthMax']*1e3:.2f} mm deep "
             f"({r['startedDepthJet']*1e3:.2f} mm within 10 mm of the axis)"
             if r['started'] else ""))
    if r['started']:
        unit = 'mm^2' if a == 'x' else 'mm^3'
        scale = 1e6 if a == 'x' else 1e9
        print(f"  cracked zone (the elements with a started crack: its size, "
              f"where the count of its joints grows with their density): "
              f"{r['startedArea']*scale:.2f} {unit}, "
              f"{r['startedAreaJet']*scale:.2f} {unit} within 10 mm of the axis")
    print(f"  cracks (broken joints): {r['cracks']}: tensile {r['tensile']} "
          f"({100*r['tensile']/n:.0f} %), shear {r['shear']} "
          f"({100*r['shear']/n:.0f} %), mixed {r['mixed']} "
          f"({100*r['mixed']/n:.0f} %)")
    print(f"  mixed-mode share: {100*r['mixedShare']:.1f} %")
    nd = max(r['damaged'], 1)
    print(f"  damaged joints (past the peak strength, not broken): "
          f"{r['damaged']}: tensile {r['damagedTensile']} "
          f"({100*r['damagedTensile']/nd:.0f} %), shear {r['damagedShear']} "
          f"({100*r['damagedShear']/nd:.0f} %), mixed {r['damagedMixed']} "
          f"({100*r['damagedMixed']/nd:.0f} %)"
          + (f"; first at {r['firstDamageTime']*1e6:.1f} us"
             if r['firstDamageTime'] is not None else ""))
    if r['firstCrackTime'] is not None:
        print(f"  first crack: {r['firstCrackMode']} at "
              f"{r['firstCrackTime']*1e6:.1f} us")
    fc = r['firstCracksFrame']
    if fc:
        print(f"  first cracks frame: {fc['n']} broken joints at "
              f"{fc['time']*1e6:.1f} us, {ax} = {fc['absXmin']*1e3:.2f} .. "
              f"{fc['absXmax']*1e3:.2f} mm, {fc['depthMin']*1e3:.2f} .. "
              f"{fc['depthMax']*1e3:.2f} mm below the top")
    if a == 'x':
        print(f"  fragments: {r['fragments']}, detached volume "
              f"{r['detached']*1e6:.4g} mm^2, eroded (moved more than its "
              f"size) {r['eroded']*1e6:.4g} mm^2, carried out of the fluid "
              f"domain {r['carriedOut']*1e6:.4g} mm^2 (areas per metre "
              f"thickness in 2D)")
    else:
        print(f"  fragments: {r['fragments']}, detached volume "
              f"{r['detached']*1e9:.4g} mm^3, eroded (moved more than its "
              f"size) {r['eroded']*1e9:.4g} mm^3, carried out of the fluid "
              f"domain {r['carriedOut']*1e9:.4g} mm^3")
    if r['cracks']:
        print(f"  broken joints span {a} = {r['crackXmin']*1e3:.2f} .. "
              f"{r['crackXmax']*1e3:.2f} mm (std {r['crackXstd']*1e3:.2f} mm), "
              f"depth range {r['crackDepth']*1e3:.2f} mm")
    print(f"  peak tension in the rock, {ax} < 10 mm (sigma1, write times): "
          f"{r['peakTension']/1e6:.2f} MPa = {r['tensionRatio']:.2f} ft at "
          f"{r['peakTensionTime']*1e6:.1f} us, {a} = {r['peakTensionX']*1e3:.2f} mm, "
          f"{r['peakTensionDepth']*1e3:.2f} mm below the top; elements above "
          f"ft/2: {a} std {r['tensionXstd']*1e3:.2f} mm")
    print(f"  peak tension recovered at the vertices, {ax} < 10 mm: "
          f"{r['recoveredTension']/1e6:.2f} MPa = {r['recoveredRatio']:.2f} ft at "
          f"{r['recoveredTensionTime']*1e6:.1f} us, {a} = "
          f"{r['recoveredTensionX']*1e3:.2f} mm, "
          f"{r['recoveredTensionDepth']*1e3:.2f} mm below the top")
    print(f"  peak stagnation pressure on the rock: "
          f"{r['peakStagnation']/1e6:.2f} MPa at {r['peakStagnationTime']*1e6:.1f} us "
          f"(backPressure {r['backPressure']/1e6:g} MPa included)")
    print(f"  run time: {r['wall']:.0f} s wall, {r['cpu']:.0f} s CPU "
          f"(solid {r['solidWall']:.0f} s, coupling {r.get('couplingWall', 0):.0f} s); {r.get('fluidSteps', 0)} fluid steps, "
          f"{r.get('solidSteps', 0)} solid sub-steps")


if __name__ == '__main__':
    main()
