/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::materialConstants

Description
    The constants of one element material, as the element kernel uses
    them: the Lame constants of its stress law (fdem::elementMaterial,
    entry 'model': stVenantKirchhoff, neoHookean), viscous and mass
    damping, density, a pre-stress and the pore-pressure constants.

        sigma_visc = mu sym(L),  L = Fdot F^-1  (Cauchy)

    The in-situ stress S0 is a constant PK2 pre-stress added to the law's
    (energy S0:E, E the Green-Lagrange strain): it rotates with the body
    and keeps the law conservative.

    Pore pressure (src/fdem/poro, per material): the constants poro
    (alpha, B K_u, p0) of the selected poroModel; the element kernel adds
    the undrained pore term -alpha (p - p0) I, p = p0 - B K_u ln J, to the
    stress, and the P-wave modulus (stable step) becomes the undrained one,
    lambda + 2G + alpha B K_u = K_u + 4G/3.

\*---------------------------------------------------------------------------*/

#ifndef fdem_materialConstants_H
#define fdem_materialConstants_H

#include "solidSettings.H"
#include "poroModel.H"
#include "error.H"

#include <array>
#include <cmath>
#include <string>

namespace fdem
{

struct materialConstants
{
    //- Index of its stress law among the solid's (solid::stressLaws)
    int law = 0;

    //- Lame constants [Pa]
    double lambda = 0;
    double G = 0;

    //- Viscous damping coefficient [Pa s]
    double mu = 0;

    //- Mass damping [1/s]
    double alpha = 0;

    //- Density [kg/m^3]
    double rho = 0;

    //- Pre-stress xx yy zz xy yz xz [Pa]
    std::array<double, 6> S0{{0, 0, 0, 0, 0, 0}};

    //- Pore-pressure constants (inactive: none)
    poroConstants poro;

    //- P-wave modulus [Pa]: lambda + 2G, plus alpha B K_u undrained
    double pWaveModulus() const { return lambda + 2*G + poro.alpha*poro.BKu; }

    //- From settings; throws fdem::error naming the material and entry
    static materialConstants from
    (
        const materialSettings& m,
        const poreFluidSettings& fluid,
        const std::string& name
    )
    {
        auto check = [&](const char* entry, double v, bool ok, const char* allowed)
        {
            if (!ok || !std::isfinite(v))
            {
                throw error(msg("material '", name, "' entry '", entry,
                    "' = ", v, ": allowed ", allowed));
            }
        };
        check("E", m.E, m.E > 0, "> 0");
        check("nu", m.nu, m.nu > -1 && m.nu < 0.5, "-1 < nu < 0.5");
        check("rho", m.rho, m.rho > 0, "> 0");
        check("damping", m.damping, m.damping >= 0, ">= 0");
        check("massDamping", m.massDamping, m.massDamping >= 0, ">= 0");
        for (double s : m.initialStress)
        {
            check("initialStress", s, true, "finite values");
        }
        materialConstants c;
        c.lambda = m.E*m.nu/((1 + m.nu)*(1 - 2*m.nu));
        c.G = m.E/(2*(1 + m.nu));
        c.mu = m.damping;
        c.alpha = m.massDamping;
        c.rho = m.rho;
        c.S0 = m.initialStress;
        c.poro =
            poroModel::New(m.poroModel, m.poroCoeffs)->constants
            (
                m.E, m.nu, fluid, name
            );
        return c;
    }
};

} // End namespace fdem

#endif
