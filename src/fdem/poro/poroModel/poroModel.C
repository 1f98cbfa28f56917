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
    return newModel<poroModel>(registry(), "poroModel", type, coeffs);
}
