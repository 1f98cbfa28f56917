/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Description
    The run-time selection shared by the core's model families (joint law,
    contact, pore pressure): a family keeps a name -> constructor map, and
    newModel() builds the named model or throws fdem::error listing the
    names allowed, and refuses a coefficient the model did not ask for
    (a misspelt optional entry is an error, not its default). The core's counterpart of OpenFOAM's
    runTimeSelectionTable.

Usage
    \code
    std::unique_ptr<jointLaw> jointLaw::New(type, coeffs)
    {
        return newModel<jointLaw>(registry(), "joint law (entry 'model')", type, coeffs);
    }
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_modelRegistry_H
#define fdem_modelRegistry_H

#include "error.H"
#include "modelCoeffs.H"

#include <map>
#include <memory>
#include <string>

namespace fdem
{

//- Build model 'type' of a family from its registry; extra names (e.g. a
//  "none" handled by the caller) are listed among the allowed ones
template<class Model, class Registry>
std::unique_ptr<Model> newModel
(
    const Registry& registry,
    const std::string& family,
    const std::string& type,
    const modelCoeffs& coeffs,
    const std::string& extraAllowed = ""
)
{
    const auto it = registry.find(type);
    if (it == registry.end())
    {
        std::string allowed = extraAllowed;
        for (const auto& r : registry)
        {
            allowed += (allowed.empty() ? "" : " ") + r.first;
        }
        throw error(msg(family, " '", type, "': allowed (", allowed, ")"));
    }
    std::unique_ptr<Model> model = it->second(coeffs);
    coeffs.checkAllAsked(family + " '" + type + "'");
    return model;
}

} // End namespace fdem

#endif
