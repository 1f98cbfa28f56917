"""Voronoi grains: seeds whose cells have a given mean size and spread, and
the cells as convex polygons / polyhedra (scipy) for the conformal mesh.

Grain size = equivalent diameter: sqrt(4 A/pi) in 2D, (6 V/pi)^(1/3) in
3D. Spread = coefficient of variation of that diameter. Poisson seeds give
the widest spread (~0.26 in 2D, ~0.17 in 3D, cells cut by the domain
boundary included); Lloyd's iterations (each seed to its cell's centroid)
narrow it, and we stop at the first iteration whose spread is at or below
the one asked for.
"""
import math

import numpy as np
from scipy.spatial import ConvexHull, HalfspaceIntersection, Voronoi, cKDTree

from .errors import InputError, check_positive


def equivalent_diameter(measure, dim):
    measure = np.asarray(measure, float)
    return np.sqrt(4*measure/math.pi) if dim == 2 else np.cbrt(6*measure/math.pi)


def cell_measures(seeds, points, weight):
    """Area/volume of each seed's cell within the domain, by a point grid."""
    owner = cKDTree(seeds).query(points)[1]
    return np.bincount(owner, minlength=len(seeds))*weight, owner


def make_seeds(domain, mean_size, spread, rng, max_lloyd=40, points_per_cell=300):
    """Seeds in the domain; returns (seeds, measured mean size, spread, Lloyd
    iterations). The count is corrected until the mean size is within 1 %."""
    check_positive('--grain-size', mean_size)
    if not 0 <= spread < 1:
        raise InputError('--spread', spread, 'a coefficient of variation in [0, 1)')
    dim = domain.dim
    v_mean = math.pi*mean_size**2/4 if dim == 2 else math.pi*mean_size**3/6
    n = max(2, int(round(domain.measure()/v_mean)))
    for attempt in range(6):
        points, weight = domain.grid_points(max(20000, points_per_cell*n))
        seeds = points[rng.choice(len(points), n, replace=False)]
        for it in range(max_lloyd + 1):
            vol, owner = cell_measures(seeds, points, weight)
            d = equivalent_diameter(vol[vol > 0], dim)
            cv = d.std()/d.mean()
            if cv <= spread or it == max_lloyd:
                break
            for k in range(dim):
                sums = np.bincount(owner, weights=points[:, k], minlength=n)
                cnt = np.bincount(owner, minlength=n)
                seeds[cnt > 0, k] = sums[cnt > 0]/cnt[cnt > 0]
        seeds = seeds[vol > 0]
        mean = d.mean()
        if abs(mean/mean_size - 1) < 0.01:
            break
        n = max(2, int(round(len(seeds)*(mean/mean_size)**dim)))
    return seeds, mean, cv, it


def cells(seeds, lo, hi):
    """Convex cell of each seed clipped to the box [lo, hi]: a list of
    vertex arrays (2D: counter-clockwise polygon; 3D: list of planar faces,
    each an ordered vertex array)."""
    dim = seeds.shape[1]
    span = hi - lo
    # Mirror-free: the box planes bound every cell, the bisectors with the
    # Voronoi neighbours cut it
    vor = Voronoi(seeds) if len(seeds) > dim + 1 else None
    neighbours = [[] for _ in seeds]
    if vor is not None:
        for a, b in vor.ridge_points:
            neighbours[a].append(b)
            neighbours[b].append(a)
    else:
        neighbours = [[j for j in range(len(seeds)) if j != i] for i in range(len(seeds))]
    out = []
    eye = np.eye(dim)
    for i, s in enumerate(seeds):
        hs = []
        for j in neighbours[i]:
            nrm = seeds[j] - s
            mid = 0.5*(seeds[j] + s)
            hs.append(np.r_[nrm, -nrm @ mid])            # nrm.x - nrm.mid <= 0
        for k in range(dim):
            hs.append(np.r_[-eye[k], lo[k] - 0.0])       # -x_k + lo_k <= 0
            hs.append(np.r_[eye[k], -hi[k]])             # x_k - hi_k <= 0
        hs = np.array(hs)
        # an interior point: the seed nudged into the box
        inner = np.clip(s, lo + 1e-9*span, hi - 1e-9*span)
        verts = HalfspaceIntersection(hs, inner).intersections
        # several planes through one vertex give it several times
        key = np.round((verts - lo)/span*1e9).astype(np.int64)
        verts = verts[np.unique(key, axis=0, return_index=True)[1]]
        hull = ConvexHull(verts)
        verts = verts[hull.vertices] if dim == 2 else verts
        if dim == 2:
            out.append(verts)                            # hull.vertices: ccw in 2D
        else:
            out.append(_faces(verts, hull))
    return out


def _faces(verts, hull):
    """Planar faces of a convex hull (coplanar triangles merged), each an
    ordered vertex loop."""
    faces, used = [], np.zeros(len(hull.simplices), bool)
    scale = np.ptp(verts, axis=0).max()
    for f in range(len(hull.simplices)):
        if used[f]:
            continue
        eq = hull.equations[f]
        same = np.where((np.abs(hull.equations[:, :3] @ eq[:3] - 1) < 1e-9)
                        & (np.abs(hull.equations[:, 3] - eq[3]) < 1e-9*scale))[0]
        used[same] = True
        idx = np.unique(hull.simplices[same])
        p = verts[idx]
        c = p.mean(axis=0)
        u = p[0] - c
        u /= np.linalg.norm(u)
        w = np.cross(eq[:3], u)
        ang = np.arctan2((p - c) @ w, (p - c) @ u)
        faces.append(p[np.argsort(ang)])
    return faces


def junctions(seeds, domain):
    """Voronoi vertices (grain junctions) inside the domain."""
    vor = Voronoi(seeds)
    v = vor.vertices
    return v[domain.contains(v)]
