"""Synthetic grey images with known truth (no CT of the sandstone is
available): grains of known sizes, pores of known fraction, noise.

Grains: Voronoi cells of Lloyd-relaxed seeds (equant, mean size set by the
seed density), each trimmed to the ball of radius rho * (its cell's
equivalent radius) about its seed; rho is bisected until the pore fraction
(what is left: the spaces at the grain junctions, as in a sandstone) hits
the target. Grey: every grain its own level in [0.6, 0.8], the pores 0.15,
grain contacts a little darker (0.45, one pixel wide), a Gaussian blur of
0.7 px (the scanner's point spread) and Gaussian noise.

Truth: the label image (0 = pore, k = grain k), its porosity, the grain
count and the equivalent diameters.
"""
import math

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from .errors import InputError, check_porosity, check_positive
from .voronoi import equivalent_diameter


def generate(shape, grain_size_px, porosity, rng, noise=0.05, lloyd=8):
    shape = tuple(int(n) for n in shape)
    if len(shape) not in (2, 3):
        raise InputError('--shape', shape, 'two or three pixel counts (2D image or 3D stack)')
    check_porosity('--porosity', porosity)
    check_positive('--grain-size', grain_size_px)
    dim = len(shape)
    grid = np.stack([g.ravel() for g in np.meshgrid(*[np.arange(n) + 0.5 for n in shape],
                                                    indexing='ij')], axis=1)
    cell = math.pi/4*grain_size_px**2 if dim == 2 else math.pi/6*grain_size_px**3
    n = max(2, int(round(grid.shape[0]*(1 - porosity)/cell)))
    seeds = grid[rng.choice(len(grid), n, replace=False)]
    for _ in range(lloyd + 1):
        dist, owner = cKDTree(seeds).query(grid)
        cnt = np.bincount(owner, minlength=n)
        for k in range(dim):
            seeds[cnt > 0, k] = np.bincount(owner, weights=grid[:, k], minlength=n)[cnt > 0]/cnt[cnt > 0]
    dist, owner = cKDTree(seeds).query(grid)
    cnt = np.bincount(owner, minlength=n)
    radius = equivalent_diameter(cnt, dim)/2            # per cell [px]
    rel = dist/radius[owner]                            # 1 at the equivalent ball
    lo, hi = 0.5, 3.0
    for _ in range(50):                                 # bisect rho on the pore fraction
        rho = 0.5*(lo + hi)
        if (rel > rho).mean() > porosity:
            lo = rho
        else:
            hi = rho
    solid = rel <= rho
    labels = np.where(solid, owner + 1, 0).reshape(shape)
    # renumber the grains that exist 1..N
    used = np.unique(labels[labels > 0])
    lut = np.zeros(n + 1, int)
    lut[used] = np.arange(1, len(used) + 1)
    labels = lut[labels]
    level = np.r_[0.15, rng.uniform(0.6, 0.8, len(used))]
    grey = level[labels]
    contact = (labels > 0) & (ndimage.grey_dilation(labels, size=3) != labels) & \
        (ndimage.grey_erosion(np.where(labels > 0, labels, n + 10), size=3) != labels)
    grey[contact] = np.minimum(grey[contact], 0.45)
    grey = ndimage.gaussian_filter(grey, 0.7) + noise*rng.standard_normal(shape)
    return dict(grey=grey.astype(np.float32), labels=labels, truth=truth(labels))


def truth(labels):
    dim = labels.ndim
    sizes = np.bincount(labels.ravel())[1:]
    sizes = sizes[sizes > 0]
    d = equivalent_diameter(sizes, dim)
    return dict(porosity=float((labels == 0).mean()), grains=int(len(sizes)),
                mean_size_px=float(d.mean()), sizes_px=d)
