"""exactOverlap solid -> fluid mapping: exactness checks and timings.

Meshes (blockMesh, 2D one cell of 1 mm thick): uniform2D 80 x 80 cells
of 0.5 mm, graded2D 60 x 70 graded (5, 0.3), skewed2D 70 x 75 convex
non-rectangular quadrilaterals, uniform3D 32^3 of 0.625 mm, graded3D
24 x 28 x 30 graded (3, 0.4, 2), timing2D 267^2 of 0.15 mm.
Bodies, all off-grid, all with the rigid velocity (0.37 -1.21 0.53):
circle (setImmersedBody, 6144 triangles, an inscribed 192-gon of R 10
mm), disc (gmsh, h 0.3 mm, R 8 mm), 2D box (288 triangles), sphere
(24576 tets, R 6 mm), 3D box (1296 tets); timing: circle of 40344
triangles (ring spacing 0.23 mm, R 18.5 mm) on the 0.15 mm grid.
exactOverlap runs with nRedistributionSweeps 0: what finish() would
redistribute (the volume above alpha 1) is reported as clipped.

Checks for every exactOverlap run:
  conservation   |sum(alpha V) - V_solid|/V_solid <= 1e-10, with
                 sum(alpha V) both as the log's (the base class's
                 running sum) and as an exact sum (math.fsum) of the
                 written fields;
  bounds         alpha >= 0 and, before any redistribution (logged by
                 the model), max alpha <= 1 + 1e-12; clipped volume
                 <= 1e-12 V_solid;
  fullCells      cells whose points all lie inside the solid's inscribed
                 circle (circle, disc) have alpha = 1 within 1e-12;
  boxOverlap     (axis-aligned meshes) alpha = |cell n box|/|cell|,
                 the analytic overlap of two boxes, within 1e-12;
  rigidVelocity  max |Usolid - u|/|u| over cells with solid <= 1e-12;
  octree         the octree search gives the walk's fields (1e-13);
  insideVolume   a circle across the mesh boundary: sum(alpha V) = the
                 area of its polygon clipped to the mesh x depth (1e-10).
Sampling vs exactOverlap: L1 = sum |alpha_s - alpha_e| V / V_solid
must be below subSize/20 (the sampling model's O(subSize) accuracy; the
constant measured here is 0.012-0.02, so the bound leaves a factor 2.5)
and fall with subSize (0.25 -> 0.05).
Timing (printed, not asserted): elements/s.
"""
import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '..', 'lib'))
from foamCase import read_internal_field, last_match, checks

run = sys.argv[1]
c = checks('mappingExactOverlap')
U_RIGID = (0.37, -1.21, 0.53)


def foam_list(path):
    """The first top-level list of an OpenFOAM ASCII file (after the header)."""
    text = open(path).read()
    text = re.sub(r'FoamFile\s*\{[^}]*\}', '', text, count=1)
    m = re.search(r'\n\s*(\d+)\s*\n\s*\(', text)
    return int(m.group(1)), text[m.end():]


def cell_points(mesh):
    """Points of every cell of mesh/constant/polyMesh: list of lists."""
    pm = os.path.join(mesh, 'constant', 'polyMesh')
    n, body = foam_list(os.path.join(pm, 'points'))
    pts = [tuple(float(v) for v in t.split())
           for t in re.findall(r'\(([^()]*)\)', body)[:n]]
    n, body = foam_list(os.path.join(pm, 'faces'))
    faces = [[int(v) for v in t.split()]
             for t in re.findall(r'\d+\(([^()]*)\)', body)[:n]]
    n, body = foam_list(os.path.join(pm, 'owner'))
    own = [int(v) for v in body.split(None, n)[:n]]
    n, body = foam_list(os.path.join(pm, 'neighbour'))
    nei = [int(v) for v in body.split(None, n)[:n]]
    nCells = max(own) + 1
    cp = [set() for _ in range(nCells)]
    for f, o in enumerate(own):
        cp[o].update(faces[f])
        if f < len(nei):
            cp[nei[f]].update(faces[f])
    return [[pts[p] for p in s] for s in cp]


