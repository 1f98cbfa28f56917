/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::elementMaterial

Description
    Run-time selectable stress law of the elements (material entry
    'model'): the hyperelastic second Piola-Kirchhoff stress S(F) and its
    energy W(F) per reference volume, from the Lame constants of each
    material (fdem::materialConstants, from E and nu). What every law
    shares is the element kernel's: the in-situ pre-stress S0, viscous
    damping, the undrained pore term (fdem::simplexElement).

    The forces of a law's elements are the law's (forces()): a law derives
    from elementMaterialKernel<Law> (elementKernel.H), which runs the
    element kernel with the concrete law, so the stress is inlined in the
    loop and nothing is chosen by type at run time. One law object serves
    every material of its model (the laws' constants are the materials').

    Selection: elementMaterial::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones ("stVenantKirchhoff",
    "neoHookean").

Usage
    \code
    std::unique_ptr<fdem::elementMaterial> law =
        fdem::elementMaterial::New("neoHookean", fdem::modelCoeffs("neoHookeanCoeffs"));
    \endcode

SourceFiles
    elementMaterial.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_elementMaterial_H
#define fdem_elementMaterial_H

#include "modelCoeffs.H"
#include "modelRegistry.H"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{

struct elementKernelData;

//- A law's elements: element index[i] for i < n (index nullptr: the
//  elements 0 .. n-1)
struct elementList
{
    const int* index = nullptr;
    int n = 0;

    int operator[](const int i) const { return index ? index[i] : i; }
};


class elementMaterial
:
    public runTimeSelectable<elementMaterial>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<elementMaterial> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~elementMaterial() = default;

    //- Name of the law
    virtual std::string type() const = 0;

    //- Nodal forces of the listed elements (see elementForces); returns
    //  their elastic energy and damping power
    virtual std::array<double, 2> forces
    (
        int dim,
        const elementKernelData& in,
        const elementList& elements
    ) const = 0;

    //- Cauchy stress xx yy zz xy yz xz [Pa] of element e (total: with the
    //  pre-stress and the pore pressure; alphaDpDrained = alpha (p - p0)
    //  of a drained material)
    virtual void cauchy
    (
        int dim,
        const elementKernelData& in,
        int e,
        double alphaDpDrained,
        double sigma[6]
    ) const = 0;
};

} // End namespace fdem

#endif
