/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::jointLaw

Description
    Run-time selectable traction-separation law of the joint elements,
    evaluated per matched node pair (nodal quadrature). One law object
    holds the parameters of one joint class (grain-based model: one for
    intra-grain, one for inter-grain joints); the per-pair history (damage)
    lives in a jointPairState owned by the solid, touched by one thread
    only.

    Selection: jointLaw::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones ("elastic", "cohesive"). A
    model registers itself with a static addToRegistry object in its .C.

    Sign convention: opening delta = x_b - x_a, normal n from A to B,
    delta_n = delta.n > 0 is opening; traction t on side A is tension
    positive (t.n > 0 pulls A towards B).

Usage
    \code
    fdem::modelCoeffs c("cohesiveCoeffs");
    c.set("kn", 195e9); c.set("ft", 3.5e6); c.set("c", 17.5e6);
    c.set("phi", 23); c.set("GI", 8.2); c.set("GII", 171.7);
    std::unique_ptr<fdem::jointLaw> law = fdem::jointLaw::New("cohesive", c);
    \endcode

SourceFiles
    jointLaw.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointLaw_H
#define fdem_jointLaw_H

#include "modelCoeffs.H"
#include "modelRegistry.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fdem
{

//- History of one matched node pair (damage variables, irreversible)
struct jointPairState
{
    //- Largest combined damage D = sqrt(D_I^2 + D_II^2) reached [-];
    //  D >= 1: the pair (and so its joint) is broken
    double D = 0;

    //- Opening and slip parts D_I, D_II at the state where D was reached
    double DI = 0;
    double DII = 0;

    //- Plastic (frictional) slip vector [m], in the joint's plane, the
    //  accumulated plastic slip [m] and the joint's normal when sp was
    //  last updated (laws with elastoplastic shear: sp turns with it)
    double sp[3] = {0, 0, 0};
    double kappa = 0;
    double nSp[3] = {0, 0, 0};

    //- Length of the elastic slip at the last evaluation [m] (for the
    //  plastic work over a step)
    double seLast = 0;
};


//- Failure modes (the report's index; stored as signed char)
enum class failureMode : signed char
{
    intact = -1,
    tensile = 1,
    shear = 2,
    mixed = 3
};


class jointLaw
:
    public runTimeSelectable<jointLaw>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<jointLaw> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~jointLaw() = default;

    //- Name of the law
    virtual std::string type() const = 0;

    //- Traction t [Pa] on side A of a pair from the opening
    //  delta = x_b - x_a [m], the current unit normal n (A to B), the joint
    //  size h [m] and the pore-pressure shift alphaP = alpha p [Pa] (mean
    //  of the two elements; effective normal stress = sigma_n + alphaP,
    //  tension positive). Updates the pair history st; returns the stored
    //  energy per area [J/m^2] and sets dissipated [J/m^2] to the energy
    //  dissipated by damage growth in this evaluation.
    virtual double traction
    (
        const double delta[3],
        const double n[3],
        double h,
        double alphaP,
        jointPairState& st,
        double t[3],
        double& dissipated
    ) const = 0;

    //- Largest penalty [Pa], for the stable time step
    virtual double maxPenalty() const = 0;

    //- Stored energy per area [J/m^2] of the pair's compression (opening
    //  delta.n < 0): released, not as fracture, when the joint breaks
    //  closed (laws that can break)
    virtual double compressionEnergy
    (
        const double delta[3],
        const double n[3],
        double h
    ) const
    {
        return 0;
    }

    //- Whether the law can break a joint (has history)
    virtual bool canBreak() const { return false; }

    //- Failure mode of a pair broken with history st
    virtual failureMode mode(const jointPairState&) const
    {
        return failureMode::intact;
    }

    //- Check the law for a joint of size h [m]; throws fdem::error when
    //  the parameters are inadmissible for it (e.g. fracture energy below
    //  the elastic energy at the peak)
    virtual void checkJointSize(double h) const {}
};

} // End namespace fdem

#endif
