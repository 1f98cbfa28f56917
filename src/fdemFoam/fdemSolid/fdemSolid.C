/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "fdemSolid.H"
#include "Time.H"
#include "poreFlow.H"
#include "addToRunTimeSelectionTable.H"
#include "timeControlFunctionObject.H"
#include "stateArchive.H"
#include "Tuple2.H"
#include "OSspecific.H"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>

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
    writeHeader
    (
        e,
        "balance = kinetic + elastic + contact + dissipated - external -"
        " water (water: the work of the pore and crack water on the solid;"
        " fracture: the part of dissipated by damage and breaking)"
    );
    writeCommented(e, "Time");
    for
    (
        const char* col :
        {
            "kinetic", "elastic", "dissipated", "external", "water",
            "contact", "fracture", "balance"
        }
    )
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

    if (solid_->flowPtr())
    {
        flowFile_ = createFile("flow");
        OFstream& w = flowFile_();
        writeHeader
        (
            w,
            "Pore and crack water (fdem::poreFlow); volumes [m^3; m^2 per"
            " metre in 2D], rates [m^3/s; m^2/s], pressures [Pa]"
        );
        writeHeader
        (
            w,
            "stored = inflow + added: the water in the rock relative to the"
            " start; added: the water of saturated microcracks that became"
            " cracks (less that of cracks opened into open water);"
            " closedPoreOutflow: the water the enclosed pores still closed"
            " gave the cracks (part of inflow; fdem::poreChambers);"
            " energies [J; J/m in 2D]: the water's in the rock, the work"
            " that came in with it, the flow's dissipation (waterEnergy -"
            " waterEnergyIn + flowDissipation + energy.dat's water: the"
            " water's books, constant where the model keeps energy)"
        );

        writeCommented(w, "Time");
        for
        (
            const char* col :
            {
                "nWetCracks", "nOpenCracks", "nPoints", "nWettedPoints",
                "inflowRate", "inflow", "added", "stored", "maxCrackPressure",
                "maxPorePressure", "nSolves", "nClosedPores",
                "maxClosedPorePressure", "minClosedPorePressure",
                "closedPoreOutflow", "waterEnergy", "waterEnergyIn",
                "flowDissipation"
            }
        )
        {
            writeTabbed(w, col);
        }
        w << endl;
    }

    fragmentsFile_ = createFile("fragments");
    OFstream& f = fragmentsFile_();
    writeHeader
    (
        f,
        solid_->dim() == 2
      ? "Fragments; detached area [m^2] (per metre thickness)"
      : "Fragments; detached volume [m^3]"
    );
    writeHeader
    (
        f,
        "eroded: detached fragments moved more than their size (largest"
        " element) from where they were; carriedOut: detached fragments"
        " whose centroid left the fluid domain; unresolved: eroded"
        " fragments too small for the fluid mesh, carried as particles"
        " (fluidCoupling unresolvedCells)"
    );
    writeCommented(f, "Time");
    writeTabbed(f, "nFragments");
    writeTabbed(f, "detachedVolume");
    writeTabbed(f, "erodedVolume");
    writeTabbed(f, "carriedOutVolume");
    writeTabbed(f, "nUnresolved");
    writeTabbed(f, "unresolvedVolume");
    f << endl;
}


void Foam::functionObjects::fdemSolid::updateFragments()
{
    const label nCracks = label(solid_->joints().cracks().size());
    if (nCracks != nCracksAtFragments_)
    {
        fragments_ = solid_->fragments();
        const fdem::fragmentInfo& frag = fragments_;
        nFragments_ = frag.nFragments;
        detachedVolume_ = frag.detachedVolume;
        nCracksAtFragments_ = nCracks;
        if (coupling_)
        {
            coupling_->updateAddedMass(*solid_, frag);
        }
    }
}


