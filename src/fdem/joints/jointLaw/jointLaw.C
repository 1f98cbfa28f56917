/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "jointLaw.H"
#include "error.H"
#include "modelRegistry.H"

std::map<std::string, fdem::jointLaw::constructor>&
fdem::jointLaw::registry()
{
    // Function-local static: safe against static-initialisation order
    static std::map<std::string, constructor> r;
    return r;
}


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
