"""Meshes in the format fdemSolidFoam reads (see
tutorials/fdemSolidFoam/brazilianDiscGBM/makeGrains.py): gmsh 2.2 ASCII,
one cell physical group per grain (grain1 ... grainN), facet groups on
the exposed faces (the domain's named groups, and "pores" on the pore
walls), plus a grainMaterials file for constant/fdemProperties.

Two routes:
- mesh_voronoi: the domain, less the round pores, is meshed by gmsh at a
  uniform size h, and each element takes the grain of the seed nearest its
  centroid (as makeGrains.py does). Why not the exact Voronoi geometry
  (OpenCASCADE fragment of the cells with the domain): Voronoi diagrams have
  very short edges (2 um in a disc of 1 mm grains), the elements there set
  the explicit solver's stable step (1.8e-12 s instead of ~1e-9 s: 280,000
  sub-steps per 0.5 us). Grain boundaries are then element edges/faces
  within one element of the exact bisectors (checked by the tests).
- mesh_labels: a labelled image (0 = pore, k > 0 = grain k) on a regular
  pixel/voxel grid; the domain is meshed uniformly and each element takes
  the label under its centroid (as makeGrains.py does with its seeds), so
  grain boundaries are element edges/faces within one element of the
  image's.
Both drop pieces that hang on the rest by a vertex or not at all (in FDEM
only a shared edge/face carries a joint): they would be loose bodies.
"""
import math

import gmsh
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from .errors import InputError


