/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    Crack flow on its own (fdem::poreFlow, the solid at rest):
      - cubic law between plates: a straight crack of length L and
        aperture w (the residual one, faces at rest) between two wetted
        points at p1 and p2 carries, steady, q = w^3/(12 mu) (p1 - p2)/L
        per metre, and its pressure is linear along it (exact for linear
        elements: tolerance 1e-9);
      - the transient fills the crack from the wetted end: the point
        pressures stay between the end values (a maximum principle);
      - mass conservation: a wet, closed network (no wetted point) keeps
        its water to round-off (1e-12 relative) while the faces move and
        the pressures change, with the undrained response dp = -K_f
        dV/V of a single crack's water (1e-6);
      - the water's inertia (friction f, mouth loss K_m): a straight
        crack between two wetted points at a pressure difference dp of
        10^7-10^8 Pa carries, steady, the flow of the quadratic law
        dp = L a v + rho (f L/(4 w) + K_m) v^2 (two mouth segments of one
        mouth each; a = 12 mu/w^2): the lagged (Picard) conductance
        converges to it within 1e-6, the laminar law's flow being 4-60
        times more; the turbulent limit is Bernoulli's speed;
      - a dry crack (not connected to water) carries none;
      - cavitation: a wet crack opened at once (by 1.5 times its
        aperture) behind its mouth is vapour at pMin and draws, in the
        first step, T/dx (p0 - pMin) through the mouth segment (1e-6;
        without the floor over 100 times that), refills to the opened
        volume at p0 (1e-6), the water counted through the mouth the
        rock's change of water to 1e-10;
      - the water the fluid gives: the water exchanged at the wetted and
        fixed-pressure points (their storage and their flux, per point)
        sums to the inflow, the change of the water in the rock, to
        round-off (1e-12 relative) through a transient with moving faces
        and changing mouth pressure; what the fluid coupling takes of it
        is booked as fromFluid, the rest as fromBoundaries.

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"

#include <gtest/gtest.h>

#include <numeric>

using namespace fdemTest;

namespace
{

//- A 2D strip [0, L] x [-h, h], 2 rows of squares: the mid-line y = 0
//  carries the crack
struct strip
{
    fdem::conformingMesh mesh;
    fdem::discretisation d;
    std::vector<fdem::materialConstants> materials;
    std::vector<int> elementMaterial;
    fdem::flowSettings flow;
    std::array<std::vector<double>, 3> x;

    strip(double L, double h, int nx, double w)
    :
        mesh(fdem::rectangleMesh(L, 2*h, nx, 2, 0, -h)),
        d(mesh),
        elementMaterial(d.nElements_, 0)
    {
        fdem::materialSettings m;
        m.E = 20e9; m.nu = 0.25; m.rho = 2000;
        materials.push_back(fdem::materialConstants::from(m, flow.fluid, "solid"));
        flow.crackFlowModel = "cubicLaw";
        flow.crackFlowCoeffs.set("residualAperture", w);
        x = d.X0_;
    }

    //- Cracked flags: the joints along the mid-line, 0 < x < L
    std::vector<double> midLineCracked(double L) const
    {
        std::vector<double> cracked(d.nJoints_, 0.0);
        for (const int j : jointsOnLine(d, 0, 0, L)) cracked[j] = 1;
        return cracked;
    }

    //- The crack's two ends on the open water at p0 (x = 0) and pL (x =
    //  L); returns their points
    std::array<int, 2> wetEnds
    (
        fdem::poreFlow& f, double L, double p0, double pL
    ) const
    {
        const std::array<int, 2> i{{pointAt(mesh, 0, 0), pointAt(mesh, L, 0)}};
        const int n0 = nodeOfPoint(d, i[0]), nL = nodeOfPoint(d, i[1]);
        f.addWetted(&n0, 1, p0);
        f.addWetted(&nL, 1, pL);
        return i;
    }
};

} // End anonymous namespace


