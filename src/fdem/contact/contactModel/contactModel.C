/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "error.H"
#include "modelRegistry.H"

std::map<std::string, fdem::contactModel::constructor>&
fdem::contactModel::registry()
{
    // Function-local static: safe against static-initialisation order
    static std::map<std::string, constructor> r;
    return r;
}


std::unique_ptr<fdem::contactModel> fdem::contactModel::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    return newModel<contactModel>
    (
        registry(), "contactModel", type, coeffs, "none"
    );
}
