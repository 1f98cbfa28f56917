"""Sample domains: disc and rectangle (2D, plane x-y), cylinder and box
(3D). Each knows its size, which points lie in it, how to build itself in
gmsh's OpenCASCADE kernel, and which named facet group an exposed mesh
facet on its outer surface belongs to (the rest of the exposed facets are
pore walls, group "pores").

Loading axis y in every domain (as tutorials/fdemSolidFoam/brazilianDiscGBM):
- disc (radius R, centre 0): "top", "bottom" arcs of half-angle alpha about
  +y / -y (the jaws), "free" elsewhere;
- rectangle [0, Lx] x [0, Ly]: "bottom", "top", "left", "right";
- cylinder (radius R, axis y from 0 to H, centre of the base at 0):
  "bottom", "top", "side";
- box [0, Lx] x [0, Ly] x [0, Lz]: "bottom", "top", "left", "right",
  "back" (z = 0), "front".
"""
import math

import numpy as np

from .errors import InputError, check_positive


class Domain:
    dim = 2
    groups = ()

    def size(self):
        """Largest extent [m], for tolerances."""
        lo, hi = self.bounds()
        return float(np.max(hi - lo))

    def grid_points(self, n_target):
        """About n_target points of a regular grid inside the domain: the
        quadrature of Lloyd's iterations and of the cell sizes."""
        lo, hi = self.bounds()
        box = float(np.prod(hi - lo))
        spacing = (box/n_target*self.measure()/box)**(1.0/self.dim)
        axes = [np.arange(a + spacing/2, b, spacing) for a, b in zip(lo, hi)]
        pts = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing='ij')], axis=1)
        return pts[self.contains(pts)], spacing**self.dim

    def classify(self, facet_xyz, h):
        """Group name of each exposed facet (facet_xyz: nFacets x nVertices x 3);
        "pores" for those not on the outer surface."""
        tol = 1e-7*self.size()
        on = np.all(self.on_surface(facet_xyz.reshape(-1, 3), tol).reshape(facet_xyz.shape[:2]), axis=1)
        # A chord of a curved surface sags inside by <= h^2/(8R): its
        # centroid must be that near, else the facet crosses a pore
        centre = facet_xyz.mean(axis=1)
        on &= self.on_surface(centre, tol + h*h/self.curvature_radius())
        names = np.full(len(facet_xyz), 'pores', dtype=object)
        names[on] = self.surface_group(centre[on])
        return names

    def curvature_radius(self):
        return 1e30


class Disc(Domain):
    dim = 2
    groups = ('top', 'bottom', 'free')

    def __init__(self, radius, alpha_deg=10.0):
        check_positive('--radius', radius)
        if not 0 < alpha_deg < 90:
            raise InputError('--alpha', alpha_deg, 'a jaw half-angle in (0, 90) degrees')
        self.R, self.alpha = radius, math.radians(alpha_deg)

    def bounds(self):
        return np.array([-self.R, -self.R]), np.array([self.R, self.R])

    def measure(self):
        return math.pi*self.R**2

    def contains(self, p):
        return (p[:, 0]**2 + p[:, 1]**2) < self.R**2

    def curvature_radius(self):
        return self.R

    def contains_ball(self, c, r):
        return np.hypot(c[:, 0], c[:, 1]) + r < self.R

    def on_surface(self, p, tol):
        return np.abs(np.hypot(p[:, 0], p[:, 1]) - self.R) < tol

    def surface_group(self, c):
        # angle from the +y axis
        a = np.arctan2(c[:, 0], c[:, 1])
        out = np.full(len(c), 'free', dtype=object)
        out[np.abs(a) < self.alpha] = 'top'
        out[np.abs(np.abs(a) - math.pi) < self.alpha] = 'bottom'
        return out

    def occ(self, occ):
        """The disc from four arcs, so that mesh nodes sit at the jaw edges."""
        R, al = self.R, self.alpha
        c = occ.addPoint(0, 0, 0)
        p = [occ.addPoint(R*math.sin(a), R*math.cos(a), 0)
             for a in (al, -al, math.pi + al, math.pi - al)]
        arcs = [occ.addCircleArc(p[1], c, p[0]), occ.addCircleArc(p[0], c, p[3]),
                occ.addCircleArc(p[3], c, p[2]), occ.addCircleArc(p[2], c, p[1])]
        s = occ.addPlaneSurface([occ.addCurveLoop(arcs)])
        occ.remove([(0, c)])
        return (2, s)


