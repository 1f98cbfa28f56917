/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "fdemProperties.H"

#include <algorithm>
#include <cctype>
#include <vector>
#include "gmshReader.H"
#include "ioError.H"
#include "Function1.H"
#include "Constant.H"

#include <memory>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    std::array<double, 3> toArray(const Foam::scalar s) { return {{s, 0, 0}}; }
    std::array<double, 3> toArray(const Foam::vector& v)
    {
        return {{v.x(), v.y(), v.z()}};
    }

    //- Entry key of dict as an OpenFOAM Function1 of time (constant,
    //  table, ramps, square, ...): a constant one sets value and returns
    //  no function (the core's fast path), any other returns the function
    template<class Type>
    std::function<std::array<double, 3>(double)> readFunctionOfTime
    (
        const Foam::word& key,
        const Foam::dictionary& dict,
        std::array<double, 3>& value
    )
    {
        using namespace Foam;
        std::shared_ptr<Function1<Type>> f(Function1<Type>::New(key, dict).ptr());
        if (isA<Function1Types::Constant<Type>>(*f))
        {
            value = toArray(f->value(0));
            return {};
        }
        return [f](const double t) { return toArray(f->value(t)); };
    }
}

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fdemProperties, 0);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fdemProperties::getAbove
(
    const dictionary& dict,
    const word& key,
    const scalar lower,
    const bool strict
)
{
    const scalar value = dict.get<scalar>(key);
    if (strict ? !(value > lower) : !(value >= lower))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << value << " in "
            << dict.name() << ": allowed " << (strict ? "> " : ">= ")
            << lower << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::fdemProperties::getAboveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lower,
    const bool strict
)
{
    return dict.found(key) ? getAbove(dict, key, lower, strict) : deflt;
}


namespace
{
    //- Edits (insert, delete, substitute) from a to b, case-blind
    Foam::label editDistance(const Foam::word& a, const Foam::word& b)
    {
        std::vector<Foam::label> d(b.size() + 1);
        for (size_t j = 0; j <= b.size(); ++j) d[j] = Foam::label(j);
        for (size_t i = 1; i <= a.size(); ++i)
        {
            Foam::label diag = d[0];
            d[0] = Foam::label(i);
            for (size_t j = 1; j <= b.size(); ++j)
            {
                const Foam::label up = d[j];
                const bool same =
                    std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
                d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (same ? 0 : 1)});
                diag = up;
            }
        }
        return d[b.size()];
    }
}


void Foam::fdemProperties::checkEntries
(
    const dictionary& dict,
    const wordList& allowed,
    const bool nearOnly
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (allowed.found(key))
        {
            continue;
        }
        word nearest;
        label best = labelMax;
        for (const word& w : allowed)
        {
            const label d = editDistance(key, w);
            if (d < best)
            {
                best = d;
                nearest = w;
            }
        }
        const bool near = best <= max(label(2), label(key.size()/3));
        if (nearOnly && !near)
        {
            continue;
        }
        FatalIOErrorInFunction(dict)
            << "unknown entry '" << key << "' in " << dict.name();
        if (near)
        {
            FatalIOError << " (did you mean '" << nearest << "'?)";
        }
        if (nearOnly)
        {
            FatalIOError
                << " (other names are allowed here as $variables, not"
                << " this close to a keyword)";
        }
        FatalIOError
            << "; allowed: " << flatOutput(allowed) << exit(FatalIOError);
    }
}


