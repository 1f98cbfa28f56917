/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "penaltyContact.H"
#include "simplexClip.H"
#include "error.H"

#include <algorithm>
#include <cmath>

namespace
{

const fdem::contactModel::addToRegistry addPenalty
(
    "penalty",
    [](const fdem::modelCoeffs& c)
    {
        return std::unique_ptr<fdem::contactModel>(new fdem::penaltyContact(c));
    }
);


// Inverse of the current edge matrix [x_k - x_0] of a simplex; false if
// inverted or degenerate (such an element takes no part in contact)
template<int Dim>
bool edgeInverse(const double (&x)[4][3], double (&B)[3][3])
{
    double D[3][3];
    for (int r = 0; r < Dim; ++r)
    {
        for (int k = 0; k < Dim; ++k) D[r][k] = x[k + 1][r] - x[0][r];
    }
    if constexpr (Dim == 2)
    {
        const double det = D[0][0]*D[1][1] - D[0][1]*D[1][0];
        const double scale = D[0][0]*D[0][0] + D[1][0]*D[1][0]
            + D[0][1]*D[0][1] + D[1][1]*D[1][1];
        if (!(det > 1e-12*scale)) return false;
        B[0][0] = D[1][1]/det;  B[0][1] = -D[0][1]/det;
        B[1][0] = -D[1][0]/det; B[1][1] = D[0][0]/det;
    }
    else
    {
        const double c00 = D[1][1]*D[2][2] - D[1][2]*D[2][1];
        const double c01 = D[1][2]*D[2][0] - D[1][0]*D[2][2];
        const double c02 = D[1][0]*D[2][1] - D[1][1]*D[2][0];
        const double det = D[0][0]*c00 + D[0][1]*c01 + D[0][2]*c02;
        double scale = 0;
        for (int r = 0; r < 3; ++r)
        {
            for (int k = 0; k < 3; ++k) scale += D[r][k]*D[r][k];
        }
        if (!(det > 1e-12*std::pow(scale, 1.5))) return false;
        B[0][0] = c00/det;
        B[0][1] = (D[0][2]*D[2][1] - D[0][1]*D[2][2])/det;
        B[0][2] = (D[0][1]*D[1][2] - D[0][2]*D[1][1])/det;
        B[1][0] = c01/det;
        B[1][1] = (D[0][0]*D[2][2] - D[0][2]*D[2][0])/det;
        B[1][2] = (D[0][2]*D[1][0] - D[0][0]*D[1][2])/det;
        B[2][0] = c02/det;
        B[2][1] = (D[0][1]*D[2][0] - D[0][0]*D[2][1])/det;
        B[2][2] = (D[0][0]*D[1][1] - D[0][1]*D[1][0])/det;
    }
    return true;
}


// Barycentric coordinates lambda_0..Dim of point p in simplex (x0, B)
template<int Dim>
void barycentric
(
    const double (&x0)[3],
    const double (&B)[3][3],
    const double (&p)[3],
    double (&l)[4]
)
{
    double s = 0;
    for (int k = 0; k < Dim; ++k)
    {
        double v = 0;
        for (int c = 0; c < Dim; ++c) v += B[k][c]*(p[c] - x0[c]);
        l[k + 1] = v;
        s += v;
    }
    l[0] = 1 - s;
    for (int k = Dim + 1; k < 4; ++k) l[k] = 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::penaltyContact::penaltyContact(const modelCoeffs& c)
:
    kc_(c.get("kc", 0, modelCoeffs::above)),
    mu_(c.getOrDefault("friction", 0, 0, modelCoeffs::atLeast)),
    stick_(c.getOrDefault("stickFactor", 0.1, 0, modelCoeffs::above)),
    kt_(c.getOrDefault("kt", kc_, 0, modelCoeffs::above)),
    buffer_(c.getOrDefault("buffer", -1, 0, modelCoeffs::above))
{
    if (!std::isfinite(kc_))
    {
        throw error(msg("entry 'kc' = ", kc_, " in ", c.name(),
            ": allowed finite > 0 [Pa]"));
    }
    if (stick_ > 0.25)
    {
        throw error(msg("entry 'stickFactor' = ", stick_, " in ", c.name(),
            ": allowed 0 < stickFactor <= 0.25"));
    }
}


// * * * * * * * * * * * * * * * * Kernels  * * * * * * * * * * * * * * * //

template<int Dim>
bool fdem::penaltyContact::oneWay
(
    const double (&xc)[4][3], const double (&vc)[4][3],
    const double (&mc)[4], const bool (&freeC)[4],
    const double (&xt)[4][3], const double (&vt)[4][3],
    const double (&mt)[4], const double (&Bt)[3][3],
    const double dt,
    const double (&hIn)[4][3], double (&hOut)[4][3],
    double (&fc)[4][3], double (&ft)[4][3],
    double& frictionPower
) const
{
    // A face out of contact keeps its stick displacement while the pair
    // is a candidate: under light loads the contact chatters (the static
    // penetration is tiny against any vibration), and a reset at every
    // opening would lose the stick
    for (int f = 0; f < 4; ++f)
    {
        for (int c = 0; c < 3; ++c) hOut[f][c] = hIn[f][c];
    }
    constexpr int nv = Dim + 1;
    constexpr int K = Dim - 1;
    using namespace simplexClip;

    // Target coordinates of the contactor's vertices
    double lt[4][4];
    for (int v = 0; v < nv; ++v)
    {
        barycentric<Dim>(xt[0], Bt, xc[v], lt[v]);
    }
    // Whole contactor on the outer side of one target face: nothing
    for (int k = 0; k < nv; ++k)
    {
        bool out = true;
        for (int v = 0; v < nv && out; ++v) out = lt[v][k] < 0;
        if (out) return false;
    }

    bool any = false;
    simplexList<K> L, tmp;
    for (int f = 0; f < nv; ++f)
    {
        if (!freeC[f]) continue;
        int fv[3], nf = 0;
        for (int v = 0; v < nv; ++v) if (v != f) fv[nf++] = v;

        bool out = false;
        for (int k = 0; k < nv && !out; ++k)
        {
            out = true;
            for (int q = 0; q < Dim && out; ++q) out = lt[fv[q]][k] < 0;
        }
        if (out) continue;

        // Outward unit normal of the face (away from vertex f)
        double n[3] = {0, 0, 0};
        const double* p0 = xc[fv[0]];
        if constexpr (Dim == 2)
        {
            n[0] = xc[fv[1]][1] - p0[1];
            n[1] = -(xc[fv[1]][0] - p0[0]);
        }
        else
        {
            const double a[3] = {xc[fv[1]][0] - p0[0], xc[fv[1]][1] - p0[1],
                xc[fv[1]][2] - p0[2]};
            const double b[3] = {xc[fv[2]][0] - p0[0], xc[fv[2]][1] - p0[1],
                xc[fv[2]][2] - p0[2]};
            n[0] = a[1]*b[2] - a[2]*b[1];
            n[1] = a[2]*b[0] - a[0]*b[2];
            n[2] = a[0]*b[1] - a[1]*b[0];
        }
        const double nn = std::sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2]);
        if (!(nn > 0)) continue;
        double side = 0;
        for (int c = 0; c < 3; ++c) side += n[c]*(xc[f][c] - p0[c]);
        const double sgn = side > 0 ? -1.0/nn : 1.0/nn;
        for (double& c : n) c *= sgn;

        // Integrals of phi, phi N_i (contactor), phi lambda_j (target)
        double I0 = 0, Ic[4] = {0, 0, 0, 0}, It[4] = {0, 0, 0, 0};
        for (int i = 0; i < nv; ++i)
        {
            L.n = 1;
            for (int q = 0; q < Dim; ++q)
            {
                vertex& w = L.s[0][q];
                for (int c = 0; c < 3; ++c) w.x[c] = xc[fv[q]][c];
                for (int k = 0; k < 4; ++k)
                {
                    w.lt[k] = lt[fv[q]][k];
                    w.lc[k] = k == fv[q] ? 1.0 : 0.0;
                }
            }
            clipToSubSimplex<K, Dim>(L, tmp, i);
            for (int s = 0; s < L.n; ++s)
            {
                const vertex* S = L.s[s];
                const double A = measure<K>(S);
                double phi[K + 1], sp = 0;
                for (int v = 0; v <= K; ++v)
                {
                    phi[v] = nv*std::max(S[v].lt[i], 0.0);
                    sp += phi[v];
                }
                if (!(A*sp > 0)) continue;
                I0 += A*sp/(K + 1);
                const double w2 = A/((K + 1)*(K + 2));
                for (int k = 0; k < nv; ++k)
                {
                    double fc2 = 0, sc = 0, ft2 = 0, st = 0;
                    for (int v = 0; v <= K; ++v)
                    {
                        fc2 += phi[v]*S[v].lc[k];
                        sc += S[v].lc[k];
                        ft2 += phi[v]*S[v].lt[k];
                        st += S[v].lt[k];
                    }
                    Ic[k] += w2*(fc2 + sp*sc);
                    It[k] += w2*(ft2 + sp*st);
                }
            }
        }
        if (!(I0 > 0)) continue;
        any = true;

        // Normal: on c -k phi n, on t the reaction at the same points
        for (int k = 0; k < nv; ++k)
        {
            for (int c = 0; c < Dim; ++c)
            {
                fc[k][c] -= kc_*Ic[k]*n[c];
                ft[k][c] += kc_*It[k]*n[c];
            }
        }

        if (mu_ <= 0) continue;

        // Friction at the face's contact point, same weights: an elastic
        // stick spring on the tangential relative displacement, capped at
        // mu F_n (return mapping: the excess is slip, dissipated)
        double wc[4], wt[4], vr[3] = {0, 0, 0}, im = 0;
        for (int k = 0; k < nv; ++k)
        {
            wc[k] = Ic[k]/I0;
            wt[k] = It[k]/I0;
            im += wc[k]*wc[k]/mc[k] + wt[k]*wt[k]/mt[k];
            for (int c = 0; c < Dim; ++c)
            {
                vr[c] += wc[k]*vc[k][c] - wt[k]*vt[k][c];
            }
        }
        if (!(im > 0)) continue;

        // Tangential penalty of a joint of penalty kt_ and size the face
        // size: k_t = kt A_f/l_f (kt in 2D, kt sqrt(A_f) in 3D); constant
        // in time (a k_t following F_n pumps energy into rocking), capped
        // for stability
        const double Fmax = mu_*kc_*I0;
        const double ks = std::min
        (
            kt_*(Dim == 2 ? 1.0 : std::sqrt(0.5*nn)), stick_/(im*dt*dt)
        );
        double d[3] = {0, 0, 0}, dn = 0, vn = 0;
        for (int c = 0; c < Dim; ++c)
        {
            dn += hIn[f][c]*n[c];
            vn += vr[c]*n[c];
        }
        double d2 = 0;
        for (int c = 0; c < Dim; ++c)
        {
            // Old stick displacement projected on the current tangent
            // plane, plus this step's tangential motion v_t dt
            d[c] = hIn[f][c] - dn*n[c] + dt*(vr[c] - vn*n[c]);
            d2 += d[c]*d[c];
        }
        const double dm = std::sqrt(d2);
        if (!(dm > 0) || !(ks > 0)) continue;
        double Ft = ks*dm;
        if (Ft > Fmax)
        {
            frictionPower += Fmax*(dm - Fmax/ks)/dt;
            Ft = Fmax;
        }
        for (int c = 0; c < Dim; ++c)
        {
            const double t = Ft*d[c]/dm;
            hOut[f][c] = t/ks;
            for (int k = 0; k < nv; ++k)
            {
                fc[k][c] -= wc[k]*t;
                ft[k][c] += wt[k]*t;
            }
        }
    }
    return any;
}


