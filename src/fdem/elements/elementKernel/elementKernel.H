/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Function
    fdem::elementKernel

Description
    The element forces of one stress law's elements (an elementList), with
    the concrete law (elementMaterialKernel<Law>: its stress inlined):
    each element writes (not adds) the forces of its own dim+1 nodes, so
    the loop needs no clearing pass and no atomics; the energy and the
    damping power are summed in a fixed order (chunkedLoop).

\*---------------------------------------------------------------------------*/

#ifndef fdem_elementKernel_H
#define fdem_elementKernel_H

#include "discretisation.H"
#include "deterministicSum.H"
#include "elementMaterial.H"
#include "simplexElement.H"

namespace fdem
{

//- Inputs and outputs of the element kernel
struct elementKernelData
{
    const discretisation* d = nullptr;

    //- Constants per material, material per element
    const materialConstants* materials = nullptr;
    const int* elementMaterial = nullptr;

    //- Node positions and velocities; forces (written)
    const std::array<std::vector<double>, 3>* x = nullptr;
    const std::array<std::vector<double>, 3>* v = nullptr;
    std::array<std::vector<double>, 3>* f = nullptr;

    //- Output per element: alpha p (undrained pore pressure); nullptr:
    //  no pore pressure
    double* elementAlphaP = nullptr;
};


//- Positions (and velocities) of element e's nodes and its Dm^-1
template<int Dim>
inline void gatherElement
(
    const elementKernelData& in,
    const int e,
    double xe[Dim + 1][Dim],
    double ve[Dim + 1][Dim],
    typename simplexElement<Dim>::mat& DmInv
)
{
    constexpr int nv = Dim + 1;
    const discretisation& d = *in.d;
    for (int k = 0; k < nv; ++k)
    {
        const int n = e*nv + k;
        for (int c = 0; c < Dim; ++c)
        {
            xe[k][c] = (*in.x)[c][n];
            if (ve) ve[k][c] = (*in.v)[c][n];
        }
    }
    for (int r = 0; r < Dim; ++r)
    {
        for (int s = 0; s < Dim; ++s) DmInv(r, s) = d.DmInv_[r*Dim + s][e];
    }
}


//- Forces of the listed elements with law; returns their elastic energy
//  and damping power
template<int Dim, class Law>
inline std::array<double, 2> elementForces
(
    const Law& law,
    const elementKernelData& in,
    const elementList& elements
)
{
    using elem = simplexElement<Dim>;
    constexpr int nv = Dim + 1;
    const discretisation& d = *in.d;
    std::array<std::vector<double>, 3>& f = *in.f;
    return chunkedLoop<2>
    (
        elements.n,
        [&](const int i, std::array<double, 2>& acc)
        {
            const int e = elements[i];
            double xe[nv][Dim], ve[nv][Dim], fe[nv][Dim] = {};
            typename elem::mat DmInv;
            gatherElement<Dim>(in, e, xe, ve, DmInv);
            double W, Pd, p;
            const materialConstants& mat = in.materials[in.elementMaterial[e]];
            elem::forces(xe, ve, DmInv, d.V0_[e], law, mat, fe, W, Pd, p);
            if (in.elementAlphaP) in.elementAlphaP[e] = mat.poro.alpha*p;
            for (int k = 0; k < nv; ++k)
            {
                for (int c = 0; c < Dim; ++c) f[c][e*nv + k] = fe[k][c];
            }
            acc[0] += W;
            acc[1] += Pd;
        }
    );
}


//- Base of a concrete stress law Law (final, deriving from it): the
//  elementMaterial interface run with Law. Law provides
//  template<int Dim> stress(F, E, m, S, W, Szz) (see simplexElement)
template<class Law>
class elementMaterialKernel
:
    public elementMaterial
{
    const Law& law() const { return static_cast<const Law&>(*this); }

public:

    std::array<double, 2> forces
    (
        const int dim,
        const elementKernelData& in,
        const elementList& elements
    ) const override
    {
        return dim == 2
          ? elementForces<2>(law(), in, elements)
          : elementForces<3>(law(), in, elements);
    }

    void cauchy
    (
        const int dim,
        const elementKernelData& in,
        const int e,
        const double alphaDpDrained,
        double sigma[6]
    ) const override
    {
        const materialConstants& m = in.materials[in.elementMaterial[e]];
        if (dim == 2)
        {
            double xe[3][2];
            simplexElement<2>::mat DmInv;
            gatherElement<2>(in, e, xe, nullptr, DmInv);
            simplexElement<2>::cauchy(xe, DmInv, law(), m, sigma, alphaDpDrained);
        }
        else
        {
            double xe[4][3];
            simplexElement<3>::mat DmInv;
            gatherElement<3>(in, e, xe, nullptr, DmInv);
            simplexElement<3>::cauchy(xe, DmInv, law(), m, sigma, alphaDpDrained);
        }
    }
};

} // End namespace fdem

#endif
