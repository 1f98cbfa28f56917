/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::penaltyContact

Description
    Munjiza's potential-based distributed penalty contact (Munjiza 2004,
    The Combined Finite-Discrete Element Method, ch. 2; Munjiza & Andrews
    2000), for triangles (2D) and tetrahedra (3D) alike, with regularised
    Coulomb friction. Selected as "penalty".

    Potential of an element (target t), zero on its faces, 1 at its
    centroid, linear on each of its dim+1 sub-simplices (centroid + face):
        phi_t(x) = (dim+1) min_k lambda_k(x)
    lambda_k the barycentric coordinates of t (= sub-triangle areas /
    sub-tetrahedron volumes over the element's: Munjiza's 3A_i/A in 2D).

    Normal force. The penalty energy of a contactor c in t is
        W_ct = k_c int_{c cap t} phi_t dV.
    Its exact derivative with respect to c's nodes is a boundary integral
    over the part of c's surface inside t,
        f_c,i = -k_c int_{dc cap t} phi_t N_i n_c dA,
    N_i c's shape functions, n_c its outward unit normal; the equal and
    opposite force acts on t at the same points, distributed with t's shape
    functions lambda_j:
        f_t,j = +k_c int_{dc cap t} phi_t lambda_j n_c dA.
    So each point force has its reaction at the same point: linear and
    angular momentum are conserved exactly. The pair is evaluated both
    ways (c in t, t in c). Only free faces (no joint, or a broken one) are
    contactor surfaces: interior faces of a body would cancel pairwise,
    so the force is that of the body's surface, and cheaper. The integrals
    are exact: each contactor face is clipped to each sub-simplex of t
    (where phi_t is linear) and phi N (quadratic) integrated exactly.

    Penetration. A flat face at depth d in an element of altitude h_t on
    that face sees phi = (dim+1) d/h_t; both ways together give the normal
    pressure
        p = k_c (dim+1) d (1/h_c + 1/h_t),   d/h = p/(2 (dim+1) k_c)
    for equal altitudes h. Penetration is a model error that k_c keeps
    small: e.g. k_c = 2.77 GPa, p = 10 MPa, 2D: d/h = 3e-4. The node
    stiffness is that of a joint of penalty k_n = 4(dim+1) k_c (joint
    size h_A + h_B = 2h), which is what maxPenalty() returns for the stable
    time step.

    Friction (penalty Coulomb: an elastic stick spring with a return
    mapping). For each contactor face in t: normal resultant
    F_n = k_c int phi_t dA, force weights w_i (contactor nodes) and w_j
    (target nodes) of the normal distribution, relative velocity of the
    face's contact point v = sum w_i v_i - sum w_j v_j, its tangential part
    v_t, effective mass m_e = 1/(sum w_i^2/m_i + sum w_j^2/m_j). A
    tangential stick displacement d per (pair, side, face) is kept between
    steps (history, carried over re-detections, and kept while the face is
    momentarily out of contact: under light loads the static penetration
    is tiny against any vibration and the contact chatters):
        d  <- d - (d.n) n + v_t dt            (rotated onto the tangent plane)
        F_t = -k_t d,  k_t = min(k_t' A_f/l_f, s m_e/dt^2)
        |F_t| > mu_c F_n:  F_t <- mu_c F_n F_t/|F_t|,  d = -F_t/k_t   (slip)
    distributed with the same weights (reaction on t). k_t' = kt [Pa]
    (default k_c), A_f/l_f = 1 in 2D, sqrt(face area) in 3D: the
    tangential penalty of a joint as large as the face. k_t does not
    follow F_n (that pumps energy into rocking modes); the cap (s =
    stickFactor, omega dt = sqrt(s) per face) keeps it stable. A sticking
    contact moves only by its elastic stick displacement F_t/k_t. The slip
    dissipation mu_c F_n |slip|/dt >= 0 is returned as the friction power;
    the stick spring's (small) elastic energy is not counted.

    Energy: W = k_c (int_{c cap t} phi_t + int_{t cap c} phi_c), by
    clipping each whole element to the other's sub-simplices; computed
    only for touching pairs.

Usage
    \code
    penaltyCoeffs
    {
        kc          415.5e9;    // contact penalty [Pa], > 0 (required)
        friction    0.6;        // Coulomb coefficient mu_c, >= 0 (0)
        kt          415.5e9;    // tangential stick penalty [Pa], > 0 (kc)
        stickFactor 0.1;        // (0, 0.25] (0.1)
        buffer      1e-4;       // search buffer [m], > 0 (optional)
    }
    \endcode

SourceFiles
    penaltyContact.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_penaltyContact_H
#define fdem_penaltyContact_H

#include "contactModel.H"

namespace fdem
{

class penaltyContact final
:
    public contactModel
{
    //- Contact penalty k_c [Pa]
    double kc_;

    //- Coulomb friction coefficient mu_c
    double mu_;

    //- Stability cap factor s of the tangential stiffness
    double stick_;

    //- Tangential (stick) penalty [Pa]
    double kt_;

    //- Search buffer [m] (< 0: default)
    double buffer_;

    template<int Dim>
    void pairDim(const contactPairInput& in, contactPairOutput& out) const;

    //- Contactor c (its free faces) in target t: adds forces to fc, ft;
    //  returns true if any force
    template<int Dim>
    bool oneWay
    (
        const double (&xc)[4][3], const double (&vc)[4][3],
        const double (&mc)[4], const bool (&freeC)[4],
        const double (&xt)[4][3], const double (&vt)[4][3],
        const double (&mt)[4], const double (&Bt)[3][3],
        double dt,
        const double (&hIn)[4][3], double (&hOut)[4][3],
        double (&fc)[4][3], double (&ft)[4][3],
        double& frictionPower
    ) const;

    //- Energy k_c int_{c cap t} phi_t dV
    template<int Dim>
    double energyOneWay
    (
        const double (&xc)[4][3],
        const double (&xt)[4][3],
        const double (&Bt)[3][3]
    ) const;

public:

    //- From coefficients kc (> 0), friction (>= 0), stickFactor, buffer
    explicit penaltyContact(const modelCoeffs& c);

    std::string type() const override { return "penalty"; }

    void pair(int dim, const contactPairInput& in, contactPairOutput& out)
        const override;

    double maxPenalty(int dim) const override { return 4*(dim + 1)*kc_; }

    double buffer() const override { return buffer_; }

    bool hasHistory() const override { return mu_ > 0; }

    double kc() const { return kc_; }
    double friction() const { return mu_; }
};

} // End namespace fdem

#endif
