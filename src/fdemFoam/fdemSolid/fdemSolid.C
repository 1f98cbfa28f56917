/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "fdemSolid.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

#include <exception>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fdemSolid, 0);
    addToRunTimeSelectionTable(functionObject, fdemSolid, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::fdemSolid::writeFileHeaders()
{
    if (!writeToFile())
    {
        return;
    }

    energyFile_ = createFile("energy");
    OFstream& e = energyFile_();
    writeHeader(e, "FDEM solid energies [J] (per metre thickness in 2D)");
    writeHeader(e, "balance = kinetic + elastic + dissipated - external");
    writeCommented(e, "Time");
    for (const char* col : {"kinetic", "elastic", "dissipated", "external", "balance"})
    {
        writeTabbed(e, col);
    }
    e << endl;

    loadsFile_ = createFile("loads");
    OFstream& l = loadsFile_();
    writeHeader(l, "Per boundary condition: mean displacement [m], force [N]");
    writeHeader(l, "(force: reaction on the body for fixed/velocity groups)");
    writeCommented(l, "Time");
    for (const fdem::groupLoad& g : solid_->loads())
    {
        for (const char* c : {"_ux", "_uy", "_uz", "_Fx", "_Fy", "_Fz"})
        {
            writeTabbed(l, g.name + c);
        }
    }
    l << endl;

    cracksFile_ = createFile("cracks");
    OFstream& c = cracksFile_();
    writeHeader
    (
        c,
        "Broken joints by failure mode (1 tensile, 2 shear, 3 mixed); damaged"
        " joints (past the peak strength, softening, not broken) by the mode"
        " of their most damaged pair"
    );
    writeCommented(c, "Time");
    for
    (
        const char* col :
        {
            "nTensile", "nShear", "nMixed", "nCracks", "mixedShare",
            "nDamagedTensile", "nDamagedShear", "nDamagedMixed", "nDamaged"
        }
    )
    {
        writeTabbed(c, col);
    }
    c << endl;

    fragmentsFile_ = createFile("fragments");
    OFstream& f = fragmentsFile_();
    writeHeader
    (
        f,
        solid_->dim() == 2
      ? "Fragments; detached area [m^2] (per metre thickness)"
      : "Fragments; detached volume [m^3]"
    );
    writeCommented(f, "Time");
    writeTabbed(f, "nFragments");
    writeTabbed(f, "detachedVolume");
    f << endl;
}


void Foam::functionObjects::fdemSolid::updateFragments()
{
    const label nCracks = label(solid_->cracks().size());
    if (nCracks != nCracksAtFragments_)
    {
        const fdem::fragmentInfo frag = solid_->fragments();
        nFragments_ = frag.nFragments;
        detachedVolume_ = frag.detachedVolume;
        nCracksAtFragments_ = nCracks;
        if (coupling_)
        {
            coupling_->updateAddedMass(*solid_, frag);
        }
    }
}


void Foam::functionObjects::fdemSolid::writeDatFiles()
{
    if (!writeToFile())
    {
        return;
    }

    const fdem::energies& en = solid_->energy();
    OFstream& e = energyFile_();
    writeCurrentTime(e);
    e   << tab << en.kinetic << tab << en.elastic() << tab << en.dissipated
        << tab << en.externalWork << tab << en.balance() << endl;

    OFstream& l = loadsFile_();
    writeCurrentTime(l);
    for (const fdem::groupLoad& g : solid_->loads())
    {
        for (int i = 0; i < 3; ++i) l << tab << g.meanDisplacement[i];
        for (int i = 0; i < 3; ++i) l << tab << g.force[i];
    }
    l << endl;

    const label nCracks = solid_->nTensile() + solid_->nShear() + solid_->nMixed();
    OFstream& c = cracksFile_();
    writeCurrentTime(c);
    c   << tab << solid_->nTensile() << tab << solid_->nShear()
        << tab << solid_->nMixed() << tab << nCracks
        << tab << (nCracks ? scalar(solid_->nMixed())/nCracks : 0);
    const std::array<int, 3> nDamaged = solid_->nDamagedByMode();
    c   << tab << nDamaged[0] << tab << nDamaged[1] << tab << nDamaged[2]
        << tab << (nDamaged[0] + nDamaged[1] + nDamaged[2]) << endl;

    OFstream& f = fragmentsFile_();
    writeCurrentTime(f);
    f << tab << nFragments_ << tab << detachedVolume_ << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fdemSolid::fdemSolid
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(runTime, name, typeName, dict),
    properties_(),
    solid_(),
    vtk_(),
    nCracksAtFragments_(-1),
    nFragments_(1),
    detachedVolume_(0),
    log_(true),
    nSubSteps_(0),
    clock_(),
    startTime_(runTime.startTime().value()),
    solidWall_(0),
    mappingWall_(0),
    forcesWall_(0),
    maxSpeed_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::fdemSolid::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    log_ = dict.getOrDefault<Switch>("log", true);

    // The solid is built once: re-reading controlDict must not reset it
    if (solid_)
    {
        return true;
    }

    const word propsName = dict.getOrDefault<word>("properties", "fdemProperties");
    properties_.reset(new fdemProperties(time_, propsName));

    const fdem::conformingMesh mesh = properties_->readMesh();
    try
    {
        solid_.reset(new fdem::solid(mesh, properties_->settings()));
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(*properties_)
            << e.what() << nl << "    in " << properties_->objectPath()
            << exit(FatalIOError);
    }

    // A user step above the stable one would blow up: refuse it
    const scalar dtUser = properties_->deltaT();
    if (dtUser > solid_->stableTimeStep())
    {
        FatalIOErrorInFunction(*properties_)
            << "entry 'deltaT' = " << dtUser << " in "
            << properties_->objectPath() << ": above the stable time step "
            << solid_->stableTimeStep() << " s (eq. (11) of the report times"
            << " safetyFactor " << properties_->settings().safetyFactor
            << "); allowed <= " << solid_->stableTimeStep()
            << ", or no entry for the automatic step" << exit(FatalIOError);
    }

    // A node faster than the P-wave speed has a strain above 1 (v = sigma/
    // (rho c)): the solution has diverged, and the run stops there
    maxSpeed_ = dict.getOrDefault<scalar>("maxSpeed", solid_->maxWaveSpeed());
    if (!(maxSpeed_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'maxSpeed' = " << maxSpeed_ << " in " << dict.name()
            << ": allowed > 0 [m/s] (default: the largest P-wave speed of the"
            << " materials, " << solid_->maxWaveSpeed() << " m/s)"
            << exit(FatalIOError);
    }

    Info<< type() << ' ' << name() << ": " << solid_->dim() << "D solid from "
        << properties_->meshFile().name() << ": "
        << solid_->nElements() << " elements, " << solid_->nNodes()
        << " element-owned nodes, " << solid_->nJoints() << " joints, "
        << solid_->nBoundaryFacets() << " boundary facets" << nl
        << "    stable time step " << solid_->stableTimeStep() << " s"
        << " (safety factor " << properties_->settings().safetyFactor
        << ")";
    const scalar dtSolid =
        properties_->deltaT() > 0 ? properties_->deltaT() : solid_->stableTimeStep();
    if (properties_->deltaT() > 0)
    {
        Info<< ", user time step " << properties_->deltaT() << " s";
    }
    Info<< ", " << label(time_.deltaTValue()/dtSolid) + 1
        << " sub-steps per time step of " << time_.deltaTValue() << " s"
        << nl << endl;

    vtk_.reset
    (
        new solidVtkOutput(time_.path(), name(), properties_->vtkAscii())
    );
    vtk_->write(*solid_, time_.value());
    writeFileHeaders();

    // Coupled when the application has a fluid mesh (ibPimpleFoam)
    if (time_.foundObject<fvMesh>(polyMesh::defaultRegion))
    {
        const fvMesh& mesh =
            time_.lookupObject<fvMesh>(polyMesh::defaultRegion);
        coupling_.reset(new fluidCoupling(mesh, dict));
        coupling_->mapSolid(*solid_, true);
        const auto& m = coupling_->lastMap();
        Info<< type() << ' ' << name() << ": coupled to the fluid mesh ("
            << mesh.nCells() << " cells); solid volume " << m.solidVolume
            << " mapped with relative error " << m.relativeError() << nl
            << endl;
        if (writeToFile())
        {
            couplingFile_ = createFile("coupling");
            OFstream& c = couplingFile_();
            writeHeader(c, "Fluid-solid coupling (force: fluid on solid)");
            writeCommented(c, "Time");
            for
            (
                const char* col :
                {"nWetted", "Fx", "Fy", "Fz", "solidVolume", "mappedVolume",
                 "mappingError"}
            )
            {
                writeTabbed(c, col);
            }
            c << endl;
        }
    }
    return true;
}


void Foam::functionObjects::fdemSolid::checkDiverged()
{
    const scalar vMax = solid_->maxNodeSpeed();
    if (vMax <= maxSpeed_)
    {
        return;
    }
    // Keep what was computed: the tables and the solid as it is now
    writeDatFiles();
    write();
    FatalErrorInFunction
        << "the solution diverged at time " << time_.timeName() << " s (step "
        << time_.timeIndex() << "): largest solid node speed " << vMax
        << " m/s, above maxSpeed " << maxSpeed_ << " m/s (default: the"
        << " largest P-wave speed; a node that fast has a strain above 1)."
        << nl << "    The results up to here are written (postProcessing/"
        << name() << ", VTK/" << name() << ".pvd). Coupled runs: a very"
        << " negative minPressure lets the water pull loosened fragments"
        << " without bound, which the explicit coupling cannot follow."
        << exit(FatalError);
}


bool Foam::functionObjects::fdemSolid::execute()
{
    const scalar target = time_.value() - startTime_;
    const scalar deltaT = target - solid_->time();
    int nSub = 0;
    clockTime timer;
    if (coupling_)
    {
        coupling_->applyFluidForces(*solid_);
        forcesWall_ += timer.timeIncrement();
    }
    if (deltaT > 0)
    {
        try
        {
            nSub = solid_->advance(deltaT, properties_->deltaT());
            solidWall_ += timer.timeIncrement();
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << nl << "    at time " << time_.timeName()
                << exit(FatalError);
        }
    }
    nSubSteps_ += nSub;
    updateFragments();
    checkDiverged();
    if (coupling_)
    {
        timer.timeIncrement();
        coupling_->mapSolid(*solid_);
        mappingWall_ += timer.timeIncrement();
        if (couplingFile_.valid())
        {
            const auto& m = coupling_->lastMap();
            const vector& F = coupling_->fluidForce();
            OFstream& c = couplingFile_();
            writeCurrentTime(c);
            c   << tab << coupling_->nWetted() << tab << F.x() << tab << F.y()
                << tab << F.z() << tab << m.solidVolume << tab
                << m.mappedVolume << tab << m.relativeError() << endl;
        }
    }

    if (log_)
    {
        const scalar wall = clock_.elapsedTime();
        const scalar done = time_.value() - startTime_;
        const scalar toGo = time_.endTime().value() - time_.value();
        const fdem::energies& en = solid_->energy();
        Info<< type() << ' ' << name() << ": t = " << time_.timeName()
            << " s, step " << time_.timeIndex()
            << ", " << nSub << " sub-steps (" << nSubSteps_ << " in all)"
            << ", kinetic " << en.kinetic << " J, elastic " << en.elastic()
            << " J, cracks " << solid_->nTensile() << " tensile "
            << solid_->nShear() << " shear " << solid_->nMixed()
            << " mixed, fragments " << nFragments_
            << ", wall " << wall << " s, ETA "
            << (done > 0 ? label(wall*toGo/done + 0.5) : label(0)) << " s"
            << endl;
    }

    writeDatFiles();
    return true;
}


bool Foam::functionObjects::fdemSolid::write()
{
    const fileName file = vtk_->write(*solid_, time_.value());
    if (log_)
    {
        Info<< type() << ' ' << name() << ": wrote " << file.name() << endl;
    }
    return true;
}


bool Foam::functionObjects::fdemSolid::end()
{
    const scalar wall = clock_.elapsedTime();
    const std::array<int, 3> nDamaged = solid_->nDamagedByMode();
    Info<< type() << ' ' << name() << ": " << nSubSteps_ << " solid steps, "
        << solid_->nTensile() << " tensile, " << solid_->nShear() << " shear, "
        << solid_->nMixed() << " mixed cracks, " << nFragments_
        << " fragments, detached " << detachedVolume_ << "; damaged joints "
        << nDamaged[0] << " tensile, " << nDamaged[1] << " shear, "
        << nDamaged[2] << " mixed" << nl
        << "    wall time " << wall << " s: solid " << solidWall_;
    if (coupling_)
    {
        Info<< ", fluid forces " << forcesWall_ << ", mapping " << mappingWall_
            << ", fluid and the rest "
            << wall - solidWall_ - forcesWall_ - mappingWall_;
    }
    Info<< " s" << nl;
    if (wall > 0)
    {
        Info<< "    shares: solid " << 100*solidWall_/wall << " %";
        if (coupling_)
        {
            Info<< ", fluid forces " << 100*forcesWall_/wall << " %, mapping "
                << 100*mappingWall_/wall << " %, fluid and the rest "
                << 100*(1 - (solidWall_ + forcesWall_ + mappingWall_)/wall)
                << " %";
        }
        Info<< nl;
    }
    Info<< endl;
    return true;
}


// ************************************************************************* //
