/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
-------------------------------------------------------------------------------
License
    This file is part of OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Application
    ibPimpleFoam

Group
    grpIncompressibleSolvers

Description
    fdemFoam: transient incompressible solver with an immersed body, for
    water jets on fracturing rock: OpenFOAM v1912 pimpleFoam plus the
    immersed-body method (IBM) of the report, section 3.1, eqs. (3)-(5),
    in a volume-penalisation form. PIMPLE, turbulence models, MRF,
    fvOptions and function objects behave exactly as in pimpleFoam; with
    no solid (alphaSolid absent or zero) the equations, and the results,
    are pimpleFoam's (tests/cases/poiseuille checks it to 1e-12).

    \heading Formulation
    The solid is given on the fluid mesh by its volume fraction
    alphaSolid (0..1) and velocity Usolid (from the FDEM solid through a
    conservative mapping, Foam::solidToFluidMapping, or fixed:
    setImmersedBody). Momentum, kinematic (p and the penalty divided by
    rho_f), eq. (3) with the coupling term of eq. (4):

        \f[
            \ddt{\vec{U}} + \div \left( \vec{U} \vec{U} \right)
          - \div \gvec{R}
          = - \grad p + \vec{S}_U
          + \sigma \alpha_s \left( \vec{U}_s - \vec{U} \right),
            \qquad \sigma = \hat{\sigma}/\rho_f = \lambda/\Delta t
        \f]

    with lambda = penaltyFactor (1: the report's sigma_hat = rho_f/dt),
    implicit in U (fvm::Sp), so that it is stable for any lambda and, in
    the solid, U -> Usolid within O(1/(sigma |U|)) of the other terms.

    Continuity, eq. (5): div(u_hat) = 0 for the blended velocity
        u_hat = (1 - alpha_s) U + alpha_s U_s.
    Implemented as div(phi) = 0 on the penalised U, the PISO/PIMPLE
    pressure equation unchanged: the penalty sits in UEqn.A() and its
    source in UEqn.H(), so the pressure equation makes the flux of U
    divergence-free while U equals U_s in the solid to the penalty's
    accuracy. Then div(u_hat) = div(alpha_s (U_s - U)), which is of the
    order of the penalty residual (U_s - U), and the d alpha_s/dt source
    of a moving solid is carried by U itself (U = U_s in the solid, so
    fluid moved by the solid is displaced by a divergence-free U). The
    solver logs max and mean |div(u_hat)| every step to show it.

    Force on the body, by momentum exchange (Foam::immersedBodyForce):
        F = rho_f sum_c alpha_s [sigma (U - U_s) + ddt(U)] V_c
    (2D: per metre), logged every step with its pressure part
        F_p = -rho_f sum_c alpha_s grad(p) V_c.

    Cavitation (immersedBodyProperties cavitation yes; createCavitation.H,
    cavitationPEqn.H, updateVapour.H): where p falls below the water's
    vapour pressure p_v (the coupled fdemSolid's minPressure against its
    backPressure), continuity takes a volume source, vapour,

        div(phi) = C (p_v - p),   C = 1e4 rAU/h^2,

    implicit in p, so that the pressure there stays near p_v whatever
    volume the flow cannot give; where vapour is and p > p_v it condenses
    at the same rate, at most the vapour the cell holds (alphaVapour, its
    volume per cell volume, written with the fields). The vapour is not
    carried by the flow (it forms and condenses where it is): a
    homogeneous, local model, enough for a gap or crack that opens faster
    than water can reach it (tests/cases/cavitation), not for a
    cavitating jet's cloud.

    Compressible water (immersedBodyProperties speedOfSound c > 0;
    createCompressibility.H, compressibilityPEqn.H): continuity becomes

        (1/c^2) dp/dt + div(phi) = 0

    (linear acoustic water, K_f = rho c^2, implicit Euler): water enclosed
    by moving pieces answers with K_f dV/V, a face moving at v into it with
    rho c v (the water hammer, tests/cases/waterHammer), where the
    incompressible pressure is unbounded.

    Fragments too small for the fluid mesh (fdemSolid's unresolvedCells,
    Foam::fluidCoupling) are carried as particles, not immersed bodies:
    the fluid receives the reaction of their drag and pressure-gradient
    force, + fvm::Sp(fragmentDrag, U) - fragmentDragSource
    (immersedFragmentsUEqn.H; both zero without such fragments).

    \heading Required fields
    \plaintable
        U          | Velocity [m/s]
        p          | Kinematic pressure, p/rho [m2/s2]
        alphaSolid | Solid volume fraction [-] (optional: zero)
        Usolid     | Solid velocity [m/s] (optional: zero)
        \<turbulence fields\> | As required by user selection
    \endplaintable

Usage
    The fluid density (for the force in N, and the coupled solid's load):
    entry rho of constant/transportProperties (default 1000).

    Optional constant/immersedBodyProperties:
    \verbatim
        penaltyFactor   1;
        log             true;
    \endverbatim

    \table
        Property      | Description                         | Required | Default
        penaltyFactor | lambda = sigma_hat dt/rho_f, > 0; 1 is the report's; larger for large steps to steady state | no | 1
        log           | log force and div(u_hat) each step  | no       | true
        cavitation    | the water cavitates below the coupled fdemSolid's minPressure (needs one) | no | no
        speedOfSound  | compressible water: its speed of sound [m/s] > 0 (1482 at 20 C); 0 incompressible | no | 0
    \endtable

    The coupling updates the fields each step through the registry:
    \verbatim
        volScalarField& alphaSolid =
            mesh.lookupObjectRef<volScalarField>("alphaSolid");
        volVectorField& Usolid =
            mesh.lookupObjectRef<volVectorField>("Usolid");
    \endverbatim

Note
   The motion frequency of this solver can be influenced by the presence
   of "updateControl" and "updateInterval" in the dynamicMeshDict.

See also
    Foam::immersedBodyForce
    Foam::solidToFluidMapping
    pimpleFoam

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "CorrectPhi.H"
#include "fvOptions.H"
#include "zeroGradientFvPatchFields.H"
#include "immersedBodyForce.H"
#include "fdemProperties.H"
#include "fdemSolid.H"
#include "timeControlFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for incompressible, turbulent flow"
        " of Newtonian fluids on a moving mesh, with an immersed body"
        " (fdemFoam)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createImmersedBody.H"
    #include "createUfIfPresent.H"
    #include "CourantNo.H"
    #include "setInitialDeltaTUnlessRestart.H"
    #include "createFdemSolid.H"
    #include "createCavitation.H"
    #include "createCompressibility.H"

    turbulence->validate();

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "updateImmersedBody.H"

        // --- Fluid-solid iterations: one pass, unless a strongly coupled
        // solid asks for another (coupleImmersedBody.H)
        bool immersedBodyConverged = false;
        while (!immersedBodyConverged)
        {

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                // Do any mesh changes
                mesh.controlledUpdate();

                if (mesh.changing())
                {
                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        #include "coupleImmersedBody.H"
        }

        #include "immersedBodyReport.H"

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
