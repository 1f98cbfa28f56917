/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    The clipping and integration behind the potential contact:
      - a simplex clipped to the dim+1 sub-simplices of itself integrates
        the potential to V/(dim+1) (each sub-simplex: volume V/(dim+1),
        mean potential 1/(dim+1) ... times dim+1 sub-simplices), 1e-12;
      - an element inside another (scaled by 1/2 about the centroid):
        penalty energy as integrated by hand, 1e-12, and zero net force
        on the inner one (int grad phi = 0) and on both, 1e-9 k_c;
      - an unknown contact model throws, naming the allowed ones.

\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "simplexClip.H"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

template<int Dim>
void selfIntegral(const double (&x)[4][3], double V)
{
    using namespace fdem::simplexClip;
    simplexList<Dim> L, tmp;
    double I = 0, Vsum = 0;
    for (int i = 0; i <= Dim; ++i)
    {
        L.n = 1;
        for (int v = 0; v <= Dim; ++v)
        {
            for (int c = 0; c < 3; ++c) L.s[0][v].x[c] = x[v][c];
            for (int k = 0; k < 4; ++k)
            {
                L.s[0][v].lt[k] = k == v ? 1 : 0;
                L.s[0][v].lc[k] = 0;
            }
        }
        clipToSubSimplex<Dim, Dim>(L, tmp, i);
        for (int s = 0; s < L.n; ++s)
        {
            double sp = 0;
            for (int v = 0; v <= Dim; ++v) sp += (Dim + 1)*L.s[s][v].lt[i];
            const double m = measure<Dim>(L.s[s]);
            I += m*sp/(Dim + 1);
            Vsum += m;
        }
    }
    std::printf("  %dD: sum of sub-simplex volumes %.15g (V %.15g), "
        "int phi %.15g (V/(dim+1) %.15g)\n", Dim, Vsum, V, I, V/(Dim + 1));
    EXPECT_NEAR(Vsum, V, 1e-12*V);
    EXPECT_NEAR(I, V/(Dim + 1), 1e-12*V);
}

} // End anonymous namespace


TEST(clip, subSimplexIntegrals)
{
    const double tri[4][3] = {{0.1, 0.2, 0}, {1.3, 0.1, 0}, {0.4, 0.9, 0}, {0, 0, 0}};
    selfIntegral<2>(tri, 0.5*((1.2)*(0.7) - (-0.1)*(0.3)));
    const double tet[4][3] = {{0, 0, 0}, {1, 0.1, 0}, {0.2, 1.1, 0.1}, {0.1, 0.3, 0.9}};
    const double d =
        1*(1.1*0.9 - 0.1*0.3) - 0.1*(0.2*0.9 - 0.1*0.1) + 0*(0.2*0.3 - 1.1*0.1);
    selfIntegral<3>(tet, d/6);
}


TEST(clip, elementInsideElement)
{
    // b = a scaled by s about its centroid: phi_a = (1 - s) + s phi_b on
    // b, so W = k_c [(1 - s) V_b + (1 + s) V_b/(dim+1)], V_b = s^dim V
    fdem::modelCoeffs c("penaltyCoeffs");
    const double kc = 1e9, sc = 0.5;
    c.set("kc", kc);
    const auto m = fdem::contactModel::New("penalty", c);
    for (int dim = 2; dim <= 3; ++dim)
    {
        fdem::contactPairInput in{};
        const double x[4][3] =
            {{0, 0, 0}, {1, 0.1, 0}, {0.2, 1.1, 0}, {0.1, 0.3, 0.9}};
        double xc[3] = {0, 0, 0};
        for (int k = 0; k <= dim; ++k)
        {
            for (int q = 0; q < dim; ++q) xc[q] += x[k][q]/(dim + 1);
        }
        for (int k = 0; k < 4; ++k)
        {
            for (int q = 0; q < 3; ++q)
            {
                in.xa[k][q] = q < dim ? x[k][q] : 0.0;
                in.xb[k][q] = q < dim ? xc[q] + sc*(x[k][q] - xc[q]) : 0.0;
            }
            in.ma[k] = in.mb[k] = 1;
            in.freeA[k] = in.freeB[k] = true;
        }
        in.dt = 1e-6;
        fdem::contactPairOutput out;
        m->pair(dim, in, out);
        const double V = dim == 2
            ? 0.5*(1*1.1 - 0.1*0.2)
            : (1*(1.1*0.9 - 0*0.3) - 0.1*(0.2*0.9 - 0*0.1)
                + 0*(0.2*0.3 - 1.1*0.1))/6;
        const double Vb = std::pow(sc, dim)*V;
        const double W = kc*((1 - sc)*Vb + (1 + sc)*Vb/(dim + 1));
        double netB = 0, net = 0;
        for (int q = 0; q < dim; ++q)
        {
            double sb = 0, sa = 0;
            for (int k = 0; k <= dim; ++k) { sb += out.fb[k][q]; sa += out.fa[k][q]; }
            netB = std::max(netB, std::abs(sb));
            net = std::max(net, std::abs(sa + sb));
        }
        std::printf("  %dD b inside a: energy %.15g (exact %.15g, tol 1e-12 "
            "rel), net force on b %.3g, on a+b %.3g (tol 1e-9 kc)\n", dim,
            out.energy, W, netB, net);
        EXPECT_TRUE(out.touching);
        EXPECT_NEAR(out.energy, W, 1e-12*W);
        EXPECT_LT(netB, 1e-9*kc);
        EXPECT_LT(net, 1e-9*kc);
    }
}


TEST(clip, unknownModelThrows)
{
    fdem::modelCoeffs c("fooCoeffs");
    try
    {
        fdem::contactModel::New("foo", c);
        FAIL() << "no throw";
    }
    catch (const fdem::error& e)
    {
        const std::string w = e.what();
        std::printf("  %s\n", w.c_str());
        EXPECT_NE(w.find("penalty"), std::string::npos);
        EXPECT_NE(w.find("foo"), std::string::npos);
    }
}
