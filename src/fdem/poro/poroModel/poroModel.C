/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "poroModel.H"
#include "error.H"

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


std::map<std::string, fdem::poroModel::constructor>&
fdem::poroModel::registry()
{
    static std::map<std::string, constructor> r;
    return r;
}


std::unique_ptr<fdem::poroModel> fdem::poroModel::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    const auto it = registry().find(type);
    if (it == registry().end())
    {
        std::string allowed;
        for (const auto& r : registry())
        {
            allowed += (allowed.empty() ? "" : " ") + r.first;
        }
        throw error(msg("poroModel '", type, "': allowed (", allowed, ")"));
    }
    return it->second(coeffs);
}
