/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::stVenantKirchhoff

Description
    St Venant-Kirchhoff hyperelasticity, selected as "stVenantKirchhoff"
    (the default, Munjiza's and Y-Geo's):

        S = lambda tr(E) I + 2 G E               (second Piola-Kirchhoff)
        W = lambda/2 tr(E)^2 + G E:E              (per reference volume)

    E = (F^T F - I)/2 is rotation invariant, so rigid rotations give no
    stress, and at small strain S -> the linear elastic stress (plane strain
    in 2D: E_zz = 0, S_zz = lambda tr(E)). Under strong compression it
    softens (the stress turns back beyond a stretch of 1/sqrt(3) in
    uniaxial strain) and an element can be pushed through itself:
    neoHookean does not.

    Coefficients: none (the material's E, nu).

SourceFiles
    stVenantKirchhoff.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_stVenantKirchhoff_H
#define fdem_stVenantKirchhoff_H

#include "elementKernel.H"

namespace fdem
{

class stVenantKirchhoff final
:
    public elementMaterialKernel<stVenantKirchhoff>
{
public:

    std::string type() const override { return "stVenantKirchhoff"; }

    //- PK2 stress S (in-plane), energy W per reference volume and the
    //  out-of-plane S_zz (2D) from F and E = (F^T F - I)/2
    template<int Dim>
    void stress
    (
        const Eigen::Matrix<double, Dim, Dim>&,
        const Eigen::Matrix<double, Dim, Dim>& E,
        const materialConstants& m,
        Eigen::Matrix<double, Dim, Dim>& S,
        double& W,
        double& Szz
    ) const
    {
        using mat = Eigen::Matrix<double, Dim, Dim>;
        const double trE = E.trace();
        S = (m.lambda*trE)*mat::Identity() + (2*m.G)*E;
        W = 0.5*m.lambda*trE*trE + m.G*E.squaredNorm();
        Szz = m.lambda*trE;
    }
};

} // End namespace fdem

#endif
