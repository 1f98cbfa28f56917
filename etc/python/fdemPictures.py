"""fdemPictures: PNG pictures of an fdemFoam run, made without a display
(matplotlib's Agg backend; the vtk module only reads the files).

The tutorials' pictures.py scripts call the scene functions at the end of
their Allrun:

    solidScene(case, load=...)     the rock (sigma1 and the cracks by mode,
                                   at the last write and at the first
                                   crack), cracks against time, energy
                                   terms against time, load against
                                   displacement (rock-lab scenes)
    jetScene(case)                 solidScene plus the fluid's velocity and
                                   pressure around the rock (last write
                                   and the write nearest the peak
                                   stagnation pressure), the stagnation
                                   pressure against time
    fluidPicture(...)              one fluid case (schaeferTurek)

What they read: postProcessing/fdemSolid/<t>/*.dat, VTK/fdemSolid.pvd and
VTK/fdemSolidCracks.pvd (the solid's series), the fluid's OpenFOAM fields
(vtkOpenFOAMReader, no foamToVTK needed), postProcessing/probes/<t>/p.
2D scenes are drawn in the x-y plane; 3D scenes (waterJet3D, a quarter
with symmetry planes x = 0 and y = 0) on the symmetry plane y = 0 (x-z).

Every picture is made on its own: one that cannot be made is reported
("not made: why") and the others go on; the scene functions never raise.
Pictures go to <case>/pictures/. Units: mm, us, MPa, and J (per metre of
thickness in 2D). Stress sign convention: tension positive; sigma1 is the
largest (most tensile) principal stress.
"""
import glob
import math
import os
import re
import sys
import traceback

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt                       # noqa: E402
from matplotlib import colors                         # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.lines import Line2D                   # noqa: E402

# Failure modes of the cracks (VTK/fdemSolidCracks cell data "mode")
MODES = {1: ('tensile', '#000000'), 2: ('shear', '#00b000'),
         3: ('mixed', '#e000e0')}
DPI = 120


# ----------------------------------------------------------------- reading

# The readers: the project's one module (etc/python/fdemCase.py)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdemCase import table, series, nearest, read_vtu, cell_array, _np, probes  # noqa: E402,F401


def sigma1_of(g):
    """sigma1 per cell [Pa]: the written "sigma1", else the largest
    eigenvalue of "stress" (9 components, or 6 in VTK's order xx yy zz xy
    yz xz)."""
    s1 = cell_array(g, 'sigma1')
    if s1 is not None:
        return s1
    S = cell_array(g, 'stress')
    if S is None:
        raise RuntimeError('neither sigma1 nor stress in the solid VTK')
    if S.shape[1] == 6:
        xx, yy, zz, xy, yz, xz = S.T
        S = np.stack([xx, xy, xz, xy, yy, yz, xz, yz, zz], axis=1)
    T = S.reshape(-1, 3, 3)
    return np.linalg.eigvalsh(0.5*(T + T.transpose(0, 2, 1)))[:, -1]


def is3d(g):
    b = g.GetBounds()
    return b[5] - b[4] > 1e-9*max(b[1] - b[0], b[3] - b[2], 1e-30) and \
        g.GetNumberOfCells() > 0 and g.GetCell(0).GetCellDimension() == 3


def cells(g):
    """Points (n x 3) and the cells as lists of point ids."""
    P = _np(g.GetPoints().GetData()).astype(float)
    ca = g.GetCells()
    off = _np(ca.GetOffsetsArray())
    conn = _np(ca.GetConnectivityArray())
    return P, [conn[off[i]:off[i + 1]] for i in range(len(off) - 1)]


def plane_faces(g, axis, value=None, tol=None):
    """The boundary faces of the 3D grid g that lie in the plane
    x[axis] = value (default: the grid's minimum there): a list of (k x 3)
    point arrays and the ids of the cells they belong to."""
    import vtk
    sf = vtk.vtkDataSetSurfaceFilter()
    sf.SetInputData(g)
    sf.PassThroughCellIdsOn()
    sf.Update()
    s = sf.GetOutput()
    P = _np(s.GetPoints().GetData()).astype(float)
    ids = _np(s.GetCellData().GetArray('vtkOriginalCellIds'))
    b = g.GetBounds()
    if value is None:
        value = b[2*axis]
    if tol is None:
        tol = 1e-6*max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    polys, owners = [], []
    for i in range(s.GetNumberOfCells()):
        c = s.GetCell(i)
        pid = [c.GetPointId(k) for k in range(c.GetNumberOfPoints())]
        X = P[pid]
        if len(pid) >= 3 and np.all(np.abs(X[:, axis] - value) < tol):
            polys.append(X)
            owners.append(ids[i])
    return polys, np.array(owners, dtype=int)


