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

#include "jointKernel.H"
#include "solidSettings.H"

namespace fdem
{

class elasticJoint final
:
    public jointLawKernel<elasticJoint>
{
    //- Normal and tangential penalties [Pa]
    double kn_;
    double kt_;

public:

    //- From coefficients kn, kt; throws fdem::error on kn <= 0
    explicit elasticJoint(const modelCoeffs& c);

    //- From settings (kn, kt)
    explicit elasticJoint(const jointSettings& s);

    //- No history
    struct pairState {};
    static pairState stateOf(double*) { return {}; }
    static double damageOf(const pairState&) { return 0; }
    failureMode modeOf(const pairState&) const { return failureMode::intact; }

    std::string type() const override { return "elastic"; }

    //- Traction t [Pa] on side A from the opening delta [m], normal n,
    //  joint size h [m] (see jointLaw); returns the stored energy per
    //  area [J/m^2]
    double traction
    (
        const double delta[3],
        const double n[3],
        double h,
        double,
        pairState,
        double t[3],
        double& dissipated
    ) const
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

    double compressionEnergy(const double*, const double*, double) const
    {
        return 0;
    }

    void inSituOffset
    (
        const double t0[3],
        const double n[3],
        const double h,
        double offset[3],
        double& energy
    ) const override
    {
        // A joint without shear stiffness carries an in-situ shear with
        // the normal one's
        const double invKn = 1/kn_, invKt = kt_ > 0 ? 1/kt_ : invKn;
        penaltyInSituOffset(invKn, invKt, t0, n, h, offset, energy);
    }

    double maxPenalty() const override { return kn_ > kt_ ? kn_ : kt_; }

    double kn() const { return kn_; }
    double kt() const { return kt_; }
};

} // End namespace fdem

#endif
