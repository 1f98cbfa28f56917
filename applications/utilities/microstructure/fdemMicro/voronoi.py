"""Voronoi grains: seeds whose cells have a given mean size and spread, and
the cells as convex polygons / polyhedra (scipy) for the conformal mesh.

Grain size = equivalent diameter: sqrt(4 A/pi) in 2D, (6 V/pi)^(1/3) in
3D. Spread = coefficient of variation of that diameter. Poisson seeds give
the widest spread (~0.26 in 2D, ~0.17 in 3D, cells cut by the domain
boundary included); Lloyd's iterations (each seed to its cell's centroid)
narrow it, and we stop at the first iteration whose spread is at or below
the one asked for. The cells themselves are never built as geometry: the
mesh takes them element by element (meshing.mesh_voronoi).
"""
import math

import numpy as np
from scipy.spatial import Voronoi, cKDTree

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


def junctions(seeds, domain):
    """Voronoi vertices (grain junctions) inside the domain."""
    vor = Voronoi(seeds)
    v = vor.vertices
    return v[domain.contains(v)]