std::array<Foam::scalar, 2>
Foam::functionObjects::fdemSolid::erodedVolume() const
{
    std::array<scalar, 2> v{{0, 0}};
    const fdem::fragmentInfo& f = fragments_;
    if (f.nFragments < 2)
    {
        return v;
    }
    const fdem::solid::fragmentMotion m = solid_->motion(f);
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (!m.hasLeft(f, i)) continue;
        v[0] += f.volume[i];
        if (coupling_ && !coupling_->inFluidDomain(m.centroid[i], solid_->dim()))
        {
            v[1] += f.volume[i];
        }
    }
    return v;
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
        << tab << en.externalWork << tab << en.waterWork << tab
        << en.contact << tab << en.fracture << tab << en.balance() << endl;

    if (flowFile_.valid())
    {
        const fdem::flowStatistics& st = solid_->flowPtr()->statistics();
        OFstream& w = flowFile_();
        writeCurrentTime(w);
        w   << tab << st.nWetCracks << tab << st.nOpenCracks << tab
            << st.nPoints << tab << st.nWetted << tab << st.inflowRate << tab
            << st.inflow << tab << st.added << tab << st.stored << tab
            << st.maxCrackPressure << tab << st.maxPorePressure << tab
            << st.nSolves;
        const fdem::poreChambers* pc = solid_->flowPtr()->chambers();
        const std::array<double, 2> range =
            pc ? pc->pressureRange() : std::array<double, 2>{{0, 0}};
        const fdem::poreFlow& fl = *solid_->flowPtr();
        w   << tab << (pc ? pc->nClosed() : 0) << tab << range[0] << tab
            << range[1] << tab << (pc ? pc->given() : 0.0) << tab
            << fl.waterEnergy() << tab << fl.waterEnergyIn() << tab
            << fl.flowDissipation() << endl;
    }

    OFstream& l = loadsFile_();
    writeCurrentTime(l);
    for (const fdem::groupLoad& g : solid_->loads())
    {
        for (int i = 0; i < 3; ++i) l << tab << g.meanDisplacement[i];
        for (int i = 0; i < 3; ++i) l << tab << g.force[i];
    }
    l << endl;

    const label nCracks = solid_->joints().nTensile() + solid_->joints().nShear() + solid_->joints().nMixed();
    OFstream& c = cracksFile_();
    writeCurrentTime(c);
    c   << tab << solid_->joints().nTensile() << tab << solid_->joints().nShear()
        << tab << solid_->joints().nMixed() << tab << nCracks
        << tab << (nCracks ? scalar(solid_->joints().nMixed())/nCracks : 0);
    const std::array<int, 3> nDamaged = solid_->joints().nDamagedByMode();
    c   << tab << nDamaged[0] << tab << nDamaged[1] << tab << nDamaged[2]
        << tab << (nDamaged[0] + nDamaged[1] + nDamaged[2]) << endl;

    OFstream& f = fragmentsFile_();
    writeCurrentTime(f);
    const std::array<scalar, 2> er = erodedVolume();
    f   << tab << nFragments_ << tab << detachedVolume_ << tab << er[0]
        << tab << er[1] << tab << (coupling_ ? coupling_->nUnresolved() : 0)
        << tab << (coupling_ ? coupling_->unresolvedVolume() : 0) << endl;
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
    timeOrigin_(startTime_),
    solidWall_(0),
    mappingWall_(0),
    forcesWall_(0),
    outputWall_(0),
    maxSpeed_(0),
    strong_(false),
    maxIterations_(1),
    tolerance_(1e-3),
    iterationStep_(-1),
    iteration_(0),
    lastSubSteps_(0),
    lastResidual_(0),
    nIterationsTotal_(0),
    nUnconverged_(0),
    maxIterationsSeen_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::UPtrList<Foam::functionObjects::fdemSolid>
Foam::functionObjects::fdemSolid::loaded(const Time& runTime)
{
    DynamicList<fdemSolid*> found;
    const functionObjectList& fos = runTime.functionObjects();
    for (label i = 0; i < fos.size(); ++i)
    {
        const functionObject* fo = &fos[i];
        if (auto* tc = dynamic_cast<const functionObjects::timeControl*>(fo))
        {
            fo = &tc->filter();
        }
        if (auto* s = dynamic_cast<const fdemSolid*>(fo))
        {
            found.append(const_cast<fdemSolid*>(s));
        }
    }
    UPtrList<fdemSolid> list(found.size());
    forAll(found, i)
    {
        list.set(i, found[i]);
    }
    return list;
}


void Foam::functionObjects::fdemSolid::checkLoaded(Time& runTime)
{
    // What the first runTime.run() would do; it re-reads the list later
    // and keeps these objects (their dictionaries unchanged)
    runTime.functionObjects().start();

    const UPtrList<fdemSolid> solids(loaded(runTime));
    const dictionary& functions =
        runTime.controlDict().subOrEmptyDict("functions");
    wordList missing;
    for (const entry& e : functions)
    {
        if
        (
            !e.isDict()
         || e.dict().getOrDefault<word>("type", "") != typeName
         || !e.dict().getOrDefault<bool>("enabled", true)
        )
        {
            continue;
        }
        bool found = false;
        forAll(solids, i)
        {
            found = found || solids[i].name() == e.keyword();
        }
        if (!found)
        {
            missing.append(e.keyword());
        }
    }
    if (!missing.empty() && runTime.functionObjects().status())
    {
        FatalErrorInFunction
            << "function object(s) " << missing << " of type " << typeName
            << " in 'functions' of " << runTime.controlDict().name()
            << " could not be built (the warning above says why): the run"
            << " would go on without its solid" << exit(FatalError);
    }
}


