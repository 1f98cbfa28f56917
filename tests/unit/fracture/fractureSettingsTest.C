/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture and pore-pressure settings

Description
    Run-time selection and input checking: unknown joint law / poro model
    types list the allowed ones; invalid coefficients name the entry; the
    default class is used for both joint classes; the undrained P-wave
    modulus enters the stable step.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"
#include "jointLaw.H"
#include "poroModel.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const fdem::error& e) { return e.what(); }
    return "";
}

fdem::solidSettings baseSettings()
{
    fdem::solidSettings set;
    set.materials["solid"] = material(gildehaus::E, gildehaus::nu, gildehaus::rho);
    set.joints = cohesiveGildehaus(10*gildehaus::E);
    return set;
}

} // End anonymous namespace


TEST(fractureSettings, selectionAndErrors)
{
    fdem::modelCoeffs c("xCoeffs");
    const std::string e1 = errorOf([&]() { fdem::jointLaw::New("plastic", c); });
    EXPECT_NE(e1.find("cohesive"), std::string::npos) << e1;
    EXPECT_NE(e1.find("elastic"), std::string::npos) << e1;
    const std::string e2 = errorOf([&]() { fdem::poroModel::New("biot", c); });
    EXPECT_NE(e2.find("biotUndrained"), std::string::npos) << e2;
    EXPECT_NE(e2.find("none"), std::string::npos) << e2;

    const fdem::conformingMesh m = fdem::rectangleMesh(0.01, 0.01, 4, 4);
    fdem::solidSettings set = baseSettings();
    set.joints.coeffs.set("ft", -1);
    const std::string e3 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e3.find("'ft'"), std::string::npos) << e3;

    set = baseSettings();
    set.joints.coeffs.set("kMu", 0.4);
    const std::string e4 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e4.find("'kMu'"), std::string::npos) << e4;

    set = baseSettings();
    set.joints.coeffs.setWord("softening", "exponential");
    const std::string e5 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e5.find("munjiza linear"), std::string::npos) << e5;

    // A class by a phase no material has (a typo) names the phases there
    set = baseSettings();
    set.jointClasses.push_back
    (
        {
            "quartzFeldspar", fdem::jointClassSettings::selection::between,
            {"quartz", "feldspr"}, set.joints
        }
    );
    set.materials["solid"].phase = "quartz";
    const std::string e6 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e6.find("phase 'feldspr' is no material's"), std::string::npos) << e6;
    EXPECT_NE(e6.find("quartz"), std::string::npos) << e6;

    // nu = 0.35: default nu_u = nu/0.6 > 0.5
    set = baseSettings();
    set.materials["solid"].nu = 0.35;
    set.materials["solid"].poroModel = "biotUndrained";
    set.materials["solid"].poroCoeffs.set("B", 0.9);
    const std::string e7 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e7.find("'nuU'"), std::string::npos) << e7;

    // B too small: alpha > 1
    set = baseSettings();
    set.materials["solid"].poroModel = "biotUndrained";
    set.materials["solid"].poroCoeffs.set("B", 0.5);
    const std::string e8 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e8.find("alpha"), std::string::npos) << e8;

    // G_I below the elastic energy at the peak
    set = baseSettings();
    set.joints.kn = 1e6;
    const std::string e9 = errorOf([&]() { fdem::solid s(m, set); });
    EXPECT_NE(e9.find("GI"), std::string::npos) << e9;
    std::printf("  messages:\n    %s\n    %s\n    %s\n    %s\n", e1.c_str(), e2.c_str(),
        e7.c_str(), e8.c_str());
}


TEST(fractureSettings, classesAndStableStep)
{
    // Two groups: inter-grain joints along x = 0.005
    fdem::conformingMesh m = fdem::rectangleMesh(0.01, 0.01, 4, 4);
    for (int c = 0; c < m.nCells(); ++c)
    {
        double cx = 0;
        for (int k = 0; k < 3; ++k) cx += m.x[m.cells[c][k]]/3;
        m.cellGroup[c] = cx < 0.005 ? 1 : 2;
    }
    m.groupNames.erase({2, 1});
    fdem::solidSettings set = baseSettings();
    set.materials["1"] = set.materials["solid"];
    set.materials["2"] = set.materials["solid"];
    set.materials.erase("solid");
    fdem::solid s(m, set);
    EXPECT_EQ(s.joints().nInterGrain(), 4);
    EXPECT_EQ(s.joints().status(0), fdem::jointStatus::intact);

    // Undrained P-wave modulus in the stable step
    const double dt0 = s.stableTimeStep();
    for (auto& mm : set.materials)
    {
        mm.second.poroModel = "biotUndrained";
        mm.second.poroCoeffs.set("B", 0.9);
    }
    set.joints.kn = 1e3;           // elastic-free: joints negligible
    set.joints.model = "elastic";
    set.joints.coeffs = fdem::modelCoeffs("elasticCoeffs");
    fdem::solid sp(m, set);
    set.materials["1"].poroModel = "none";
    set.materials["2"].poroModel = "none";
    fdem::solid sd(m, set);
    const double nu = gildehaus::nu, nuU = nu/0.6, G = gildehaus::E/(2*(1 + nu));
    const double Md = 2*G*(1 - nu)/(1 - 2*nu), Mu = 2*G*(1 - nuU)/(1 - 2*nuU);
    const double ratio = sd.stableTimeStep()/sp.stableTimeStep();
    std::printf("  stable step drained/undrained %.5f vs sqrt(M_u/M) = %.5f (dt cohesive %.3e s)\n",
        ratio, std::sqrt(Mu/Md), dt0);
    EXPECT_NEAR(ratio, std::sqrt(Mu/Md), 1e-3);
}