class Mesh:
    """Nodes X (n x 3), cells T (m x dim+1), grain id per cell (1..N),
    exposed facets F with their group names. Built from all the elements of
    the domain's mesh with grain 0 for the void ones."""

    def __init__(self, X, T, grain, domain, h):
        self.domain, self.h = domain, h
        self.dim = T.shape[1] - 1
        self.dropped_loose = 0
        grain, self.bridged = self._bridge(T, np.asarray(grain).copy())
        solid = grain > 0
        X, T, grain = self._keep_connected(X, T[solid], grain[solid])
        used = np.unique(grain)
        self.original_id = used                 # input id of each final grain (index k-1)
        renumber = np.zeros(used.max() + 1, int)
        renumber[used] = np.arange(1, len(used) + 1)
        self.grain = renumber[grain]
        nodes = np.unique(T)
        index = np.full(len(X), -1)
        index[nodes] = np.arange(len(nodes))
        self.X, self.T = X[nodes], index[T]
        facets, count = self._facets(self.T)
        self.F = facets[count == 1]
        self.F_group = domain.classify(self.X[self.F], h) if len(self.F) else np.array([])

    @staticmethod
    def _local_facets(dim):
        return [(0, 1), (1, 2), (2, 0)] if dim == 2 else [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]

    def _facets(self, T):
        loc = self._local_facets(self.dim)
        all_f = np.sort(np.concatenate([T[:, list(f)] for f in loc]), axis=1)
        uniq, inv, count = np.unique(all_f, axis=0, return_inverse=True, return_counts=True)
        return uniq, count

    def _facet_pairs(self, T):
        """Element pairs sharing a facet."""
        loc = self._local_facets(self.dim)
        all_f = np.sort(np.concatenate([T[:, list(f)] for f in loc]), axis=1)
        owner = np.tile(np.arange(len(T)), len(loc))
        _, inv = np.unique(all_f, axis=0, return_inverse=True)
        order = np.argsort(inv, kind='stable')
        inv_s, own_s = inv[order], owner[order]
        pair = np.where(inv_s[1:] == inv_s[:-1])[0]
        return own_s[pair], own_s[pair + 1]

    def _bridge(self, T, grain, passes=6):
        """Where a piece of solid hangs on the rest by a vertex only (a
        narrow grain contact at the element size), fill the void elements
        that touch it by a facet and another piece by a vertex, with its
        grain: the contact then carries a joint instead of the piece being
        dropped."""
        a, b = self._facet_pairs(T)
        a, b = np.r_[a, b], np.r_[b, a]
        m, n_nodes = len(T), int(T.max()) + 1
        filled = 0
        for _ in range(passes):
            solid = grain > 0
            sa, sb = a[solid[a] & solid[b]], b[solid[a] & solid[b]]
            g = coo_matrix((np.ones(len(sa)), (sa, sb)), shape=(m, m))
            _, comp = connected_components(g, directed=False)
            comp = np.where(solid, comp, -1)
            ids, counts = np.unique(comp[solid], return_counts=True)
            if len(ids) <= 1:
                break
            big = ids[counts.argmax()]
            loose = np.zeros(comp.max() + 2, bool)
            loose[ids[ids != big]] = True
            # components touching each node, then each void element
            cs = np.flatnonzero(solid)
            rows = T[cs].ravel()
            cols = np.repeat(comp[cs], T.shape[1])
            node_comp = coo_matrix((np.ones(len(rows)), (rows, cols)),
                                   shape=(n_nodes, comp.max() + 1)).tocsr()
            node_comp.data[:] = 1
            void = np.flatnonzero(~solid)
            inc = coo_matrix((np.ones(void.size*T.shape[1]), (np.repeat(np.arange(void.size), T.shape[1]),
                                                               T[void].ravel())), shape=(void.size, n_nodes)).tocsr()
            touching = np.asarray(((inc @ node_comp) > 0).sum(axis=1)).ravel()
            # a facet neighbour in a loose piece
            sel = (~solid[a]) & solid[b] & loose[comp[b]]
            cand = {}
            for e, nb in zip(a[sel], b[sel]):
                cand.setdefault(e, nb)
            pos = {e: i for i, e in enumerate(void)}
            fill = [(e, nb) for e, nb in cand.items() if touching[pos[e]] >= 2]
            if not fill:
                break
            for e, nb in fill:
                grain[e] = grain[nb]
            filled += len(fill)
        return grain, filled

    def _keep_connected(self, X, T, grain):
        """Keep the largest body connected through shared facets."""
        m = len(T)
        loc = self._local_facets(self.dim)
        all_f = np.sort(np.concatenate([T[:, list(f)] for f in loc]), axis=1)
        owner = np.tile(np.arange(m), len(loc))
        _, inv = np.unique(all_f, axis=0, return_inverse=True)
        order = np.argsort(inv, kind='stable')
        inv_s, own_s = inv[order], owner[order]
        pair = np.where(inv_s[1:] == inv_s[:-1])[0]
        a, b = own_s[pair], own_s[pair + 1]
        g = coo_matrix((np.ones(len(a)), (a, b)), shape=(m, m))
        ncomp, comp = connected_components(g, directed=False)
        if ncomp > 1:
            big = np.bincount(comp).argmax()
            keep = comp == big
            self.dropped_loose = int((~keep).sum())
            T, grain = T[keep], grain[keep]
        return X, T, grain

    # -- measures --------------------------------------------------------
    def element_measures(self):
        P = self.X[self.T]
        if self.dim == 2:
            d1, d2 = P[:, 1, :2] - P[:, 0, :2], P[:, 2, :2] - P[:, 0, :2]
            return 0.5*np.abs(d1[:, 0]*d2[:, 1] - d1[:, 1]*d2[:, 0])
        d = P[:, 1:] - P[:, :1]
        return np.abs(np.einsum('ij,ij->i', d[:, 0], np.cross(d[:, 1], d[:, 2])))/6

    def n_grains(self):
        return int(self.grain.max())

    def porosity(self):
        return 1 - self.element_measures().sum()/self.domain.measure()

    def grain_sizes(self):
        from .voronoi import equivalent_diameter
        v = np.bincount(self.grain, weights=self.element_measures())[1:]
        return equivalent_diameter(v, self.dim)

    def summary(self):
        groups = {g: int((self.F_group == g).sum()) for g in np.unique(self.F_group)}
        d = self.grain_sizes()
        return (f'{len(self.T)} {"triangles" if self.dim == 2 else "tetrahedra"}, '
                f'{len(self.X)} nodes, {self.n_grains()} grains (mean size {d.mean():.4g} m), '
                f'porosity {self.porosity():.4f}, facets {groups}, '
                f'void elements filled to bridge vertex contacts {self.bridged}, '
                f'loose elements dropped {self.dropped_loose}')

    # -- output ----------------------------------------------------------
    def write(self, msh_path, materials_path=None, material='quartz', origin=None):
        """gmsh 2.2 file (and the grains' materials); origin: a shift of the
        nodes, the domain's origin placed there in the scene."""
        names = [g for g in list(self.domain.groups) + ['pores']]
        ftag = {g: i + 1 for i, g in enumerate(names)}
        fdim, cdim = self.dim - 1, self.dim
        ftype, ctype = (1, 2) if self.dim == 2 else (2, 4)
        nG = self.n_grains()
        with open(msh_path, 'w') as f:
            f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n')
            f.write(f'$PhysicalNames\n{len(names) + nG}\n')
            for g in names:
                f.write(f'{fdim} {ftag[g]} "{g}"\n')
            for i in range(1, nG + 1):
                f.write(f'{cdim} {i} "grain{i}"\n')
            f.write('$EndPhysicalNames\n')
            f.write(f'$Nodes\n{len(self.X)}\n')
            X = np.zeros((len(self.X), 3))
            X[:, :self.dim] = self.X[:, :self.dim]
            if origin is not None:
                X[:, :len(origin)] += np.asarray(origin, float)
            f.write(''.join(f'{i + 1} {x:.17g} {y:.17g} {zz:.17g}\n'
                            for i, (x, y, zz) in enumerate(X)))
            f.write('$EndNodes\n')
            f.write(f'$Elements\n{len(self.F) + len(self.T)}\n')
            lines, e = [], 0
            for fac, g in zip(self.F, self.F_group):
                e += 1
                t = ftag[g]
                lines.append(f'{e} {ftype} 2 {t} {t} ' + ' '.join(str(v + 1) for v in fac))
            for cell, g in zip(self.T, self.grain):
                e += 1
                lines.append(f'{e} {ctype} 2 {g} {g} ' + ' '.join(str(v + 1) for v in cell))
            f.write('\n'.join(lines) + '\n$EndElements\n')
        if materials_path:
            with open(materials_path, 'w') as f:
                f.write(f'// Written by fdemMicro: one material per grain, all {material}\n')
                for i in range(1, nG + 1):
                    f.write(f'grain{i} {{ ${material}; }}\n')


