/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "poroModel.H"
#include "error.H"
#include "modelRegistry.H"

namespace
{

fdem::poroModel::addToRegistry addNone
(
    "none",
    [](const fdem::modelCoeffs&) -> std::unique_ptr<fdem::poroModel>
    {
        return std::unique_ptr<fdem::poroModel>(new fdem::noPoro());
    }
);

} // End anonymous namespace


std::unique_ptr<fdem::poroModel> fdem::poroModel::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    return newModel<poroModel>(registry(), "poroModel", type, coeffs);
}


fdem::poroConstants fdem::biotFromSkempton
(
    const double E,
    const double nu,
    const double B,
    const double nuUGiven,
    const std::string& name,
    const std::string& material
)
{
    const double nuU = nuUGiven < 0 ? nu/0.6 : nuUGiven;
    if (!(nuU > nu && nuU < 0.5))
    {
        throw error(msg("material '", material, "' ", name, " entry 'nuU'"
            " = ", nuU, nuUGiven < 0 ? " (default nu/0.6)" : "",
            ": allowed nu = ", nu, " < nuU < 0.5",
            nuUGiven < 0 ? "; give nuU explicitly" : ""));
    }
    const double G = E/(2*(1 + nu));
    const double K = E/(3*(1 - 2*nu));
    poroConstants p;
    p.B = B;
    p.nuU = nuU;
    p.Ku = 2*G*(1 + nuU)/(3*(1 - 2*nuU));
    p.alpha = 3*(nuU - nu)/(B*(1 - 2*nu)*(1 + nuU));
    if (!(p.alpha <= 1))
    {
        throw error(msg("material '", material, "' ", name, " entry 'B' = ",
            B, ": gives Biot's alpha = ", p.alpha, " > 1 (eq. 10, nu = ", nu,
            ", nuU = ", nuU, "); allowed B >= ",
            3*(nuU - nu)/((1 - 2*nu)*(1 + nuU)), " (or a smaller nuU)"));
    }
    p.BKu = B*p.Ku;
    p.M = (p.Ku - K)/(p.alpha*p.alpha);
    return p;
}


fdem::poroConstants fdem::biotFromPorosity
(
    const double E,
    const double nu,
    const double phi,
    const double Ks,
    const double Kf,
    const std::string& name,
    const std::string& material
)
{
    const double G = E/(2*(1 + nu));
    const double K = E/(3*(1 - 2*nu));
    if (!(phi > 0 && phi < 1))
    {
        throw error(msg("material '", material, "' ", name,
            " entry 'porosity' = ", phi, ": allowed 0 < porosity < 1"));
    }
    poroConstants p;
    p.alpha = 1 - K/Ks;
    if (!(Ks > K) || !(p.alpha >= phi))
    {
        throw error(msg("material '", material, "' ", name, " entry 'Ks' = ",
            Ks, ": gives Biot's alpha = 1 - K/Ks = ", p.alpha, " (K = ", K,
            " Pa); allowed Ks >= K/(1 - porosity) = ", K/(1 - phi),
            " Pa (alpha >= porosity)"));
    }
    p.M = 1/(phi/Kf + (p.alpha - phi)/Ks);
    p.Ku = K + p.alpha*p.alpha*p.M;
    p.B = p.alpha*p.M/p.Ku;
    p.nuU = (3*p.Ku - 2*G)/(2*(3*p.Ku + G));
    p.BKu = p.alpha*p.M;
    return p;
}
