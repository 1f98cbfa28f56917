/*---------------------------------------------------------------------------*\
  fdemFoam

Application
    fdemSolidFoam

Group
    grpFdemFoam

Description
    Solid-only FDEM scenes (Brazilian disc, UCS, ...): a time loop with no
    fluid mesh. The solid itself is the fdemSolid function object listed in
    system/controlDict, which advances after every time step with its own
    stable sub-steps: the same code path as in the coupled solver
    ibPimpleFoam. deltaT in controlDict is the output/monitoring interval,
    not the solid's step.

Usage
    \verbatim
    fdemSolidFoam [-case dir]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fdemSolid.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solid-only FDEM scenes: advances the case's fdemSolid function"
        " object in time; no fluid mesh."
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "checkFdemSolid.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