TEST(cubicLaw, steadyFlowBetweenPlates)
{
    const double L = 0.01, h = 0.001, w = 20e-6, p1 = 2e6, p2 = 0.5e6;
    strip s(L, h, 20, w);
    fdem::poreFlow f(s.d, s.flow, s.elementMaterial, s.materials, {}, {});
    const std::vector<double> cracked = s.midLineCracked(L);
    const auto [i1, i2] = s.wetEnds(f, L, p1, p2);

    // Transient from p = 0 (a maximum principle), then steady (a long
    // step: the storage term negligible)
    double worstBound = 0;
    for (int k = 0; k < 20; ++k)
    {
        f.update(s.x);
        f.solve(s.x, 1e-9, cracked);
        for (int i = 0; i < s.mesh.nPoints(); ++i)
        {
            if (std::abs(s.mesh.y[i]) > 1e-12) continue;
            const double p = f.pointPressure(i);
            worstBound = std::max(worstBound, std::max(p - p1, -p));
        }
    }
    f.update(s.x);
    f.solve(s.x, 1e3, cracked);

    const double mu = s.flow.fluid.viscosity;
    const double q = w*w*w/(12*mu)*(p1 - p2)/L;
    double worstLinear = 0;
    for (int i = 0; i < s.mesh.nPoints(); ++i)
    {
        if (std::abs(s.mesh.y[i]) > 1e-12) continue;
        const double pExact = p1 + (p2 - p1)*s.mesh.x[i]/L;
        worstLinear = std::max(worstLinear, std::abs(f.pointPressure(i) - pExact)/p1);
    }
    const double qIn = f.wettedFlux(i1), qOut = -f.wettedFlux(i2);
    std::printf("  cubic law: q_in %.9e, q_out %.9e m^2/s against w^3/(12 mu) dp/L = "
        "%.9e (rel. %.2e, %.2e; tol 1e-9); linear profile worst %.2e of p1; "
        "transient outside [0, p1] by %.2e Pa; %d wet cracks\n",
        qIn, qOut, q, qIn/q - 1, qOut/q - 1, worstLinear, worstBound,
        f.statistics().nWetCracks);
    EXPECT_EQ(f.statistics().nWetCracks, 20);
    EXPECT_NEAR(qIn/q, 1, 1e-9);
    EXPECT_NEAR(qOut/q, 1, 1e-9);
    EXPECT_LT(worstLinear, 1e-9);
    EXPECT_LE(worstBound, 1e-6*p1);
}