bool Foam::functionObjects::fdemSolid::read(const dictionary& dict)
{
    // Every entry is one that is read: a misspelt optional one would be
    // its default without a word
    fdemProperties::checkEntries
    (
        dict,
        {
            // functionObject, timeControl, writeFile
            "type", "libs", "region", "enabled", "log", "timeStart",
            "timeEnd", "executeControl", "executeInterval", "writeControl",
            "writeInterval", "outputControl", "outputInterval",
            "deltaTCoeff", "nStepsToStartTimeChange", "writePrecision",
            "writeToFile", "useUserTime", "updateHeader",
            // fdemSolid
            "properties", "threads", "maxSpeed", "couplingScheme",
            "strongCouplingCoeffs",
            // its fluid coupling (Foam::fluidCoupling); rhoFluid refused
            // there with its own reason
            "backPressure", "minPressure", "addedMassCoeff", "fluidForces",
            "p", "U", "mapping", "mapInterval", "fluidMassExchange",
            "unresolvedCells",
            "rhoFluid"
        }
    );
    if (dict.found("strongCouplingCoeffs"))
    {
        fdemProperties::checkEntries
        (
            dict.subDict("strongCouplingCoeffs"),
            {"method", "maxIterations", "tolerance", "relaxation"}
        );
    }
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    log_ = dict.getOrDefault<Switch>("log", true);

    // The solid is built once: re-reading controlDict must not reset it
    if (solid_)
    {
        return true;
    }

    // A start from a later time continues from the solid's state written
    // there; without one the intact, unstressed rock at its initial mesh
    // would come back under a fluid that goes on
    const fileName restartFile = stateFile(time_.timePath());
    if (startTime_ != 0 && !isFile(restartFile))
    {
        FatalIOErrorInFunction(time_.controlDict())
            << "start time " << startTime_ << " (entries 'startFrom', "
            << "'startTime' of " << time_.controlDict().name() << "): the "
            << "solid's state to restart from, " << restartFile
            << ", is missing (fdemSolid writes it at the case's write times);"
            << " allowed: a start at time 0 or at a write time with the"
            << " solid's state (a run in parallel wrote it into"
            << " processor*/<time>/: restart that one decomposed, with the"
            << " same decomposition; reconstructPar does not carry it)"
            << exit(FatalIOError);
    }

    readThreads(dict);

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

    solid_->setSpeedLimit(maxSpeed_);

    Info<< type() << ' ' << name() << ": " << solid_->dim() << "D solid from "
        << properties_->meshFile().name() << ": "
        << solid_->nElements() << " elements, " << solid_->nNodes()
        << " element-owned nodes, " << solid_->nJoints() << " joints, "
        << solid_->nBoundaryFacets() << " boundary facets" << nl;
    if (solid_->joints().classNames().size() > 1)
    {
        // What each class took: a class that selects nothing is a typo's
        // sign (a phase of no grain boundary)
        labelList n(solid_->joints().classNames().size(), Zero);
        for (const unsigned char c : solid_->joints().jointClass()) ++n[c];
        Info<< "    joints by class:";
        forAll(n, k)
        {
            Info<< (k ? ", " : " ") << solid_->joints().classNames()[k].c_str()
                << ' ' << n[k];
        }
        Info<< nl;
    }
    Info<< "    stable time step " << solid_->stableTimeStep() << " s"
        << " (safety factor " << properties_->settings().safetyFactor
        << ")";
    const scalar dtSolid =
        properties_->deltaT() > 0 ? properties_->deltaT() : solid_->stableTimeStep();
    if (properties_->deltaT() > 0)
    {
        Info<< ", user time step " << properties_->deltaT() << " s";
    }
    // The sub-steps of a time step are counted in an int (the count of a
    // quasi-static level's relaxation steps is maxIterations')
    const scalar nSubPerStep = time_.deltaTValue()/dtSolid;
    if (!(nSubPerStep < scalar(labelMax)) && !properties_->settings().quasiStatic.on)
    {
        FatalIOErrorInFunction(time_.controlDict())
            << "entry 'deltaT' = " << time_.deltaTValue() << " in "
            << time_.controlDict().name() << ": " << nSubPerStep
            << " solid steps of " << dtSolid << " s (the stable step of "
            << properties_->objectPath() << ") in one time step; allowed"
            << " at most " << labelMax << ": a shorter deltaT"
            << exit(FatalIOError);
    }
    Info<< ", " << label(nSubPerStep) + 1
        << " sub-steps per time step of " << time_.deltaTValue() << " s"
        << nl << endl;

    vtk_.reset
    (
        new solidVtkOutput
        (
            time_.globalPath(), name(), properties_->vtkAscii()
        )
    );

    // Coupled when the application has a fluid mesh (ibPimpleFoam); the
    // coupling is made before the state is read, which holds its part
    const fvMesh* fluidMesh =
        time_.foundObject<fvMesh>(polyMesh::defaultRegion)
      ? &time_.lookupObject<fvMesh>(polyMesh::defaultRegion)
      : nullptr;
    if (fluidMesh)
    {
        if (properties_->settings().quasiStatic.on)
        {
            FatalIOErrorInFunction(*properties_)
                << "entry 'quasiStatic' in " << properties_->objectPath()
                << ": a quasi-static solid under a fluid that flows in time"
                << " (" << time_.controlDict().name() << " runs a coupled"
                << " solver); allowed: quasiStatic in solid-only runs"
                << " (fdemSolidFoam), or 'enabled no'" << exit(FatalIOError);
        }
        coupling_.reset(new fluidCoupling(*fluidMesh, dict));
    }
    if (startTime_ != 0)
    {
        readSolidState(restartFile);
    }
    vtk_->write(*solid_, time_.value());
    writeFileHeaders();

    if (fluidMesh)
    {
        const fvMesh& mesh = *fluidMesh;
        coupling_->mapSolid(*solid_, true);
        coupling_->checkGeometry(properties_->meshFile());
        warnUnresolvedCracks(mesh);
        readCouplingScheme(dict);
        const auto& m = coupling_->lastMap();
        Info<< type() << ' ' << name() << ": coupled to the fluid mesh ("
            << returnReduce(mesh.nCells(), sumOp<label>()) << " cells";
        if (Pstream::parRun())
        {
            Info<< " on " << Pstream::nProcs() << " processors, the solid"
                << " on each";
        }
        Info<< "); solid volume " << m.solidVolume
            << " mapped with relative error " << m.relativeError() << nl
            << endl;
        if (writeToFile())
        {
            couplingFile_ = createFile("coupling");
            OFstream& c = couplingFile_();
            writeHeader(c, "Fluid-solid coupling (force: fluid on solid)");
            writeHeader
            (
                c,
                "waterToRock: water that entered the rock through the wetted"
                " faces, waterTaken: water the fluid gave (fluidMassExchange),"
                " since the start (restarts go on) [m^3; m^2 per metre in 2D];"
                " F*Uncavitated: the force without the cavitation floor (the"
                " incompressible fluid's, for Newton's third law)"
            );
            writeCommented(c, "Time");
            for
            (
                const char* col :
                {"nWetted", "Fx", "Fy", "Fz", "solidVolume", "mappedVolume",
                 "mappingError", "nIterations", "residual", "waterToRock",
                 "waterTaken", "FxUncavitated", "FyUncavitated",
                 "FzUncavitated"}
            )
            {
                writeTabbed(c, col);
            }
            c << endl;
        }
    }
    return true;
}


