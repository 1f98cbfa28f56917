/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "jointLaw.H"
#include "error.H"

std::map<std::string, fdem::jointLaw::constructor>&
fdem::jointLaw::registry()
{
    // Function-local static: safe against static-initialisation order
    static std::map<std::string, constructor> r;
    return r;
}


std::unique_ptr<fdem::jointLaw> fdem::jointLaw::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    const auto it = registry().find(type);
    if (it == registry().end())
    {
        std::string allowed;
        for (const auto& r : registry())
        {
            allowed += (allowed.empty() ? "" : " ") + r.first;
        }
        throw error(msg("joint law (entry 'model') '", type, "': allowed (",
            allowed, ")"));
    }
    return it->second(coeffs);
}