class View:
    """How a grid is drawn: 2D in x-y; 3D on the plane y = 0 (x-z)."""

    def __init__(self, threeD):
        self.threeD = threeD
        self.axes = (0, 2) if threeD else (0, 1)
        self.up = self.axes[1]
        self.labels = ('x [mm]', 'z [mm]') if threeD else ('x [mm]', 'y [mm]')
        self.where = ' (plane y = 0)' if threeD else ''


def polygons(g, view):
    """2D polygons (mm) of the grid g as drawn in view, and for each the
    id of its cell."""
    a = list(view.axes)
    if view.threeD:
        polys, owners = plane_faces(g, 1)
        return [1e3*X[:, a] for X in polys], owners
    P, cl = cells(g)
    return [1e3*P[c][:, a] for c in cl], np.arange(len(cl))


def crack_segments(c, view, yPlane=None):
    """The crack cells of c (VTK/fdemSolidCracks) as drawn in view: 2D, the
    segments; 3D, the crack faces' intersections with the plane y = 0 (the
    edges that lie in it), and every face's centroid, with each one's
    mode: (segments (mm), their modes, centroids (mm), their modes)."""
    if c.GetNumberOfCells() == 0:
        return [], np.zeros(0), np.zeros((0, 2)), np.zeros(0)
    mode = cell_array(c, 'mode')
    P, cl = cells(c)
    a = list(view.axes)
    if not view.threeD:
        seg = [1e3*P[cc][:, a] for cc in cl]
        return seg, mode, np.zeros((0, 2)), np.zeros(0)
    b = c.GetBounds()
    y0 = b[2] if yPlane is None else yPlane
    tol = 1e-6*max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-3)
    seg, segMode, cen = [], [], []
    for k, cc in enumerate(cl):
        X = P[cc]
        cen.append(1e3*X.mean(axis=0)[a])
        on = X[np.abs(X[:, 1] - y0) < tol]
        if len(on) >= 2:
            seg.append(1e3*on[:2][:, a])
            segMode.append(mode[k])
    return seg, np.array(segMode), np.array(cen), mode


# ---------------------------------------------------------------- drawing

def _norm(v):
    """A colour scale for a signed field: centred on 0 where the field
    takes both signs (blue compression, red tension), from the 0.5 and
    99.5 percentiles so that a few extreme cells do not wash it out."""
    lo, hi = np.percentile(v, [0.5, 99.5]) if len(v) > 20 else (v.min(), v.max())
    if lo == hi:
        lo, hi = lo - 1, hi + 1
    if lo < 0 < hi:
        return colors.TwoSlopeNorm(vcenter=0, vmin=lo, vmax=hi), 'RdBu_r'
    return colors.Normalize(lo, hi), ('Reds' if lo >= 0 else 'Blues_r')


def _extend(v, norm):
    lo, hi = v.min() < norm.vmin, v.max() > norm.vmax
    return {(False, False): 'neither', (True, False): 'min',
            (False, True): 'max', (True, True): 'both'}[(lo, hi)]