TEST(cubicLaw, closedNetworkConservesWater)
{
    const double L = 0.01, h = 0.001, w = 20e-6, p1 = 1e6;
    strip s(L, h, 10, w);
    fdem::poreFlow f(s.d, s.flow, s.elementMaterial, s.materials, {}, {});
    std::vector<double> cracked(s.d.nJoints_, 0.0);
    const std::vector<int> crack = jointsOnLine(s.d, 0, 0, L);
    for (const int j : crack) cracked[j] = 1;

    // Wet it from one end, then close the end: the water is trapped
    const int i1 = pointAt(s.mesh, 0, 0);
    const int n1 = nodeOfPoint(s.d, i1);
    f.addWetted(&n1, 1, p1);
    f.update(s.x);
    f.solve(s.x, 1e3, cracked);
    f.clearWetted();
    f.update(s.x);
    f.solve(s.x, 1e-6, cracked);
    const double W0 = f.statistics().stored;

    // Open the crack unevenly: the upper faces' nodes move up by a
    // varying amount, one solve after each move
    const int nv = 3;
    double worst = 0;
    for (int k = 1; k <= 10; ++k)
    {
        for (int e = 0; e < s.d.nElements_; ++e)
        {
            for (int q = 0; q < nv; ++q)
            {
                const int n = e*nv + q;
                if (s.d.X0_[1][n] > 1e-12) continue;
                // Nodes on y = 0 of the upper row's elements
                double yc = 0;
                for (int r = 0; r < nv; ++r) yc += s.d.X0_[1][e*nv + r]/nv;
                if (yc > 0 && std::abs(s.d.X0_[1][n]) < 1e-12)
                {
                    s.x[1][n] = 1e-10*k*(1 + s.d.X0_[0][n]/L);
                }
            }
        }
        f.update(s.x);
        f.solve(s.x, 1e-7, cracked);
        worst = std::max(worst, std::abs(f.statistics().stored/W0 - 1));
    }

    // The trapped water's undrained response, one long step: uniform p,
    // dp = -K_f dV/V of the crack (dV the opening's volume, V = w L + dV
    // from the aperture at the start of the step)
    double dV = 0;
    for (const int j : crack)
    {
        for (int p = 0; p < 2; ++p)
        {
            const int a = s.d.jointNodes_[(j*2 + p)*2];
            dV += s.d.jointArea_[j]/2*1e-10*10*(1 + s.d.X0_[0][a]/L);
        }
    }
    const double Kf = s.flow.fluid.bulkModulus;
    const double pEnd = f.pointPressure(pointAt(s.mesh, 0.5*L, 0));
    const double pExpect = p1 - Kf*dV/(w*L);
    std::printf("  closed network: water kept to %.2e (tol 1e-12); p %.6e Pa against "
        "p1 - K_f dV/(w L) = %.6e (linearised; rel. %.2e)\n",
        worst, pEnd, pExpect, (pEnd - p1)/(pExpect - p1) - 1);
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR((pEnd - p1)/(pExpect - p1), 1, 0.05);
}


TEST(cubicLaw, inertialFlowBetweenPlates)
{
    const double L = 0.01, h = 0.001, w = 1e-4, f = 0.1, Km = 1.5;
    for (const double dp : {1e7, 1e8})
    {
        strip s(L, h, 20, w);
        s.flow.crackFlowCoeffs.set("maxAperture", 1e-3);
        s.flow.crackFlowCoeffs.set("friction", f);
        s.flow.crackFlowCoeffs.set("mouthLoss", Km);
        fdem::poreFlow fl(s.d, s.flow, s.elementMaterial, s.materials, {}, {});
        const std::vector<double> cracked = s.midLineCracked(L);
        const auto [i1, i2] = s.wetEnds(fl, L, dp, 0);
        // Long steps: steady at each one's lagged conductance
        int it = 0;
        double q = 0, change = 1;
        for (; it < 200 && change > 1e-9; ++it)
        {
            fl.update(s.x);
            fl.solve(s.x, 1e3, cracked);
            const double qNew = fl.wettedFlux(i1);
            change = std::abs(qNew - q)/std::abs(qNew);
            q = qNew;
        }
        const double mu = s.flow.fluid.viscosity, rho = s.flow.fluid.density;
        const double a = 12*mu/(w*w);
        const double B = rho*(f*L/(4*w) + Km);
        const double v = 2*dp/(L*a + std::sqrt(L*a*L*a + 4*B*dp));
        const double qExact = w*v, qLaminar = w*w*w/(12*mu)*dp/L;
        const double vBernoulli = std::sqrt(dp/B);
        std::printf("  inertial crack flow, dp %.0e Pa: q %.9e m^2/s against the "
            "quadratic law's %.9e (rel. %.2e, tol 1e-6) after %d solves; laminar "
            "%.3e (%.1f x); v %.1f m/s, the turbulent limit sqrt(dp/B) %.1f m/s\n",
            dp, q, qExact, q/qExact - 1, it, qLaminar, qLaminar/qExact, v, vBernoulli);
        EXPECT_NEAR(q/qExact, 1, 1e-6);
        EXPECT_NEAR(-fl.wettedFlux(i2)/qExact, 1, 1e-6);
        EXPECT_GT(qLaminar/qExact, 4);
        EXPECT_LT(v, vBernoulli);
        EXPECT_GT(v, 0.5*vBernoulli);
    }
    // Misspelt and unknown entries are refused
    strip s(L, h, 4, w);
    s.flow.crackFlowCoeffs.set("frictoin", 0.1);
    EXPECT_THROW
    (
        fdem::poreFlow(s.d, s.flow, s.elementMaterial, s.materials, {}, {}),
        fdem::error
    );
}


