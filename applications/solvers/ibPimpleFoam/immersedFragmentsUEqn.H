// The drag of the fragments too small for the fluid mesh, carried as
// particles (Foam::fluidCoupling): the reaction of the force each
// receives, implicit in U in its drag part (the fluid is relaxed towards
// the fragment's velocity at the rate fragmentDrag, stable for any step)
// and explicit in its pressure-gradient part
if (immersedFragments)
{
    UEqn += fvm::Sp(fragmentDrag, U) - fragmentDragSource;
}
