/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "immersedBodyForce.H"
#include "fvMesh.H"
#include "fvcDdt.H"
#include "fvcGrad.H"
#include "emptyFvPatch.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * //

Foam::scalar Foam::immersedBodyForce::density(const fvMesh& mesh)
{
    const word name("transportProperties");
    autoPtr<IOdictionary> own;
    const IOdictionary* tp = mesh.foundObject<IOdictionary>(name)
      ? &mesh.lookupObject<IOdictionary>(name) : nullptr;
    if (!tp)
    {
        own.reset
        (
            new IOdictionary
            (
                IOobject
                (
                    name, mesh.time().constant(), mesh,
                    IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
                )
            )
        );
        tp = own.get();
    }
    scalar rho = 1000;
    if (tp->found("rho"))
    {
        ITstream& is = tp->lookup("rho");
        // A plain number, or dimensioned: [1 -3 0 0 0 0 0] 1000
        token t(is);
        if (t.isNumber())
        {
            rho = t.number();
        }
        else
        {
            rho = dimensionedScalar("rho", dimDensity, *tp).value();
        }
    }
    if (!(rho > 0))
    {
        FatalIOErrorInFunction(*tp)
            << "entry 'rho' = " << rho << " in " << tp->objectPath()
            << ": allowed > 0 [kg/m^3] (the fluid's density)"
            << exit(FatalIOError);
    }
    return rho;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::immersedBodyForce::immersedBodyForce
(
    const volScalarField& alphaSolid,
    const volVectorField& Usolid,
    const scalar rhoRef,
    const scalar penaltyFactor
)
:
    alphaSolid_(alphaSolid),
    Usolid_(Usolid),
    rhoRef_(rhoRef),
    penaltyFactor_(penaltyFactor),
    depth_(1)
{
    const fvMesh& mesh = alphaSolid_.mesh();
    if (mesh.nSolutionD() == 2)
    {
        const boundBox& bb = mesh.bounds();
        const direction d = 
            mesh.geometricD()[vector::Z] == -1 ? vector::Z
          : mesh.geometricD()[vector::Y] == -1 ? vector::Y : vector::X;
        depth_ = bb.max()[d] - bb.min()[d];
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::dimensionedScalar Foam::immersedBodyForce::sigma() const
{
    return penaltyFactor_/alphaSolid_.mesh().time().deltaT();
}


Foam::tmp<Foam::volVectorField> Foam::immersedBodyForce::forceDensity
(
    const volVectorField& U,
    const bool inertia
) const
{
    const dimensionedScalar rho("rho", dimDensity, rhoRef_);

    tmp<volVectorField> tf
    (
        new volVectorField
        (
            IOobject
            (
                "immersedBodyForceDensity",
                U.time().timeName(),
                U.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            rho*alphaSolid_*sigma()*(U - Usolid_)
        )
    );

    // The fluid inside the body is accelerated with it: its momentum
    // change is not a force on the body. ddt(U) needs the old time.
    if (inertia && U.nOldTimes())
    {
        tf.ref() += rho*alphaSolid_*fvc::ddt(U);
    }

    return tf;
}


Foam::vector Foam::immersedBodyForce::force
(
    const volVectorField& U,
    const bool inertia
) const
{
    return
        gSum(forceDensity(U, inertia)().primitiveField()*U.mesh().V())
       /depth_;
}


Foam::vector Foam::immersedBodyForce::pressureForce
(
    const volScalarField& p
) const
{
    return
       -rhoRef_
       *gSum
        (
            alphaSolid_.primitiveField()
           *fvc::grad(p)().primitiveField()
           *p.mesh().V()
        )/depth_;
}


Foam::vector Foam::immersedBodyForce::wallContactForce
(
    const volScalarField& p
) const
{
    const fvMesh& mesh = p.mesh();
    vector F(Zero);
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        if (patch.coupled() || isA<emptyFvPatch>(patch))
        {
            continue;
        }
        const scalarField alphaB(alphaSolid_.boundaryField()[patchi].patchInternalField());
        const scalarField& pB = p.boundaryField()[patchi];
        const vectorField& Sf = patch.Sf();
        forAll(Sf, facei)
        {
            F += alphaB[facei]*pB[facei]*Sf[facei];
        }
    }
    reduce(F, sumOp<vector>());
    return rhoRef_*F/depth_;
}


Foam::vector Foam::immersedBodyForce::wettedSurfaceForce
(
    const volVectorField& U,
    const volScalarField& p
) const
{
    return force(U) + wallContactForce(p);
}


// ************************************************************************* //
