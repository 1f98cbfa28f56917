/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "cohesiveJoint.H"
#include "error.H"

namespace
{

fdem::jointLaw::addToRegistry addCohesive
(
    "cohesive",
    [](const fdem::modelCoeffs& c) -> std::unique_ptr<fdem::jointLaw>
    {
        return std::unique_ptr<fdem::jointLaw>(new fdem::cohesiveJoint(c));
    }
);

} // End anonymous namespace


double fdem::cohesiveJoint::integral(const softeningCurve curve)
{
    const int n = 4000;
    const double dx = 1.0/n;
    double s = z(curve, 0) + z(curve, 1);
    for (int i = 1; i < n; ++i)
    {
        s += (i % 2 ? 4 : 2)*z(curve, i*dx);
    }
    return s*dx/3;
}


fdem::cohesiveJoint::cohesiveJoint(const modelCoeffs& c)
:
    kn_(c.get("kn", 0, modelCoeffs::above)),
    kt_(c.getOrDefault("kt", -1)),
    ft_(c.get("ft", 0, modelCoeffs::above)),
    c_(c.get("c", 0, modelCoeffs::above)),
    tanPhi_(0),
    GI_(c.get("GI", 0, modelCoeffs::above)),
    GII_(c.get("GII", 0, modelCoeffs::above)),
    curve_(softeningCurve::munjiza),
    Iz_(0),
    modeThreshold_(c.getOrDefault("modeThreshold", 0.1, 0, modelCoeffs::above))
{
    if (!std::isfinite(kt_))
    {
        throw error(msg("entry 'kt' = ", kt_, " in ", c.name(),
            ": allowed >= 0 [Pa], or < 0 for kt = kn"));
    }
    if (kt_ < 0) kt_ = kn_;
    if (!(kt_ > 0))
    {
        throw error(msg("entry 'kt' = ", kt_, " in ", c.name(),
            ": allowed > 0 [Pa] for a cohesive joint, or < 0 for kt = kn"));
    }
    if (c.found("phi") && c.found("kMu"))
    {
        throw error(msg("entries 'phi' and 'kMu' both given in ", c.name(),
            ": allowed one of them (kMu = tan(phi))"));
    }
    if (c.found("phi"))
    {
        const double phi = c.get("phi");
        if (!(phi >= 0 && phi < 90))
        {
            throw error(msg("entry 'phi' = ", phi, " in ", c.name(),
                ": allowed 0 <= phi < 90 [deg]"));
        }
        tanPhi_ = std::tan(phi*3.14159265358979323846/180);
    }
    else
    {
        tanPhi_ = c.getOrDefault("kMu", 0, 0, modelCoeffs::atLeast);
    }
    if (!(modeThreshold_ < 0.5))
    {
        throw error(msg("entry 'modeThreshold' = ", modeThreshold_, " in ",
            c.name(), ": allowed 0 < modeThreshold < 0.5"));
    }
    const std::string w = c.getWordOrDefault("softening", "munjiza");
    if (w == "munjiza") curve_ = softeningCurve::munjiza;
    else if (w == "linear") curve_ = softeningCurve::linear;
    else
    {
        throw error(msg("entry 'softening' = '", w, "' in ", c.name(),
            ": allowed (munjiza linear)"));
    }
    Iz_ = integral(curve_);
    for (const auto& e : c.scalars())
    {
        if (!std::isfinite(e.second))
        {
            throw error(msg("entry '", e.first, "' = ", e.second, " in ",
                c.name(), ": allowed finite values"));
        }
    }
}


void fdem::cohesiveJoint::checkJointSize(const double h) const
{
    const double eI = 0.5*ft_*ft_*h/kn_;
    if (!(GI_ > eI))
    {
        throw error(msg("cohesive joint: GI = ", GI_, " J/m^2 is not above "
            "the elastic energy at the peak ft^2 h/(2 kn) = ", eI, " J/m^2 "
            "of a joint of size h = ", h, " m (ft = ", ft_, " Pa, kn = ", kn_,
            " Pa): allowed GI > ft^2 h/(2 kn); raise kn or refine the mesh"));
    }
    const double eII = 0.5*c_*c_*h/kt_;
    if (!(GII_ > eII))
    {
        throw error(msg("cohesive joint: GII = ", GII_, " J/m^2 is not above"
            " the elastic energy at the peak c^2 h/(2 kt) = ", eII, " J/m^2 "
            "of a joint of size h = ", h, " m (c = ", c_, " Pa, kt = ", kt_,
            " Pa): allowed GII > c^2 h/(2 kt); raise kt or refine the mesh"));
    }
}
