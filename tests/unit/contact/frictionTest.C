/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    A block on a fixed base, gravity g = 9.81 m/s^2 tilted by theta = 30
    degrees (a slope), 2D: block 0.1 x 0.05 m (4 x 2 squares), base
    0.4 x 0.05 m (16 x 2), bottom of the base fixed. E = 1 GPa,
    nu = 0.25, rho = 2000, k_n = 10 GPa, k_c = 2.77 GPa.
    Gravity is applied as external nodal forces: first 10 ms with only its
    normal part and the velocities relaxed (so that the block rests on
    the base), then 30 ms with the tangential part ramped in over 5 ms (a
    sudden load rocks the undamped block, whose static penetration,
    ~1e-9 m, is tiny) and then held.
      - mu_c = 0.3 < tan(theta): the block slides with the acceleration
        g (sin(theta) - mu_c cos(theta)) = 2.356 m/s^2, measured as the
        slope of a least-squares line through the block's mean velocity
        over the last 20 ms, within 2 %;
      - mu_c = 0.8 > tan(theta): the block sticks: its mean displacement
        after 30 ms below 1e-6 m (sliding would give ~1e-3 m; the bound
        allows the elastic shear of block and base, ~1e-7 m).

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"
#include "contact.H"

#include <gtest/gtest.h>

namespace
{

struct slideResult { double accel; double displacement; };

slideResult slope(double mu, double theta)
{
    using namespace fdemContactTest;
    const double g = 9.81;
    fdem::conformingMesh m = merge
    (
        fdem::rectangleMesh(0.4, 0.05, 16, 2),
        fdem::rectangleMesh(0.1, 0.05, 4, 2), "block_", {{0.15, 0.05, 0}}
    );
    fdem::solidSettings set = settings(1e9, 0.25, 2000, 1e10, 2.77e9, mu);
    set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed});
    fdem::solid s(m, set);
    const int nBase = 16*2*2;
    const int nv = 3;
    const double dt = s.stableTimeStep();

    // Settle under the normal part of gravity, velocities relaxed
    for (int n = 0; n < s.nNodes(); ++n)
    {
        s.externalForceY()[n] = -s.mass()[n]*g*std::cos(theta);
    }
    const long n1 = long(0.01/dt);
    for (long i = 0; i < n1; ++i)
    {
        s.step(dt);
        for (int n = 0; n < s.nNodes(); ++n)
        {
            s.vx()[n] *= 0.995;
            s.vy()[n] *= 0.995;
        }
    }

    // Tilted gravity, its tangential part ramped over 5 ms (a sudden load
    // rocks the undamped block, whose static penetration is tiny); the
    // block's mean x velocity and displacement
    auto blockMean = [&](const std::vector<double>& f)
    {
        double a = 0, mm = 0;
        for (int n = nBase*nv; n < s.nNodes(); ++n)
        {
            a += s.mass()[n]*f[n];
            mm += s.mass()[n];
        }
        return a/mm;
    };
    const double x0 = blockMean(s.x());
    const long n2 = long(0.03/dt), nRamp = long(0.005/dt);
    double St = 0, Sv = 0, Stt = 0, Stv = 0, N = 0;
    for (long i = 0; i < n2; ++i)
    {
        const double r = std::min(1.0, double(i)/nRamp);
        for (int n = 0; n < s.nNodes(); ++n)
        {
            s.externalForceX()[n] = r*s.mass()[n]*g*std::sin(theta);
        }
        s.step(dt);
        const double t = (i + 0.5)*dt;     // velocities at mid-steps
        const double v = blockMean(s.vx());
        if (i > 2*nRamp)
        {
            St += t; Sv += v; Stt += t*t; Stv += t*v; N += 1;
        }
    }
    const double a = (N*Stv - St*Sv)/(N*Stt - St*St);
    return {a, blockMean(s.x()) - x0};
}

} // End anonymous namespace


TEST(friction, slidesWhenTanThetaAboveMu)
{
    const double theta = M_PI/6, mu = 0.3, g = 9.81;
    const slideResult r = slope(mu, theta);
    const double aExact = g*(std::sin(theta) - mu*std::cos(theta));
    std::printf("  mu 0.3, theta 30 deg: acceleration %.5g m/s^2, exact "
        "%.5g, error %.3g %% (tol 2 %%); displacement %.4g m\n", r.accel,
        aExact, 100*(r.accel/aExact - 1), r.displacement);
    EXPECT_NEAR(r.accel, aExact, 0.02*aExact);
}

TEST(friction, sticksWhenTanThetaBelowMu)
{
    const slideResult r = slope(0.8, M_PI/6);
    std::printf("  mu 0.8, theta 30 deg: displacement after 30 ms %.4g m "
        "(tol 1e-6 m), fitted acceleration %.3g m/s^2\n", r.displacement,
        r.accel);
    EXPECT_LT(std::abs(r.displacement), 1e-6);
}
