"""Grain-based Brazilian disc mesh: a gmsh disc (triangles), cut into
Voronoi grains by assigning each triangle to the nearest of N random seeds
(Lloyd-relaxed, so that the grains are equant), written as gmsh 2.2 ASCII
with one cell physical group per grain (grain1 ... grainN) and the facet
groups top, bottom (loading arcs) and free; plus constant/grainMaterials,
one materials entry per grain ({ $quartz; }, the properties set in
constant/fdemProperties).

Usage: python3 makeGrains.py [h [grainSize [seed [alpha]]]]   (metres;
defaults 2e-4, 1e-3, 1; alpha: half-angle of the loading arcs [deg],
default 10). Grain boundaries follow element edges, so every joint is
either inside a grain (intraGrain) or between two (interGrain).
"""
import math
import sys

import gmsh
import numpy as np

h = float(sys.argv[1]) if len(sys.argv) > 1 else 2e-4
dg = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-3
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
alpha = (float(sys.argv[4]) if len(sys.argv) > 4 else 10)*math.pi/180
R = 5e-3

gmsh.initialize()
gmsh.option.setNumber('General.Terminal', 0)
gmsh.model.add('disc')
geo = gmsh.model.geo
c = geo.addPoint(0, 0, 0, h)
p = [geo.addPoint(R*math.sin(a), R*math.cos(a), 0, h)
     for a in (alpha, -alpha, math.pi + alpha, math.pi - alpha)]
# top arc p0-p1 (through +y), left free p1-p2, bottom p2-p3, right free p3-p0
top = geo.addCircleArc(p[1], c, p[0])
free1 = geo.addCircleArc(p[0], c, p[3])
bottom = geo.addCircleArc(p[3], c, p[2])
free2 = geo.addCircleArc(p[2], c, p[1])
loop = geo.addCurveLoop([top, free1, bottom, free2])
surf = geo.addPlaneSurface([loop])
geo.synchronize()
gmsh.option.setNumber('Mesh.Algorithm', 6)
gmsh.model.mesh.generate(2)

tags, xyz, _ = gmsh.model.mesh.getNodes()
X = xyz.reshape(-1, 3)
index = {int(t): i for i, t in enumerate(tags)}
_, _, tri = gmsh.model.mesh.getElements(2, surf)
T = np.array([index[int(n)] for n in tri[0]]).reshape(-1, 3)
lines = {}
for name, cv in (('top', top), ('bottom', bottom), ('free', free1), ('free ', free2)):
    _, _, ln = gmsh.model.mesh.getElements(1, cv)
    lines.setdefault(name.strip(), []).extend(
        np.array([index[int(n)] for n in ln[0]]).reshape(-1, 2).tolist())
gmsh.finalize()

# Seeds: N ~ disc area / grain area, uniform in the disc, Lloyd-relaxed on
# the element centroids
rng = np.random.default_rng(seed)
cent = X[T].mean(axis=1)[:, :2]
N = max(2, int(round(math.pi*R*R/(dg*dg))))
r = R*np.sqrt(rng.random(N))
t = 2*math.pi*rng.random(N)
S = np.c_[r*np.cos(t), r*np.sin(t)]
for it in range(20):
    d2 = ((cent[:, None, :] - S[None, :, :])**2).sum(axis=2)
    g = d2.argmin(axis=1)
    for k in range(N):
        if (g == k).any():
            S[k] = cent[g == k].mean(axis=0)
d2 = ((cent[:, None, :] - S[None, :, :])**2).sum(axis=2)
g = d2.argmin(axis=1)
used = sorted(set(g.tolist()))
grainId = {k: i + 1 for i, k in enumerate(used)}
nG = len(used)

with open('constant/disc.msh', 'w') as f:
    f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n')
    f.write(f'$PhysicalNames\n{3 + nG}\n')
    f.write('1 1 "top"\n1 2 "bottom"\n1 3 "free"\n')
    for i in range(1, nG + 1):
        f.write(f'2 {100 + i} "grain{i}"\n')
    f.write('$EndPhysicalNames\n')
    f.write(f'$Nodes\n{len(X)}\n')
    for i, x in enumerate(X):
        f.write(f'{i + 1} {x[0]:.17g} {x[1]:.17g} 0\n')
    f.write('$EndNodes\n')
    nL = sum(len(v) for v in lines.values())
    f.write(f'$Elements\n{nL + len(T)}\n')
    e = 0
    for name, tag in (('top', 1), ('bottom', 2), ('free', 3)):
        for a, b in lines[name]:
            e += 1
            f.write(f'{e} 1 2 {tag} {tag} {a + 1} {b + 1}\n')
    for k, (a, b, cc) in enumerate(T):
        e += 1
        gt = 100 + grainId[g[k]]
        f.write(f'{e} 2 2 {gt} {gt} {a + 1} {b + 1} {cc + 1}\n')
    f.write('$EndElements\n')

with open('constant/grainMaterials', 'w') as f:
    f.write('// Written by makeGrains.py: one material per grain, all quartz\n')
    for i in range(1, nG + 1):
        f.write(f'grain{i} {{ $quartz; }}\n')

# Inter-grain edges (for the README's fraction)
edges = {}
for k, tr in enumerate(T):
    for a, b in ((tr[0], tr[1]), (tr[1], tr[2]), (tr[2], tr[0])):
        edges.setdefault((min(a, b), max(a, b)), []).append(g[k])
inner = [v for v in edges.values() if len(v) == 2]
inter = sum(1 for v in inner if v[0] != v[1])
print(f'grains {nG} (size {dg*1e3:g} mm), elements {len(T)}, h {h*1e3:g} mm, '
      f'inner edges {len(inner)}, inter-grain {inter} ({100*inter/len(inner):.1f} %)')