void Foam::functionObjects::fdemSolid::warnUnresolvedCracks
(
    const fvMesh& mesh
) const
{
    // A crack wider than the crack flow's largest aperture is the fluid's
    // (open water); the fluid resolves a gap of two cells: between the
    // two, its faces would carry no water pressure (Foam::fluidCoupling
    // loads a face only where the fluid resolves the gap in front of it)
    const fdem::poreFlow* flow = solid_->flowPtr();
    if (!flow || !flow->crackFlow())
    {
        return;
    }
    const scalar depth =
        solid_->dim() == 2 ? mesh.bounds().span().z() : scalar(1);
    const scalar vMin = gMin(mesh.V().field());
    const scalar h =
        solid_->dim() == 2 ? Foam::sqrt(vMin/depth) : Foam::cbrt(vMin);
    const scalar wMax = flow->maxCrackAperture();
    if (wMax < 2*h*(1 - 1e-6))
    {
        WarningInFunction
            << "the crack flow's maxAperture " << wMax << " m ("
            << properties_->objectPath() << ") is below two of the finest "
            << "fluid cells, 2 h = " << 2*h << " m: cracks opened between "
            << "the two are open water the fluid does not resolve, and "
            << "their faces carry no water pressure. Set maxAperture >= "
            << 2*h << " m" << endl;
    }
}