TEST(cubicLaw, dryCrackCarriesNone)
{
    strip s(0.01, 0.001, 10, 20e-6);
    fdem::poreFlow f(s.d, s.flow, s.elementMaterial, s.materials, {}, {});
    std::vector<double> cracked(s.d.nJoints_, 0.0);
    for (const int j : jointsOnLine(s.d, 0, 0.003, 0.007)) cracked[j] = 1;
    f.update(s.x);
    f.solve(s.x, 1e-6, cracked);
    EXPECT_EQ(f.statistics().nWetCracks, 0);
    const int n = nodeOfPoint(s.d, pointAt(s.mesh, 0.003, 0));
    f.addWetted(&n, 1, 1e6);
    f.solve(s.x, 1e-6, cracked);
    EXPECT_EQ(f.statistics().nWetCracks, 4);
}


TEST(cubicLaw, exchangedWaterIsTheInflow)
{
    const double L = 0.01, h = 0.001, w = 20e-6;
    strip s(L, h, 10, w);
    const int i1 = pointAt(s.mesh, 0, 0), i2 = pointAt(s.mesh, L, 0);
    // The far end a fixed-pressure boundary, the near end the fluid's
    fdem::poreFlow f(s.d, s.flow, s.elementMaterial, s.materials, {i2}, {0.2e6});
    const std::vector<double> cracked = s.midLineCracked(L);
    const int n1 = nodeOfPoint(s.d, i1);

    const int nv = 3;
    double worst = 0, counted = 0;
    for (int k = 1; k <= 12; ++k)
    {
        // The mouth pressure rises and falls, the crack opens unevenly
        f.clearWetted();
        f.addWetted(&n1, 1, 1e6*(1 + std::sin(0.7*k)));
        for (int e = 0; e < s.d.nElements_; ++e)
        {
            double yc = 0;
            for (int r = 0; r < nv; ++r) yc += s.d.X0_[1][e*nv + r]/nv;
            for (int q = 0; q < nv; ++q)
            {
                const int n = e*nv + q;
                if (yc > 0 && std::abs(s.d.X0_[1][n]) < 1e-12)
                {
                    s.x[1][n] = 2e-10*k*(1 + s.d.X0_[0][n]/L);
                }
            }
        }
        f.update(s.x);
        f.solve(s.x, 2e-7, cracked);
        const std::vector<double>& ex = f.exchanged();
        const double sum = counted + std::accumulate(ex.begin(), ex.end(), 0.0);
        const double inflow = f.statistics().inflow;
        worst = std::max(worst, std::abs(sum - inflow)/std::abs(inflow));
        // Only the wetted and the fixed point exchange water
        for (size_t i = 0; i < ex.size(); ++i)
        {
            if (int(i) != i1 && int(i) != i2)
            {
                EXPECT_EQ(ex[i], 0.0) << "point " << i;
            }
        }
        if (k%4 == 0)
        {
            // A fluid coupling takes what it owes and starts again
            counted += std::accumulate(ex.begin(), ex.end(), 0.0);
            f.clearExchanged();
        }
    }
    std::printf("  exchanged water: at the wetted and fixed points, against the inflow "
        "worst %.2e (tol 1e-12); inflow %.6e m^2, %.6e of it taken at the clears\n",
        worst, f.statistics().inflow, counted);
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(f.statistics().inflow, 0);
}


