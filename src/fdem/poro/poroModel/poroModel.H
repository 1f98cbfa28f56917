/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::poroModel

Description
    Run-time selectable pore-pressure model of a material: "none" (dry /
    drained: no pore pressure), "biotUndrained" (Biot, undrained, the
    report's eqs. (6)-(10)) or "biotDrained" (Biot with Darcy flow of the
    pore water, solved by fdem::poreFlow). A model turns its coefficients
    and the material's drained E, nu into the constants the element kernel
    uses (poroConstants): undrained, the pore pressure follows the volume
    change J = det F,
        p = p0 - B K_u ln J,
    and the total stress is the effective (drained elastic) stress minus
    alpha (p - p0) I (Kirchhoff; Cauchy divided by J). Drained, the fluid
    content zeta changes by flow too: p = p0 + M (zeta - alpha ln J), with
    Biot's modulus M = B K_u/alpha. Sign convention: stress tension
    positive, p > 0 compressive, so compression (J < 1) raises p.

    Selection: poroModel::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones.

SourceFiles
    poroModel.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_poroModel_H
#define fdem_poroModel_H

#include <cmath>
#include "modelCoeffs.H"
#include "modelRegistry.H"
#include "solidSettings.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fdem
{

//- Constants of the pore-pressure part of a material
struct poroConstants
{
    //- Biot's coefficient alpha [-] (0: no pore pressure)
    double alpha = 0;

    //- B K_u [Pa]: p = p0 - B K_u ln J
    double BKu = 0;

    //- Initial (back) pore pressure p0 [Pa], positive compressive
    double p0 = 0;

    //- Lowest pore pressure [Pa]: the pore water cavitates below it, so
    //  a dilation past p = pMin draws no more suction
    double pMin = -HUGE_VAL;

    //- ln J of the pore term: ln J, held at the cavitation strain
    //  (p0 - pMin)/(B K_u) beyond it
    double lnJPore(const double lnJ) const
    {
        const double lc = (p0 - pMin)/BKu;
        return lnJ > lc ? lc : lnJ;
    }

    //- Pore energy per reference volume, alpha B K_u (ln J)^2/2 up to the
    //  cavitation strain, linear (constant suction) beyond
    double energy(const double lnJ) const
    {
        const double l = lnJPore(lnJ);
        return alpha*BKu*(0.5*l*l + l*(lnJ - l));
    }

    //- Skempton's B, undrained Poisson's ratio, undrained bulk modulus
    //  K_u [Pa] and Biot modulus M [Pa] (K_u = K + alpha^2 M), for output
    double B = 0;
    double nuU = 0;
    double Ku = 0;
    double M = 0;

    //- Drained (biotDrained): the pressure comes from fdem::poreFlow,
    //  not from the element's own volume change
    bool drained = false;

    //- Intrinsic permeability [m^2] (biotDrained)
    double permeability = 0;

    //- Forchheimer's coefficient beta [1/m] (biotDrained; 0: Darcy)
    double forchheimer = 0;

    //- Whether the material has pore pressure
    bool active() const { return BKu > 0; }
};


//- Biot's constants from Skempton's B and the undrained Poisson's ratio
//  nuU (< 0: the report's nu/0.6), eqs. (9)-(10); 'name' (the model's
//  coefficients) and 'material' for the messages. Throws fdem::error on
//  an inadmissible nuU or an alpha above 1
poroConstants biotFromSkempton
(
    double E,
    double nu,
    double B,
    double nuU,
    const std::string& name,
    const std::string& material
);

//- Biot's constants from the porosity phi and the grain and fluid bulk
//  moduli (Biot-Gassmann): alpha = 1 - K/Ks, 1/M = phi/Kf + (alpha -
//  phi)/Ks, K_u = K + alpha^2 M, B = alpha M/K_u. Throws fdem::error
//  unless 0 < phi < 1 and alpha = 1 - K/Ks lies in [phi, 1)
poroConstants biotFromPorosity
(
    double E,
    double nu,
    double phi,
    double Ks,
    double Kf,
    const std::string& name,
    const std::string& material
);


class poroModel
:
    public runTimeSelectable<poroModel>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<poroModel> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~poroModel() = default;

    //- Name of the model
    virtual std::string type() const = 0;

    //- Constants for a material of drained E [Pa], nu, with pore water
    //  'fluid'; throws fdem::error naming the material and entry on
    //  inadmissible values
    virtual poroConstants constants
    (
        double E,
        double nu,
        const poreFluidSettings& fluid,
        const std::string& material
    ) const = 0;
};


//- "none": no pore pressure
class noPoro final
:
    public poroModel
{
public:

    std::string type() const override { return "none"; }

    poroConstants constants
    (
        double,
        double,
        const poreFluidSettings&,
        const std::string&
    ) const override
    {
        return poroConstants();
    }
};

} // End namespace fdem

#endif