void Foam::functionObjects::fdemSolid::readCouplingScheme
(
    const dictionary& dict
)
{
    const word scheme = dict.getOrDefault<word>("couplingScheme", "explicit");
    if (scheme != "explicit" && scheme != "strong")
    {
        FatalIOErrorInFunction(dict)
            << "entry 'couplingScheme' = " << scheme << " in " << dict.name()
            << ": allowed explicit (staggered, once a step) or strong"
            << " (sub-iterations until the interface force converges)"
            << exit(FatalIOError);
    }
    strong_ = (scheme == "strong");
    // Every pass of a step takes the same solid steps
    solid_->setContactStepAlways(strong_);
    if (strong_ && writeToFile())
    {
        iterationsFile_ = createFile("couplingIterations");
        OFstream& o = iterationsFile_();
        writeHeader(o, "Strong coupling: each iteration's relative force residual");
        writeCommented(o, "Time");
        writeTabbed(o, "iteration");
        writeTabbed(o, "residual");
        writeTabbed(o, "nCracks");
        o << endl;
    }
    const dictionary sub = dict.subOrEmptyDict("strongCouplingCoeffs");
    maxIterations_ = sub.getOrDefault<label>("maxIterations", 20);
    if (maxIterations_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'maxIterations' = " << maxIterations_ << " in "
            << sub.name() << ": allowed an integer >= 1 (1: the explicit"
            << " scheme)" << exit(FatalIOError);
    }
    tolerance_ = fdemProperties::getAboveOrDefault(sub, "tolerance", 1e-3, 0);
    acceleration_.reset(new couplingAcceleration(sub));
    if (strong_)
    {
        Info<< type() << ' ' << name() << ": strong coupling, up to "
            << maxIterations_ << " iterations a step to a relative force"
            << " residual of " << tolerance_ << " ("
            << acceleration_->methodName() << ", first relaxation "
            << acceleration_->relaxation() << ")" << nl << endl;
    }
}


void Foam::functionObjects::fdemSolid::checkDiverged()
{
    if (solid_->maxNodeSpeed() > maxSpeed_)
    {
        stopDiverged(std::string());
    }
}


void Foam::functionObjects::fdemSolid::stopDiverged(const std::string& where)
{
    const scalar vMax = solid_->maxNodeSpeed();
    const std::string caught = where.empty() ? where : " (" + where + ")";
    // Keep what was computed: the tables and the solid as it is now
    writeDatFiles();
    write();
    FatalErrorInFunction
        << "the solution diverged at time " << time_.timeName() << " s (step "
        << time_.timeIndex() << "): largest solid node speed " << vMax
        << " m/s, above maxSpeed " << maxSpeed_ << " m/s"
        << caught.c_str()
        << " (default: the"
        << " largest P-wave speed; a node that fast has a strain above 1)."
        << nl << "    The results up to here are written (postProcessing/"
        << name() << ", VTK/" << name() << ".pvd). Coupled runs: a very"
        << " negative minPressure lets the water pull loosened fragments"
        << " without bound, which the explicit coupling cannot follow; in"
        << " the fragmentation phase the water of an opening crater pulls"
        << " so too unless it cavitates (immersedBodyProperties cavitation"
        << " yes; see tutorials/ibPimpleFoam/waterJet2D/README.md)."
        << exit(FatalError);
}


int Foam::functionObjects::fdemSolid::advanceSolid(const scalar target)
{
    const scalar deltaT = target - solid_->time();
    if (!(deltaT > 0))
    {
        return 0;
    }
    clockTime timer;
    int nSub = 0;
    try
    {
        nSub = solid_->advance(deltaT, properties_->deltaT());
    }
    catch (const fdem::divergence& e)
    {
        // Caught inside the solid's steps, before its forces overflow
        stopDiverged(std::string(e.what()).substr(6));
    }
    catch (const std::exception& e)
    {
        // Keep what was computed: the tables and the solid as it is now
        writeDatFiles();
        write();
        FatalErrorInFunction
            << e.what() << nl << "    at time " << time_.timeName()
            << " s (step " << time_.timeIndex() << "); the results up to"
            << " here are written (postProcessing/" << name() << ", VTK/"
            << name() << ".pvd)" << exit(FatalError);
    }
    solidWall_ += timer.timeIncrement();
    nSubSteps_ += nSub;
    if (coupling_)
    {
        coupling_->solidAdvanced();
    }
    return nSub;
}


void Foam::functionObjects::fdemSolid::mapSolid()
{
    clockTime timer;
    coupling_->mapSolid(*solid_, strong_);
    mappingWall_ += timer.timeIncrement();
}


