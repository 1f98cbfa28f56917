"""The elastic Brazilian disc, exactly: Hondros' field for a radial
pressure p on two opposite arcs of half-angle alpha, and the comparison of
an FDEM result with it averaged the way the FDEM averages (over each
element), along the loaded diameter.

Plane problem per unit thickness (t = 1 m in 2D); tension positive. The
disc has radius R, centre (0, 0), the arcs about the y axis. P is the
vertical resultant of each arc's load (the platen reaction):
P = 2 p R sin(alpha); Hondros' own load is 2 p R alpha.

Field: the arcs' pressure is a sum of diametral pairs of radial point
forces dF = p R dtheta, each Flamant's half-plane solution from both ends
plus the isotropic tension dF/(pi R) that frees the disc's rim (Timoshenko
& Goodier, Theory of Elasticity, 3rd ed., section 43); summed by Gauss-
Legendre quadrature over the arc. hondros_axis is the closed form on the
loaded diameter (Hondros 1959, Aust. J. Appl. Sci. 10), which checks it.
"""
import math

import numpy as np


def hondros_axis(y, P, R, alpha):
    """sigma_xx, sigma_yy on the loaded diameter (x = 0) at heights y"""
    rho2 = (np.asarray(y, float) / R) ** 2
    PH = P * alpha / math.sin(alpha)
    s = 2 * PH / (math.pi * 2 * R * alpha)
    a = (1 - rho2) * math.sin(2 * alpha) / (1 - 2 * rho2 * math.cos(2 * alpha) + rho2 ** 2)
    b = np.arctan((1 + rho2) / (1 - rho2) * math.tan(alpha))
    return s * (a - b), -s * (a + b)


def hondros_field(x, y, P, R, alpha, n=400):
    """sigma_xx, sigma_yy, sigma_xy at points (x, y) (arrays of one shape)"""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    p = P / (2 * R * math.sin(alpha))
    g, w = np.polynomial.legendre.leggauss(n)
    theta = alpha * g
    dF = p * R * alpha * w
    sxx = np.zeros_like(x)
    syy = np.zeros_like(x)
    sxy = np.zeros_like(x)
    for th, f in zip(theta, dF):
        A = (R * math.sin(th), R * math.cos(th))
        for end in (1, -1):
            ax, ay = end * A[0], end * A[1]
            dx, dy = x - ax, y - ay
            r2 = dx * dx + dy * dy
            # inward direction -A/R from this end; sigma_rr = -2F cos(phi)/(pi r)
            cosr = -(dx * ax + dy * ay) / R          # r cos(phi)
            c = -2 * f / math.pi * cosr / (r2 * r2)  # times dx dx, dx dy, dy dy
            sxx += c * dx * dx
            syy += c * dy * dy
            sxy += c * dx * dy
        sxx += f / (math.pi * R)
        syy += f / (math.pi * R)
    return sxx, syy, sxy


# Dunavant's 7-point rule (degree 5) on a triangle: barycentric, weights
_A1, _B1 = 0.059715871789770, 0.470142064105115
_A2, _B2 = 0.797426985353087, 0.101286507323456
_RULE = np.array([
    (1 / 3, 1 / 3, 1 / 3, 0.225),
    (_A1, _B1, _B1, 0.132394152788506), (_B1, _A1, _B1, 0.132394152788506),
    (_B1, _B1, _A1, 0.132394152788506),
    (_A2, _B2, _B2, 0.125939180544827), (_B2, _A2, _B2, 0.125939180544827),
    (_B2, _B2, _A2, 0.125939180544827)])


def element_means(tri, P, R, alpha):
    """The exact field's mean over each triangle, tri[e, vertex, (x, y)]:
    sigma_xx, sigma_yy, sigma_xy per element"""
    tri = np.asarray(tri, float)
    out = np.zeros((3, len(tri)))
    for l1, l2, l3, w in _RULE:
        q = l1 * tri[:, 0, :] + l2 * tri[:, 1, :] + l3 * tri[:, 2, :]
        s = hondros_field(q[:, 0], q[:, 1], P, R, alpha)
        for k in range(3):
            out[k] += w * s[k]
    return out


def triangle_areas(tri):
    """Areas of triangles tri[e, vertex, (x, y)]"""
    tri = np.asarray(tri, float)
    return 0.5 * np.abs((tri[:, 1, 0] - tri[:, 0, 0]) * (tri[:, 2, 1] - tri[:, 0, 1])
                        - (tri[:, 2, 0] - tri[:, 0, 0]) * (tri[:, 1, 1] - tri[:, 0, 1]))


def diameter_profile(vtu, P, R, alpha, strip, nBins=10):
    """Along the loaded diameter: the elements whose centroid is within
    |x| < strip, in nBins bins of y over (-R, R); per bin the area-weighted
    mean sigma_xx and sigma_yy of the FDEM (cell array 'stress') and of the
    exact field over the same elements. Returns a list of dicts (y, n,
    fdem_xx, exact_xx, fdem_yy, exact_yy) [m, Pa]"""
    import fdemCase
    g = fdemCase.read_vtu(vtu)
    X0 = fdemCase.reference_points(g)
    conn = fdemCase.simplices(g)
    sxx, syy = fdemCase.component('xx', g), fdemCase.component('yy', g)
    tri = X0[conn][:, :, :2]                        # the reference geometry
    cen = tri.mean(axis=1)
    area = triangle_areas(tri)
    sel = np.where(np.abs(cen[:, 0]) < strip)[0]
    exact = element_means(tri[sel], P, R, alpha)
    edges = np.linspace(-R, R, nBins + 1)
    rows = []
    for b in range(nBins):
        inBin = (cen[sel, 1] >= edges[b]) & (cen[sel, 1] < edges[b + 1])
        if not inBin.any():
            continue
        w = area[sel][inBin]
        m = lambda v: float(np.sum(w * v) / np.sum(w))
        rows.append(dict(
            y=0.5 * (edges[b] + edges[b + 1]), n=int(inBin.sum()),
            fdem_xx=m(sxx[sel][inBin]), exact_xx=m(exact[0][inBin]),
            fdem_yy=m(syy[sel][inBin]), exact_yy=m(exact[1][inBin])))
    return rows
