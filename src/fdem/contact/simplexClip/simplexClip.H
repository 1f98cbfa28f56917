/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::simplexClip

Description
    Clipping of K-simplices (K = 1 segment, 2 triangle, 3 tetrahedron,
    embedded in 3D) by half-spaces g >= 0, g linear, and exact integrals of
    (products of) linear fields over the pieces. Used by the potential
    contact: a contactor face, or a whole contactor element, is clipped to
    one sub-simplex of the target, where the target potential is linear.

    Every vertex carries its position x, the target barycentric
    coordinates lt and the contactor barycentric coordinates lc (=
    contactor shape functions); all are affine in x, so a cut vertex is
    the linear interpolation of all of them. Half-spaces are given as
    g = sum_k c_k lt_k (a linear function of position).

    A clip keeps a list of simplices: a simplex with P vertices on the kept
    side gives 1 (P = 1, or K = 1), 2 (K = 2, P = 2) or 3 (K = 3, P = 2 or
    3: a wedge, split into 3 tetrahedra along non-cyclic diagonals)
    simplices. No allocation: fixed-capacity lists on the stack.

    Integrals over a K-simplex S with vertex values f_v, g_v of linear
    fields (exact):
        int_S f   = |S|/(K+1) sum_v f_v
        int_S f g = |S|/((K+1)(K+2)) (sum_v f_v g_v + sum_v f_v sum_v g_v)

\*---------------------------------------------------------------------------*/

#ifndef fdem_simplexClip_H
#define fdem_simplexClip_H

#include <cmath>

namespace fdem
{
namespace simplexClip
{

//- A clip vertex: position, target and contactor barycentric coordinates
struct vertex
{
    double x[3];
    double lt[4];
    double lc[4];
};


//- Fixed-capacity list of K-simplices, enough for clipping by 4 planes
template<int K>
struct simplexList
{
    //- 3 tets per tet and plane over 4 planes is 81; 2 triangles per
    //  triangle over 4 planes 16
    static constexpr int capacity = K == 3 ? 81 : (K == 2 ? 16 : 1);