def _finish(fig, path):
    os.makedirs(os.path.dirname(path) or '.', exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def draw_cracks(ax, c, view):
    """Cracks by mode on ax; returns the counts by mode."""
    seg, segMode, cen, cenMode = crack_segments(c, view)
    allModes = cenMode if view.threeD else segMode
    counts = {m: int(np.sum(allModes == m)) for m in (1, 2, 3)}
    for m in (1, 2, 3):
        s = [x for x, k in zip(seg, segMode) if k == m]
        if s:
            ax.add_collection(LineCollection(s, colors=MODES[m][1], linewidths=1.6,
                                             zorder=4))
        if view.threeD and len(cen):
            sel = cenMode == m
            if sel.any():
                ax.plot(cen[sel, 0], cen[sel, 1], '.', ms=2, color=MODES[m][1],
                        alpha=0.5, zorder=3)
    return counts


def _ticks(norm):
    """Colour-bar ticks on both sides of 0 for a TwoSlopeNorm."""
    if isinstance(norm, colors.TwoSlopeNorm):
        lo = matplotlib.ticker.MaxNLocator(4).tick_values(norm.vmin, 0)
        hi = matplotlib.ticker.MaxNLocator(4).tick_values(0, norm.vmax)
        t = np.unique(np.concatenate([lo, hi]))
        return t[(t >= norm.vmin) & (t <= norm.vmax)]
    return None


def solid_picture(path, frame, crackFrame, title, view=None, zoom=None):
    """The rock coloured by sigma1 [MPa] (tension positive) at a solid frame
    (time, vtu), with the broken joints of crackFrame by mode and the
    damaged (softening, not yet broken) elements marked. zoom: a function
    of the drawn extent (x0, x1, y0, y1) [mm] giving a second panel's."""
    t, f = frame
    g = read_vtu(f)
    if view is None:
        view = View(is3d(g))
    s1 = sigma1_of(g)/1e6
    polys, owners = polygons(g, view)
    if not polys:
        raise RuntimeError(f'{os.path.basename(f)}: nothing to draw')
    v = s1[owners]
    norm, cmap = _norm(v)
    X = np.concatenate(polys)
    ext = (X[:, 0].min(), X[:, 0].max(), X[:, 1].min(), X[:, 1].max())
    boxes = [ext] + ([zoom(ext)] if zoom else [])
    hs = [min(5.5, max(1.6, 6.6*(b[3] - b[2])/max(b[1] - b[0], 1e-9))) for b in boxes]
    fig, axes = plt.subplots(len(boxes), 1, figsize=(9, sum(hs) + 1.3*len(boxes) + 0.8),
                             gridspec_kw=dict(height_ratios=hs), squeeze=False)
    axes = axes[:, 0]
    dmg = cell_array(g, 'damage')
    C, dLabel = np.zeros((0, 2)), ''
    if dmg is not None and len(owners):
        # Damaged elements (their largest joint damage): all of them where
        # they are few, else those past 0.1 (small damage is widespread
        # in a loaded disc)
        for d0, dLabel in ((0.0, 'damaged elements'),
                           (0.1, 'elements with damage > 0.1'),
                           (0.5, 'elements with damage > 0.5')):
            hit = dmg[owners] > d0
            if hit.sum() <= 400:
                break
        C = np.array([p.mean(axis=0) for p, h in zip(polys, hit) if h]).reshape(-1, 2)
    c = read_vtu(crackFrame[1]) if crackFrame is not None else None
    for k, (ax, b) in enumerate(zip(axes, boxes)):
        pc = PolyCollection(polys, array=v, cmap=cmap, norm=norm, edgecolors='face',
                            linewidths=0.2)
        ax.add_collection(pc)
        cb = fig.colorbar(pc, ax=ax, extend=_extend(v, norm), shrink=0.95,
                          ticks=_ticks(norm))
        cb.set_label('sigma1 [MPa]\n(tension +)')
        extra = []
        if len(C):
            ax.plot(C[:, 0], C[:, 1], 'o', mfc='none', mec='#505050',
                    ms=3 if k == 0 else 5, mew=0.6, zorder=3)
            extra.append(Line2D([], [], ls='none', marker='o', mfc='none',
                                mec='#505050', ms=4,
                                label=f'{dLabel} ({len(C)})'))
        counts = draw_cracks(ax, c, view) if c is not None else {}
        ax.set_aspect('equal')
        dx, dy = 0.02*(b[1] - b[0]), 0.02*(b[3] - b[2])
        ax.set_xlim(b[0] - dx, b[1] + dx)
        ax.set_ylim(b[2] - dy, b[3] + dy)
        ax.set_xlabel(view.labels[0])
        ax.set_ylabel(view.labels[1])
        if k == 0:
            ax.set_title(f'{title}, t = {t*1e6:.1f} us{view.where}', fontsize=10)
            h = [Line2D([], [], color=MODES[m][1], lw=2,
                        label=f'{MODES[m][0]} ({counts.get(m, 0)})')
                 for m in (1, 2, 3)]
            fig.legend(handles=h + extra, loc='lower center', ncol=len(h + extra),
                       fontsize=8, title='broken joints by mode' + (
                           ' (lines: cut by the plane; dots: every crack face, '
                           'projected)' if view.threeD else ''),
                       title_fontsize=8, frameon=False)
        else:
            ax.set_title('zoom', fontsize=9)
    fig.tight_layout(rect=(0, 0.09 if len(boxes) == 1 else 0.06, 1, 0.985))
    _finish(fig, path)


def first_crack_time(case):
    """The time of the first broken joint (cracks.dat nCracks > 0), else of
    the first damaged one (nDamaged > 0, the report's crack started), and
    which it is; None where there is neither."""
    c = table(case, 'cracks.dat')
    for key, what in (('nCracks', 'first broken joint'),
                      ('nDamaged', 'first damaged joint (none broken yet)')):
        if key in c:
            i = np.nonzero(c[key] > 0)[0]
            if len(i):
                return c['Time'][i[0]], what
    return None, None


def cracks_plot(path, case, title):
    """Broken joints by mode against time; damaged (softening, not broken)
    joints dashed."""
    c = table(case, 'cracks.dat')
    t = c['Time']*1e6
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for m, key in ((1, 'nTensile'), (2, 'nShear'), (3, 'nMixed')):
        if key in c:
            ax.plot(t, c[key], color=MODES[m][1], lw=1.6, drawstyle='steps-post',
                    label=f'broken, {MODES[m][0]}')
    if 'nCracks' in c:
        ax.plot(t, c['nCracks'], color='#808080', lw=2.5, alpha=0.6,
                drawstyle='steps-post', label='broken, all')
    for m, key in ((1, 'nDamagedTensile'), (2, 'nDamagedShear'), (3, 'nDamagedMixed')):
        if key in c and c[key].max() > 0:
            ax.plot(t, c[key], color=MODES[m][1], lw=1.2, ls='--',
                    drawstyle='steps-post', label=f'damaged, {MODES[m][0]}')
    ax.set_xlabel('time [us]')
    ax.set_ylabel('joints [-]')
    n = c['nCracks'][-1] if 'nCracks' in c else 0
    d = c['nDamaged'][-1] if 'nDamaged' in c else 0
    ax.set_title(f'{title}: cracks by mode ({int(n)} broken, {int(d)} damaged '
                 f'at the end)', fontsize=10)
    ax.grid(alpha=0.3)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8, loc='upper left')
    fig.tight_layout()
    _finish(fig, path)