template<int Dim>
double fdem::penaltyContact::energyOneWay
(
    const double (&xc)[4][3],
    const double (&xt)[4][3],
    const double (&Bt)[3][3]
) const
{
    constexpr int nv = Dim + 1;
    using namespace simplexClip;

    double lt[4][4];
    for (int v = 0; v < nv; ++v)
    {
        barycentric<Dim>(xt[0], Bt, xc[v], lt[v]);
    }
    double W = 0;
    simplexList<Dim> L, tmp;
    for (int i = 0; i < nv; ++i)
    {
        L.n = 1;
        for (int v = 0; v < nv; ++v)
        {
            vertex& w = L.s[0][v];
            for (int c = 0; c < 3; ++c) w.x[c] = xc[v][c];
            for (int k = 0; k < 4; ++k)
            {
                w.lt[k] = lt[v][k];
                w.lc[k] = 0;
            }
        }
        clipToSubSimplex<Dim, Dim>(L, tmp, i);
        for (int s = 0; s < L.n; ++s)
        {
            double sp = 0;
            for (int v = 0; v <= Dim; ++v)
            {
                sp += nv*std::max(L.s[s][v].lt[i], 0.0);
            }
            W += measure<Dim>(L.s[s])*sp/(Dim + 1);
        }
    }
    return kc_*W;
}


