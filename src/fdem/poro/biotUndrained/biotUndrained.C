/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "biotUndrained.H"
#include "error.H"

#include <cmath>

namespace
{

fdem::poroModel::addToRegistry addBiotUndrained
(
    "biotUndrained",
    [](const fdem::modelCoeffs& c) -> std::unique_ptr<fdem::poroModel>
    {
        return std::unique_ptr<fdem::poroModel>(new fdem::biotUndrained(c));
    }
);

} // End anonymous namespace


fdem::biotUndrained::biotUndrained(const modelCoeffs& c)
:
    B_(c.get("B", 0, modelCoeffs::above)),
    nuU_(c.getOrDefault("nuU", -1)),
    p0_(c.getOrDefault("p0", 0)),
    pMin_(c.getOrDefault("pMin", -1e5)),
    name_(c.name())
{
    if (!(B_ <= 1))
    {
        throw error(msg("entry 'B' = ", B_, " in ", name_,
            ": allowed 0 < B <= 1"));
    }
    if (!std::isfinite(p0_) || !std::isfinite(nuU_))
    {
        throw error(msg("entries 'p0' = ", p0_, ", 'nuU' = ", nuU_, " in ",
            name_, ": allowed finite values"));
    }
    if (!(pMin_ < p0_))
    {
        throw error(msg("entry 'pMin' = ", pMin_, " in ", name_,
            ": allowed pMin < p0 = ", p0_, " (the pore water cavitates below"
            " pMin; default -1e5, vacuum at atmospheric ambient)"));
    }
}


fdem::poroConstants fdem::biotUndrained::constants
(
    const double E,
    const double nu,
    const std::string& material
) const
{
    const double nuU = nuU_ < 0 ? nu/0.6 : nuU_;
    if (!(nuU > nu && nuU < 0.5))
    {
        throw error(msg("material '", material, "' ", name_, " entry 'nuU'"
            " = ", nuU, nuU_ < 0 ? " (default nu/0.6)" : "", ": allowed nu = ",
            nu, " < nuU < 0.5", nuU_ < 0 ? "; give nuU explicitly" : ""));
    }
    const double G = E/(2*(1 + nu));
    const double K = E/(3*(1 - 2*nu));
    poroConstants p;
    p.B = B_;
    p.nuU = nuU;
    p.p0 = p0_;
    p.pMin = pMin_;
    p.Ku = 2*G*(1 + nuU)/(3*(1 - 2*nuU));
    p.alpha = 3*(nuU - nu)/(B_*(1 - 2*nu)*(1 + nuU));
    if (!(p.alpha <= 1))
    {
        throw error(msg("material '", material, "' ", name_, " entry 'B' = ",
            B_, ": gives Biot's alpha = ", p.alpha, " > 1 (eq. 10, nu = ", nu,
            ", nuU = ", nuU, "); allowed B >= ",
            3*(nuU - nu)/((1 - 2*nu)*(1 + nuU)), " (or a smaller nuU)"));
    }
    p.BKu = B_*p.Ku;
    p.M = (p.Ku - K)/(p.alpha*p.alpha);
    return p;
}
