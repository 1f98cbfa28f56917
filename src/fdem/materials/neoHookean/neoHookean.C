/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "neoHookean.H"

namespace
{
fdem::elementMaterial::addToRegistry addNeoHookean
(
    "neoHookean",
    [](const fdem::modelCoeffs&) -> std::unique_ptr<fdem::elementMaterial>
    {
        return std::unique_ptr<fdem::elementMaterial>
        (
            new fdem::neoHookean()
        );
    }
);
} // End anonymous namespace