class Rectangle(Domain):
    dim = 2
    groups = ('bottom', 'top', 'left', 'right')

    def __init__(self, lx, ly):
        check_positive('--lx', lx)
        check_positive('--ly', ly)
        self.L = np.array([lx, ly], float)

    def bounds(self):
        return np.zeros(2), self.L.copy()

    def measure(self):
        return float(np.prod(self.L))

    def contains(self, p):
        return np.all((p[:, :2] > 0) & (p[:, :2] < self.L), axis=1)

    def contains_ball(self, c, r):
        return np.all((c[:, :2] > r) & (c[:, :2] < self.L - r), axis=1)

    def on_surface(self, p, tol):
        d = np.minimum(np.abs(p[:, :2]), np.abs(p[:, :2] - self.L))
        return d.min(axis=1) < tol

    def surface_group(self, c):
        d = np.c_[c[:, 1], self.L[1] - c[:, 1], c[:, 0], self.L[0] - c[:, 0]]
        return np.array(self.groups, dtype=object)[d.argmin(axis=1)]

    def occ(self, occ):
        return (2, occ.addRectangle(0, 0, 0, self.L[0], self.L[1]))


class Box(Domain):
    dim = 3
    groups = ('bottom', 'top', 'left', 'right', 'back', 'front')

    def __init__(self, lx, ly, lz):
        for a, v in (('--lx', lx), ('--ly', ly), ('--lz', lz)):
            check_positive(a, v)
        self.L = np.array([lx, ly, lz], float)

    def bounds(self):
        return np.zeros(3), self.L.copy()

    def measure(self):
        return float(np.prod(self.L))

    def contains(self, p):
        return np.all((p > 0) & (p < self.L), axis=1)

    def contains_ball(self, c, r):
        return np.all((c > r) & (c < self.L - r), axis=1)

    def on_surface(self, p, tol):
        d = np.minimum(np.abs(p), np.abs(p - self.L))
        return d.min(axis=1) < tol

    def surface_group(self, c):
        d = np.c_[c[:, 1], self.L[1] - c[:, 1], c[:, 0], self.L[0] - c[:, 0],
                  c[:, 2], self.L[2] - c[:, 2]]
        return np.array(self.groups, dtype=object)[d.argmin(axis=1)]

    def occ(self, occ):
        return (3, occ.addBox(0, 0, 0, *self.L))


class Cylinder(Domain):
    dim = 3
    groups = ('bottom', 'top', 'side')

    def __init__(self, radius, height):
        check_positive('--radius', radius)
        check_positive('--height', height)
        self.R, self.H = radius, height

    def bounds(self):
        return np.array([-self.R, 0, -self.R]), np.array([self.R, self.H, self.R])

    def measure(self):
        return math.pi*self.R**2*self.H

    def contains(self, p):
        return ((p[:, 0]**2 + p[:, 2]**2) < self.R**2) & (p[:, 1] > 0) & (p[:, 1] < self.H)

    def curvature_radius(self):
        return self.R

    def contains_ball(self, c, r):
        return (np.hypot(c[:, 0], c[:, 2]) + r < self.R) & (c[:, 1] > r) & (c[:, 1] < self.H - r)

    def on_surface(self, p, tol):
        r = np.hypot(p[:, 0], p[:, 2])
        return (np.abs(r - self.R) < tol) | (np.abs(p[:, 1]) < tol) | (np.abs(p[:, 1] - self.H) < tol)

    def surface_group(self, c):
        d = np.c_[np.abs(c[:, 1]), np.abs(self.H - c[:, 1]),
                  np.abs(np.hypot(c[:, 0], c[:, 2]) - self.R)]
        return np.array(self.groups, dtype=object)[d.argmin(axis=1)]

    def occ(self, occ):
        return (3, occ.addCylinder(0, 0, 0, 0, self.H, 0, self.R))


def from_args(kind, radius=None, lx=None, ly=None, lz=None, height=None, alpha=10.0):
    if kind == 'disc':
        return Disc(radius, alpha)
    if kind == 'rectangle':
        return Rectangle(lx, ly)
    if kind == 'box':
        return Box(lx, ly, lz)
    if kind == 'cylinder':
        return Cylinder(radius, height)
    raise InputError('--domain', kind, 'disc, rectangle, cylinder or box')
