/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::elasticJoint

Description
    Elastic penalty joint (holds, never breaks), selected as "elastic":

        t = (k_n/h) delta_n n + (k_t/h) delta_t,
        delta_n = delta.n,  delta_t = delta - delta_n n

    k_n, k_t [Pa]; h = h_A + h_B, the sum of the two elements' altitudes
    onto the facet, i.e. Y-Geo's sigma = p delta/(2h) for elements of size
    h (delta_p = 2 h f_t / p).

    Coefficients: kn [Pa] > 0; kt [Pa] (optional; < 0 or absent: kt = kn).

SourceFiles
    elasticJoint.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_elasticJoint_H
#define fdem_elasticJoint_H

#include "jointLaw.H"
#include "solidSettings.H"

namespace fdem
{

class elasticJoint final
:
    public jointLaw
{
    //- Normal and tangential penalties [Pa]
    double kn_;
    double kt_;

public:

    //- From coefficients kn, kt; throws fdem::error on kn <= 0
    explicit elasticJoint(const modelCoeffs& c);

    //- From settings (kn, kt)
    explicit elasticJoint(const jointSettings& s);

    std::string type() const override { return "elastic"; }

    double traction
    (
        const double delta[3],
        const double n[3],
        double h,
        double,
        jointPairState&,
        double t[3],
        double& dissipated
    ) const override
    {
        const double dn = delta[0]*n[0] + delta[1]*n[1] + delta[2]*n[2];
        const double an = kn_/h, at = kt_/h;
        double et = 0;
        for (int i = 0; i < 3; ++i)
        {
            const double dt = delta[i] - dn*n[i];
            t[i] = an*dn*n[i] + at*dt;
            et += dt*dt;
        }
        dissipated = 0;
        return 0.5*(an*dn*dn + at*et);
    }

    double maxPenalty() const override { return kn_ > kt_ ? kn_ : kt_; }

    double kn() const { return kn_; }
    double kt() const { return kt_; }
};

} // End namespace fdem

#endif
