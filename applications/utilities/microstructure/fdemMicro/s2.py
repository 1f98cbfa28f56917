"""Two-point correlation S2 and the stochastic reconstruction of the
report's 4.1.1.

S2(r): probability that two points a distance r apart both lie in the pore
phase; S2(0) = porosity phi, S2(inf) -> phi^2. Computed by FFT on the
zero-padded image and divided by the number of pairs at each offset (no
periodicity assumed), then averaged over offsets of equal length (rings /
shells, one pixel wide) up to r_max.

Error of a reconstruction: the RMS over r of S2_rec - S2_target, divided by
the target's variance phi (1 - phi) (so 0.05 means a 5 % misfit of the
correlated part).

Reconstruction: the rectangle / box of the target is cut into Voronoi
cells of a seed diagram (Lloyd-relaxed seeds, cell size given); cells are
pores or grains. Start: random pore cells up to the target porosity. Move:
swap a pore cell with a grain cell of similar size (the porosity stays
put), accepted by the Metropolis rule at temperature T (simulated
annealing, T cooled geometrically), until the error is below the tolerance
or the iterations run out.
"""
import math

import numpy as np
from scipy.spatial import cKDTree


class Correlator:
    """S2 of binary images of one shape, the FFT plan's normalisation and
    ring indices computed once."""

    def __init__(self, shape, r_max):
        self.shape = tuple(shape)
        self.pad = tuple(2*n for n in shape)
        ones = np.zeros(self.pad)
        ones[tuple(slice(0, n) for n in shape)] = 1
        f = np.fft.rfftn(ones)
        self.pairs = np.fft.irfftn(f*np.conj(f), self.pad)
        grids = np.meshgrid(*[np.minimum(np.arange(p), p - np.arange(p)) for p in self.pad],
                            indexing='ij')
        dist = np.sqrt(sum(g.astype(float)**2 for g in grids))
        self.r_max = int(r_max)
        ring = np.rint(dist).astype(int)
        self.mask = (ring <= self.r_max) & (self.pairs > 0.5)
        self.ring = ring[self.mask]
        self.count = np.bincount(self.ring, minlength=self.r_max + 1)
        self.pairs_m = self.pairs[self.mask]

    def __call__(self, image):
        a = np.zeros(self.pad)
        a[tuple(slice(0, n) for n in self.shape)] = image
        f = np.fft.rfftn(a)
        corr = np.fft.irfftn(f*np.conj(f), self.pad)[self.mask]/self.pairs_m
        return np.bincount(self.ring, weights=corr, minlength=self.r_max + 1)/self.count


def s2(image, r_max=None):
    image = np.asarray(image, float)
    if r_max is None:
        r_max = min(image.shape)//4
    return Correlator(image.shape, r_max)(image)


def s2_error(s2_rec, s2_target):
    phi = s2_target[0]
    return float(np.sqrt(np.mean((s2_rec - s2_target)**2))/max(phi*(1 - phi), 1e-12))


def cell_labels(shape, cell_size_px, rng, lloyd=5):
    """Voronoi cells of a seed diagram on the pixel grid: label image
    (0..n-1) and seed coordinates in pixels."""
    dim = len(shape)
    grid = np.stack([g.ravel() for g in np.meshgrid(*[np.arange(n) + 0.5 for n in shape],
                                                    indexing='ij')], axis=1)
    vol = float(np.prod(shape))
    cell = (math.pi/4*cell_size_px**2) if dim == 2 else (math.pi/6*cell_size_px**3)
    n = max(4, int(round(vol/cell)))
    seeds = grid[rng.choice(len(grid), n, replace=False)]
    for _ in range(lloyd):
        owner = cKDTree(seeds).query(grid)[1]
        cnt = np.bincount(owner, minlength=n)
        for k in range(dim):
            seeds[cnt > 0, k] = np.bincount(owner, weights=grid[:, k], minlength=n)[cnt > 0]/cnt[cnt > 0]
    owner = cKDTree(seeds).query(grid)[1]
    return owner.reshape(shape), seeds


def reconstruct(target, cell_size_px, rng, tolerance=0.05, max_iterations=20000,
                r_max=None, t_start=None, cooling=0.999, log=None):
    """Pore/grain assignment of Voronoi cells whose S2 matches the target's
    (target: bool image, True = pore). Returns dict with the image, the cell
    labels, pore flag per cell, S2 curves, error history and iterations."""
    target = np.asarray(target, bool)
    if r_max is None:
        r_max = min(target.shape)//4
    corr = Correlator(target.shape, r_max)
    s2_t = corr(target)
    phi = target.mean()
    labels, seeds = cell_labels(target.shape, cell_size_px, rng)
    n = labels.max() + 1
    size = np.bincount(labels.ravel(), minlength=n)
    pore = np.zeros(n, bool)
    total, goal = 0, phi*labels.size
    for i in rng.permutation(n):
        if abs(total + size[i] - goal) < abs(total - goal):
            pore[i] = True
            total += size[i]
    energy = lambda s: float(np.sum((s - s2_t)**2))
    s_cur = corr(pore[labels])
    e_cur = energy(s_cur)
    scale = (phi*(1 - phi))**2*(r_max + 1)      # energy of a 100 % RMS misfit
    history = [s2_error(s_cur, s2_t)]
    order = np.argsort(size)
    rank = np.empty(n, int)
    rank[order] = np.arange(n)
    T = t_start if t_start is not None else 0.02*e_cur + 1e-12*scale
    it = 0
    while history[-1] > tolerance and it < max_iterations:
        it += 1
        a = rng.choice(np.flatnonzero(pore))
        # a grain cell among the ~10 of the nearest size
        lo, hi = max(0, rank[a] - 10), min(n, rank[a] + 11)
        cand = [c for c in order[lo:hi] if not pore[c]]
        if not cand:
            continue
        b = cand[rng.integers(len(cand))]
        pore[a], pore[b] = False, True
        s_new = corr(pore[labels])
        e_new = energy(s_new)
        if e_new <= e_cur or rng.random() < math.exp(-(e_new - e_cur)/T):
            s_cur, e_cur = s_new, e_new
        else:
            pore[a], pore[b] = True, False
        T *= cooling
        history.append(s2_error(s_cur, s2_t))
        if log and it % 500 == 0:
            log(f'iteration {it}: S2 error {history[-1]:.4f} (tolerance {tolerance})')
    return dict(image=pore[labels], labels=labels, seeds=seeds, pore=pore,
                s2_target=s2_t, s2_reconstructed=s_cur, error=history[-1],
                history=np.array(history), iterations=it, r=np.arange(r_max + 1))