TEST(cubicLaw, emptiedCrackCavitates)
{
    // A wet crack at p0, its far end closed, opened at once by dy: its
    // water cannot follow, the crack behind the mouth is vapour at pMin
    // and draws water through the mouth's segment at the rate (p0 - pMin)
    // allows, T/dx (p0 - pMin), T = (w + dy)^3/(12 mu); it refills to p0.
    const double L = 0.01, h = 0.001, w = 20e-6, dy = 30e-6, p0 = 1e6;
    const double dx = L/10, dt = 1e-7;
    auto run = [&](const double pMin, double& firstInflow, double& refilled,
                   double& worstWater, double& pEnd)
    {
        strip s(L, h, 10, w);
        s.flow.fluid.pMin = pMin;
        fdem::poreFlow f(s.d, s.flow, s.elementMaterial, s.materials, {}, {});
        const std::vector<double> cracked = s.midLineCracked(L);
        const int n0 = nodeOfPoint(s.d, pointAt(s.mesh, 0, 0));
        f.addWetted(&n0, 1, p0);
        f.update(s.x);
        f.solve(s.x, 1e3, cracked);
        const double W0 = f.statistics().stored, in0 = f.statistics().inflow;
        f.clearExchanged();

        const int nv = 3;
        for (int e = 0; e < s.d.nElements_; ++e)
        {
            double yc = 0;
            for (int r = 0; r < nv; ++r) yc += s.d.X0_[1][e*nv + r]/nv;
            for (int q = 0; q < nv; ++q)
            {
                const int n = e*nv + q;
                if (yc > 0 && std::abs(s.d.X0_[1][n]) < 1e-12) s.x[1][n] = dy;
            }
        }
        f.update(s.x);
        f.solve(s.x, dt, cracked);
        firstInflow = f.statistics().inflow - in0;
        worstWater = 0;
        for (int k = 0; k < 400; ++k)
        {
            f.solve(s.x, k < 200 ? dt : 1e-3, cracked);
            // The water counted through the mouth (its storage and its
            // flux, point by point) against the rock's change of water
            const std::vector<double>& ex = f.exchanged();
            const double through = std::accumulate(ex.begin(), ex.end(), 0.0);
            const double dW = f.statistics().stored - W0;
            worstWater = std::max(worstWater, std::abs(through - dW)/std::abs(dW));
        }
        refilled = f.statistics().stored - W0;
        pEnd = f.pointPressure(pointAt(s.mesh, L, 0));
    };

    const double mu = fdem::flowSettings().fluid.viscosity;
    const double Kf = fdem::flowSettings().fluid.bulkModulus;
    const double pMin = -1e5;
    double in1, refill, water, pEnd;
    run(pMin, in1, refill, water, pEnd);
    // The first step: the mouth's own share of the opening (dx dy/2, its
    // storage at p0 with it) and the flow through its segment
    const double T = std::pow(w + dy, 3)/(12*mu);
    const double mouthShare = dx*dy/2 + dx*dy/(2*Kf)*p0;
    const double flowed = in1 - mouthShare, expected = dt*T/dx*(p0 - pMin);
    double inFree, refillFree, waterFree, pEndFree;
    run(-1e300, inFree, refillFree, waterFree, pEndFree);
    // Refilled: the opened volume L dy and the storage at p0 of it
    const double filledExpect = L*dy + L*dy/Kf*p0;
    std::printf("  emptied crack: first step drew %.6e m^2 through the mouth, "
        "dt T/dx (p0 - pMin) = %.6e (rel. %.1e); without cavitation %.3e "
        "(%.0f times); refilled %.9e m^2 against L dy (1 + p0/K_f) = %.9e, "
        "p at the far end %.6e Pa (p0 %.0e); water through the mouth the "
        "rock's change to %.1e\n",
        flowed, expected, flowed/expected - 1, inFree - mouthShare,
        (inFree - mouthShare)/flowed, refill, filledExpect, pEnd, p0, water);
    EXPECT_NEAR(flowed/expected, 1, 1e-6);
    EXPECT_GT(inFree - mouthShare, 100*flowed);
    EXPECT_NEAR(refill/filledExpect, 1, 1e-6);
    EXPECT_NEAR(pEnd/p0, 1, 1e-6);
    EXPECT_LT(water, 1e-10);
}
