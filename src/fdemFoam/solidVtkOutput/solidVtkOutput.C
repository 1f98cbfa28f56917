/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "solidVtkOutput.H"
#include "poreFlow.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "vtkWriter.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidVtkOutput::solidVtkOutput
(
    const fileName& caseDir,
    const word& name,
    bool ascii
)
:
    dir_(caseDir/"VTK"/name),
    name_(name),
    ascii_(ascii),
    series_(new fdem::vtkSeriesWriter(caseDir/"VTK"/(name + ".pvd"))),
    crackSeries_
    (
        new fdem::vtkSeriesWriter(caseDir/"VTK"/(name + "Cracks.pvd"))
    ),
    nWritten_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::solidVtkOutput::write
(
    const fdem::solid& solid,
    const scalar time
)
{
    const fileName file = dir_/(name_ + "_" + Foam::name(nWritten_) + ".vtu");
    ++nWritten_;
    frameTimes_.push_back(time);
    // Every processor holds the whole solid: the master writes it
    if (!Pstream::master())
    {
        return file;
    }
    mkDir(dir_);

    const int nNodes = solid.nNodes();
    const int nElements = solid.nElements();
    const int nv = solid.nElementNodes();

    fdem::vtkWriter vtk
    (
        ascii_ ? fdem::vtkWriter::format::ascii
               : fdem::vtkWriter::format::appended
    );
    vtk.setTime(time);
    vtk.setPoints(solid.x(), solid.y(), solid.z());

    // Owned nodes: element e's vertices are e*nv .. e*nv + nv - 1
    std::vector<int> connectivity(size_t(nElements)*nv);
    for (size_t i = 0; i < connectivity.size(); ++i)
    {
        connectivity[i] = int(i);
    }
    vtk.setCells
    (
        connectivity,
        nv,
        solid.dim() == 2
      ? fdem::vtkWriter::triangle
      : fdem::vtkWriter::tetra
    );

    std::vector<double> dx(nNodes), dy(nNodes), dz(nNodes);
    for (int i = 0; i < nNodes; ++i)
    {
        dx[i] = solid.x()[i] - solid.X0()[i];
        dy[i] = solid.y()[i] - solid.Y0()[i];
        dz[i] = solid.z()[i] - solid.Z0()[i];
    }
    vtk.addPointData("displacement", dx, dy, dz);
    vtk.addPointData("velocity", solid.vx(), solid.vy(), solid.vz());

    fdem::stressField s;
    solid.elementStress(s);
    vtk.addCellData
    (
        "stress",
        s.sigma[0], s.sigma[1], s.sigma[2], s.sigma[3], s.sigma[4], s.sigma[5]
    );
    vtk.addCellData("sigma1", s.sigma1);
    vtk.addCellData("sigma3", s.sigma3);
    std::vector<double> diff(nElements);
    for (int e = 0; e < nElements; ++e)
    {
        diff[e] = s.sigma1[e] - s.sigma3[e];
    }
    vtk.addCellData("differentialStress", diff);
    vtk.addCellData("group", solid.elementGroup());

    // Largest damage of an element's joints: > 0 where a crack has started
    // (the joint is past its strength, softening), 1 where one is broken
    std::vector<double> damage(nElements, 0.0);
    for (int j = 0; j < solid.nJoints(); ++j)
    {
        const double D = solid.joints().jointDamage(j);
        if (D <= 0) continue;
        const std::array<int, 6> nodes = solid.jointNodes(j);
        for (const int n : {nodes[0], nodes[1]})
        {
            damage[n/nv] = std::max(damage[n/nv], D);
        }
    }
    vtk.addCellData("damage", damage);

    // Fragment ids are renumbered so that the largest is 0
    const fdem::fragmentInfo frag = solid.fragments();
    std::vector<int> fragment(frag.elementFragment);
    for (int& f : fragment)
    {
        f = (f == frag.largest) ? 0 : (f < frag.largest ? f + 1 : f);
    }
    vtk.addCellData("fragment", fragment);

    if (solid.poroActive())
    {
        std::vector<double> p;
        solid.elementPorePressure(p);
        vtk.addCellData("porePressure", p);
    }

    // The crack water: the largest pressure of an element's wet cracks,
    // and whether it has one (1 wet, 2 open water)
    const fdem::poreFlow* flow = solid.flowPtr();
    if (flow && flow->crackFlow())
    {
        std::vector<double> pc(nElements, 0.0);
        std::vector<int> wet(nElements, 0);
        for (int j = 0; j < solid.nJoints(); ++j)
        {
            const int w = flow->jointWet()[j];
            if (!w) continue;
            const double p = flow->crackPressure(j);
            const std::array<int, 6> nodes = solid.jointNodes(j);
            for (const int n : {nodes[0], nodes[1]})
            {
                pc[n/nv] = std::max(pc[n/nv], p);
                wet[n/nv] = std::max(wet[n/nv], w);
            }
        }
        vtk.addCellData("crackPressure", pc);
        vtk.addCellData("wetCrack", wet);
    }

    series_->write(vtk, time, file);
    writeCracks(solid, time, nWritten_ - 1);
    return file;
}


