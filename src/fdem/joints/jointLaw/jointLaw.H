/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::jointLaw

Description
    Abstract traction-separation law of the joint elements, evaluated per
    matched node pair (nodal quadrature). A cohesive (fracture) law
    replaces elasticJoint later; it may keep per-pair history indexed by
    the pair index s, which is touched by one thread only.

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointLaw_H
#define fdem_jointLaw_H

#include <string>

namespace fdem
{

class jointLaw
{
public:

    virtual ~jointLaw() = default;

    //- Name of the law
    virtual std::string type() const = 0;

    //- Traction t [Pa] on side A of pair s (= joint*dim + p) from the
    //  opening delta = x_b - x_a [m], the current unit normal n (from A to
    //  B) and the joint size h [m]; returns the stored energy per area
    //  [J/m^2]
    virtual double traction
    (
        int s,
        const double delta[3],
        const double n[3],
        double h,
        double t[3]
    ) = 0;

    //- Largest penalty [Pa], for the stable time step
    virtual double maxPenalty() const = 0;
};

} // End namespace fdem

#endif
