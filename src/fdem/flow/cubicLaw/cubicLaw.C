/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "cubicLaw.H"
#include "error.H"
#include <cmath>

namespace
{

fdem::crackFlowModel::addToRegistry addCubicLaw
(
    "cubicLaw",
    [](const fdem::modelCoeffs& c) -> std::unique_ptr<fdem::crackFlowModel>
    {
        return std::unique_ptr<fdem::crackFlowModel>(new fdem::cubicLaw(c));
    }
);

} // End anonymous namespace


fdem::cubicLaw::cubicLaw(const modelCoeffs& c)
:
    wRes_(c.get("residualAperture", 0, modelCoeffs::above)),
    wMax_(c.getOrDefault("maxAperture", 1e-4)),
    friction_(c.getOrDefault("friction", 0, modelCoeffs::atLeast)),
    mouthLoss_(c.getOrDefault("mouthLoss", 0, modelCoeffs::atLeast))
{
    for (const auto& e : c.scalars())
    {
        if (!std::isfinite(e.second))
        {
            throw error(msg("entry '", e.first, "' = ", e.second, " in ",
                c.name(), ": allowed finite values"));
        }
    }
    if (!(wMax_ > wRes_))
    {
        throw error(msg("entry 'maxAperture' = ", wMax_, " in ", c.name(),
            ": allowed > residualAperture = ", wRes_));
    }
}


double fdem::cubicLaw::inertialShare
(
    const double w,
    const double G,
    const double L,
    const int nMouths,
    const double mu,
    const double rho
) const
{
    const double b =
        rho*(0.25*friction_/w + 0.5*nMouths*mouthLoss_/L);
    if (!(b > 0) || !(G > 0) || !(w > 0)) return 1;
    const double a = 12*mu/(w*w);
    return 2*a/(a + std::sqrt(a*a + 4*b*G));
}
