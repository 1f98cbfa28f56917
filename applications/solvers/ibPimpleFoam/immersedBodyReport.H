// The force on the body (momentum exchange, Foam::immersedBodyForce) and
// the continuity of the blended velocity of eq. (5),
//     u_hat = (1 - alphaSolid) U + alphaSolid Usolid,
// whose face flux is phi + flux(alphaSolid (Usolid - U)): div(u_hat) is
// the divergence of the second part, O(1/sigma), since div(phi) = 0.
if (immersedBodyActive && immersedBodyLog)
{
    const vector F(ibForce.force(U));
    const vector Fp(ibForce.pressureForce(p));
    const vector Fw(ibForce.wallContactForce(p));

    const volScalarField divUhat
    (
        fvc::div(phi + fvc::flux(alphaSolid*(Usolid - U)))
    );
    const scalarField& V = mesh.V();
    const scalar Vs = gSum(alphaSolid.primitiveField()*V);

    Info<< "immersedBody: solid volume = " << Vs
        << ", force = " << F
        << ", pressure part = " << Fp << nl
        << "immersedBody: on the wetted surface = " << F + Fw
        << " (wall contact " << Fw << ")" << nl
        << "immersedBody: div(u_hat) max = "
        << gMax(mag(divUhat.primitiveField()))
        << ", volume average = "
        << gSum(mag(divUhat.primitiveField())*V)/gSum(V)
        << ", max |Usolid - U| in the solid (alphaSolid > 0.99) = "
        << gMax
           (
               pos(alphaSolid.primitiveField() - 0.99)
              *mag(Usolid.primitiveField() - U.primitiveField())
           )
        << endl;
}
// The water the solid took this step and the fluid's net inflow through
// its boundary: equal when the fluid gives the rock what it takes (the
// continuity equation to the pressure solver's tolerance)
if (immersedBodyInflow && immersedBodyLog)
{
    const scalar intoSolid = gSum
    (
        (
            solidInflowCoeff.primitiveField()*p.primitiveField()
          + solidInflow.primitiveField()
        )*mesh.V()
    );
    scalar boundaryInflow = 0;
    forAll(phi.boundaryField(), patchi)
    {
        boundaryInflow -= sum(phi.boundaryField()[patchi]);
    }
    reduce(boundaryInflow, sumOp<scalar>());
    Info<< "immersedBody: water into the solid = " << intoSolid
        << " m^3 this step (" << intoSolid/runTime.deltaTValue()
        << " m^3/s), net inflow through the boundary = " << boundaryInflow
        << " m^3/s" << endl;
}

if (cavitation && immersedBodyLog)
{
    const scalarField& a = alphaVapour.primitiveField();
    label nVapour = 0;
    forAll(a, i)
    {
        nVapour += (a[i] > 0);
    }
    Info<< "cavitation: vapour volume = " << gSum(a*mesh.V())
        << " m^3 in " << returnReduce(nVapour, sumOp<label>())
        << " cells, max alphaVapour = " << gMax(a) << endl;
}
