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

    The water's inertia (optional; off by default): the laminar law
    holds to a Reynolds number of a few tens in rough fractures
    (Zimmerman et al. 2004, Int. J. Rock Mech. Min. Sci. 41); beyond, the
    gradient grows with the square of the mean speed v = q/w, along the
    crack (Darcy-Weisbach, hydraulic diameter 2w) and at each mouth (a
    point on the open water) of a segment, K_m velocity heads spread over
    the segment's length L:
        -dp/ds = (12 mu/w^2) v + rho (f/(4 w) + n_m K_m/(2 L)) v^2
    f the friction factor of the fully rough turbulent regime, n_m the
    segment's mouths. Without it the cubic law let a 0.8 mm crack at
    10^8 Pa carry water at 10^6 m/s between two crack mouths (waterJet2D
    coarse, 113 us). Solved per segment for v at the gradient of the
    present pressures (lagged, Picard, as the matrix's Forchheimer term):
    the transmissivity's share 2a/(a + sqrt(a^2 + 4 b G)), a = 12 mu/w^2,
    b the inertial coefficient; its turbulent limit v = sqrt(G/b) is, at
    a short mouth segment, the Bernoulli speed sqrt(2 dp/(rho K_m)).
    Coefficients (cubicLawCoeffs): residualAperture [m] > 0 (required);
    maxAperture [m] > residualAperture (optional, default 1e-4);
    friction f >= 0 (optional, default 0; Louis 1969 for rough rock
    fractures: 0.08-0.4 at relative roughness 0.03-0.3); mouthLoss K_m >=
    0 (optional, default 0; water entering from the open water pays 1.5
    heads, one to accelerate it and half of one at the sharp entry,
    Idelchik 1986, water leaving a crack pays the one that accelerated
    it: 0.75-1.5 a mouth). Any other entry is refused.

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

    //- Turbulent friction factor, and velocity heads lost at a mouth
    double friction_, mouthLoss_;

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

    bool inertial() const override
    {
        return friction_ > 0 || mouthLoss_ > 0;
    }

    double inertialShare
    (
        double w,
        double G,
        double L,
        int nMouths,
        double mu,
        double rho
    ) const override;
};

} // End namespace fdem

#endif
