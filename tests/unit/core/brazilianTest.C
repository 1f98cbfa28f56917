/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Elastic Brazilian disc (2D, D = 2 m, t = 1 m): uniform pressure on two
    diametral rim patches of half-angle alpha = 7.5 deg at +y and -y,
    resultant P = p 2R sin(alpha) each. Static state by the quasi-static
    mode (dynamic relaxation, adaptive damping, residual 1e-6 of the
    loads). Mesh: 16 rings (1536 triangles), joints kn = 100 E.

    Compared like with like: the mean stress over the elements within
    0.1 R of the centre against the mean of Hondros' exact field of the
    patches' pressure over the same elements (7-point rule per element;
    the field as a sum of diametral Flamant pairs, etc/python/brazilian.py).
    That mean is 0.970 of the point value 2P/(pi D t) for sigma_xx (the
    old check against the point value with 5 % passed by that margin).
    Tolerance 1 % (measured 0.42 % and 0.27 %).

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

namespace
{

const double pi = 3.14159265358979323846;

//- Hondros' field (xx, yy) at (x, y): pressure p on the arcs |theta| <=
//  alpha about +y and -y of a disc of radius R, as diametral pairs of
//  radial point forces dF = p R dtheta (Flamant from both ends plus the
//  isotropic dF/(pi R)), by the midpoint rule in n parts
std::array<double, 2> hondros(double x, double y, double p, double R, double alpha, int n = 400)
{
    std::array<double, 2> s{{0, 0}};
    for (int i = 0; i < n; ++i)
    {
        const double th = -alpha + (i + 0.5)*2*alpha/n;
        const double f = p*R*2*alpha/n;
        for (const double end : {1.0, -1.0})
        {
            const double ax = end*R*std::sin(th), ay = end*R*std::cos(th);
            const double dx = x - ax, dy = y - ay, r2 = dx*dx + dy*dy;
            const double c = -2*f/pi*(-(dx*ax + dy*ay)/R)/(r2*r2);
            s[0] += c*dx*dx;
            s[1] += c*dy*dy;
        }
        s[0] += f/(pi*R);
        s[1] += f/(pi*R);
    }
    return s;
}

} // End anonymous namespace


TEST(brazilian, centreStressElasticDisc)
{
    const double E = 1e9, nu = 0.25, rho = 1000, R = 1, alpha = 7.5*pi/180;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 100*E);
    set.quasiStatic.on = true;
    set.quasiStatic.tolerance = 1e-6;
    const double p = 1e-4*E;
    set.boundaryConditions.push_back({"top", fdem::bcType::pressure, {true, true, true}, {p, 0, 0}});
    set.boundaryConditions.push_back({"bottom", fdem::bcType::pressure, {true, true, true}, {p, 0, 0}});
    fdem::solid s(fdem::discMesh(R, 16, alpha + 1e-6), set);
    const long steps = s.advance(1.0);

    // Dunavant's 7-point rule (degree 5)
    const double a1 = 0.059715871789770, b1 = 0.470142064105115;
    const double a2 = 0.797426985353087, b2 = 0.101286507323456;
    const double w1 = 0.132394152788506, w2 = 0.125939180544827;
    const double rule[7][4] =
    {
        {1.0/3, 1.0/3, 1.0/3, 0.225},
        {a1, b1, b1, w1}, {b1, a1, b1, w1}, {b1, b1, a1, w1},
        {a2, b2, b2, w2}, {b2, a2, b2, w2}, {b2, b2, a2, w2}
    };

    fdem::stressField sf;
    s.elementStress(sf);
    double fdemXX = 0, fdemYY = 0, exactXX = 0, exactYY = 0, V = 0;
    for (int e = 0; e < s.nElements(); ++e)
    {
        double X[3], Y[3], cx = 0, cy = 0;
        for (int k = 0; k < 3; ++k)
        {
            X[k] = s.X0()[s.elementNode(e, k)];
            Y[k] = s.Y0()[s.elementNode(e, k)];
            cx += X[k]/3;
            cy += Y[k]/3;
        }
        if (cx*cx + cy*cy >= 0.01*R*R) continue;
        const double Ve = s.elementVolume()[e];
        double ex = 0, ey = 0;
        for (const auto& q : rule)
        {
            const auto h = hondros
            (
                q[0]*X[0] + q[1]*X[1] + q[2]*X[2],
                q[0]*Y[0] + q[1]*Y[1] + q[2]*Y[2], p, R, alpha
            );
            ex += q[3]*h[0];
            ey += q[3]*h[1];
        }
        fdemXX += sf.sigma[0][e]*Ve;
        fdemYY += sf.sigma[1][e]*Ve;
        exactXX += ex*Ve;
        exactYY += ey*Ve;
        V += Ve;
    }
    fdemXX /= V; fdemYY /= V; exactXX /= V; exactYY /= V;

    const double P = p*2*R*std::sin(alpha);
    const double ref = 2*P/(pi*2*R);
    std::printf("  Brazilian: mean within 0.1 R: sigma_xx %.5e Pa, exact over the same "
        "elements %.5e Pa (ratio %.4f; the point value 2P/(pi D t) = %.5e Pa is %.4f of "
        "the exact mean); sigma_yy %.5e / %.5e (ratio %.4f); %ld relaxation steps\n",
        fdemXX, exactXX, fdemXX/exactXX, ref, ref/exactXX, fdemYY, exactYY,
        fdemYY/exactYY, steps);
    EXPECT_NEAR(fdemXX/exactXX, 1, 0.01);
    EXPECT_NEAR(fdemYY/exactYY, 1, 0.01);
}
