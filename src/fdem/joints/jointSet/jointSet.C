/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "jointSet.H"
#include "discretisation.H"
#include "error.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

fdem::jointSet::jointSet
(
    const discretisation& d,
    const solidSettings& settings,
    const std::vector<std::string>& materialPhase,
    const std::vector<materialConstants>& materials,
    const std::vector<int>& elementMaterial
)
:
    dim_(d.dim_),
    nJoints_(d.nJoints_)
{
    // Joint laws per class: 0 the default 'joints', then the classes
    // (grain-based model), each joint the first class that selects it
    {
        using sel = jointClassSettings::selection;
        const int nClasses = 1 + int(settings.jointClasses.size());
        if (nClasses > 255)
        {
            throw error(msg("jointClasses: ", nClasses - 1, " classes: "
                "allowed at most 254"));
        }
        for (const jointClassSettings& c : settings.jointClasses)
        {
            const size_t nPhases =
                c.select == sel::between ? 2 : c.select == sel::within;
            if (c.phases.size() != nPhases)
            {
                throw error(msg("joint class '", c.name, "': ",
                    c.phases.size(), " phases given: allowed ", nPhases));
            }
            for (const std::string& ph : c.phases)
            {
                if
                (
                    std::find(materialPhase.begin(), materialPhase.end(), ph)
                 == materialPhase.end()
                )
                {
                    // The phases there (the first ten: without 'phase'
                    // entries every grain is one)
                    const std::set<std::string> phases
                    (
                        materialPhase.begin(), materialPhase.end()
                    );
                    std::string have;
                    int listed = 0;
                    for (const std::string& q : phases)
                    {
                        if (listed++ == 10)
                        {
                            have += " ...";
                            break;
                        }
                        have += (have.empty() ? "" : " ") + q;
                    }
                    throw error(msg("joint class '", c.name, "': phase '",
                        ph, "' is no material's: the materials' phases are (",
                        have, ") (entry 'phase', default the cell group's "
                        "name)"));
                }
            }
        }
        // Class of each joint, the joints of each class and the largest
        // joint size per class
        const int nv = dim_ + 1;
        const auto selects = [&]
        (
            const jointClassSettings& c,
            const bool inter,
            const std::string& pA,
            const std::string& pB
        )
        {
            switch (c.select)
            {
                case sel::intraGrain: return !inter;
                case sel::interGrain: return inter;
                case sel::within: return !inter && pA == c.phases[0];
                case sel::between:
                    return inter
                     && (
                            (pA == c.phases[0] && pB == c.phases[1])
                         || (pA == c.phases[1] && pB == c.phases[0])
                        );
            }
            return false;
        };
        jointClass_.assign(d.nJoints_, 0);
        jointInterGrain_.assign(d.nJoints_, 0);
        materialClasses_.assign
        (
            materials.size(), std::vector<char>(nClasses, 0)
        );
        std::vector<double> hMax(nClasses, 0.0);
        nOfClass_.assign(nClasses, 0);
        std::vector<int>& nOfClass = nOfClass_;
        for (int j = 0; j < d.nJoints_; ++j)
        {
            const int eA = d.jointNodes_[size_t(j)*2*dim_]/nv;
            const int eB = d.jointNodes_[size_t(j)*2*dim_ + 1]/nv;
            const bool inter = d.elementGroup_[eA] != d.elementGroup_[eB];
            const std::string& pA = materialPhase[elementMaterial[eA]];
            const std::string& pB = materialPhase[elementMaterial[eB]];
            int k = 0;
            for (size_t c = 0; c < settings.jointClasses.size(); ++c)
            {
                if (selects(settings.jointClasses[c], inter, pA, pB))
                {
                    k = int(c) + 1;
                    break;
                }
            }
            jointClass_[j] = static_cast<unsigned char>(k);
            jointInterGrain_[j] = inter;
            hMax[k] = std::max(hMax[k], d.jointSize_[j]);
            ++nOfClass[k];
            materialClasses_[elementMaterial[eA]][k] = 1;
            materialClasses_[elementMaterial[eB]][k] = 1;
        }
        if
        (
            d.nJoints_ > 0 || settings.joints.kn != 0
         || !settings.jointClasses.empty()
        )
        {
            for (int k = 0; k < nClasses; ++k)
            {
                const bool own = k > 0;
                jointClassNames_.push_back
                (
                    own ? settings.jointClasses[k - 1].name : "joints"
                );
                classKc_.push_back
                (
                    own ? settings.jointClasses[k - 1].joints.kc
                        : settings.joints.kc
                );
                if (!own && nOfClass[0] == 0 && nClasses > 1)
                {
                    // The classes take every joint: the default's law
                    // would only be checked, and its penalty enter the
                    // stable step
                    jointLaws_.push_back(nullptr);
                    continue;
                }
                const jointSettings& js =
                    own ? settings.jointClasses[k - 1].joints : settings.joints;
                modelCoeffs c = js.coeffs;
                if (!c.found("kn")) c.set("kn", js.kn);
                if (!c.found("kt")) c.set("kt", js.kt);
                try
                {
                    jointLaws_.push_back(jointLaw::New(js.model, c));
                }
                catch (const error& err)
                {
                    if (!own) throw;
                    throw error(msg("joint class '", jointClassNames_[k], "': ",
                        std::string(err.what()).substr(6)));
                }
            }
        }

        classJoints_.assign(nClasses, {});
        if
        (
            std::count(nOfClass.begin(), nOfClass.end(), 0)
          < int(nOfClass.size()) - 1
        )
        {
            for (size_t k = 0; k < nOfClass.size(); ++k)
            {
                classJoints_[k].reserve(nOfClass[k]);
            }
            for (int j = 0; j < d.nJoints_; ++j)
            {
                classJoints_[jointClass_[j]].push_back(j);
            }
        }
        for (size_t k = 0; k < jointLaws_.size(); ++k)
        {
            if (!jointLaws_[k]) continue;
            if (hMax[k] > 0) jointLaws_[k]->checkJointSize(hMax[k]);
            if (nOfClass[k] > 0)
            {
                jointStateStride_ =
                    std::max(jointStateStride_, jointLaws_[k]->stateSize());
            }
        }
        if (jointStateStride_ > 0 && d.nJoints_ > 0)
        {
            jointState_.assign
            (
                size_t(d.nJoints_)*dim_*jointStateStride_, 0.0
            );
        }
        jointBreaking_.assign(d.nJoints_, -1);
        jointMode_.assign(d.nJoints_, -1);
        jointBreakTime_.assign(d.nJoints_, -1.0);
    }

    // In-situ stress carried by the joints, so that initialStress with
    // matching boundary loads is an equilibrium state
    {
        bool any = false;
        for (const materialConstants& m : materials)
        {
            for (const double s : m.S0) any = any || s != 0;
        }
        const int nv = dim_ + 1;
        if (any && d.nJoints_ > 0)
        {
            jointS0_.assign(size_t(d.nJoints_)*6, 0.0);
            for (int j = 0; j < d.nJoints_; ++j)
            {
                const int eA = d.jointNodes_[size_t(j)*2*dim_]/nv;
                const int eB = d.jointNodes_[size_t(j)*2*dim_ + 1]/nv;
                const auto& sA = materials[elementMaterial[eA]].S0;
                const auto& sB = materials[elementMaterial[eB]].S0;
                for (int c = 0; c < 6; ++c)
                {
                    jointS0_[size_t(j)*6 + c] = 0.5*(sA[c] + sB[c]);
                }
            }
        }
    }
    broken_.assign(d.nJoints_, 0);
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * //

double fdem::jointSet::maxPenalty() const
{
    // The classes that have joints (a class's penalty elsewhere stiffens
    // nothing)
    double k = 0;
    for (size_t c = 0; c < jointLaws_.size(); ++c)
    {
        if (jointLaws_[c] && nOfClass_[c] > 0)
        {
            k = std::max(k, jointLaws_[c]->maxPenalty());
        }
    }
    return k;
}


template<int Dim>
std::array<double, 4> fdem::jointSet::forces
(
    const discretisation& d,
    jointKernelData in,
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& buf
)
{
    in.broken = broken_.data();
    if (!jointS0_.empty()) in.jointS0 = jointS0_.data();
    if (!jointState_.empty())
    {
        in.state = jointState_.data();
        in.stateStride = jointStateStride_;
        in.breaking = jointBreaking_.data();
    }

    // Each class's joints with its own law
    std::array<double, 4> r{{0, 0, 0, 0}};
    for (size_t k = 0; k < jointLaws_.size(); ++k)
    {
        if (nOfClass_[k] == 0) continue;
        // Its list, or none where one class has them all
        jointList joints;
        joints.index = classJoints_[k].empty() ? nullptr : classJoints_[k].data();
        joints.n = nOfClass_[k];
        const std::array<double, 4> rk =
            jointLaws_[k]->pairForces(Dim, d, in, joints, x, buf);
        for (int i = 0; i < 4; ++i) r[i] += rk[i];
    }
    return r;
}


template std::array<double, 4> fdem::jointSet::forces<2>
(
    const discretisation&, jointKernelData,
    const std::array<std::vector<double>, 3>&,
    std::array<std::vector<double>, 3>&
);
template std::array<double, 4> fdem::jointSet::forces<3>
(
    const discretisation&, jointKernelData,
    const std::array<std::vector<double>, 3>&,
    std::array<std::vector<double>, 3>&
);


bool fdem::jointSet::setBroken(const int j, const bool broken)
{
    if (j < 0 || j >= nJoints_)
    {
        throw error(msg("setJointBroken (jointSet::setBroken): joint ", j,
            ": allowed 0..",
            nJoints_ - 1));
    }
    if (bool(broken_[j]) == broken) return false;
    broken_[j] = broken;
    changed_ = true;
    return true;
}


std::vector<double> fdem::jointSet::damages() const
{
    std::vector<double> D(nJoints_, 0.0);
    for (int j = 0; j < nJoints_; ++j) D[j] = jointDamage(j);
    return D;
}


void fdem::jointSet::checkInSituStress
(
    const std::vector<materialConstants>& materials,
    const std::vector<std::string>& names
) const
{
    for (size_t k = 0; k < materials.size(); ++k)
    {
        const materialConstants& m = materials[k];
        bool any = false;
        for (const double s : m.S0) any = any || s != 0;
        if (!any) continue;

        // Principal stresses of the effective in-situ stress (pores at p0),
        // in the plane in 2D (the joints' planes contain z)
        const double p = m.poro.active() ? m.poro.alpha*m.poro.p0 : 0.0;
        Eigen::Matrix3d S;
        S << m.S0[0] + p, m.S0[3], m.S0[5],
             m.S0[3], m.S0[1] + p, m.S0[4],
             m.S0[5], m.S0[4], m.S0[2] + p;
        double s1, s3;
        if (dim_ == 2)
        {
            const double c = 0.5*(S(0, 0) + S(1, 1));
            const double r = std::hypot(0.5*(S(0, 0) - S(1, 1)), S(0, 1));
            s1 = c + r;
            s3 = c - r;
        }
        else
        {
            const Eigen::Vector3d e =
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues();
            s1 = e(2);
            s3 = e(0);
        }

        // The classes of this material's joints
        const std::string& name = names[k];
        for (size_t c = 0; c < jointLaws_.size(); ++c)
        {
            if (!jointLaws_[c] || !materialClasses_[k][c]) continue;
            const jointLaw& law = *jointLaws_[c];
            // Every plane through the principal directions of s1 and s3
            const double C = 0.5*(s1 + s3), R = 0.5*(s1 - s3);
            double worst = -HUGE_VAL, sn = 0, tau = 0, ft = 0, fs = 0;
            for (int i = 0; i <= 180; ++i)
            {
                const double th = M_PI*i/180;
                const double n = C + R*std::cos(2*th);
                const double t = std::abs(R*std::sin(2*th));
                double fti, fsi;
                const double f = law.strengthRatio(n, t, fti, fsi);
                if (f > worst)
                {
                    worst = f; sn = n; tau = t; ft = fti; fs = fsi;
                }
            }
            if (worst >= 1)
            {
                throw error(msg("material '", name, "': entry 'initialStress'"
                    " (effective, pores at p0) has principal stresses ", s1,
                    ", ", s3, " Pa, beyond the joints' strength (class '",
                    jointClassNames_[c], "'): on the worst plane sigma_n = ",
                    sn, " Pa, tau = ", tau, " Pa against ft = ", ft,
                    " Pa, c + max(0, -sigma_n) tan(phi) = ", fs, " Pa (",
                    worst, " of it); allowed: an in-situ stress inside the "
                    "envelope (an intact rock cannot carry more)"));
            }
        }
    }
}


template<int Dim>
bool fdem::jointSet::recordBreaking
(
    const discretisation& d,
    const std::array<std::vector<double>, 3>& x,
    const double time
)
{
    // Serial, in joint order: deterministic for any thread count
    bool any = false;
    for (int j = 0; j < d.nJoints_; ++j)
    {
        const signed char m = jointBreaking_[j];
        if (m < 0) continue;
        jointBreaking_[j] = -1;
        crack c;
        c.joint = j;
        c.mode = m;
        c.time = time;
        c.interGrain = jointInterGrain_[j];
        c.jointClass = jointClass_[j];
        for (int q = 0; q < 2*Dim; ++q)
        {
            const int n = d.jointNodes_[size_t(j)*2*Dim + q];
            for (int k = 0; k < Dim; ++k) c.position[k] += x[k][n]/(2*Dim);
        }
        jointMode_[j] = m;
        jointBreakTime_[j] = time;
        if (m >= 1 && m <= 3) ++nMode_[m - 1];
        cracks_.push_back(c);
        any = setBroken(j) || any;
    }
    return any;
}


template bool fdem::jointSet::recordBreaking<2>
(
    const discretisation&, const std::array<std::vector<double>, 3>&, double
);
template bool fdem::jointSet::recordBreaking<3>
(
    const discretisation&, const std::array<std::vector<double>, 3>&, double
);


int fdem::jointSet::nInterGrain() const
{
    int n = 0;
    for (const char c : jointInterGrain_) n += c;
    return n;
}


double fdem::jointSet::classContactPenalty(const int cls) const
{
    if (cls < 0 || cls >= int(classKc_.size()))
    {
        throw error(msg("jointSet::classContactPenalty: class ", cls,
            ": allowed 0 to ", int(classKc_.size()) - 1));
    }
    return classKc_[cls];
}


fdem::jointStatus fdem::jointSet::status(const int j) const
{
    if (broken_[j]) return jointStatus::broken;
    return jointDamage(j) > 0 ? jointStatus::damaged : jointStatus::intact;
}


std::array<int, 3> fdem::jointSet::nDamagedByMode() const
{
    std::array<int, 3> n{{0, 0, 0}};
    if (jointState_.empty()) return n;
    for (int j = 0; j < nJoints_; ++j)
    {
        if (broken_[j]) continue;
        const jointLaw& law = *jointLaws_[jointClass_[j]];
        const double* worst = nullptr;
        double Dworst = 0;
        for (int p = 0; p < dim_; ++p)
        {
            const double D = law.damage(pairState(j, p));
            if (D > Dworst)
            {
                Dworst = D;
                worst = pairState(j, p);
            }
        }
        if (!worst) continue;
        const int m = int(law.mode(worst));
        if (m >= 1 && m <= 3) ++n[m - 1];
    }
    return n;
}


double fdem::jointSet::jointDamage(const int j) const
{
    if (broken_[j]) return 1;
    double D = 0;
    if (!jointState_.empty())
    {
        const jointLaw& law = *jointLaws_[jointClass_[j]];
        for (int p = 0; p < dim_; ++p)
        {
            D = std::max(D, law.damage(pairState(j, p)));
        }
    }
    return std::min(D, 1.0);
}


// ************************************************************************* //