fdem::materialSettings Foam::fdemProperties::readMaterial
(
    const dictionary& dict
)
{
    fdem::materialSettings m;
    m.model = dict.getOrDefault<word>("model", "stVenantKirchhoff");
    checkEntries
    (
        dict,
        {
            "E", "nu", "rho", "damping", "massDamping", "initialStress",
            "initialVelocity", "poroModel", "biotUndrainedCoeffs",
            "biotDrainedCoeffs", "phase", "model", m.model + "Coeffs"
        }
    );
    m.coeffs = readCoeffs(dict, m.model);
    m.E = getAbove(dict, "E", 0);
    // Bounds of matter (diamond 1.2e12 Pa, osmium 22,600 kg/m^3) with room
    // to spare: beyond them a typo (a missing "e-3", Pa for MPa twice)
    if (!(m.E <= 1e14))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'E' = " << m.E << " in " << dict.name() << ": allowed"
            << " 0 < E <= 1e14 Pa (the stiffest solid, diamond, has 1.2e12)"
            << exit(FatalIOError);
    }
    m.nu = dict.get<scalar>("nu");
    if (!(m.nu > -1 && m.nu < 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'nu' = " << m.nu << " in " << dict.name()
            << ": allowed -1 < nu < 0.5" << exit(FatalIOError);
    }
    m.rho = getAbove(dict, "rho", 0);
    if (!(m.rho <= 1e6))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'rho' = " << m.rho << " in " << dict.name()
            << ": allowed 0 < rho <= 1e6 kg/m^3 (the densest solid, osmium,"
            << " has 22,600)" << exit(FatalIOError);
    }
    m.damping = getAboveOrDefault(dict, "damping", 0, 0, false);
    m.massDamping = getAboveOrDefault(dict, "massDamping", 0, 0, false);
    if (dict.found("initialStress"))
    {
        const symmTensor s0 = dict.get<symmTensor>("initialStress");
        // OpenFOAM orders xx xy xz yy yz zz; the core xx yy zz xy yz xz
        m.initialStress = {{s0.xx(), s0.yy(), s0.zz(), s0.xy(), s0.yz(), s0.xz()}};
    }
    if (dict.found("initialVelocity"))
    {
        const vector v0 = dict.get<vector>("initialVelocity");
        m.initialVelocity = {{v0.x(), v0.y(), v0.z()}};
    }
    m.poroModel = dict.getOrDefault<word>("poroModel", "none");
    m.poroCoeffs = readCoeffs(dict, m.poroModel);
    m.phase = dict.getOrDefault<word>("phase", word::null);
    return m;
}


fdem::modelCoeffs Foam::fdemProperties::readCoeffs
(
    const dictionary& dict,
    const word& model
)
{
    const word coeffsName = model + "Coeffs";
    fdem::modelCoeffs c(dict.name() + "." + coeffsName);
    const dictionary* cd = dict.findDict(coeffsName);
    if (!cd)
    {
        return c;
    }
    for (const entry& e : *cd)
    {
        if (e.isDict())
        {
            FatalIOErrorInFunction(*cd)
                << "entry '" << e.keyword() << "' in " << cd->name()
                << " is a dictionary: allowed a number or a word"
                << exit(FatalIOError);
        }
        ITstream& is = e.stream();
        token t(is);
        if (t.isNumber())
        {
            c.set(e.keyword(), t.number());
        }
        else if (t.isWord())
        {
            c.setWord(e.keyword(), t.wordToken());
        }
        else
        {
            FatalIOErrorInFunction(*cd)
                << "entry '" << e.keyword() << "' in " << cd->name()
                << " is neither a number nor a word" << exit(FatalIOError);
        }
    }
    return c;
}


fdem::jointSettings Foam::fdemProperties::readJointClass
(
    const dictionary& dict,
    const wordList& selection
)
{
    fdem::jointSettings j;
    wordList allowed
    {
        "kn", "kt", "kc", "model", "elasticCoeffs", "cohesiveCoeffs"
    };
    allowed.append(selection);
    checkEntries(dict, allowed);
    j.kn = getAbove(dict, "kn", 0);
    j.kt = getAboveOrDefault(dict, "kt", j.kn, 0);
    j.kc = getAboveOrDefault(dict, "kc", -1, 0);
    j.model = dict.getOrDefault<word>("model", "elastic");
    j.coeffs = readCoeffs(dict, j.model);
    return j;
}


