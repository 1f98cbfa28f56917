// Strong fluid-solid coupling (fdemSolid's couplingScheme strong): after
// each pass of the PIMPLE loop the solid is advanced again from the step's
// start with the new fluid force (Aitken-relaxed) and mapped, and the
// fluid solved again, until that force converges. Without a strongly
// coupled solid this is one pass: the explicit scheme, the solid advanced
// by its function object after the step.
immersedBodyConverged = true;
{
    UPtrList<functionObjects::fdemSolid> solids
    (
        functionObjects::fdemSolid::loaded(runTime)
    );
    forAll(solids, i)
    {
        if (solids[i].stronglyCoupled())
        {
            immersedBodyConverged =
                solids[i].subIterate() && immersedBodyConverged;
        }
    }
}