def read_run(mesh, name):
    d = os.path.join(run, mesh)
    alpha = read_internal_field(os.path.join(d, 'fields', name, 'alphaSolid'))
    U = read_internal_field(os.path.join(d, 'fields', name, 'Usolid'))
    log = os.path.join(d, 'log.' + name)
    return alpha, U, log


def logged(log, key):
    num = r'([-+0-9.eE]+)'
    pats = {
        'solid': r'solid volume = ' + num,
        'mapped': r'mapped volume sum\(alphaSolid V\) = ' + num,
        'clipped': r'clipped at alpha 1 = ' + num,
        'relErr': r'conservation: relative error = ' + num,
        'alphaMax': r'max alphaSolid before redistribution = ' + num,
        'wall': r'element-cell pieces in ' + num + ' s wall',
        'elements': r'Solid \w+: (\d+) elements',
        'mappedIn': r'mapped in ' + num + ' s',
        'octree': r'mesh octree in ' + num + ' s',
        'planes': r'planes of \d+ cells made in ' + num + ' s',
    }
    return last_match(log, pats[key])


def inscribed_circle_circle():
    """Centre and inradius of setImmersedBody's circle (a 6 nRings-gon)."""
    N = 6*32
    return (0.02013, 0.01987), 0.01*math.cos(math.pi/N)


def inscribed_circle_disc():
    """Centre and inradius of the gmsh disc's boundary polygon."""
    text = open(os.path.join(run, 'disc.msh')).read()
    body = text.split('$Nodes')[1].split('$EndNodes')[0].split('\n')
    n = int(body[1])
    xy = [tuple(float(v) for v in l.split()[1:3]) for l in body[2:2 + n]]
    R = 8e-3
    bnd = sorted((math.atan2(y, x), x, y) for x, y in xy
                 if abs(math.hypot(x, y) - R) < 1e-9*R)
    rin = R
    for i in range(len(bnd)):
        _, x0, y0 = bnd[i]
        _, x1, y1 = bnd[(i + 1) % len(bnd)]
        # distance of the origin from the chord's line
        L = math.hypot(x1 - x0, y1 - y0)
        rin = min(rin, abs(x0*y1 - x1*y0)/L)
    return (0.0203, 0.0196), rin


def box_overlap(cpts, lo, hi, dim):
    """|cell n box|/|cell| of an axis-aligned cell given by its points."""
    f = 1.0
    for d in range(dim):
        a = min(p[d] for p in cpts)
        b = max(p[d] for p in cpts)
        f *= max(0.0, min(b, hi[d]) - max(a, lo[d]))/(b - a)
    return f


