/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    A crack held open by its water (crack flow, cubicLaw): Sneddon's
    pressurised crack. A plane-strain square of side 10 a with a straight
    crack of length 2 a along its middle (broken joints), its centre point
    wetted at a pressure p (as a fluid would, every step), relaxed by mass
    damping. The water fills the crack (its residual aperture conducts)
    and pushes its faces apart; Sneddon's solution for a crack in an
    infinite plane,

        w(x) = 4 p (1 - nu^2)/E sqrt(a^2 - x^2),
        V    = 2 pi p a^2 (1 - nu^2)/E        (per metre),

    is met by the crack volume within 10 % with a/h = 5 elements along
    the half-crack (measured: 0.906, 0.915, 0.998 of it with a/h = 4, 5,
    8, relaxed over 10 or 20 L/c alike; the finite plate of 10 a adds
    sec(pi/10)^(1/2) - 1 = 2.5 % of opening). At rest the elastic energy
    is p V/2 (Clapeyron: the crack water's push is the load) within 1 %,
    and the energy balance, the water's work booked, closes within 1 % of
    that work (which is below p V: the pressure lags the opening while
    the crack fills). The water's own books (fdem::poreFlow waterEnergy:
    stored - the work that came in + the flow's dissipation + its work
    on the solid) fall, no energy made (measured -17 % of what came in:
    the implicit flow's and the mouth's damping).

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

struct sneddonResult
{
    double V, Vs, waterWork, pV, balance, elastic, dissipated;
    double waterEnergy, waterIn, flowDissipation;
    int nWet, nCrack;
};

//- The pressurised crack with nPerA elements along its half-length a
sneddonResult pressurisedCrack(const int nPerA)
{
    const double a = 0.005, Lb = 10*a, p = 1e6;
    const double E = 20e9, nu = 0.25, rho = 2000;
    const int nx = 10*nPerA;
    const fdem::conformingMesh mesh =
        fdem::rectangleMesh(Lb, Lb, nx, nx, -0.5*Lb, -0.5*Lb);

    fdem::solidSettings set;
    fdem::materialSettings m;
    m.E = E; m.nu = nu; m.rho = rho;
    const double cP = std::sqrt(E/rho);
    m.massDamping = 2*cP/Lb;
    set.materials["solid"] = m;
    set.joints.kn = 100*E;
    set.flow.crackFlowModel = "cubicLaw";
    // An aperture that fills the crack at once (its water stiffness K_f/w
    // small against the joints')
    set.flow.crackFlowCoeffs.set("residualAperture", 1e-4);
    set.flow.crackFlowCoeffs.set("maxAperture", 1e-3);
    fdem::solid s(mesh, set);
    fdem::discretisation d(mesh);
    const std::vector<int> crack = jointsOnLine(d, 0, -a, a);
    for (const int j : crack) s.setJointBroken(j);

    const int nc = nodeOfPoint(d, pointAt(mesh, 0, 0));
    const double dt = s.stableTimeStep();
    const double tEnd = 10*Lb/cP;
    while (s.time() < tEnd)
    {
        s.clearWetted();
        s.addWetted(&nc, 1, p);
        s.step(dt);
    }

    // Crack volume from the pair openings
    double V = 0;
    for (const int j : crack)
    {
        for (int q = 0; q < 2; ++q)
        {
            const int na = d.jointNodes_[(j*2 + q)*2], nb = d.jointNodes_[(j*2 + q)*2 + 1];
            V += d.jointArea_[j]/2*(s.y()[nb] - s.y()[na]);
        }
    }
    const fdem::energies& e = s.energy();
    sneddonResult r;
    r.V = V;
    r.Vs = 2*pi*p*a*a*(1 - nu*nu)/E;
    r.waterWork = e.waterWork;
    r.pV = p*V;
    r.balance = e.balance();
    r.elastic = e.elastic();
    r.dissipated = e.dissipated;
    r.nWet = s.flowPtr()->statistics().nWetCracks;
    r.waterEnergy = s.flowPtr()->waterEnergy();
    r.waterIn = s.flowPtr()->waterEnergyIn();
    r.flowDissipation = s.flowPtr()->flowDissipation();
    r.nCrack = int(crack.size());
    return r;
}

} // End anonymous namespace


TEST(sneddon, pressurisedCrack2D)
{
    const sneddonResult r = pressurisedCrack(5);
    std::printf("  Sneddon (a/h = 5): crack volume %.5e m^2 against 2 pi p a^2 (1 - nu^2)/E = "
        "%.5e (rel. %.3f, tol 0.1); elastic %.5e J against p V/2 = %.5e (rel. %.2e, "
        "tol 0.01); water work %.5e J, dissipated %.5e J; balance %.2e J (%.2e of the "
        "water's work, tol 1 %%); %d of %d cracks wet\n",
        r.V, r.Vs, r.V/r.Vs - 1, r.elastic, 0.5*r.pV, r.elastic/(0.5*r.pV) - 1,
        r.waterWork, r.dissipated, r.balance, r.balance/r.waterWork, r.nWet, r.nCrack);
    const double books = r.waterEnergy - r.waterIn + r.flowDissipation + r.waterWork;
    std::printf("  the water's books: stored %.5e, in %.5e, dissipated %.5e, work %.5e: "
        "%.3e (%.2e of what came in)\n", r.waterEnergy, r.waterIn, r.flowDissipation,
        r.waterWork, books, books/r.waterIn);
    // The water's books fall (the implicit flow and the mouth's reset
    // damp): no energy is made
    EXPECT_LT(books, 1e-6*r.waterIn);
    EXPECT_EQ(r.nWet, r.nCrack);
    EXPECT_NEAR(r.V/r.Vs, 1, 0.1);
    EXPECT_NEAR(r.elastic/(0.5*r.pV), 1, 0.01);
    EXPECT_LT(std::abs(r.balance), 0.01*r.waterWork);
}