void Foam::solidVtkOutput::restart(const std::vector<double>& times)
{
    // The files of the earlier run that are there (a case copied without
    // its VTK folder lists none); the numbering goes on after them all
    frameTimes_ = times;
    nWritten_ = label(times.size());
    if (!Pstream::master())
    {
        return;
    }
    mkDir(dir_);
    mkDir(dir_ + "Cracks");
    for (size_t i = 0; i < times.size(); ++i)
    {
        const word n(Foam::name(label(i)) + ".vtu");
        const fileName solidFile(dir_/(name_ + "_" + n));
        const fileName crackFile(fileName(dir_ + "Cracks")/(name_ + "Cracks_" + n));
        if (isFile(solidFile)) series_->add(times[i], solidFile);
        if (isFile(crackFile)) crackSeries_->add(times[i], crackFile);
    }
}


Foam::fileName Foam::solidVtkOutput::writeCracks
(
    const fdem::solid& solid,
    const scalar time,
    const label frame
)
{
    const fileName dir(dir_ + "Cracks");
    mkDir(dir);

    const int dim = solid.dim();
    const std::vector<fdem::crack>& cracks = solid.joints().cracks();
    const int nCracks = int(cracks.size());

    // The facet of each broken joint on its first side: nodes 0, 2 (, 4)
    std::vector<double> x, y, z;
    std::vector<int> connectivity;
    std::vector<int> mode(nCracks), interGrain(nCracks), jointClass(nCracks);
    std::vector<double> breakTime(nCracks);
    for (int i = 0; i < nCracks; ++i)
    {
        const std::array<int, 6> nodes = solid.jointNodes(cracks[i].joint);
        for (int k = 0; k < dim; ++k)
        {
            const int n = nodes[2*k];
            connectivity.push_back(int(x.size()));
            x.push_back(solid.x()[n]);
            y.push_back(solid.y()[n]);
            z.push_back(solid.z()[n]);
        }
        mode[i] = cracks[i].mode;
        breakTime[i] = cracks[i].time;
        interGrain[i] = cracks[i].interGrain;
        jointClass[i] = cracks[i].jointClass;
    }

    fdem::vtkWriter vtk
    (
        ascii_ ? fdem::vtkWriter::format::ascii
               : fdem::vtkWriter::format::appended
    );
    vtk.setTime(time);
    vtk.setPoints(x, y, z);
    vtk.setCells
    (
        connectivity,
        dim,
        dim == 2 ? fdem::vtkWriter::line : fdem::vtkWriter::triangle
    );
    vtk.addCellData("mode", mode);
    vtk.addCellData("time", breakTime);
    vtk.addCellData("interGrain", interGrain);
    if (solid.joints().classNames().size() > 1)
    {
        vtk.addCellData("jointClass", jointClass);
    }

    const fileName file =
        dir/(name_ + "Cracks_" + Foam::name(frame) + ".vtu");
    crackSeries_->write(vtk, time, file);
    return file;
}


// ************************************************************************* //