def check_exact(mesh, name, body, V, cpts, dim, axisAligned):
    label = f'{mesh}.{name}'
    alpha, U, log = read_run(mesh, name)
    Vs = logged(log, 'solid')

    err = logged(log, 'relErr')
    c.true(f'{label}.conservationLog', abs(err) <= 1e-10,
           f'|sum(alpha V) - V_solid|/V_solid (log) = {abs(err):.3g} (tol 1e-10)')
    exact = math.fsum(a*v for a, v in zip(alpha, V))
    err = (exact - Vs)/Vs
    c.true(f'{label}.conservation', abs(err) <= 1e-10,
           f'|fsum(alpha V) - V_solid|/V_solid = {abs(err):.3g} (tol 1e-10)')

    amin = min(alpha)
    amax = logged(log, 'alphaMax')
    clipped = logged(log, 'clipped')
    c.true(f'{label}.bounds', amin >= 0 and amax <= 1 + 1e-12
           and clipped <= 1e-12*Vs,
           f'min alpha {amin:.3g} (>= 0), max alpha before redistribution '
           f'1 + {amax - 1:.3g} (tol 1e-12), clipped/V_solid '
           f'{clipped/Vs:.3g} (tol 1e-12)')

    if body in ('circle', 'disc'):
        (xc, yc), rin = (inscribed_circle_circle() if body == 'circle'
                         else inscribed_circle_disc())
        full = [i for i, pts in enumerate(cpts)
                if all(math.hypot(p[0] - xc, p[1] - yc) < rin for p in pts)]
        dev = max(abs(alpha[i] - 1) for i in full) if full else 1.0
        c.true(f'{label}.fullCells', len(full) > 0 and dev <= 1e-12,
               f'{len(full)} cells inside the inscribed circle: '
               f'max |alpha - 1| = {dev:.3g} (tol 1e-12)')

    if body == 'box' and axisAligned:
        lo, hi = ((0.00731, 0.01122), (0.02954, 0.03177)) if dim == 2 else \
            ((0.00312, 0.00457, 0.00633), (0.01371, 0.01213, 0.01499))
        dev = max(abs(a - box_overlap(p, lo, hi, dim))
                  for a, p in zip(alpha, cpts))
        c.true(f'{label}.boxOverlap', dev <= 1e-12,
               f'max |alpha - |cell n box|/|cell|| = {dev:.3g} (tol 1e-12)')

    u = U_RIGID[:dim] + (0.0,)*(3 - dim)
    magU = math.sqrt(sum(x*x for x in u))
    dev = max(math.sqrt(sum((Ui[k] - u[k])**2 for k in range(3)))
              for a, Ui in zip(alpha, U) if a > 0)/magU
    c.true(f'{label}.rigidVelocity', dev <= 1e-12,
           f'max |Usolid - u|/|u| where alpha > 0 = {dev:.3g} (tol 1e-12)')
    return alpha


def clipped_polygon_area(poly, lo, hi):
    """Area of a polygon clipped to the box [lo, hi] (Sutherland-Hodgman)."""
    for d in range(2):
        for bound, sign in ((lo[d], 1), (hi[d], -1)):
            out = []
            for i in range(len(poly)):
                p, q = poly[i], poly[(i + 1) % len(poly)]
                gp, gq = sign*(p[d] - bound), sign*(q[d] - bound)
                if gp >= 0:
                    out.append(p)
                if (gp >= 0) != (gq >= 0):
                    t = gp/(gp - gq)
                    out.append((p[0] + t*(q[0] - p[0]), p[1] + t*(q[1] - p[1])))
            poly = out
    return 0.5*abs(math.fsum(poly[i][0]*poly[(i + 1) % len(poly)][1]
                             - poly[(i + 1) % len(poly)][0]*poly[i][1]
                             for i in range(len(poly))))


def check_edge(mesh, V):
    """A circle across the mesh boundary: what is inside is mapped."""
    label = f'{mesh}.circleEdgeExact'
    alpha, U, log = read_run(mesh, 'circleEdgeExact')
    N, R, (xc, yc) = 6*32, 0.01, (0.03571, 0.02134)
    poly = [(xc + R*math.cos(2*math.pi*j/N), yc + R*math.sin(2*math.pi*j/N))
            for j in range(N)]
    depth = 1e-3
    ref = clipped_polygon_area(poly, (0, 0), (0.04, 0.04))*depth
    mapped = math.fsum(a*v for a, v in zip(alpha, V))
    c.true(label + '.insideVolume', abs(mapped - ref) <= 1e-10*ref,
           f'fsum(alpha V) {mapped:.12g} vs the polygon clipped to the mesh '
           f'{ref:.12g}: rel err {abs(mapped - ref)/ref:.3g} (tol 1e-10; '
           f'{1 - ref/logged(log, "solid"):.3g} of the solid outside)')


def l1(alpha, ref, V, Vs):
    return math.fsum(abs(a - b)*v for a, b, v in zip(alpha, ref, V))/Vs


