/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::cubicLaw

Description
    Parallel-plate (cubic-law) flow along a crack, selected as "cubicLaw":

        w   = min(D w_res + max(delta_n, 0), w_max)     (conducts)
        q   = -(w^3/(12 mu)) grad p          (flow per unit width)
        w_s = min(w_res + max(delta_n, 0), w_max)       (holds water)

    w_res the residual hydraulic aperture: the conductive aperture of a
    broken crack whose faces touch (the roughness of a rock fracture;
    Lisjak et al. 2017 and Yan et al. 2016 take a residual aperture for
    the joints of hydraulic FDEM), w_max the aperture beyond which the
    crack is open water that the fluid mesh resolves (a cap that keeps
    w^3 and the linear system bounded). A damaged joint (0 < D < 1) is a
    process zone of microcracks: the share D of it has opened, and
    conducts as D w_res plus its opening (with the full w_res a crack
    just started carried 8 darcy's worth, and the water ran ahead of the
    damage through the whole rock). It holds the water of the full
    residual aperture (its storage w_s, and the stiffness K_f/w_res of
    its water in the stable step, stay bounded).

    Coefficients (cubicLawCoeffs): residualAperture [m] > 0 (required);
    maxAperture [m] > residualAperture (optional, default 1e-4).

SourceFiles
    cubicLaw.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_cubicLaw_H
#define fdem_cubicLaw_H

#include "crackFlowModel.H"

#include <algorithm>

namespace fdem
{

class cubicLaw final
:
    public crackFlowModel
{
    //- Residual and largest hydraulic aperture [m]
    double wRes_, wMax_;

public:

    explicit cubicLaw(const modelCoeffs& c);

    std::string type() const override { return "cubicLaw"; }

    double aperture(const double deltaN) const override
    {
        return std::min(wRes_ + std::max(deltaN, 0.0), wMax_);
    }

    double conductingAperture(const double deltaN, const double D) const override
    {
        const double d = D < 0 ? 0 : (D > 1 ? 1 : D);
        return std::min(d*wRes_ + std::max(deltaN, 0.0), wMax_);
    }

    double minAperture() const override { return wRes_; }

    double transmissivity(const double w, const double mu) const override
    {
        return w*w*w/(12*mu);
    }
};

} // End namespace fdem

#endif
