/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "elasticJoint.H"
#include "error.H"

#include <cmath>

namespace
{

fdem::jointLaw::addToRegistry addElastic
(
    "elastic",
    [](const fdem::modelCoeffs& c) -> std::unique_ptr<fdem::jointLaw>
    {
        return std::unique_ptr<fdem::jointLaw>(new fdem::elasticJoint(c));
    }
);

} // End anonymous namespace


fdem::elasticJoint::elasticJoint(const modelCoeffs& c)
:
    kn_(c.getOrDefault("kn", 0)),
    kt_(c.getOrDefault("kt", -1))
{
    if (!(kn_ > 0) || !std::isfinite(kn_))
    {
        throw error(msg("joints entry 'kn' = ", kn_, ": allowed > 0 [Pa]"));
    }
    if (!std::isfinite(kt_))
    {
        throw error(msg("joints entry 'kt' = ", kt_,
            ": allowed >= 0 [Pa], or < 0 for kt = kn"));
    }
    if (kt_ < 0) kt_ = kn_;
}


fdem::elasticJoint::elasticJoint(const jointSettings& s)
:
    elasticJoint
    (
        [&]()
        {
            modelCoeffs c("elasticCoeffs");
            c.set("kn", s.kn);
            c.set("kt", s.kt);
            return c;
        }()
    )
{}