def energy_plot(path, case, title, threeD=False):
    """The energy terms of energy.dat against time."""
    e = table(case, 'energy.dat')
    t = e['Time']*1e6
    unit = 'J' if threeD else 'J/m (per metre of thickness)'
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    zero = []
    for k in e:
        if k == 'Time':
            continue
        if not np.any(e[k]):
            zero.append(k)
            continue
        ax.plot(t, e[k], lw=2.2 if k == 'external' else 1.4,
                ls='--' if k == 'balance' else '-', label=k)
    ax.set_xlabel('time [us]')
    ax.set_ylabel(f'energy [{unit}]')
    ax.set_title(f'{title}: energy terms', fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc='upper left',
              title=('zero throughout: ' + ', '.join(zero)) if zero else None,
              title_fontsize=7)
    ax.text(0.99, 0.01, 'balance = kinetic + elastic + contact + dissipated '
            '- external - water', transform=ax.transAxes, ha='right', fontsize=7)
    fig.tight_layout()
    _finish(fig, path)


def brazilian_load(D, t=1.0, extra=None):
    """The load curve of a Brazilian disc (platens top and bottom):
    platen load P [kN/m] against the closure [um], the peak with the
    indirect strength 2P/(pi D t); extra(P) adds lines to the peak's label"""
    def peak(P, d):
        text = (f'peak {P:.1f} kN/m at {d:.1f} um: '
                f'2P/(pi D t) = {2e3*P/(math.pi*D*t)/1e6:.2f} MPa')
        return text + (extra(P) if extra else '')
    return dict(
        x=lambda c: 1e6*(c['bottom_uy'] - c['top_uy']),
        y=lambda c: -1e-3*c['top_Fy'],
        xlabel='platen closure (bottom u_y - top u_y) [um]',
        ylabel='platen load P [kN/m] (per metre of thickness)',
        peak=peak)


