/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::dynamicRelaxation

Description
    Dynamic relaxation to the static state of a load level: the explicit
    central-difference steps with the loads frozen, mass damping c chosen
    each step as the critical damping of the mode the body moves in
    (Underwood's adaptive damping, in: Belytschko & Hughes (eds.),
    Computational Methods for Transient Analysis, 1983, ch. 5),

        c = 2 sqrt( dx.(-df) / dx.M dx ),

    dx = x_n - x_{n-1} = dt v_{n-1/2}, df = f_n - f_{n-1}: the Rayleigh
    quotient of the tangent stiffness on the last increment (-df ~ K dx).
    As the stiff modes die out dx turns into the softest mode, so the
    damping needs no tuning by hand. The state counts as static when the
    out-of-balance force on the free node components is below
    tolerance x the reference force (the reactions of the constraints and
    the applied loads, all as Euclidean norms).

    This file: the settings, the damping's update and the convergence
    test; fdem::solid runs the steps (its stepDim<Dim, true>).

SourceFiles
    dynamicRelaxation.H

\*---------------------------------------------------------------------------*/

#ifndef fdem_dynamicRelaxation_H
#define fdem_dynamicRelaxation_H

#include <array>
#include <cmath>
#include <vector>

namespace fdem
{

//- Quasi-static mode (solidSettings::quasiStatic)
struct quasiStaticSettings
{
    //- Relax each load level to the static state (off: dynamic run)
    bool on = false;

    //- Out-of-balance force / reference force at which a level is static,
    //  in (0, 1)
    double tolerance = 1e-4;

    //- Most relaxation steps per load level, >= 1
    long maxIterations = 1000000;
};


class dynamicRelaxation
{
public:

    //- The sums of one relaxation step, over the free node components
    //  (residual, Rayleigh quotient) and the loads (reference)
    struct sums
    {
        double residual2 = 0;   //!< |f|^2 of the free components
        double reference2 = 0;  //!< |reactions|^2 + |applied loads|^2
        double work = 0;        //!< dx.(-df)
        double inertia = 0;     //!< dx.M dx
    };

    explicit dynamicRelaxation(const quasiStaticSettings& s = {})
    :
        settings_(s)
    {}

    bool on() const { return settings_.on; }
    const quasiStaticSettings& settings() const { return settings_; }

    //- The mass damping of the next step [1/s]
    double damping() const { return damping_; }

    //- The total force of each free node component at the last step
    //  (sized by the solid when the mode is on)
    std::array<std::vector<double>, 3>& previousForce() { return fPrev_; }

    //- The static positions of the level before the last one, and the
    //  last level's length [s] (0: none yet), the constraints' motion
    //  and the loads' change over it: the next level starts from the last
    //  increment times the next level's load step projected on the last
    //  one's (a proportional, linear response needs no relaxation then; a
    //  level that holds starts where it is)
    std::array<std::vector<double>, 3>& levelPositions() { return xLevel_; }
    double& levelDeltaT() { return levelDeltaT_; }
    std::vector<double>& levelJump() { return levelJump_; }
    std::array<std::vector<double>, 3>& levelLoadChange() { return levelDF_; }

    //- The reaction of each constrained node component at the last step
    //  (in boundaryConditions::constrained_ order; sized by the solid)
    std::vector<double>& reaction() { return reaction_; }

    //- Whether the previous forces are those of the last step (not at
    //  the first step of a load level: the load changed in between)
    bool havePrevious() const { return havePrevious_; }

    //- The next step's damping from the last step's sums, and the
    //  convergence test; returns whether the level is static
    bool update(const sums& s)
    {
        if (havePrevious_ && s.inertia > 0)
        {
            damping_ = 2*std::sqrt(std::max(s.work, 0.0)/s.inertia);
        }
        havePrevious_ = true;
        residual_ = std::sqrt(s.residual2);
        reference_ = std::sqrt(s.reference2);
        return residual_ <= settings_.tolerance*reference_ || residual_ == 0;
    }

    //- A new load level: the forces jump, the last step's are not the
    //  previous ones of the quotient
    void newLevel() { havePrevious_ = false; }

    //- Out-of-balance and reference force of the last step [N]
    double residual() const { return residual_; }
    double reference() const { return reference_; }

    //- The state a restart needs (damping, previous forces)
    template<class Archive>
    void transferState(Archive& ar)
    {
        ar(damping_);
        ar(fPrev_);
        ar(reaction_);
        ar(xLevel_);
        ar(levelDeltaT_);
        ar(levelJump_);
        ar(levelDF_);
        ar(havePrevious_);
    }


private:

    quasiStaticSettings settings_;
    double damping_ = 0;
    std::array<std::vector<double>, 3> fPrev_;
    std::vector<double> reaction_;
    std::array<std::vector<double>, 3> xLevel_;
    double levelDeltaT_ = 0;
    std::vector<double> levelJump_;
    std::array<std::vector<double>, 3> levelDF_;
    bool havePrevious_ = false;
    double residual_ = 0;
    double reference_ = 0;
};

} // End namespace fdem

#endif
