/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::immersedBodyForce

Group
    grpFdemFoam

Description
    The fluid force on the immersed body of ibPimpleFoam, by momentum
    exchange: the solid enters the fluid momentum equation (report eqs.
    3-4) as the penalty force density, on the fluid,

        f_pen = rho_f alphaSolid sigma_hat (Usolid - U),
        sigma_hat = penaltyFactor/deltaT      (kinematic: rho_f/deltaT)

    so by Newton's third law the fluid pushes the solid with -f_pen. The
    pressure and viscous stresses on the body surface reach the body
    through this term: inside the body the penalised momentum equation
    balances them, so that -f_pen integrated over the body equals
    the surface integral of the fluid stress (minus the rate of change of
    momentum of the fluid that fills the body, Uhlmann 2005, added here).
    Force density on the solid [N/m3]:

        f_s = rho_f alphaSolid [ sigma_hat (U - Usolid) + ddt(U) ]

    and force on the body [N] (2D: per metre, divided by the mesh depth):

        F = sum_c f_s,c V_c

    The pressure part alone, for diagnostics, is
        F_p = - sum_c rho_f alphaSolid_c grad(p)_c V_c
    (p kinematic), the surface pressure force in the sharp limit; the
    viscous part is F - F_p in that limit.

    The drag and lift of tests/cases/schaeferTurek are F's components.
    It is the force on a body the fluid surrounds: where a body rests on
    a wall of the fluid mesh (the rock slabs of the water-jet scenes) the
    pressure inside it, which the penalty leaves free, acts on that wall:

        F_w = rho_f sum_b alphaSolid_b p_b S_b     (wallContactForce)

    over the boundary faces b under the body (S_b outward). Inside the
    body the penalty balances the pressure gradient, so by Gauss the
    force of the fluid on the body's wetted surface is

        F_t = F + F_w                             (wettedSurfaceForce)

    the force the fluid loses to the solid and, through the solid's
    supports, to the wall. The coupled solid's load is the traction
    sampled on its wetted faces (Foam::fluidCoupling); Newton's third law
    between the two is tested (tests/cases/jetOnSolid, waterJet2D: the
    solid's traction against F_t, stated tolerances).

    One fluid density for the solver and the coupling: density() reads it
    from constant/transportProperties (entry rho, default 1000, water).

Usage
    \verbatim
        immersedBodyForce ibForce(alphaSolid, Usolid, rhoRef, penaltyFactor);
        const vector F = ibForce.force(U);          // [N] (2D: N/m)
        tmp<volVectorField> tf = ibForce.forceDensity(U);
    \endverbatim

    Constructor arguments:
    \table
        Argument      | Description                             | Unit
        alphaSolid    | solid volume fraction on the fluid mesh | -
        Usolid        | solid velocity on the fluid mesh        | m/s
        rhoRef        | fluid density rho_f (density(mesh))     | kg/m3
        penaltyFactor | sigma_hat deltaT (1: the report's)      | -
    \endtable

SourceFiles
    immersedBodyForce.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBodyForce_H
#define immersedBodyForce_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class immersedBodyForce Declaration
\*---------------------------------------------------------------------------*/

class immersedBodyForce
{
public:

    //- The fluid density [kg/m^3]: entry rho of constant/transportProperties
    //  (default 1000), > 0; the one value for the solver's force and the
    //  solid's coupling
    static scalar density(const fvMesh& mesh);

private:

    // Private data

        //- Solid volume fraction
        const volScalarField& alphaSolid_;

        //- Solid velocity
        const volVectorField& Usolid_;

        //- Fluid density [kg/m3]
        const scalar rhoRef_;

        //- sigma_hat deltaT
        const scalar penaltyFactor_;

        //- Depth of a 2D mesh (z-span), 1 in 3D [m]
        scalar depth_;


public:

    // Constructors

        //- Construct from the solid fields, the density and the factor
        immersedBodyForce
        (
            const volScalarField& alphaSolid,
            const volVectorField& Usolid,
            const scalar rhoRef,
            const scalar penaltyFactor = 1
        );


    // Member Functions

        //- The penalty coefficient sigma_hat/rho_f = penaltyFactor/deltaT
        dimensionedScalar sigma() const;

        //- Force density on the solid [N/m3]; with inertia false without
        //  the internal-fluid term rho_f alphaSolid ddt(U)
        tmp<volVectorField> forceDensity
        (
            const volVectorField& U,
            const bool inertia = true
        ) const;

        //- Force on the solid [N]; 2D: per metre of depth [N/m]
        vector force(const volVectorField& U, const bool inertia = true)
            const;

        //- Pressure part -rho_f sum(alphaSolid grad(p) V) (p kinematic)
        vector pressureForce(const volScalarField& p) const;

        //- The pressure inside the body on the walls it rests on,
        //  rho_f sum_b alphaSolid_b p_b S_b [N; N/m in 2D]
        vector wallContactForce(const volScalarField& p) const;

        //- The fluid's force on the body's wetted surface, force(U) +
        //  wallContactForce(p) [N; N/m in 2D]
        vector wettedSurfaceForce
        (
            const volVectorField& U,
            const volScalarField& p
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