def load_plot(path, case, title, x, y, xlabel, ylabel, peak=None):
    """A load-displacement curve: x(cols), y(cols) from loads.dat (cols: its
    columns by name); the peak of y marked, labelled by peak(y_peak, x_peak)
    where given."""
    c = table(case, 'loads.dat')
    X, Y = x(c), y(c)
    k = int(np.argmax(Y))
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    ax.plot(X, Y, color='#1f4e9c', lw=1.6)
    ax.plot(X[k], Y[k], 'o', color='#c00000')
    text = peak(Y[k], X[k]) if peak else f'peak {Y[k]:.4g}'
    right = X[k] > X.min() + 0.5*np.ptp(X)
    ax.annotate(text, (X[k], Y[k]), textcoords='offset points',
                xytext=(-10 if right else 10, -14), ha='right' if right else 'left',
                fontsize=8, color='#c00000')
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(f'{title}: load against displacement', fontsize=10)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    _finish(fig, path)


def _control(case, key, default, where=('system', 'controlDict')):
    f = os.path.join(case, *where)
    if not os.path.exists(f):
        return default
    m = re.search(r'\b' + key + r'\s+([-+0-9.eE]+)\s*;', open(f).read())
    return float(m.group(1)) if m else default


def stagnation_series(case):
    """Time [s] and the stagnation pressure [Pa] on the rock: probe 0 of
    postProcessing/probes/*/p (the axis, first fluid cell above the rock),
    rho p + backPressure, as summary.py."""
    rho = _control(case, 'rho', 1000, ('constant', 'transportProperties'))
    pb = _control(case, 'backPressure', 0)
    rows = [(r[0], r[1]) for r in probes(case, 'p')]
    if not rows:
        raise RuntimeError('no postProcessing/probes/*/p')
    a = np.array(rows)
    return a[:, 0], rho*a[:, 1] + pb


def stagnation_plot(path, case, title):
    t, p = stagnation_series(case)
    k = int(np.argmax(p))
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    ax.plot(t*1e6, p/1e6, color='#1f4e9c', lw=1.4)
    ax.plot(t[k]*1e6, p[k]/1e6, 'o', color='#c00000')
    right = t[k] > t.min() + 0.5*np.ptp(t)
    ax.annotate(f'peak {p[k]/1e6:.1f} MPa at {t[k]*1e6:.1f} us', (t[k]*1e6, p[k]/1e6),
                textcoords='offset points', xytext=(-10 if right else 10, -14),
                ha='right' if right else 'left', fontsize=8, color='#c00000')
    ax.set_xlabel('time [us]')
    ax.set_ylabel('stagnation pressure on the rock [MPa]')
    ax.set_title(f'{title}: pressure on the axis, first fluid cell above the rock',
                 fontsize=10)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    _finish(fig, path)


# ----------------------------------------------------------------- fluid

def fluid_times(case):
    import vtk
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(os.path.join(case, 'system', 'controlDict'))
    r.UpdateInformation()
    tv = r.GetTimeValues()
    return [tv.GetValue(i) for i in range(tv.GetNumberOfTuples())] if tv else []


def read_fluid(case, t):
    """The fluid's internal mesh at time t (cell data) by vtkOpenFOAMReader."""
    import vtk
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(os.path.join(case, 'system', 'controlDict'))
    r.UpdateInformation()
    r.SetCreateCellToPoint(0)
    r.DisableAllPatchArrays()
    r.SetPatchArrayStatus('internalMesh', 1)
    r.UpdateTimeStep(t)
    r.Update()
    m = r.GetOutput()
    it = m.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        b = it.GetCurrentDataObject()
        if b is not None and b.GetNumberOfCells() > 0:
            return b
        it.GoToNextItem()
    raise RuntimeError(f'no fluid mesh at t = {t:g}')


