/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "stVenantKirchhoff.H"

namespace
{
fdem::elementMaterial::addToRegistry addStVenantKirchhoff
(
    "stVenantKirchhoff",
    [](const fdem::modelCoeffs&) -> std::unique_ptr<fdem::elementMaterial>
    {
        return std::unique_ptr<fdem::elementMaterial>
        (
            new fdem::stVenantKirchhoff()
        );
    }
);
} // End anonymous namespace
