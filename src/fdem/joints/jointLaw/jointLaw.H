/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::jointLaw

Description
    Run-time selectable traction-separation law of the joint elements,
    evaluated per matched node pair (nodal quadrature). One law object
    holds the parameters of one joint class (grain-based model: one per
    class, solidSettings::jointClasses); the per-pair history is the
    law's own: stateSize() doubles per pair, kept by fdem::jointSet in one
    flat array and read only by the law (damage(), mode()), each pair
    touched by one thread only. The law also owns what follows from its
    stiffness: the in-situ opening of a pre-stressed joint
    (inSituOffset()) and its strength envelope (strengthRatio()).

    The forces of a class's joints are the law's (pairForces()): a law
    derives from jointLawKernel<Law> (jointKernel.H), which runs the joint
    kernel with the concrete law, so the traction is inlined in the loop
    and nothing is chosen by type at run time.

    Selection: jointLaw::New(type, coeffs); an unknown type throws
    fdem::error listing the registered ones ("elastic", "cohesive"). A
    model registers itself with a static addToRegistry object in its .C.

    Sign convention: opening delta = x_b - x_a, normal n from A to B,
    delta_n = delta.n > 0 is opening; traction t on side A is tension
    positive (t.n > 0 pulls A towards B).

Usage
    \code
    fdem::modelCoeffs c("cohesiveCoeffs");
    c.set("kn", 195e9); c.set("ft", 3.5e6); c.set("c", 17.5e6);
    c.set("phi", 23); c.set("GI", 8.2); c.set("GII", 171.7);
    std::unique_ptr<fdem::jointLaw> law = fdem::jointLaw::New("cohesive", c);
    \endcode

SourceFiles
    jointLaw.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointLaw_H
#define fdem_jointLaw_H

#include "modelCoeffs.H"
#include "modelRegistry.H"

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{

class discretisation;
struct jointKernelData;

//- A joint class's joints: joint index[i] for i < n (index nullptr: the
//  joints 0 .. n-1)
struct jointList
{
    const int* index = nullptr;
    int n = 0;

    int operator[](const int i) const { return index ? index[i] : i; }
};


//- Failure modes (the report's index; stored as signed char)
enum class failureMode : signed char
{
    intact = -1,
    tensile = 1,
    shear = 2,
    mixed = 3
};


class jointLaw
:
    public runTimeSelectable<jointLaw>
{
public:

    //- Select by name; throws fdem::error naming the allowed types
    static std::unique_ptr<jointLaw> New
    (
        const std::string& type,
        const modelCoeffs& coeffs
    );

    virtual ~jointLaw() = default;

    //- Name of the law
    virtual std::string type() const = 0;

    //- History doubles per node pair (0: the law keeps none)
    virtual int stateSize() const = 0;

    //- Combined damage D of a pair's history [-] (D >= 1: broken; 0 for a
    //  law without history)
    virtual double damage(const double* state) const = 0;

    //- Failure mode of a pair with history state
    virtual failureMode mode(const double* state) const = 0;

    //- Pair forces of the joints of this law's class into buf (see
    //  jointPairForces); returns the joints' elastic energy, the energy
    //  dissipated by damage, the number of joints breaking now and the
    //  compression energy they held
    virtual std::array<double, 4> pairForces
    (
        int dim,
        const discretisation& d,
        const jointKernelData& in,
        const jointList& joints,
        const std::array<std::vector<double>, 3>& x,
        std::array<std::vector<double>, 3>& buf
    ) const = 0;

    //- In-situ opening: the offset [m] of a pair's opening with which a
    //  joint of size h [m] carries the traction t0 [Pa] at zero opening
    //  (normal n), and its stored energy per area there [J/m^2]
    virtual void inSituOffset
    (
        const double t0[3],
        const double n[3],
        double h,
        double offset[3],
        double& energy
    ) const = 0;

    //- Largest penalty [Pa], for the stable time step
    virtual double maxPenalty() const = 0;

    //- Strength envelope of the intact joint: the ratio (>= 1: beyond the
    //  strength) of the traction sigma_n (tension positive), |tau| [Pa] on
    //  a plane to the strength there, with the tensile strength ft and the
    //  shear strength fs at sigma_n [Pa] it used. A law that cannot break
    //  returns 0
    virtual double strengthRatio
    (
        double sigmaN,
        double tau,
        double& ft,
        double& fs
    ) const
    {
        ft = fs = HUGE_VAL;
        return 0;
    }

    //- Check the law for a joint of size h [m]; throws fdem::error when
    //  the parameters are inadmissible for it (e.g. fracture energy below
    //  the elastic energy at the peak)
    virtual void checkJointSize(double h) const {}
};

//- In-situ opening of a penalty joint (normal and tangential compliances
//  invKn = 1/k_n, invKt = 1/k_t [1/Pa]): the offset h (t0_n n/k_n +
//  t0_t/k_t) and its stored energy per area h (t0_n^2/k_n + |t0_t|^2/k_t)/2
//  (see jointLaw::inSituOffset)
inline void penaltyInSituOffset
(
    const double invKn,
    const double invKt,
    const double t0[3],
    const double n[3],
    const double h,
    double offset[3],
    double& energy
)
{
    const double t0n = t0[0]*n[0] + t0[1]*n[1] + t0[2]*n[2];
    double e0 = t0n*t0n*invKn;
    for (int c = 0; c < 3; ++c)
    {
        const double tt = t0[c] - t0n*n[c];
        offset[c] = h*(t0n*n[c]*invKn + tt*invKt);
        e0 += tt*tt*invKt;
    }
    energy = 0.5*h*e0;
}

} // End namespace fdem

#endif
