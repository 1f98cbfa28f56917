// Strong fluid-solid coupling (fdemSolid's couplingScheme strong): after
// each pass of the PIMPLE loop the solid is advanced again from the step's
// start with the new fluid force (Aitken-relaxed) and mapped, and the
// fluid solved again, until that force converges. Without a strongly
// coupled solid this is one pass: the explicit scheme, the solid advanced
// by its function object after the step.
immersedBodyConverged = true;
for (label i = 0; i < runTime.functionObjects().size(); ++i)
{
    // A function object with write or execute controls is wrapped in a
    // timeControl: the solid is its filter
    functionObject* fo = &runTime.functionObjects()[i];
    if (auto* tc = dynamic_cast<functionObjects::timeControl*>(fo))
    {
        fo = const_cast<functionObject*>(&tc->filter());
    }
    auto* solid = dynamic_cast<functionObjects::fdemSolid*>(fo);
    if (solid && solid->stronglyCoupled())
    {
        immersedBodyConverged = solid->subIterate() && immersedBodyConverged;
    }
}
