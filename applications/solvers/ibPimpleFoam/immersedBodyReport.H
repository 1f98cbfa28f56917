// The force on the body (momentum exchange, Foam::immersedBodyForce) and
// the continuity of the blended velocity of eq. (5),
//     u_hat = (1 - alphaSolid) U + alphaSolid Usolid,
// whose face flux is phi + flux(alphaSolid (Usolid - U)): div(u_hat) is
// the divergence of the second part, O(1/sigma), since div(phi) = 0.
if (immersedBodyActive && immersedBodyLog)
{
    const vector F(ibForce.force(U));
    const vector Fp(ibForce.pressureForce(p));

    const volScalarField divUhat
    (
        fvc::div(phi + fvc::flux(alphaSolid*(Usolid - U)))
    );
    const scalarField& V = mesh.V();
    const scalar Vs = gSum(alphaSolid.primitiveField()*V);

    Info<< "immersedBody: solid volume = " << Vs
        << ", force = " << F
        << ", pressure part = " << Fp << nl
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
