/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::simplexElement

Description
    Element kernel of the linear simplex (Dim = 2: triangle, plane strain;
    Dim = 3: tetrahedron), finite strain:

        F = Ds Dm^-1     (current / reference edge vectors X_k - X_0)
        E = (F^T F - I)/2
        P = F (S(F) + S0) + J sigma_visc F^-T
        W = W(F) + S0:E
        f_k = -V0 P Dm^-T e_k,  f_0 = -sum_k f_k

    with S(F), W(F) the stress law's (Law: fdem::stVenantKirchhoff,
    fdem::neoHookean; in 2D plane strain, F_zz = 1), S0 and sigma_visc
    from materialConstants, plus the undrained pore term
    P_p = -alpha (p - p0) F^-T when the material has pore pressure (see
    biotUndrained). A drained material's pore term (biotDrained: p from
    fdem::poreFlow) is not in forces(): poreForces() gives it on its own,
    so that its work is booked as the water's. The kernel reads and writes
    only its own dim+1 nodes.

\*---------------------------------------------------------------------------*/

#ifndef fdem_simplexElement_H
#define fdem_simplexElement_H

#include "materialConstants.H"

#include <Eigen/Dense>

#include <cmath>

namespace fdem
{

template<int Dim>
struct simplexElement
{
    using mat = Eigen::Matrix<double, Dim, Dim>;

    //- In-plane part of the pre-stress as a matrix
    static inline mat preStress(const materialConstants& m)
    {
        mat S0;
        if constexpr (Dim == 2)
        {
            S0 << m.S0[0], m.S0[3], m.S0[3], m.S0[1];
        }
        else
        {
            S0 << m.S0[0], m.S0[3], m.S0[5],
                  m.S0[3], m.S0[1], m.S0[4],
                  m.S0[5], m.S0[4], m.S0[2];
        }
        return S0;
    }

    //- Green-Lagrange strain, PK2 stress (in-plane, with the pre-stress),
    //  the law's energy per reference volume and its out-of-plane PK2
    //  S_zz (2D, plane strain; without the pre-stress) from F
    template<class Law>
    static inline void strainStress
    (
        const mat& F,
        const Law& law,
        const materialConstants& m,
        mat& E,
        mat& S,
        double& W,
        double& Szz
    )
    {
        E = 0.5*(F.transpose()*F - mat::Identity());
        law.template stress<Dim>(F, E, m, S, W, Szz);
        S += preStress(m);
    }

    //- Nodal forces f (added to), elastic energy W, damping power Pd and
    //  pore pressure p (p0 without pore pressure) of one element. x, v:
    //  current positions, velocities of its nodes
    template<class Law>
    static inline void forces
    (
        const double x[Dim + 1][Dim],
        const double v[Dim + 1][Dim],
        const mat& DmInv,
        const double V0,
        const Law& law,
        const materialConstants& m,
        double f[Dim + 1][Dim],
        double& W,
        double& Pd,
        double& p
    )
    {
        mat Ds;
        for (int k = 1; k <= Dim; ++k)
        {
            for (int i = 0; i < Dim; ++i) Ds(i, k-1) = x[k][i] - x[0][i];
        }
        const mat F = Ds*DmInv;
        mat E, S;
        double Wl, Szz;
        strainStress(F, law, m, E, S, Wl, Szz);
        W = V0*(Wl + (preStress(m).cwiseProduct(E)).sum());

        mat P = F*S;
        p = m.poro.p0;
        if (m.poro.BKu > 0 && !m.poro.drained)
        {
            // Undrained pore pressure p = p0 - B K_u ln J; Kirchhoff
            // -alpha (p - p0) I, energy alpha B K_u (ln J)^2/2
            // (held at pMin beyond the cavitation strain)
            const double lnJ = std::log(F.determinant());
            const double lp = m.poro.lnJPore(lnJ);
            p -= m.poro.BKu*lp;
            P += (m.poro.alpha*m.poro.BKu*lp)*F.inverse().transpose();
            W += V0*m.poro.energy(lnJ);
        }
        Pd = 0;
        if (m.mu > 0)
        {
            mat Dv;
            for (int k = 1; k <= Dim; ++k)
            {
                for (int i = 0; i < Dim; ++i) Dv(i, k-1) = v[k][i] - v[0][i];
            }
            const mat Finv = F.inverse();
            const double J = F.determinant();
            const mat L = (Dv*DmInv)*Finv;
            const mat D = 0.5*(L + L.transpose());
            P += (J*m.mu)*D*Finv.transpose();
            Pd = V0*J*m.mu*D.squaredNorm();
        }

        const mat H = (-V0)*P*DmInv.transpose();
        for (int i = 0; i < Dim; ++i)
        {
            double s = 0;
            for (int k = 1; k <= Dim; ++k)
            {
                f[k][i] += H(i, k-1);
                s += H(i, k-1);
            }
            f[0][i] -= s;
        }
    }