// An in-situ stress the cohesive joints cannot carry is refused with its
// numbers (Gildehaus: ft 3.5 MPa, c 17.5 MPa, phi 23 deg): a confined
// state inside the envelope is taken; a tension of 4 MPa (> ft) and a
// uniaxial compression of 100 MPa (tau 50 MPa on the 45-degree plane
// against c + 50 tan(23 deg) = 38.7 MPa) are not; elastic joints carry
// anything
TEST(fractureSettings, initialStressBeyondTheEnvelopeRefused)
{
    using namespace fdemTest;
    auto build = [](const std::array<double, 6>& s0, const std::string& law)
    {
        fdem::solidSettings set;
        fdem::materialSettings m = material(gildehaus::E, gildehaus::nu, gildehaus::rho);
        m.initialStress = s0;
        set.materials["solid"] = m;
        set.joints = cohesiveGildehaus(20*gildehaus::E);
        if (law == "elastic")
        {
            set.joints.model = "elastic";
            set.joints.coeffs = fdem::modelCoeffs("elasticCoeffs");
        }
        fdem::solid s(twoTriangles(1e-3, 5e-4), set);
        return s.nElements();
    };
    EXPECT_EQ(build({{-5e6, -0.1e6, -5e6, 0, 0, 0}}, "cohesive"), 2);
    for (const auto& s0 :
        {std::array<double, 6>{{4e6, 0, 0, 0, 0, 0}},
         std::array<double, 6>{{-100e6, 0, 0, 0, 0, 0}}})
    {
        try
        {
            build(s0, "cohesive");
            ADD_FAILURE() << "initialStress (" << s0[0] << ", ...) not refused";
        }
        catch (const fdem::error& e)
        {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("material 'solid': entry 'initialStress'"), std::string::npos) << msg;
            EXPECT_NE(msg.find("beyond the joints' strength"), std::string::npos) << msg;
            EXPECT_NE(msg.find("ft = 3500000"), std::string::npos) << msg;
        }
    }
    EXPECT_EQ(build({{-100e6, 0, 0, 0, 0, 0}}, "elastic"), 2);
}


// A value of the wrong type in a Coeffs dictionary is an error naming it,
// not the default and not "missing": a word for a number (required ft,
// optional modeThreshold) and a number for a word (softening); a
// misspelt optional entry (modeTreshold) is refused naming the allowed
TEST(fractureSettings, wrongTypeInCoeffsRefused)
{
    using namespace fdemTest;
    auto message = [](fdem::jointSettings j)
    {
        fdem::solidSettings set;
        set.materials["solid"] = material(gildehaus::E, gildehaus::nu, gildehaus::rho);
        set.joints = j;
        try
        {
            fdem::solid s(twoTriangles(1e-3, 5e-4), set);
        }
        catch (const fdem::error& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    fdem::jointSettings j = cohesiveGildehaus(20*gildehaus::E);
    fdem::modelCoeffs c("cohesiveCoeffs");
    for (const auto& s : j.coeffs.scalars()) if (s.first != "ft") c.set(s.first, s.second);
    c.setWord("softening", "munjiza");
    c.setWord("ft", "high");
    fdem::jointSettings a = j;
    a.coeffs = c;
    std::string m = message(a);
    EXPECT_NE(m.find("entry 'ft' = high in cohesiveCoeffs: allowed a number"), std::string::npos) << m;

    fdem::jointSettings b = j;
    b.coeffs.set("softening", 2);
    b.coeffs = [&]() { fdem::modelCoeffs d("cohesiveCoeffs");
        for (const auto& s : j.coeffs.scalars()) d.set(s.first, s.second);
        d.set("softening", 2); return d; }();
    m = message(b);
    EXPECT_NE(m.find("entry 'softening' = 2 in cohesiveCoeffs: allowed a word"), std::string::npos) << m;

    fdem::jointSettings o = j;
    o.coeffs.setWord("modeThreshold", "half");
    m = message(o);
    EXPECT_NE(m.find("entry 'modeThreshold' = half in cohesiveCoeffs: allowed a number"), std::string::npos) << m;

    // A misspelt optional entry is refused, not its default taken
    fdem::jointSettings t = j;
    t.coeffs.set("modeTreshold", 0.2);
    m = message(t);
    EXPECT_NE(m.find("unknown entry 'modeTreshold' in cohesiveCoeffs"), std::string::npos) << m;
    EXPECT_NE(m.find("modeThreshold"), std::string::npos) << m;   // allowed
}
