"""Pores at a target porosity, two kinds:
- "grains": whole Voronoi grains are void (random grains, added while the
  void measure stays within half a mean grain of the target, then the one
  that brings it closest);
- "junctions": round pores (discs / spheres) of a given diameter centred on
  grain junctions (Voronoi vertices), not overlapping each other nor the
  domain's surface, their count set by the porosity and their diameter
  adjusted to hit it exactly.
"""
import math

import numpy as np
from scipy.spatial import cKDTree

from .errors import InputError, check_porosity
from .voronoi import cell_measures, junctions


def void_grains(domain, seeds, porosity, rng):
    check_porosity('--porosity', porosity)
    points, weight = domain.grid_points(max(50000, 300*len(seeds)))
    vol, _ = cell_measures(seeds, points, weight)
    target = porosity*domain.measure()
    void = np.zeros(len(seeds), bool)
    total = 0.0
    for i in rng.permutation(len(seeds)):
        if abs(total + vol[i] - target) < abs(total - target):
            void[i] = True
            total += vol[i]
    return void, total/domain.measure()


def junction_pores(domain, seeds, porosity, pore_size, rng):
    """Centres and radius of the round pores."""
    check_porosity('--porosity', porosity)
    if porosity == 0:
        return np.zeros((0, domain.dim)), 0.0
    if not pore_size > 0:
        raise InputError('--pore-size', pore_size, 'a positive pore diameter [m]')
    dim = domain.dim
    r = pore_size/2
    ball = math.pi*r*r if dim == 2 else 4/3*math.pi*r**3
    n = max(1, int(round(porosity*domain.measure()/ball)))
    r = (porosity*domain.measure()/n/(math.pi if dim == 2 else 4/3*math.pi))**(1/dim)
    cand = junctions(seeds, domain)
    # fully inside, so that the void measure is exactly n balls
    inside = cand[domain.contains_ball(cand, 1.02*r)]
    chosen = []
    tree = None
    for i in rng.permutation(len(inside)):
        c = inside[i]
        if chosen and np.min(np.linalg.norm(np.array(chosen) - c, axis=1)) < 2.1*r:
            continue
        chosen.append(c)
        if len(chosen) == n:
            break
    if len(chosen) < n:
        raise InputError('--pore-size', pore_size,
                         f'a pore diameter for which {n} non-overlapping pores fit on the '
                         f'grain junctions (only {len(chosen)} did: give larger pores, '
                         f'smaller grains or a lower porosity)')
    return np.array(chosen), r