bool Foam::functionObjects::fdemSolid::subIterate()
{
    const label nNodes = solid_->nNodes();
    const int dim = solid_->dim();

    // The fluid's force on the solid as it is now (the first call of a
    // step: at its start, as the fluid saw it; then at the last iterate,
    // which the fluid saw mapped)
    // The cracks loaded are those of the step's start: one set of faces
    // for all its passes (a face that appears in one pass and not in
    // another would leave no fixed point)
    const bool first = (iterationStep_ != time_.timeIndex());
    if (first)
    {
        nCracksAtStep_ = label(solid_->joints().cracks().size());
        // From the step's start, the same for every pass
        stepTarget_ = solidTarget();
    }
    clockTime timer;
    coupling_->applyFluidForces(*solid_, nCracksAtStep_);
    forcesWall_ += timer.timeIncrement();
    std::vector<double> H(size_t(dim)*nNodes);
    const std::vector<double>* f[3] =
        {&solid_->externalForceX(), &solid_->externalForceY(), &solid_->externalForceZ()};
    for (int c = 0; c < dim; ++c)
    {
        std::copy(f[c]->begin(), f[c]->end(), H.begin() + size_t(c)*nNodes);
    }

    if (first)
    {
        // The first pass takes the fluid's force as it is: one pass is
        // the explicit (staggered) scheme
        iterationStep_ = time_.timeIndex();
        iteration_ = 0;
        lastResidual_ = 0;
        solid_->saveState();
        acceleration_->start();
        applied_ = H;
    }
    else
    {
        lastResidual_ = acceleration_->update(applied_, H);
        if (iterationsFile_.valid())
        {
            OFstream& o = iterationsFile_();
            writeCurrentTime(o);
            o << tab << iteration_ << tab << lastResidual_ << tab
              << solid_->joints().cracks().size() << endl;
        }
        if (lastResidual_ <= tolerance_ || iteration_ >= maxIterations_)
        {
            if (lastResidual_ > tolerance_)
            {
                ++nUnconverged_;
            }
            return true;
        }
        solid_->restoreState();
    }

    std::array<std::vector<double>, 3> F;
    for (int c = 0; c < dim; ++c)
    {
        F[c].assign(applied_.begin() + size_t(c)*nNodes, applied_.begin() + size_t(c + 1)*nNodes);
    }
    solid_->setExternalForces(F);
    ++iteration_;
    ++nIterationsTotal_;
    lastSubSteps_ = advanceSolid(stepTarget_);
    mapSolid();
    if (iteration_ >= maxIterations_)
    {
        // The last pass allowed: the step ends with its force unchecked,
        // the last residual above the tolerance
        if (maxIterations_ > 1)
        {
            ++nUnconverged_;
        }
        return true;
    }
    return false;
}


bool Foam::functionObjects::fdemSolid::execute()
{
    const scalar target = solidTarget();
    int nSub = 0;

    // The thread count follows the CPUs other jobs leave free
    if (threadCount_)
    {
        const int n = threadCount_->update();
        if (n > 0 && n != fdem::threadCount::threads())
        {
            fdem::threadCount::setThreads(n);
            if (log_)
            {
                Info<< type() << ' ' << name() << ": now " << n
                    << (n == 1 ? " thread (" : " threads (") << n << " of "
                    << threadCount_->allowed() << " CPUs free of other jobs)"
                    << endl;
            }
        }
    }

    // Strongly coupled: the sub-iterations advanced and mapped the solid
    const bool advanced = strong_ && coupling_ && iterationStep_ == time_.timeIndex();
    if (advanced)
    {
        nSub = lastSubSteps_;
        maxIterationsSeen_ = max(maxIterationsSeen_, iteration_);
    }
    else
    {
        if (coupling_)
        {
            clockTime timer;
            coupling_->applyFluidForces(*solid_);
            forcesWall_ += timer.timeIncrement();
        }
        nSub = advanceSolid(target);
    }
    updateFragments();
    checkDiverged();
    if (coupling_)
    {
        if (!advanced)
        {
            mapSolid();
        }
        clockTime timer;
        coupling_->mapInflow(*solid_);
        forcesWall_ += timer.timeIncrement();
        // (each processor's cells took their own part)
        const scalar waterTaken =
            returnReduce(coupling_->waterTaken(), sumOp<scalar>());
        if (couplingFile_.valid())
        {
            const auto& m = coupling_->lastMap();
            const vector& F = coupling_->fluidForce();
            OFstream& c = couplingFile_();
            writeCurrentTime(c);
            c   << tab << coupling_->nWetted() << tab << F.x() << tab << F.y()
                << tab << F.z() << tab << m.solidVolume << tab
                << m.mappedVolume << tab << m.relativeError() << tab
                << (advanced ? iteration_ : 1) << tab
                << (advanced ? lastResidual_ : 0) << tab
                << coupling_->waterToRock() << tab << waterTaken;
            const vector& Fu = coupling_->fluidForceUncavitated();
            c   << tab << Fu.x() << tab << Fu.y() << tab << Fu.z() << endl;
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
            << ", " << nSub << " sub-steps (" << nSubSteps_ << " in all)";
        if (advanced)
        {
            Info<< ", " << iteration_ << " coupling iterations (residual "
                << lastResidual_ << ")";
        }
        Info<< ", kinetic " << en.kinetic << " J, elastic " << en.elastic()
            << " J, cracks " << solid_->joints().nTensile() << " tensile "
            << solid_->joints().nShear() << " shear " << solid_->joints().nMixed()
            << " mixed";
        if (solid_->flowPtr())
        {
            const fdem::flowStatistics& st = solid_->flowPtr()->statistics();
            Info<< ", wet cracks " << st.nWetCracks << " (p max "
                << st.maxCrackPressure << " Pa)";
        }
        Info<< ", fragments " << nFragments_;
        if (coupling_ && coupling_->nUnresolved())
        {
            Info<< " (" << coupling_->nUnresolved() << " carried as particles)";
        }
        Info<< ", wall " << wall << " s, ETA "
            << (done > 0 ? label(wall*toGo/done + 0.5) : label(0)) << " s"
            << endl;
    }

    clockTime outputTimer;
    writeDatFiles();
    if (time_.writeTime())
    {
        writeSolidState();
    }
    outputWall_ += outputTimer.timeIncrement();
    return true;
}


void Foam::functionObjects::fdemSolid::readThreads(const dictionary& dict)
{
    const entry* e = dict.findEntry("threads", keyType::LITERAL);
    bool isAuto = !e;
    if (e && e->isStream())
    {
        const ITstream& is = e->stream();
        isAuto = is.size() == 1 && is[0].isWord() && is[0].wordToken() == "auto";
    }
    if (!isAuto)
    {
        const label n = dict.get<label>("threads");
        if (n < 1)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'threads' = " << n << " in " << dict.name()
                << ": allowed auto or a number >= 1" << exit(FatalIOError);
        }
        fdem::threadCount::setThreads(n);
        Info<< type() << ' ' << name() << ": " << n
            << (n == 1 ? " thread" : " threads") << endl;
        return;
    }
    if (std::getenv("OMP_NUM_THREADS"))
    {
        Info<< type() << ' ' << name() << ": "
            << fdem::threadCount::threads() << " threads (OMP_NUM_THREADS)"
            << endl;
        return;
    }
    // In parallel each processor advances its copy of the solid: one
    // thread each, the processors have the cores
    if (Pstream::parRun())
    {
        fdem::threadCount::setThreads(1);
        Info<< type() << ' ' << name() << ": 1 thread per processor"
            << " (parallel run; threads N sets more)" << endl;
        return;
    }
    threadCount_.reset(new fdem::threadCount(5));
    const int n = threadCount_->measure(0.2);
    fdem::threadCount::setThreads(n);
    Info<< type() << ' ' << name() << ": " << n
        << (n == 1 ? " thread (" : " threads (") << n << " of "
        << threadCount_->allowed() << " CPUs free of other jobs)" << endl;
}


