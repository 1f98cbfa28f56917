/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "crackFlowModel.H"
#include "modelRegistry.H"

std::unique_ptr<fdem::crackFlowModel> fdem::crackFlowModel::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    return newModel<crackFlowModel>
    (
        registry(), "crackFlow model", type, coeffs, "none"
    );
}
