/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::jointSet

Description
    The joints of a solid as a whole: their classes (0 the default
    'joints', then solidSettings::jointClasses, each joint the first class
    that selects it by the cell groups and phases of its two elements),
    one law per class, the laws' per-pair history, the in-situ stress they
    carry, the broken flags, and the record of what broke (mode, time,
    crack records, counts by mode).

    forces() runs each class's joints with its own law (jointLaw::
    pairForces: the law inlined); recordBreaking() books what the last
    forces() broke, serially in joint order (deterministic for any thread
    count). fdem::solid owns one and keeps the motion; it marks joints
    broken through setBroken() (the topology of contact and fragments
    follows, changed()).

SourceFiles
    jointSet.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointSet_H
#define fdem_jointSet_H

#include "jointKernel.H"
#include "materialConstants.H"
#include "solidSettings.H"
#include "error.H"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{

//- A broken joint (VTK "cracks" dataset, cracks.dat)
struct crack
{
    //- Joint index
    int joint = -1;

    //- Failure mode: 1 tensile, 2 shear, 3 mixed (fdem::failureMode)
    signed char mode = -1;

    //- Time of breaking [s]
    double time = 0;

    //- Facet centroid at breaking (current positions) [m]
    std::array<double, 3> position{{0, 0, 0}};

    //- Inter-grain joint (its elements in different cell groups)
    bool interGrain = false;

    //- Its joint class (jointSet::classNames)
    int jointClass = 0;
};


//- State of a joint
enum class jointStatus { intact, damaged, broken };


class jointSet
{
    // Private data

        int dim_;
        int nJoints_;

        //- Joint law per class (nullptr: the default class where the
        //  classes take every joint), the classes' names and contact
        //  penalties
        std::vector<std::unique_ptr<jointLaw>> jointLaws_;
        std::vector<std::string> jointClassNames_;
        std::vector<double> classKc_;

        //- Joint class per joint (index into jointLaws_), the joints of
        //  each class (empty lists where one class has them all), and
        //  whether a joint is inter-grain
        std::vector<unsigned char> jointClass_;
        std::vector<std::vector<int>> classJoints_;
        std::vector<int> nOfClass_;
        std::vector<char> jointInterGrain_;

        //- Per material, per class: whether a joint of the class touches
        //  an element of the material
        std::vector<std::vector<char>> materialClasses_;

        //- In-situ stress carried by the joints (6 per joint, the mean of
        //  the two elements' initial stress; empty when all are zero; see
        //  jointKernelData::jointS0)
        std::vector<double> jointS0_;

        //- Per-pair history, the laws' own (jointStateStride_ doubles a
        //  pair, the largest stateSize() of the laws; empty when none
        //  keeps any)
        std::vector<double> jointState_;
        int jointStateStride_ = 0;

        //- Failure mode being set by the joint kernel, mode and time of
        //  breaking per joint, the broken list, counts by mode
        std::vector<signed char> jointBreaking_;
        std::vector<signed char> jointMode_;
        std::vector<double> jointBreakTime_;
        std::vector<crack> cracks_;
        std::array<int, 3> nMode_{{0, 0, 0}};

        //- Broken flags, and whether they changed since changed() was
        //  last cleared
        std::vector<char> broken_;
        bool changed_ = false;


    // Private member functions

        //- The history of pair p of joint j
        const double* pairState(const int j, const int p) const
        {
            return jointState_.data()
              + (size_t(j)*dim_ + p)*jointStateStride_;
        }


public:

    // Constructors

        //- From the discretisation, the settings (joints, jointClasses),
        //  the materials' phases, constants and the element -> material
        //  map; throws fdem::error on invalid classes or laws
        jointSet
        (
            const discretisation& d,
            const solidSettings& settings,
            const std::vector<std::string>& materialPhase,
            const std::vector<materialConstants>& materials,
            const std::vector<int>& elementMaterial
        );


    // Member Functions

        //- Refuse (fdem::error) an in-situ stress of a material beyond
        //  the strength of a joint class: an intact rock holding it does
        //  not exist (names: the materials')
        void checkInSituStress
        (
            const std::vector<materialConstants>& materials,
            const std::vector<std::string>& names
        ) const;

        //- Largest penalty of the laws [Pa] (stable step)
        double maxPenalty() const;

        //- Pair forces of the intact joints into buf (in: alpha p, wet;
        //  the rest is filled here); returns the joints' elastic energy,
        //  the energy dissipated by damage, the number breaking now and
        //  the compression energy they held
        template<int Dim>
        std::array<double, 4> forces
        (
            const discretisation& d,
            jointKernelData in,
            const std::array<std::vector<double>, 3>& x,
            std::array<std::vector<double>, 3>& buf
        );