Foam::scalar Foam::functionObjects::fdemSolid::solidTarget() const
{
    // One time step on from the solid's own time, unless the case's time
    // is elsewhere (an execute interval above 1): the case's time is not
    // the same to the bit after a restart (OpenFOAM takes it from the
    // time directory's name), the solid's is
    const scalar target = time_.value() - timeOrigin_;
    const scalar next = solid_->time() + time_.deltaTValue();
    return mag(target - next) <= 1e-9*time_.deltaTValue() ? next : target;
}


Foam::fileName Foam::functionObjects::fdemSolid::stateFile
(
    const fileName& timePath
) const
{
    return timePath/name()/"state";
}


void Foam::functionObjects::fdemSolid::writeSolidState() const
{
    const fileName file = stateFile(time_.timePath());
    mkDir(file.path());
    const fileName tmp = file + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        try
        {
            solid_->writeState(os);
            fdem::stateWriter ar(os);
            ar.section("fdemSolid");
            ar(timeOrigin_);
            ar(nSubSteps_);
            ar(vtk_->frameTimes());
            // The fluid coupling's part (the water exchange's links and
            // debts): a coupled run goes on as if not stopped
            ar.section("fluidCoupling");
            const bool coupled = bool(coupling_);
            ar(coupled);
            if (coupled)
            {
                coupling_->writeState(ar);
            }
            ar.section("end");
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << nl << "    writing " << tmp << exit(FatalError);
        }
        os.close();
        if (!os)
        {
            FatalErrorInFunction
                << "the solid's state could not be written to " << tmp
                << " (disk full?)" << exit(FatalError);
        }
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
    {
        FatalErrorInFunction
            << "could not rename " << tmp << " to " << file << exit(FatalError);
    }
}


void Foam::functionObjects::fdemSolid::readSolidState(const fileName& file)
{
    std::ifstream is(file, std::ios::binary);
    std::vector<double> frames;
    try
    {
        solid_->readState(is, file);
        fdem::stateReader ar(is, file);
        ar.section("fdemSolid");
        ar(timeOrigin_);
        ar(nSubSteps_);
        ar(frames);
        ar.section("fluidCoupling");
        bool coupled = false;
        ar(coupled);
        if (coupled != bool(coupling_))
        {
            throw fdem::error
            (
                coupled
              ? "the state is of a coupled run (ibPimpleFoam) and this run "
                "has no fluid: restart it with the solver that wrote it"
              : "the state is of a solid-only run (fdemSolidFoam) and this "
                "run has a fluid: restart it with the solver that wrote it"
            );
        }
        if (coupled)
        {
            coupling_->readState(ar);
        }
        ar.section("end");
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << nl << "    restarting at time " << time_.timeName()
            << " from " << file << exit(FatalError);
    }
    // The frames from the start time on are written again (the start's
    // now, the same state)
    const scalar tol = 1e-9*max(time_.deltaTValue(), SMALL);
    while (!frames.empty() && frames.back() > time_.value() - tol)
    {
        frames.pop_back();
    }
    try
    {
        vtk_->restart(frames);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << nl << "    restarting the VTK series at time "
            << time_.timeName() << exit(FatalError);
    }
    Info<< type() << ' ' << name() << ": restarted from " << file
        << " (solid time " << solid_->time() + timeOrigin_ << " s, "
        << solid_->nSteps() << " steps, " << solid_->joints().cracks().size()
        << " broken joints)" << nl << endl;
}


