/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::contactModel

Description
    Run-time selectable contact interaction of one pair of elements
    (triangles in 2D, tetrahedra in 3D): given the current positions,
    velocities and masses of the 2(dim+1) nodes and which faces of each
    element are free (exposed: no joint, or a broken one), it returns the
    nodal forces on both elements, the stored (penalty) energy, the
    friction power and its per-pair history (friction stick), updated. The pair kernel writes only its own output, so the
    caller may evaluate pairs in parallel.

    Selection: contactModel::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones. A model registers itself with
    a static addToRegistry object in its .C file.

Usage
    \code
    fdem::modelCoeffs c("penaltyCoeffs");
    c.set("kc", 415.5e9);
    c.set("friction", 0.6);
    std::unique_ptr<fdem::contactModel> m = fdem::contactModel::New("penalty", c);
    \endcode

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_contactModel_H
#define fdem_contactModel_H

#include "modelCoeffs.H"
#include "modelRegistry.H"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace fdem
{

//- Input of one pair evaluation (element a and element b)
struct contactPairInput
{
    //- Current node positions [m] (z = 0 in 2D), velocities at the last
    //  mid-step [m/s], nodal masses [kg]; dim+1 nodes used
    double xa[4][3], xb[4][3];
    double va[4][3], vb[4][3];
    double ma[4], mb[4];

    //- Face f (opposite vertex f) of the element is free (exposed)
    bool freeA[4], freeB[4];

    //- Time step [s] (friction regularisation)
    double dt;

    //- Per-pair model state (friction: tangential stick displacement of
    //  face f of side s, component c), from the last step; zero for a new
    //  pair
    double history[2][4][3];
};


//- Output of one pair evaluation
struct contactPairOutput
{
    //- Nodal forces [N] (N/m in 2D) on the nodes of a and of b
    double fa[4][3], fb[4][3];

    //- Stored penalty energy [J] and friction dissipation power [W]
    double energy;
    double frictionPower;

    //- Any force at all (the elements overlap)
    bool touching;

    //- Updated per-pair state
    double history[2][4][3];
};


class contactModel
:
    public runTimeSelectable<contactModel>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<contactModel> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~contactModel() = default;

    //- Name of the model
    virtual std::string type() const = 0;

    //- Interaction of one pair, in dim = 2 or 3
    virtual void pair
    (
        int dim,
        const contactPairInput& in,
        contactPairOutput& out
    ) const = 0;

    //- Equivalent penalty [Pa] for the stable time step: the stiffness of
    //  a contact expressed as the joint penalty k_n that would give the
    //  same node stiffness, so that it adds to k_n in the estimate
    virtual double maxPenalty(int dim) const = 0;

    //- Search buffer [m] (< 0: the contact class picks a default)
    virtual double buffer() const { return -1; }

    //- Whether the model keeps per-pair history (the contact class then
    //  carries it over re-detections)
    virtual bool hasHistory() const { return false; }
};

} // End namespace fdem

#endif
