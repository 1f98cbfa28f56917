/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::neoHookean

Description
    Compressible neo-Hookean hyperelasticity, selected as "neoHookean"
    (Bonet and Wood, Nonlinear continuum mechanics for finite element
    analysis, the compressible neo-Hookean material):

        W = G/2 (tr C - 3) - G ln J + lambda/2 (ln J)^2
        S = G (I - C^-1) + lambda ln J C^-1       (second Piola-Kirchhoff)

    C = F^T F, J = det F; in 2D plane strain C_zz = 1, so tr C - 3 =
    tr C_2 - 2, C^-1 is the in-plane block's inverse and S_zz = lambda
    ln J. At small strain it is the linear elastic law of the same lambda,
    G (and St Venant-Kirchhoff's); unlike that one its energy grows
    without bound as J -> 0, so an element is not crushed through itself
    (a jet's crushed zone, a fragment's impact). Undefined for J <= 0: an
    inverted element gives a non-finite force, which the solid's
    non-finite check stops. It stiffens under compression (tangent ~
    lambda (1 - ln J)/J) beyond the reference P-wave modulus the stable
    step is estimated with: a block released from 40 % compression
    drifts 1.9 % at the automatic step, 0.5 % at half of it
    (tests/unit/core stressLaw): a smaller safetyFactor where elements
    are crushed.

    Coefficients: none (the material's E, nu).

SourceFiles
    neoHookean.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_neoHookean_H
#define fdem_neoHookean_H

#include "elementKernel.H"

#include <cmath>

namespace fdem
{

class neoHookean final
:
    public elementMaterialKernel<neoHookean>
{
public:

    std::string type() const override { return "neoHookean"; }

    //- PK2 stress S (in-plane), energy W per reference volume and the
    //  out-of-plane S_zz (2D) from F (E unused)
    template<int Dim>
    void stress
    (
        const Eigen::Matrix<double, Dim, Dim>& F,
        const Eigen::Matrix<double, Dim, Dim>&,
        const materialConstants& m,
        Eigen::Matrix<double, Dim, Dim>& S,
        double& W,
        double& Szz
    ) const
    {
        using mat = Eigen::Matrix<double, Dim, Dim>;
        const mat C = F.transpose()*F;
        const mat Cinv = C.inverse();
        const double lnJ = std::log(F.determinant());
        S = m.G*(mat::Identity() - Cinv) + (m.lambda*lnJ)*Cinv;
        W = 0.5*m.G*(C.trace() - Dim) - m.G*lnJ + 0.5*m.lambda*lnJ*lnJ;
        Szz = m.lambda*lnJ;
    }
};

} // End namespace fdem

#endif
