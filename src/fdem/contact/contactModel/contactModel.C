/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "error.H"

std::map<std::string, fdem::contactModel::constructor>&
fdem::contactModel::registry()
{
    // Function-local static: safe against static-initialisation order
    static std::map<std::string, constructor> r;
    return r;
}


std::unique_ptr<fdem::contactModel> fdem::contactModel::New
(
    const std::string& type,
    const modelCoeffs& coeffs
)
{
    const auto it = registry().find(type);
    if (it == registry().end())
    {
        std::string allowed = "none";
        for (const auto& r : registry()) allowed += " " + r.first;
        throw error(msg("contactModel '", type, "': allowed (", allowed,
            ")"));
    }
    return it->second(coeffs);
}