def _gmsh_start(name):
    gmsh.initialize()
    gmsh.option.setNumber('General.Terminal', 0)
    gmsh.model.add(name)


def _set_size(h, dim):
    gmsh.option.setNumber('Mesh.MeshSizeMax', h)
    gmsh.option.setNumber('Mesh.MeshSizeMin', 0.0)
    gmsh.option.setNumber('Mesh.MeshSizeFromPoints', 0)
    gmsh.option.setNumber('Mesh.MeshSizeExtendFromBoundary', 0)
    gmsh.option.setNumber('Mesh.MeshSizeFromCurvature', 12 if dim == 2 else 0)
    gmsh.option.setNumber('Mesh.Algorithm', 6)
    gmsh.option.setNumber('Mesh.Algorithm3D', 1)


def _collect(entities, dim):
    """Nodes and linear cells of the given entities: X, T, entity of each cell."""
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    index = np.zeros(int(tags.max()) + 1, int)
    index[tags.astype(int)] = np.arange(len(tags))
    X = xyz.reshape(-1, 3)
    T, owner = [], []
    etype = 2 if dim == 2 else 4
    for k, (d, tag) in enumerate(entities):
        types, _, nodes = gmsh.model.mesh.getElements(d, tag)
        for t, n in zip(types, nodes):
            if t == etype:
                c = index[n.astype(int)].reshape(-1, dim + 1)
                T.append(c)
                owner.append(np.full(len(c), k))
    return X, np.concatenate(T), np.concatenate(owner)


def mesh_voronoi(domain, seeds, void, h, pore_centres=(), pore_radius=0.0):
    """Mesh of the Voronoi grains of seeds within the domain: round pores
    (balls of pore_radius at pore_centres, inside the domain) are cut out
    of the geometry, so their walls are smooth; each element takes the
    grain of the seed nearest its centroid; elements of void grains
    (void[i] True) are dropped. Grain id k = seed k-1 before renumbering;
    Mesh.seed_of_grain maps the final ids back to the seeds."""
    from scipy.spatial import cKDTree
    dim = domain.dim
    _gmsh_start('voronoi')
    occ = gmsh.model.occ
    dom = domain.occ(occ)
    balls = [(2, occ.addDisk(c[0], c[1], 0, pore_radius, pore_radius)) if dim == 2
             else (3, occ.addSphere(c[0], c[1], c[2], pore_radius)) for c in pore_centres]
    body = occ.cut([dom], balls)[0] if balls else [dom]
    occ.synchronize()
    _set_size(h, dim)
    gmsh.model.mesh.generate(dim)
    X, T, _ = _collect(body, dim)
    gmsh.finalize()
    nearest = cKDTree(seeds).query(X[T].mean(axis=1)[:, :dim])[1]
    grain = np.where(np.asarray(void, bool)[nearest], 0, nearest + 1)
    mesh = Mesh(X, T, grain, domain, h)
    return mesh


def mesh_labels(labels, pixel_size, domain, h):
    """Mesh of a labelled image (0 = pore): the domain (a Rectangle or Box
    covering the image, origin at the image's corner) meshed uniformly at
    h, each element given the label at its centroid."""
    dim = labels.ndim
    _gmsh_start('labels')
    occ = gmsh.model.occ
    dom = domain.occ(occ)
    occ.synchronize()
    _set_size(h, dim)
    gmsh.model.mesh.generate(dim)
    X, T, _ = _collect([dom], dim)
    gmsh.finalize()
    centre = X[T].mean(axis=1)[:, :dim]
    # image index order: (row = y, col = x) in 2D, (z, y, x) in 3D
    idx = np.floor(centre[:, ::-1]/pixel_size).astype(int)
    idx = np.clip(idx, 0, np.array(labels.shape) - 1)
    lab = labels[tuple(idx.T)]
    if not (lab > 0).any():
        raise InputError('image', 'all pore', 'an image with some solid')
    return Mesh(X, T, lab, domain, h)


def element_budget_size(domain_measure, n_elements, dim):
    """Element size h that gives about n_elements on a measure (gmsh's
    Delaunay at size h: ~0.5 h^2 per triangle, ~0.12 h^3 per tetrahedron)."""
    per = 0.5 if dim == 2 else 0.12
    return (domain_measure/(per*n_elements))**(1.0/dim)