bool Foam::functionObjects::fdemSolid::write()
{
    clockTime timer;
    const fileName file = vtk_->write(*solid_, time_.value());
    outputWall_ += timer.timeIncrement();
    if (log_)
    {
        Info<< type() << ' ' << name() << ": wrote " << file.name() << endl;
    }
    return true;
}


bool Foam::functionObjects::fdemSolid::end()
{
    const scalar wall = clock_.elapsedTime();
    const std::array<int, 3> nDamaged = solid_->joints().nDamagedByMode();
    Info<< type() << ' ' << name() << ": " << nSubSteps_ << " solid steps, "
        << solid_->joints().nTensile() << " tensile, " << solid_->joints().nShear() << " shear, "
        << solid_->joints().nMixed() << " mixed cracks, " << nFragments_
        << " fragments, detached " << detachedVolume_ << ", eroded "
        << erodedVolume()[0] << "; damaged joints "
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
    if (solid_->flowPtr())
    {
        const fdem::flowStatistics& st = solid_->flowPtr()->statistics();
        Info<< "    of it the water in the rock: per-step pressures and forces "
            << st.stepWall << " s, " << st.nSolves << " flow solves "
            << st.solveWall << " s" << nl;
        if (wall > 0)
        {
            Info<< "    shares: water per step " << 100*st.stepWall/wall
                << " %, flow solves " << 100*st.solveWall/wall << " %" << nl;
        }
    }
    if (strong_ && time_.timeIndex() > 0)
    {
        Info<< "    strong coupling: " << nIterationsTotal_ << " solid passes"
            << " over " << time_.timeIndex() << " steps ("
            << scalar(nIterationsTotal_)/time_.timeIndex() << " a step, at"
            << " most " << maxIterationsSeen_ << "), " << nUnconverged_
            << " steps ended unconverged at maxIterations" << nl;
    }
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
    reportCost();
    Info<< endl;
    return true;
}


void Foam::functionObjects::fdemSolid::reportCost() const
{
    // The solid's steps by part (fdem::partTimes), the coupling's, the
    // output's; the rest of the run is the fluid's (and OpenFOAM's own)
    const scalar wall = clock_.elapsedTime();
    if (!(wall > 0))
    {
        return;
    }
    const fdem::partTimes& t = solid_->times();
    const scalar search = solid_->contactSearchWall();
    const scalar solidRest =
        max(solidWall_ - t.elements - t.joints - t.contact - t.water, 0);
    const scalar rest =
        max(wall - solidWall_ - forcesWall_ - mappingWall_ - outputWall_, 0);
    const List<Tuple2<word, scalar>> parts
    ({
        {"elements", t.elements},
        {"joints", t.joints},
        {"contact", t.contact},
        {"contactSearch", search},
        {"waterInTheRock", t.water},
        {"solidUpdateAndBCs", solidRest},
        {"fluidForces", forcesWall_},
        {"mapping", mappingWall_},
        {"output", outputWall_},
        {"fluidAndTheRest", rest},
        {"total", wall}
    });
    Info<< "    cost by part (% of the wall time):";
    for (const auto& part : parts)
    {
        if (part.first() == "total") continue;
        if (!coupling_ && (part.first() == "fluidForces" || part.first() == "mapping"))
        {
            continue;
        }
        Info<< ' ' << part.first() << ' ' << 100*part.second()/wall;
    }
    Info<< nl << "    (contactSearch is part of contact; with strong coupling"
        << " the solid's parts count every pass)" << nl;
    if (Pstream::master() && writeToFile())
    {
        autoPtr<OFstream> os =
            const_cast<fdemSolid&>(*this).createFile("cost");
        writeHeader(os(), "Wall time by part at the end of the run [s] and"
            " its share of the run's [%] (contactSearch is part of contact)");
        writeCommented(os(), "part");
        writeTabbed(os(), "wall");
        writeTabbed(os(), "share");
        os() << endl;
        for (const auto& part : parts)
        {
            os() << part.first() << tab << part.second() << tab
                << 100*part.second()/wall << endl;
        }
    }
}


// ************************************************************************* //
