// Is there a solid this time step? alphaSolid may have been changed by a
// function object at the end of the last step. Without one the equations
// are exactly pimpleFoam's.
immersedBodyActive = (gMax(alphaSolid.primitiveField()) > 0);

if (immersedBodyActive)
{
    alphaSolid.writeOpt() = IOobject::AUTO_WRITE;
    Usolid.writeOpt() = IOobject::AUTO_WRITE;
}
