/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "elasticJoint.H"
#include "error.H"

#include <cmath>

fdem::elasticJoint::elasticJoint(const jointSettings& s)
:
    kn_(s.kn),
    kt_(s.kt < 0 ? s.kn : s.kt)
{
    if (!(kn_ > 0) || !std::isfinite(kn_))
    {
        throw error(msg("joints entry 'kn' = ", s.kn, ": allowed > 0 [Pa]"));
    }
    if (!std::isfinite(kt_))
    {
        throw error(msg("joints entry 'kt' = ", s.kt,
            ": allowed >= 0 [Pa], or < 0 for kt = kn"));
    }
}
