/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::fluidCoupling

Description
    The two-way coupling of the fdemSolid function object with the fluid of
    ibPimpleFoam, once a fluid time step (explicit, staggered):

    1. fluid -> solid: on every solid face exposed to fluid (the boundary
       facets and both faces of every broken joint whose water is not the
       crack flow's) the traction

           t = -(rho_f p + p_back) n + rho_f nu (grad U + grad U^T) n

       (p kinematic, n the face's outward normal) is sampled half a fluid
       cell outside the face and applied as nodal forces, t A / dim on each
       of the face's nodes, held over the solid's sub-steps. This is the
       one fluid force on the solid, and the one the fluid loses to it:
       tests/cases/jetOnSolid checks it against the momentum the jet brings
       (the solver's penalty integral, Foam::immersedBodyForce, is not the
       force on a body that rests on a wall of the fluid mesh). The
       momentum flux through the sample surface is left out: along a wall
       jet it is balanced by the flux along the thin layer below, which
       the sample does not see (with it the tension beside the jet fell
       by 10 %: a tangential load of rho U_t U_n that is not there). A face whose
       sample point is not in the fluid mesh, or lies in solid (alphaSolid
       >= 0.5: a closed crack, a face against another fragment), is not
       wetted and gets nothing; so fluid reaches open cracks and pores but
       not closed ones. Detached fragments are carried the same way.
    2. solid -> fluid: alphaSolid and Usolid are mapped onto the fluid mesh
       by a run-time selected solidToFluidMapping (conservative).

    Pressure sign: pressures positive in compression; the traction pushes
    into the solid. p_back is the back pressure (the initial water
    pressure acting on the rock). Water cavitates instead of pulling: the
    pressure on the solid, rho_f p + p_back, is kept at or above
    minPressure (gauge; -1e5 Pa is vacuum at atmospheric ambient), since
    an incompressible fluid's start-up vortices reach tens of MPa of
    suction that real water cannot sustain.

    Detached fragments carry an added mass C_a rho_f V (addedMassCoeff):
    with the fluid load lagged one step, a fragment lighter than about
    twice the water it displaces would otherwise gain energy every step
    (the added-mass instability of explicit coupling).

Usage
    The fluid density rho_f is entry rho of constant/transportProperties
    (default 1000), the solver's too (Foam::immersedBodyForce::density).

    Entries of the fdemSolid function object (system/controlDict) used
    here:
    \table
        Property     | Description                         | Required | Default
        backPressure | added to the fluid pressure on the solid [Pa] | no | 0
        minPressure  | lowest pressure the water can pull with: cavitation [Pa, gauge] | no | -1e5
        addedMassCoeff | added-mass coefficient C_a of detached fragments: each carries C_a rho_f V of water along (stabilises the explicit coupling of light fragments); >= 0 | no | 1
        fluidForces  | apply the fluid traction to the solid | no     | yes
        p            | kinematic pressure field name       | no       | p
        U            | velocity field name                 | no       | U
        mapping      | solidToFluidMapping dictionary      | no       | { model exactOverlap; }
        mapInterval  | map every N-th step, and whenever joints broke since the last map (the mapping can cost more than the solid: rock moves microns per step) | no | 1
    \endtable

SourceFiles
    fluidCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef fluidCoupling_H
#define fluidCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "solidToFluidMapping.H"
#include "solid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fluidCoupling Declaration
\*---------------------------------------------------------------------------*/

class fluidCoupling
{
    // Private data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- Fluid density [kg/m^3]
        scalar rhoFluid_;

        //- Back pressure [Pa]
        scalar backPressure_;

        //- Cavitation: lowest pressure on the solid [Pa, gauge]
        scalar minPressure_;

        //- Added-mass coefficient of detached fragments
        scalar addedMassCoeff_;

        //- Apply the fluid traction to the solid?
        bool fluidForces_;

        //- Field names
        word pName_;
        word UName_;

        //- The solid -> fluid mapping
        autoPtr<solidToFluidMapping> mapping_;

        //- Statistics of the last mapping
        solidToFluidMapping::mappingStatistics lastMap_;

        //- Map every mapInterval_ calls; calls since the last map, and the
        //  number of cracks then
        label mapInterval_;
        label callsSinceMap_;
        label nCracksAtMap_;

        //- Wetted faces and total fluid force on the solid at the last step
        label nWetted_;
        vector fluidForce_;

        //- The fluid cell of each face's sample point at the last step
        //  (boundary facets, then two per crack): the rock moves microns a
        //  step, so the cell rarely changes and the search is skipped
        std::vector<label> sampleCell_;

        //- Steps until a face found outside the fluid (or dry: its sample
        //  point outside the mesh) is searched for again: failed searches
        //  are the costly ones
        std::vector<label> skip_;


    // Private Member Functions

        //- Add the traction on one face to the solid's external forces
        //  (if load) and report its water pressure to the solid's flow:
        //  nodes (dim of them), outward area vector S
        void addFaceForce
        (
            fdem::solid& solid,
            const int* nodes,
            const vector& S,
            const volScalarField& p,
            const volTensorField& gradU,
            const volScalarField& alpha,
            const scalar nu,
            label& cell,
            label& skip,
            const bool load
        );

        //- The cell holding p: the cached one, one of its neighbours, or
        //  a search of the mesh; -1 outside the mesh
        label findCell(const point& p, const label cached) const;


public:

    // Constructors

        //- From the fluid mesh and the function object's dictionary
        fluidCoupling(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Set the solid's external forces from the fluid (step 1), on
        //  the faces of the first nCracks broken joints (< 0: all)
        void applyFluidForces(fdem::solid& solid, label nCracks = -1);

        //- Give the detached fragments their added mass (after fragments
        //  changed)
        void updateAddedMass
        (
            fdem::solid& solid,
            const fdem::fragmentInfo& fragments
        ) const;

        //- Map the solid onto alphaSolid and Usolid (step 2), if due or
        //  forced; returns whether it mapped
        bool mapSolid(const fdem::solid& solid, const bool force = false);

        //- Statistics of the last mapping
        const solidToFluidMapping::mappingStatistics& lastMap() const
        {
            return lastMap_;
        }

        //- Wetted faces at the last step
        label nWetted() const { return nWetted_; }

        //- Total fluid force on the solid at the last step [N; N/m in 2D]
        const vector& fluidForce() const { return fluidForce_; }

        //- Whether a point of the solid (2D: x, y) lies within the fluid
        //  mesh's bounds
        bool inFluidDomain(const std::array<double, 3>& c, int dim) const
        {
            const boundBox& bb = mesh_.bounds();
            for (int k = 0; k < dim; ++k)
            {
                if (c[k] < bb.min()[k] || c[k] > bb.max()[k]) return false;
            }
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