fdem::boundaryConditionSettings
Foam::fdemProperties::readBoundaryCondition(const dictionary& dict)
{
    fdem::boundaryConditionSettings bc;
    bc.group = dict.dictName();
    checkEntries
    (
        dict,
        {
            "type", "value", "valueCoeffs", "components", "rampTime",
            "porePressure"
        }
    );

    const word type = dict.get<word>("type");
    try
    {
        bc.type = fdem::bcTypeFromString(type);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'type' = " << type << " in " << dict.name()
            << ": allowed fixed, velocity, traction, pressure, monitor"
            << exit(FatalIOError);
    }

    switch (bc.type)
    {
        case fdem::bcType::velocity:
        case fdem::bcType::traction:
        {
            bc.valueOf = readFunctionOfTime<vector>("value", dict, bc.value);
            break;
        }
        case fdem::bcType::pressure:
        {
            bc.valueOf = readFunctionOfTime<scalar>("value", dict, bc.value);
            break;
        }
        default:
            break;
    }

    if (dict.found("components"))
    {
        const wordList comps = dict.get<wordList>("components");
        bc.components = {{false, false, false}};
        for (const word& c : comps)
        {
            if (c == "x") bc.components[0] = true;
            else if (c == "y") bc.components[1] = true;
            else if (c == "z") bc.components[2] = true;
            else
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'components' has '" << c << "' in "
                    << dict.name() << ": allowed x, y, z"
                    << exit(FatalIOError);
            }
        }
    }
    bc.rampTime = getAboveOrDefault(dict, "rampTime", 0, 0, false);
    if (dict.found("porePressure"))
    {
        bc.hasPorePressure = true;
        bc.porePressure = dict.get<scalar>("porePressure");
    }
    return bc;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fdemProperties::fdemProperties