    int n = 0;
    vertex s[capacity][K + 1];
};


//- Point where g changes sign on edge p-q (gp >= 0 > gq)
inline vertex cut(const vertex& p, const vertex& q, double gp, double gq)
{
    const double t = gp/(gp - gq);
    vertex r;
    for (int k = 0; k < 3; ++k) r.x[k] = p.x[k] + t*(q.x[k] - p.x[k]);
    for (int k = 0; k < 4; ++k)
    {
        r.lt[k] = p.lt[k] + t*(q.lt[k] - p.lt[k]);
        r.lc[k] = p.lc[k] + t*(q.lc[k] - p.lc[k]);
    }
    return r;
}


//- Append a simplex to a list
template<int K>
inline void push(simplexList<K>& L, const vertex* v[K + 1])
{
    for (int k = 0; k <= K; ++k) L.s[L.n][k] = *v[k];
    ++L.n;
}


//- Clip every simplex of in by g = sum c_k lt_k >= 0 into out
template<int K>
inline void clip(const simplexList<K>& in, const double c[4], simplexList<K>& out)
{
    out.n = 0;
    for (int i = 0; i < in.n; ++i)
    {
        const vertex* s = in.s[i];
        double g[K + 1];
        int P[K + 1], N[K + 1], nP = 0, nN = 0;
        for (int v = 0; v <= K; ++v)
        {
            g[v] = c[0]*s[v].lt[0] + c[1]*s[v].lt[1]
                 + c[2]*s[v].lt[2] + c[3]*s[v].lt[3];
            if (g[v] >= 0) P[nP++] = v; else N[nN++] = v;
        }
        if (nN == 0)
        {
            const vertex* v[K + 1];
            for (int k = 0; k <= K; ++k) v[k] = &s[k];
            push<K>(out, v);
            continue;
        }
        if (nP == 0) continue;

        auto I = [&](int p, int q) { return cut(s[p], s[q], g[p], g[q]); };

        if constexpr (K == 1)
        {
            const vertex a = I(P[0], N[0]);
            const vertex* v[2] = {&s[P[0]], &a};
            push<1>(out, v);
        }
        else if constexpr (K == 2)
        {
            if (nP == 1)
            {
                const vertex a = I(P[0], N[0]), b = I(P[0], N[1]);
                const vertex* v[3] = {&s[P[0]], &a, &b};
                push<2>(out, v);
            }
            else
            {
                const vertex a = I(P[0], N[0]), b = I(P[1], N[0]);
                const vertex* v1[3] = {&s[P[0]], &s[P[1]], &b};
                const vertex* v2[3] = {&s[P[0]], &b, &a};
                push<2>(out, v1);
                push<2>(out, v2);
            }
        }
        else
        {
            if (nP == 1)
            {
                const vertex a = I(P[0], N[0]), b = I(P[0], N[1]),
                    d = I(P[0], N[2]);
                const vertex* v[4] = {&s[P[0]], &a, &b, &d};
                push<3>(out, v);
                continue;
            }
            // Wedge A B C / D E F (A-D, B-E, C-F corresponding), its
            // quadrilaterals planar; tets ABCD, BCDE, CDEF
            vertex w[6];
            if (nP == 3)
            {
                for (int k = 0; k < 3; ++k)
                {
                    w[k] = s[P[k]];
                    w[3 + k] = I(P[k], N[0]);
                }
            }
            else
            {
                w[0] = s[P[0]]; w[1] = I(P[0], N[0]); w[2] = I(P[0], N[1]);
                w[3] = s[P[1]]; w[4] = I(P[1], N[0]); w[5] = I(P[1], N[1]);
            }
            const vertex* t1[4] = {&w[0], &w[1], &w[2], &w[3]};
            const vertex* t2[4] = {&w[1], &w[2], &w[3], &w[4]};
            const vertex* t3[4] = {&w[2], &w[3], &w[4], &w[5]};
            push<3>(out, t1);
            push<3>(out, t2);
            push<3>(out, t3);
        }
    }
}


//- Measure (length, area, volume) of a K-simplex
template<int K>
inline double measure(const vertex* s)
{
    double e[3][3];
    for (int k = 0; k < K; ++k)
    {
        for (int c = 0; c < 3; ++c) e[k][c] = s[k + 1].x[c] - s[0].x[c];
    }
    if constexpr (K == 1)
    {
        return std::sqrt(e[0][0]*e[0][0] + e[0][1]*e[0][1] + e[0][2]*e[0][2]);
    }
    else if constexpr (K == 2)
    {
        const double n0 = e[0][1]*e[1][2] - e[0][2]*e[1][1];
        const double n1 = e[0][2]*e[1][0] - e[0][0]*e[1][2];
        const double n2 = e[0][0]*e[1][1] - e[0][1]*e[1][0];
        return 0.5*std::sqrt(n0*n0 + n1*n1 + n2*n2);
    }
    else
    {
        const double d =
            e[0][0]*(e[1][1]*e[2][2] - e[1][2]*e[2][1])
          - e[0][1]*(e[1][0]*e[2][2] - e[1][2]*e[2][0])
          + e[0][2]*(e[1][0]*e[2][1] - e[1][1]*e[2][0]);
        return std::abs(d)/6.0;
    }
}


//- Clip the simplices of L to sub-simplex i of the target (the part
//  where lt_i is the smallest coordinate: lt_i >= 0, lt_j - lt_i >= 0),
//  using tmp as work space; the result is left in L. Dim+1 coordinates.
template<int K, int Dim>
inline void clipToSubSimplex(simplexList<K>& L, simplexList<K>& tmp, int i)
{
    double c[4] = {0, 0, 0, 0};
    c[i] = 1;
    clip<K>(L, c, tmp);
    simplexList<K>* a = &tmp;
    simplexList<K>* b = &L;
    for (int j = 0; j <= Dim && a->n > 0; ++j)
    {
        if (j == i) continue;
        double cj[4] = {0, 0, 0, 0};
        cj[j] = 1;
        cj[i] = -1;
        clip<K>(*a, cj, *b);
        simplexList<K>* t = a; a = b; b = t;
    }
    // Dim clips in all: an odd count leaves the result in tmp
    if (a != &L)
    {
        L.n = a->n;
        for (int s = 0; s < a->n; ++s)
        {
            for (int k = 0; k <= K; ++k) L.s[s][k] = a->s[s][k];
        }
    }
}

} // End namespace simplexClip
} // End namespace fdem

#endif