def fluid_picture(path, case, t, title, pScale=1e-6,
                  pLabel='p [MPa] (rho p, gauge)', rho=None, solidFrame=None,
                  outline=None, yFrom=None, view=None, length=(1e3, 'mm')):
    """The fluid's velocity magnitude [m/s] and pressure at time t (the
    write nearest t), 2D on the x-y plane (z = min), 3D on y = 0; cells of
    the immersed body (alphaSolid >= 0.5) blank, the rock (solidFrame, the
    solid's VTK) or an outline(ax) drawn over them. length: the scale and
    unit of the axes (the rock is drawn in mm)."""
    times = fluid_times(case)
    if not times:
        raise RuntimeError('no fluid write time')
    t = min(times, key=lambda s: abs(s - t))
    g = read_fluid(case, t)
    if view is None:
        b = g.GetBounds()
        view = View(b[5] - b[4] > 0.2*max(b[1] - b[0], b[3] - b[2]))
    a = list(view.axes)
    normal = 1 if view.threeD else 2
    faces, owners = plane_faces(g, normal)
    if not faces:
        raise RuntimeError('no fluid faces on the plane')
    polys = [length[0]*X[:, a] for X in faces]
    U = cell_array(g, 'U')
    p = cell_array(g, 'p')
    if U is None or p is None:
        raise RuntimeError(f'U or p missing at t = {t:g}')
    if rho is None:
        rho = _control(case, 'rho', 1.0, ('constant', 'transportProperties'))
    alpha = cell_array(g, 'alphaSolid')
    keep = np.ones(len(owners), bool) if alpha is None else alpha[owners] < 0.5
    Umag = np.linalg.norm(U, axis=1)[owners]
    P = rho*p[owners]*pScale
    X = np.concatenate(polys)
    x0, x1 = X[:, 0].min(), X[:, 0].max()
    y0, y1 = X[:, 1].min(), X[:, 1].max()
    solid = None
    if solidFrame is not None:
        sg = read_vtu(solidFrame[1])
        solid = polygons(sg, View(is3d(sg)))[0]
        top = max(q[:, 1].max() for q in solid)
        y0 = max(y0, top - 0.5*(y1 - top))
    if yFrom is not None:
        y0 = yFrom
    w, h = x1 - x0, y1 - y0
    panelH = min(6.0, max(1.0, 8.0*h/w))
    fig, axes = plt.subplots(2, 1, figsize=(10, 2*panelH + 2.0))
    kp = [q for q, k in zip(polys, keep) if k]
    for ax, v, label, cmap, norm in (
            (axes[0], Umag[keep], '|U| [m/s]', 'viridis', None),
            (axes[1], P[keep], pLabel, None, None)):
        if cmap is None:
            norm, cmap = _norm(v)
        pc = PolyCollection(kp, array=v, cmap=cmap, norm=norm, edgecolors='face',
                            linewidths=0.2)
        ax.add_collection(pc)
        cb = fig.colorbar(pc, ax=ax, shrink=0.95,
                          extend=_extend(v, norm) if norm is not None else 'neither',
                          ticks=_ticks(norm) if norm is not None else None)
        cb.set_label(label)
        if solid is not None:
            ax.add_collection(PolyCollection(solid, facecolors='#c8c8c8',
                                             edgecolors='#c8c8c8', linewidths=0.3,
                                             zorder=3))
            ax.text(0.01, 0.03, 'rock (grey)', transform=ax.transAxes, fontsize=8,
                    zorder=5)
        if outline:
            outline(ax)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect('equal')
        ax.set_xlabel(view.labels[0].replace('[mm]', f'[{length[1]}]'))
        ax.set_ylabel(view.labels[1].replace('[mm]', f'[{length[1]}]'))
    axes[0].set_title(f'{title}: fluid velocity and pressure, t = {t*1e6:.1f} us'
                      f'{view.where}' if t < 1e-2 else
                      f'{title}: fluid velocity and pressure, t = {t:g} s{view.where}',
                      fontsize=10)
    fig.tight_layout()
    _finish(fig, path)
    return t


# ------------------------------------------------------------------ scenes

class Pictures:
    """Makes pictures one by one, each in its own try; lists what it made."""

    def __init__(self, case, folder='pictures'):
        self.case = case
        self.dir = os.path.join(case, folder)
        self.made, self.failed = [], []
        os.makedirs(self.dir, exist_ok=True)

    def make(self, name, what, fn, *args, **kw):
        path = os.path.join(self.dir, name + '.png')
        try:
            fn(path, *args, **kw)
            self.made.append((path, what))
            return True
        except Exception as e:                        # noqa: BLE001
            why = f'{type(e).__name__}: {e}'
            self.failed.append((name, why))
            if os.environ.get('FDEM_PICTURES_DEBUG'):
                traceback.print_exc()
            return False

    def skip(self, name, why):
        self.failed.append((name, why))

    def report(self):
        rel = os.path.relpath(self.dir, self.case)
        print(f'Pictures ({len(self.made)}) in {os.path.abspath(self.dir)}:')
        for path, what in self.made:
            print(f'  {os.path.join(rel, os.path.basename(path)):34s} {what}')
        for name, why in self.failed:
            print(f'  {name + ".png":34s} not made: {why}')
        sys.stdout.flush()


def _name(case):
    return os.path.basename(os.path.abspath(case))