(
    const Time& runTime,
    const word& dictName
)
:
    IOdictionary
    (
        IOobject
        (
            dictName,
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    meshFile_(),
    settings_(),
    vtkAscii_(false),
    deltaT_(-1)
{
    readSettings();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fdemProperties::readSettings()
{
    const dictionary& dict = *this;

    // A misspelt keyword at the top (the rest may be $variables)
    checkEntries
    (
        dict,
        {
            "mesh", "materials", "joints", "contact", "boundaryConditions",
            "poreWater", "gravity", "quasiStatic", "safetyFactor",
            "rigidFragmentVolume", "deltaT", "vtkFormat"
        },
        true
    );

    meshFile_ = dict.get<fileName>("mesh");
    meshFile_.expand();
    if (!meshFile_.isAbsolute())
    {
        // (in parallel the case's, not the processor directory's)
        meshFile_ = time().globalPath()/meshFile_;
    }
    if (!isFile(meshFile_))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'mesh' = " << meshFile_ << " in " << dict.name()
            << ": no such file; allowed a gmsh .msh file (format 2.2, 4.0"
            << " or 4.1) or another mesh format gmsh reads (UNV, .mesh,"
            << " ...), relative to the case directory" << exit(FatalIOError);
    }

    const dictionary& materials = dict.subDict("materials");
    if (materials.empty())
    {
        FatalIOErrorInFunction(materials)
            << "'materials' in " << dict.name() << " is empty: give one"
            << " sub-dictionary per cell physical group" << exit(FatalIOError);
    }
    for (const entry& e : materials)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(materials)
                << "entry '" << e.keyword() << "' in " << materials.name()
                << " is not a dictionary: allowed one sub-dictionary per cell"
                << " physical group" << exit(FatalIOError);
        }
        settings_.materials[e.keyword()] = readMaterial(e.dict());
    }

    const dictionary& joints = dict.subDict("joints");
    settings_.joints =
        readJointClass(joints, {"intraGrain", "interGrain", "classes"});
    {
        // A class inherits what it does not set from 'joints'
        dictionary base(joints);
        for (const word cls : {"intraGrain", "interGrain", "classes"})
        {
            base.remove(cls);
        }
        using sel = fdem::jointClassSettings::selection;
        const auto readClass = [&]
        (
            const dictionary& own,
            const sel select
        )
        {
            dictionary classDict(base);
            classDict.merge(own);
            classDict.name() = own.name();
            fdem::jointClassSettings c;
            c.name = own.dictName();
            c.select = select;
            c.joints = readJointClass
            (
                classDict,
                select == sel::between ? wordList{"between"}
              : select == sel::within ? wordList{"within"} : wordList()
            );
            return c;
        };

        // By phase, in the order given: before intraGrain and interGrain
        if (joints.found("classes"))
        {
            const dictionary& classes = joints.subDict("classes");
            for (const entry& e : classes)
            {
                if (!e.isDict())
                {
                    FatalIOErrorInFunction(classes)
                        << "entry '" << e.keyword() << "' in "
                        << classes.name() << " is not a dictionary: allowed"
                        << " one sub-dictionary per joint class, with"
                        << " 'between (phaseA phaseB)' or 'within phase'"
                        << exit(FatalIOError);
                }
                const dictionary& own = e.dict();
                const bool between = own.found("between");
                const bool within = own.found("within");
                if (between == within)
                {
                    FatalIOErrorInFunction(own)
                        << "joint class " << own.name() << ": "
                        << (between ? "both" : "neither of") << " 'between'"
                        << " and 'within' given: allowed one, between"
                        << " (phaseA phaseB) for the joints between two cell"
                        << " groups of these phases, within phase for the"
                        << " joints inside one cell group of it (a"
                        << " material's phase: its entry 'phase', default"
                        << " the cell group's name)" << exit(FatalIOError);
                }
                fdem::jointClassSettings c =
                    readClass(own, between ? sel::between : sel::within);
                if (between)
                {
                    const wordList ph = own.get<wordList>("between");
                    if (ph.size() != 2)
                    {
                        FatalIOErrorInFunction(own)
                            << "entry 'between' = " << ph << " in "
                            << own.name() << ": allowed two phases"
                            << exit(FatalIOError);
                    }
                    c.phases = {ph[0], ph[1]};
                }
                else
                {
                    c.phases = {own.get<word>("within")};
                }
                settings_.jointClasses.push_back(c);
            }
        }
        if (joints.found("intraGrain"))
        {
            settings_.jointClasses.push_back
            (
                readClass(joints.subDict("intraGrain"), sel::intraGrain)
            );
        }
        if (joints.found("interGrain"))
        {
            settings_.jointClasses.push_back
            (
                readClass(joints.subDict("interGrain"), sel::interGrain)
            );
        }
    }

    if (dict.found("contact"))
    {
        const dictionary& contact = dict.subDict("contact");
        checkEntries(contact, {"model", "penaltyCoeffs"});
        settings_.contactModel = contact.get<word>("model");
        settings_.contactCoeffs = readCoeffs(contact, settings_.contactModel);
    }

    if (dict.found("boundaryConditions"))
    {
        const dictionary& bcs = dict.subDict("boundaryConditions");
        for (const entry& e : bcs)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(bcs)
                    << "entry '" << e.keyword() << "' in " << bcs.name()
                    << " is not a dictionary: allowed one sub-dictionary per"
                    << " facet physical group" << exit(FatalIOError);
            }
            settings_.boundaryConditions.push_back
            (
                readBoundaryCondition(e.dict())
            );
        }
    }

    if (dict.found("poreWater"))
    {
        const dictionary& w = dict.subDict("poreWater");
        fdem::flowSettings& f = settings_.flow;
        f.fluid.viscosity =
            getAboveOrDefault(w, "viscosity", f.fluid.viscosity, 0);
        f.fluid.bulkModulus =
            getAboveOrDefault(w, "bulkModulus", f.fluid.bulkModulus, 0);
        f.fluid.density = getAboveOrDefault(w, "density", f.fluid.density, 0);
        f.fluid.pMin = w.getOrDefault<scalar>("pMin", f.fluid.pMin);
        f.interval = w.getOrDefault<label>("interval", f.interval);
        if (f.interval < 1)
        {
            FatalIOErrorInFunction(w)
                << "entry 'interval' = " << f.interval << " in " << w.name()
                << ": allowed an integer >= 1 (solid steps between the"
                << " implicit flow solves)" << exit(FatalIOError);
        }
        f.crackFlowModel = w.getOrDefault<word>("crackFlow", "none");
        f.crackFlowCoeffs = readCoeffs(w, f.crackFlowModel);
        f.poreChambers =
            w.getOrDefault<Switch>("enclosedPores", f.poreChambers);
        checkEntries
        (
            w,
            {
                "viscosity", "bulkModulus", "density", "pMin", "interval",
                "crackFlow", word(f.crackFlowModel + "Coeffs"),
                "enclosedPores"
            }
        );
    }

    if (dict.found("gravity"))
    {
        settings_.gravityOf =
            readFunctionOfTime<vector>("gravity", dict, settings_.gravity);
    }

    // Quasi-static: each time step a load level relaxed to its static state
    if (dict.found("quasiStatic"))
    {
        const dictionary& q = dict.subDict("quasiStatic");
        checkEntries(q, {"enabled", "tolerance", "maxIterations"});
        fdem::quasiStaticSettings& s = settings_.quasiStatic;
        s.on = q.getOrDefault<Switch>("enabled", true);
        s.tolerance = getAboveOrDefault(q, "tolerance", s.tolerance, 0);
        if (s.tolerance >= 1)
        {
            FatalIOErrorInFunction(q)
                << "entry 'tolerance' = " << s.tolerance << " in " << q.name()
                << ": allowed 0 < tolerance < 1 (the out-of-balance force"
                << " over the reactions and loads at a static state)"
                << exit(FatalIOError);
        }
        const label maxIt = q.getOrDefault<label>("maxIterations", 1000000);
        if (maxIt < 1)
        {
            FatalIOErrorInFunction(q)
                << "entry 'maxIterations' = " << maxIt << " in " << q.name()
                << ": allowed an integer >= 1 (relaxation steps per load"
                << " level)" << exit(FatalIOError);
        }
        s.maxIterations = maxIt;
    }

    settings_.safetyFactor = getAboveOrDefault(dict, "safetyFactor", 0.5, 0);
    if (settings_.safetyFactor > 1)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'safetyFactor' = " << settings_.safetyFactor << " in "
            << dict.name() << ": allowed 0 < safetyFactor <= 1"
            << exit(FatalIOError);
    }

    // Detached fragments up to this volume move rigidly (fdem::rigidFragments)
    settings_.rigidFragmentVolume =
        getAboveOrDefault(dict, "rigidFragmentVolume", 0, 0, false);

    deltaT_ = getAboveOrDefault(dict, "deltaT", -1, 0);

    const word format = dict.getOrDefault<word>("vtkFormat", "binary");
    if (format != "binary" && format != "ascii")
    {
        FatalIOErrorInFunction(dict)
            << "entry 'vtkFormat' = " << format << " in " << dict.name()
            << ": allowed binary, ascii" << exit(FatalIOError);
    }
    vtkAscii_ = (format == "ascii");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fdem::conformingMesh Foam::fdemProperties::readMesh() const
{
    try
    {
        return fdem::gmshReader::read(meshFile_);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(*this)
            << "entry 'mesh' = " << meshFile_ << " in " << name()
            << ": " << e.what() << exit(FatalIOError);
    }
    return fdem::conformingMesh();
}


// ************************************************************************* //
