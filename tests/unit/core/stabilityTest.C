/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Time-step stability:
      - the critical-step estimate (safetyFactor 1) is below the exact
        critical step 2/omega_max (power iteration on the linearised
        system) for 2D and 3D meshes with joints, kn/E = 1 and 100, and
        with viscous damping;
      - a run at the automatic step stays bounded;
      - a user step of twice the stable step throws fdem::error.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"
#include "error.H"

#include <gtest/gtest.h>

TEST(stability, estimateBelowExactCriticalStep)
{
    const double E = 1e9;
    for (int d = 2; d <= 3; ++d)
    {
        for (double r : {1.0, 100.0})
        {
            fdem::solidSettings set = fdemTest::settings(E, 0.3, 2000, r*E);
            set.safetyFactor = 1;
            fdem::conformingMesh m = d == 2
                ? fdem::rectangleMesh(1, 0.5, 6, 4)
                : fdem::boxMesh(1, 0.5, 0.5, 3, 2, 2);
            fdem::solid s(m, set);
            const double est = s.stableTimeStep();
            const double exact = fdemTest::criticalStep(s);
            std::printf("  %dD kn/E = %5g: estimate / exact critical step = %.3f\n",
                d, r, est/exact);
            EXPECT_LT(est, exact);
            EXPECT_GT(est, 0.2*exact);   // not uselessly small
        }
    }
}

TEST(stability, boundedAtAutomaticStepAndRefusesTwice)
{
    const double E = 1e9;
    fdem::solidSettings set = fdemTest::settings(E, 0.3, 2000, 100*E, 1e3, 0);
    set.boundaryConditions.push_back({"left", fdem::bcType::fixed});
    set.boundaryConditions.push_back({"right", fdem::bcType::velocity, {true, true, false}, {0.1, 0.05, 0}});
    fdem::solid s(fdem::rectangleMesh(1, 0.5, 8, 4), set);
    const double dt = s.stableTimeStep();
    for (int i = 0; i < 3000; ++i) s.step(dt);
    // Bounded: velocities of the order of the platen's, no blow-up
    const double vmax = fdemTest::maxSpeed(s);
    std::printf("  bounded: max |v| = %.3f m/s after 3000 steps (platen 0.112 m/s)\n", vmax);
    EXPECT_LT(vmax, 1.0);
    EXPECT_THROW(s.step(2*dt), fdem::error);
    EXPECT_THROW(s.step(-dt), fdem::error);
    EXPECT_NO_THROW(s.step(dt));
}

TEST(stability, invalidSettingsThrow)
{
    fdem::conformingMesh m = fdem::rectangleMesh(1, 1, 2, 2);
    fdem::solidSettings set = fdemTest::settings(1e9, 0.5, 1000, 1e10);
    EXPECT_THROW(fdem::solid(m, set), fdem::error);            // nu = 0.5
    set = fdemTest::settings(1e9, 0.3, 1000, 1e10);
    set.boundaryConditions.push_back({"nowhere", fdem::bcType::fixed});
    EXPECT_THROW(fdem::solid(m, set), fdem::error);            // unknown group
    EXPECT_THROW(fdem::bcTypeFromString("clamped"), fdem::error);
    set.boundaryConditions.clear();
    set.safetyFactor = 1.5;
    EXPECT_THROW(fdem::solid(m, set), fdem::error);

    // A fixed or velocity condition on no component of the mesh's space
    // (components (), or only z in 2D) holds nothing: refused with it
    set = fdemTest::settings(1e9, 0.3, 1000, 1e10);
    fdem::boundaryConditionSettings bc;
    bc.group = "bottom";
    bc.type = fdem::bcType::velocity;
    bc.components = {{false, false, true}};
    set.boundaryConditions = {bc};
    try
    {
        fdem::solid s(m, set);
        ADD_FAILURE() << "components (z) in 2D not refused";
    }
    catch (const fdem::error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("boundary condition on 'bottom' (velocity): entry "
            "'components' acts on no component of the 2D mesh: allowed one "
            "or more of x, y"), std::string::npos) << msg;
    }
    bc.components = {{false, true, false}};
    set.boundaryConditions = {bc};
    EXPECT_NO_THROW(fdem::solid(m, set));
}