for mesh, dim, axisAligned in (('uniform2D', 2, True), ('graded2D', 2, True),
                               ('skewed2D', 2, False), ('uniform3D', 3, True),
                               ('graded3D', 3, True)):
    d = os.path.join(run, mesh)
    V = read_internal_field(os.path.join(d, '0', 'V'))
    cpts = cell_points(d)
    if dim == 2:
        runs = [('circleExact', 'circle'), ('discExact', 'disc')]
        if axisAligned:
            runs.append(('boxExact', 'box'))
    else:
        runs = [('sphereExact', 'sphere'), ('boxExact', 'box')]
    ref = {}
    for name, body in runs:
        ref[body] = check_exact(mesh, name, body, V, cpts, dim, axisAligned)

    if os.path.isdir(os.path.join(d, 'fields', 'circleEdgeExact')):
        check_edge(mesh, V)

    body = 'circle' if dim == 2 else 'sphere'
    if os.path.isdir(os.path.join(d, 'fields', body + 'Octree')):
        alpha, U, log = read_run(mesh, body + 'Octree')
        dev = max(abs(a - b) for a, b in zip(alpha, ref[body]))
        c.true(f'{mesh}.{body}Octree', dev <= 1e-13,
               f'octree search vs walk: max |alpha difference| = {dev:.3g} (tol 1e-13)')

    Vs = logged(os.path.join(d, f'log.{body}Exact'), 'solid')
    L = {}
    for sub in ('25', '05'):
        name = f'{body}Sampling{sub}'
        if not os.path.isdir(os.path.join(d, 'fields', name)):
            continue
        alpha, U, log = read_run(mesh, name)
        L[sub] = l1(alpha, ref[body], V, Vs)
        dmax = max(abs(a - b) for a, b in zip(alpha, ref[body]))
        bound = 0.05*int(sub)/100
        c.true(f'{mesh}.{name}Agreement', L[sub] <= bound,
               f'sampling (subSize 0.{sub}) vs exactOverlap: L1 = '
               f'sum|alpha_s - alpha_e| V/V_solid = {L[sub]:.3g} '
               f'(bound subSize/20 = {bound:g}); max |alpha_s - alpha_e| = {dmax:.3g}')
    if '25' in L and '05' in L:
        c.true(f'{mesh}.{body}SamplingConvergence', L['05'] < L['25'],
               f'L1 falls with subSize: {L["25"]:.3g} (0.25) -> {L["05"]:.3g} (0.05),'
               f' ratio {L["25"]/L["05"]:.3g}')

# Timing: exactOverlap (walk, octree) vs sampling on the same body
print('Timing (not asserted; cpu times have 0.01 s resolution):')
for mesh, body in (('timing2D', 'circle'), ('uniform3D', 'sphere'),
                   ('graded3D', 'sphere')):
    d = os.path.join(run, mesh)
    logW = os.path.join(d, f'log.{body}Exact')
    logO = os.path.join(d, f'log.{body}Octree')
    logS = os.path.join(d, f'log.{body}Sampling25')
    if not all(os.path.isfile(f) for f in (logW, logO, logS)):
        continue
    nE = logged(logW, 'elements')
    tW = logged(logW, 'wall')
    tO = logged(logO, 'wall')
    tree = logged(logO, 'octree')
    tS = logged(logS, 'mappedIn')
    tSnet = max(tS - tree, 1e-9)
    print(f'  {mesh} {body}: {nE:.0f} elements; exactOverlap walk {tW:.3g} s '
          f'({nE/tW:.3g} elements/s), octree {tO:.3g} s ({nE/tO:.3g} elements/s); '
          f'sampling subSize 0.25 {tS:.3g} s incl. octree build {tree:.2g} s '
          f'({nE/tSnet:.3g} elements/s without it); '
          f'walk vs sampling {tSnet/tW:.3g}x faster; one-off: cell planes '
          f'{logged(logW, "planes"):.2g} s')
    # the timing run must still be exact
    if mesh == 'timing2D':
        alpha, U, log = read_run(mesh, 'circleExact')
        V = read_internal_field(os.path.join(d, '0', 'V'))
        Vs = logged(logW, 'solid')
        err = (math.fsum(a*v for a, v in zip(alpha, V)) - Vs)/Vs
        c.true(f'{mesh}.circleExact.conservation', abs(err) <= 1e-10,
               f'|fsum(alpha V) - V_solid|/V_solid = {abs(err):.3g} (tol 1e-10)')

c.exit()