    //- Nodal forces f (written) of a drained pore pressure on one element:
    //  Kirchhoff -alphaDp I, alphaDp = alpha (p - p0), i.e. P_p = -alphaDp
    //  F^-T: a pressure above p0 pushes the element's nodes outwards
    static inline void poreForces
    (
        const double x[Dim + 1][Dim],
        const mat& DmInv,
        const double V0,
        const double alphaDp,
        double f[Dim + 1][Dim]
    )
    {
        mat Ds;
        for (int k = 1; k <= Dim; ++k)
        {
            for (int i = 0; i < Dim; ++i) Ds(i, k-1) = x[k][i] - x[0][i];
        }
        const mat F = Ds*DmInv;
        const mat H = (V0*alphaDp)*F.inverse().transpose()*DmInv.transpose();
        for (int i = 0; i < Dim; ++i)
        {
            double s = 0;
            for (int k = 1; k <= Dim; ++k)
            {
                f[k][i] = H(i, k-1);
                s += H(i, k-1);
            }
            f[0][i] = -s;
        }
    }

    //- J = det F of one element (<= 0: inverted)
    static inline double J
    (
        const double x[Dim + 1][Dim],
        const mat& DmInv
    )
    {
        mat Ds;
        for (int k = 1; k <= Dim; ++k)
        {
            for (int i = 0; i < Dim; ++i) Ds(i, k-1) = x[k][i] - x[0][i];
        }
        return Ds.determinant()*DmInv.determinant();
    }

    //- ln J of one element (not inverted)
    static inline double lnJ
    (
        const double x[Dim + 1][Dim],
        const mat& DmInv
    )
    {
        return std::log(J(x, DmInv));
    }

    //- Pore pressure [Pa] of one element (p0 without pore pressure; for a
    //  drained material poreFlow's, not this)
    static inline double porePressure
    (
        const double x[Dim + 1][Dim],
        const mat& DmInv,
        const materialConstants& m
    )
    {
        if (!(m.poro.BKu > 0) || m.poro.drained) return m.poro.p0;
        mat Ds;
        for (int k = 1; k <= Dim; ++k)
        {
            for (int i = 0; i < Dim; ++i) Ds(i, k-1) = x[k][i] - x[0][i];
        }
        return m.poro.p0
          - m.poro.BKu*m.poro.lnJPore(std::log((Ds*DmInv).determinant()));
    }

    //- Cauchy stress xx yy zz xy yz xz (elastic + pre-stress + pore
    //  pressure: the total stress); alphaDpDrained = alpha (p - p0) of a
    //  drained material (poreFlow's p)
    template<class Law>
    static inline void cauchy
    (
        const double x[Dim + 1][Dim],
        const mat& DmInv,
        const Law& law,
        const materialConstants& m,
        double sigma[6],
        const double alphaDpDrained = 0
    )
    {
        mat Ds;
        for (int k = 1; k <= Dim; ++k)
        {
            for (int i = 0; i < Dim; ++i) Ds(i, k-1) = x[k][i] - x[0][i];
        }
        const mat F = Ds*DmInv;
        mat E, S;
        double W, Szz;
        strainStress(F, law, m, E, S, W, Szz);
        const double J = F.determinant();
        mat s = F*S*F.transpose()/J;
        double sp = 0;
        if (m.poro.drained)
        {
            sp = -alphaDpDrained/J;
            s += sp*mat::Identity();
        }
        else if (m.poro.BKu > 0)
        {
            // Pore part of the total stress, -alpha (p - p0)/J
            sp = m.poro.alpha*m.poro.BKu*m.poro.lnJPore(std::log(J))/J;
            s += sp*mat::Identity();
        }
        if constexpr (Dim == 2)
        {
            sigma[0] = s(0, 0);
            sigma[1] = s(1, 1);
            sigma[2] = (Szz + m.S0[2])/J + sp;
            sigma[3] = s(0, 1);
            sigma[4] = 0;
            sigma[5] = 0;
        }
        else
        {
            sigma[0] = s(0, 0);
            sigma[1] = s(1, 1);
            sigma[2] = s(2, 2);
            sigma[3] = s(0, 1);
            sigma[4] = s(1, 2);
            sigma[5] = s(0, 2);
        }
    }
};

} // End namespace fdem

#endif
