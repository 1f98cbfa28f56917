/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "solidVtkOutput.H"
#include "OSspecific.H"
#include "vtkWriter.H"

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
    nWritten_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::solidVtkOutput::write
(
    const fdem::solid& solid,
    const scalar time
)
{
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

    const fileName file = dir_/(name_ + "_" + Foam::name(nWritten_) + ".vtu");
    series_->write(vtk, time, file);
    ++nWritten_;
    return file;
}


// ************************************************************************* //
