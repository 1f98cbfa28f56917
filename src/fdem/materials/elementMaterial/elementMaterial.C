/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "elementMaterial.H"

std::unique_ptr<fdem::elementMaterial> fdem::elementMaterial::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    return newModel<elementMaterial>
    (
        registry(), "element material (entry 'model')", type, coeffs
    );
}
