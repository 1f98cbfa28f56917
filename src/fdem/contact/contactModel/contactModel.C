/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "error.H"
#include "modelRegistry.H"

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
