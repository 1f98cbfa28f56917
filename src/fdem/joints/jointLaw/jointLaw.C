/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "jointLaw.H"
#include "error.H"
#include "modelRegistry.H"

std::unique_ptr<fdem::jointLaw> fdem::jointLaw::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    return newModel<jointLaw>
    (
        registry(), "joint law (entry 'model')", type, coeffs
    );
}