        //- Book the joints the last forces() broke at time [s] (crack
        //  records at the positions x); returns whether any broke
        template<int Dim>
        bool recordBreaking
        (
            const discretisation& d,
            const std::array<std::vector<double>, 3>& x,
            double time
        );

        //- Mark joint j broken (or not); returns whether it changed
        bool setBroken(int j, bool broken = true);

        //- Broken flags per joint
        const std::vector<char>& broken() const { return broken_; }

        //- Whether the broken flags changed since clearChanged()
        bool changed() const { return changed_; }
        void clearChanged() { changed_ = false; }

        //- Class of each joint (index into classNames(): 0 the default
        //  'joints', then solidSettings::jointClasses in order)
        const std::vector<unsigned char>& jointClass() const
        {
            return jointClass_;
        }

        //- Names of the joint classes
        const std::vector<std::string>& classNames() const
        {
            return jointClassNames_;
        }

        //- Number of inter-grain joints (elements in two cell groups)
        int nInterGrain() const;

        //- Contact penalty k_c [Pa] given for a joint class (< 0: not
        //  given), for the contact
        double classContactPenalty(int cls) const;

        //- State of joint j: intact (D = 0), damaged (0 < D < 1), broken
        jointStatus status(int j) const;

        //- Damage of joint j: largest D of its pairs, 1 when broken
        double jointDamage(int j) const;

        //- Damage of every joint (1 broken)
        std::vector<double> damages() const;

        //- Failure mode per joint: -1 intact (not broken by the law),
        //  1 tensile, 2 shear, 3 mixed
        const std::vector<signed char>& failureModes() const
        {
            return jointMode_;
        }

        //- Time of breaking per joint [s] (-1: not broken by the law)
        const std::vector<double>& breakTimes() const
        {
            return jointBreakTime_;
        }

        //- Joints broken by the law, in order of breaking
        const std::vector<crack>& cracks() const { return cracks_; }

        //- Counts of broken joints by failure mode (cracks.dat)
        int nTensile() const { return nMode_[0]; }
        int nShear() const { return nMode_[1]; }
        int nMixed() const { return nMode_[2]; }

        //- Counts of damaged joints (past the peak strength, softening,
        //  not broken) by the mode their damage is heading to (tensile,
        //  shear, mixed): a loop over the joints, for the write times
        std::array<int, 3> nDamagedByMode() const;

        //- Write or read the joints' state (fdem::stateArchive: the
        //  history, what broke, the broken flags)
        template<class Archive>
        void transferState(Archive& ar);
};


// * * * * * * * * * * * * * * Template functions * * * * * * * * * * * * * //

template<class Archive>
void jointSet::transferState(Archive& ar)
{
    ar(jointState_);
    // A state of other joint laws (a history of another size): refused,
    // not read into this run's laws
    const size_t n = jointStateStride_ > 0
      ? size_t(nJoints_)*dim_*jointStateStride_ : 0;
    if (jointState_.size() != n)
    {
        throw error(msg("the state's joint history has ", jointState_.size(),
            " values, this run's joint laws keep ", n, " (", jointStateStride_,
            " per node pair): a state written with other joint laws; "
            "allowed a restart with the laws the state was written with"));
    }
    ar(jointBreaking_);
    ar(jointMode_);
    ar(jointBreakTime_);
    // The crack records field by field (a struct's padding bytes are
    // indeterminate: the file would not be the same to the bit)
    {
        const size_t n = cracks_.size();
        std::vector<int> joint(n);
        std::vector<signed char> mode(n);
        std::vector<double> time(n);
        std::vector<std::array<double, 3>> position(n);
        std::vector<char> interGrain(n);
        for (size_t i = 0; i < n; ++i)
        {
            const crack& c = cracks_[i];
            joint[i] = c.joint;
            mode[i] = c.mode;
            time[i] = c.time;
            position[i] = c.position;
            interGrain[i] = c.interGrain;
        }
        ar(joint);
        ar(mode);
        ar(time);
        ar(position);
        ar(interGrain);
        cracks_.resize(joint.size());
        for (size_t i = 0; i < cracks_.size(); ++i)
        {
            crack& c = cracks_[i];
            c.joint = joint[i];
            c.mode = mode[i];
            c.time = time[i];
            c.position = position[i];
            c.interGrain = interGrain[i];
            c.jointClass = c.joint >= 0 && c.joint < int(jointClass_.size())
              ? jointClass_[c.joint] : 0;
        }
    }
    ar(nMode_);
    ar(broken_);
    ar(changed_);
}

} // End namespace fdem

#endif
