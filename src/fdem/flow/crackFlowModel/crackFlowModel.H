/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::crackFlowModel

Description
    Run-time selectable law of the water flow along a crack (a damaged or
    broken joint), used by fdem::poreFlow: the hydraulic aperture w of a
    joint from its normal opening, and the crack's transmissivity w^3/(12
    mu) for the flow along it. "none" (no crack flow) is handled by the
    caller; "cubicLaw" is the parallel-plate law of hydraulic fracturing
    in FDEM (Lisjak et al. 2017, Yan et al. 2016).

    Selection: crackFlowModel::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones and "none".

SourceFiles
    crackFlowModel.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_crackFlowModel_H
#define fdem_crackFlowModel_H

#include "modelCoeffs.H"
#include "modelRegistry.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fdem
{

class crackFlowModel
:
    public runTimeSelectable<crackFlowModel>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<crackFlowModel> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~crackFlowModel() = default;

    //- Name of the model
    virtual std::string type() const = 0;

    //- Aperture [m] of the water a crack of normal opening delta_n [m]
    //  holds (negative: closed, pressed together): its storage
    virtual double aperture(double deltaN) const = 0;

    //- Hydraulic aperture [m] that conducts along a crack of opening
    //  delta_n and damage D (1 broken): its transmissivity's
    virtual double conductingAperture(double deltaN, double D) const = 0;

    //- Smallest aperture [m] (a closed crack's): sets the stiffness of
    //  the crack water, K_f/w, for the stable time step
    virtual double minAperture() const = 0;

    //- Transmissivity [m^3/(Pa s)] of aperture w for a water of viscosity
    //  mu [Pa s]: flow per unit width q = -T grad p
    virtual double transmissivity(double w, double mu) const = 0;

    //- Whether the water's inertia resists (inertialShare below 1)
    virtual bool inertial() const { return false; }

    //- The share of transmissivity(w, mu) that conducts at the pressure
    //  gradient G [Pa/m] along a crack segment of length L [m] that meets
    //  nMouths mouths (its points on the open water), for a water of
    //  viscosity mu and density rho: below 1 where the water's inertia
    //  resists (1: the laminar law alone)
    virtual double inertialShare
    (
        double w,
        double G,
        double L,
        int nMouths,
        double mu,
        double rho
    ) const
    {
        (void)w; (void)G; (void)L; (void)nMouths; (void)mu; (void)rho;
        return 1;
    }
};

} // End namespace fdem

#endif