def jet_zoom(e):
    """The zoom of a jet scene's rock: |x| < 10 mm, the top 5 mm."""
    return (max(e[0], -10.0), min(e[1], 10.0), max(e[2], e[3] - 5.0), e[3])


def solid_part(pics, title, zoom=None):
    """The rock at the last write and at the first crack; cracks and
    energies against time. Returns the solid frames (or None)."""
    case = pics.case
    try:
        frames = series(case, 'fdemSolid')
    except Exception as e:                            # noqa: BLE001
        pics.skip('rockLast', str(e))
        frames = None
    try:
        crackFrames = series(case, 'fdemSolidCracks')
    except Exception:                                 # noqa: BLE001
        crackFrames = None
    threeD = False
    if frames:
        last = frames[-1]
        cLast = nearest(crackFrames, last[0]) if crackFrames else None
        pics.make('rockLast', f'the rock, sigma1 and the cracks by mode at the '
                  f'last write ({last[0]*1e6:.1f} us)', solid_picture, last, cLast,
                  f'{title}: sigma1, cracks', zoom=zoom)
        try:
            threeD = is3d(read_vtu(last[1]))
        except Exception:                             # noqa: BLE001
            pass
        try:
            t1, what = first_crack_time(case)
        except Exception as e:                        # noqa: BLE001
            t1, what = None, str(e)
        if t1 is None:
            pics.skip('rockFirstCrack', 'no crack by the end' if what is None else what)
        else:
            # The first write at or after the first crack
            after = [f for f in frames if f[0] >= t1 - 1e-12] or [frames[-1]]
            fr = after[0]
            cf = nearest(crackFrames, fr[0]) if crackFrames else None
            pics.make('rockFirstCrack', f'the rock at the first write after the '
                      f'{what} ({t1*1e6:.1f} us): {fr[0]*1e6:.1f} us',
                      solid_picture, fr, cf, f'{title}: {what.split(" (")[0]}',
                      zoom=zoom)
    pics.make('cracks', 'cracks by mode against time', cracks_plot, case, title)
    pics.make('energy', 'energy terms against time', energy_plot, case, title,
              threeD=threeD)
    return frames


def solidScene(case='.', title=None, load=None):
    """The pictures of a solid-only scene. load: dict(x=, y=, xlabel=,
    ylabel=, peak=) for load_plot. Prints the list; returns it."""
    title = title or _name(case)
    pics = Pictures(case)
    solid_part(pics, title)
    if load:
        pics.make('loadDisplacement', 'load against displacement', load_plot,
                  case, title, **load)
    pics.report()
    return pics.made


def jetScene(case='.', title=None):
    """The pictures of a water-jet scene (waterJet2D, waterJet2DConfined's
    cases, waterJet3D)."""
    title = title or _name(case)
    pics = Pictures(case)
    frames = solid_part(pics, title, zoom=jet_zoom)
    pics.make('stagnationPressure', 'stagnation pressure on the rock against time',
              stagnation_plot, case, title)
    try:
        times = fluid_times(case)
    except Exception as e:                            # noqa: BLE001
        times = []
        pics.skip('fluidLast', str(e))
    if times:
        tl = times[-1]
        pics.make('fluidLast', f'fluid velocity and pressure around the rock at the '
                  f'last write ({tl*1e6:.1f} us)', fluid_picture, case, tl, title,
                  solidFrame=nearest(frames, tl) if frames else None)
        try:
            ts, ps = stagnation_series(case)
            tp = ts[int(np.argmax(ps))]
            tw = min(times, key=lambda s: abs(s - tp))
            if tw != tl and tw > 0:
                pics.make('fluidPeak', f'fluid velocity and pressure at the write '
                          f'nearest the peak stagnation pressure ({tp*1e6:.1f} us): '
                          f'{tw*1e6:.1f} us', fluid_picture, case, tw, title,
                          solidFrame=nearest(frames, tw) if frames else None)
        except Exception as e:                        # noqa: BLE001
            pics.skip('fluidPeak', str(e))
    pics.report()
    return pics.made


def main(scene, *args, **kw):
    """Run a scene function; never fail the caller (prints why)."""
    try:
        scene(*args, **kw)
    except Exception as e:                            # noqa: BLE001
        print(f'pictures: not made: {type(e).__name__}: {e}')
        if os.environ.get('FDEM_PICTURES_DEBUG'):
            traceback.print_exc()
    return 0
