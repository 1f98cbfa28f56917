/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    The solid's restart state (solid::writeState / readState):
      - a free 2D block vibrating (first stretch mode), written after 500
        steps and read into a second solid built from the same mesh:
        after 500 more steps each, positions, velocities and the energy
        balance are the same to the bit;
      - a state cut short, a state of another mesh (7 x 6 instead of
        6 x 6 squares), and a state of other joint laws (elastic joints,
        no history, read by a run with cohesive ones), throw fdem::error
        saying so.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"
#include "error.H"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>

namespace
{

std::unique_ptr<fdem::solid> block(int nx)
{
    return std::unique_ptr<fdem::solid>
    (
        new fdem::solid
        (
            fdem::rectangleMesh(1, 1, nx, 6),
            fdemTest::settings(1e9, 0.25, 1000, 1e10, 0, 0)
        )
    );
}

void stretch(fdem::solid& s)
{
    const double pi = 3.14159265358979323846;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        s.vx()[n] = 0.1*std::cos(pi*s.X0()[n]);
        s.vy()[n] = 0.05*std::cos(pi*s.Y0()[n]);
    }
}

} // End anonymous namespace


TEST(restartState, continuesToTheBit)
{
    std::unique_ptr<fdem::solid> pa = block(6), pb = block(6);
    fdem::solid& a = *pa;
    fdem::solid& b = *pb;
    stretch(a);
    const double dt = a.stableTimeStep();
    for (int i = 0; i < 500; ++i) a.step(dt);
    std::stringstream state;
    a.writeState(state);

    b.readState(state, "test state");
    EXPECT_EQ(b.time(), a.time());
    EXPECT_EQ(b.nSteps(), a.nSteps());
    for (int i = 0; i < 500; ++i)
    {
        a.step(dt);
        b.step(dt);
    }
    int differ = 0;
    for (int n = 0; n < a.nNodes(); ++n)
    {
        differ += a.x()[n] != b.x()[n] || a.y()[n] != b.y()[n]
            || a.vx()[n] != b.vx()[n] || a.vy()[n] != b.vy()[n];
    }
    std::printf("  %d of %d nodes differ after 500 steps past the restart; "
        "balance %.17g vs %.17g\n", differ, a.nNodes(),
        a.energy().balance(), b.energy().balance());
    EXPECT_EQ(differ, 0);
    EXPECT_EQ(a.energy().balance(), b.energy().balance());
}


TEST(restartState, refusesCutShortAndOtherMesh)
{
    std::stringstream state;
    block(6)->writeState(state);
    const std::string full = state.str();

    std::stringstream cut(full.substr(0, full.size()/2));
    try
    {
        block(6)->readState(cut, "cut.state");
        ADD_FAILURE() << "a state cut short was read";
    }
    catch (const fdem::error& e)
    {
        EXPECT_NE(std::string(e.what()).find("ends early"), std::string::npos)
            << e.what();
    }

    std::stringstream other(full);
    try
    {
        block(7)->readState(other, "other.state");
        ADD_FAILURE() << "a state of another mesh was read";
    }
    catch (const fdem::error& e)
    {
        EXPECT_NE(std::string(e.what()).find("in this run"), std::string::npos)
            << e.what();
    }
}


TEST(restartState, refusesOtherJointLaws)
{
    std::stringstream state;
    block(6)->writeState(state);

    fdem::solidSettings set = fdemTest::settings(1e9, 0.25, 1000, 1e10, 0, 0);
    set.joints.model = "cohesive";
    set.joints.coeffs = fdem::modelCoeffs("cohesiveCoeffs");
    set.joints.coeffs.set("ft", 3.5e6);
    set.joints.coeffs.set("c", 17.5e6);
    set.joints.coeffs.set("GI", 1e4);       // above ft^2 h/(2 kn) = 204 J/m^2
    set.joints.coeffs.set("GII", 1e6);
    fdem::solid cohesive(fdem::rectangleMesh(1, 1, 6, 6), set);
    try
    {
        cohesive.readState(state, "elastic.state");
        ADD_FAILURE() << "a state of other joint laws was read";
    }
    catch (const fdem::error& e)
    {
        EXPECT_NE(std::string(e.what()).find("a state written with other "
            "joint laws"), std::string::npos) << e.what();
    }
}


// ************************************************************************* //