template<int Dim>
void fdem::penaltyContact::pairDim
(
    const contactPairInput& in,
    contactPairOutput& out
) const
{
    constexpr int nv = Dim + 1;
    for (int k = 0; k < 4; ++k)
    {
        for (int c = 0; c < 3; ++c) out.fa[k][c] = out.fb[k][c] = 0;
    }
    out.energy = 0;
    out.frictionPower = 0;
    out.touching = false;
    for (int s = 0; s < 2; ++s)
    {
        for (int f = 0; f < 4; ++f)
        {
            for (int c = 0; c < 3; ++c) out.history[s][f][c] = in.history[s][f][c];
        }
    }

    // Bounding boxes first: most candidate pairs are apart
    for (int c = 0; c < Dim; ++c)
    {
        double loA = in.xa[0][c], hiA = loA, loB = in.xb[0][c], hiB = loB;
        for (int k = 1; k < nv; ++k)
        {
            loA = std::min(loA, in.xa[k][c]); hiA = std::max(hiA, in.xa[k][c]);
            loB = std::min(loB, in.xb[k][c]); hiB = std::max(hiB, in.xb[k][c]);
        }
        if (loA > hiB || loB > hiA) return;
    }

    double Ba[3][3], Bb[3][3];
    if (!edgeInverse<Dim>(in.xa, Ba) || !edgeInverse<Dim>(in.xb, Bb)) return;

    const bool ab = oneWay<Dim>
    (
        in.xa, in.va, in.ma, in.freeA, in.xb, in.vb, in.mb, Bb, in.dt,
        in.history[0], out.history[0], out.fa, out.fb, out.frictionPower
    );
    const bool ba = oneWay<Dim>
    (
        in.xb, in.vb, in.mb, in.freeB, in.xa, in.va, in.ma, Ba, in.dt,
        in.history[1], out.history[1], out.fb, out.fa, out.frictionPower
    );
    out.touching = ab || ba;
    if (out.touching)
    {
        out.energy =
            energyOneWay<Dim>(in.xa, in.xb, Bb)
          + energyOneWay<Dim>(in.xb, in.xa, Ba);
    }
}


void fdem::penaltyContact::pair
(
    const int dim,
    const contactPairInput& in,
    contactPairOutput& out
) const
{
    if (dim == 2) pairDim<2>(in, out); else pairDim<3>(in, out);
}


// ************************************************************************* //
