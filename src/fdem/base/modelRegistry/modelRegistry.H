/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Description
    The run-time selection shared by the core's model families (joint law,
    contact, pore pressure, crack flow): a family derives from
    runTimeSelectable<Family>, which keeps its name -> constructor map and
    the addToRegistry object a model registers with; newModel() builds the
    named model or throws fdem::error listing the names allowed, and
    refuses a coefficient the model did not ask for (a misspelt optional
    entry is an error, not its default). The core's counterpart of
    OpenFOAM's runTimeSelectionTable.

Usage
    \code
    class jointLaw : public runTimeSelectable<jointLaw> { ... };

    // a model's .C
    static const jointLaw::addToRegistry add
    (
        "cohesive", [](const modelCoeffs& c) { return ...; }
    );

    std::unique_ptr<jointLaw> jointLaw::New(type, coeffs)
    {
        return newModel<jointLaw>
        (
            registry(), "joint law (entry 'model')", type, coeffs
        );
    }
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_modelRegistry_H
#define fdem_modelRegistry_H

#include "error.H"
#include "modelCoeffs.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fdem
{

//- A model family's registry: its models by name, each registered by one
//  static addToRegistry object in its own .C
template<class Model>
class runTimeSelectable
{
public:

    //- Constructor function of a model, by coefficients
    using constructor =
        std::function<std::unique_ptr<Model>(const modelCoeffs&)>;

    //- Registered models by name (a function-local static: safe against
    //  the static-initialisation order of the models' .C files)
    static std::map<std::string, constructor>& registry()
    {
        static std::map<std::string, constructor> r;
        return r;
    }

    //- Registers a model on construction (one static object per model)
    struct addToRegistry
    {
        addToRegistry(const std::string& name, constructor c)
        {
            registry()[name] = std::move(c);
        }
    };

protected:

    ~runTimeSelectable() = default;
};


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
