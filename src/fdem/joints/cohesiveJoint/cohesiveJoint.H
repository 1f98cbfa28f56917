/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::cohesiveJoint

Description
    Cohesive (fracture) joint of Munjiza's FDEM, as in Y-Geo / Irazu,
    selected as "cohesive". Per matched node pair (nodal quadrature), with
    opening delta_n = delta.n, slip vector delta_t = delta - delta_n n,
    s = |delta_t|, joint size h = h_A + h_B (see elasticJoint):

    Strength
        tensile strength f_t;
        shear strength (Mohr-Coulomb on the effective normal stress)
            f_s = c + max(0, -sigma_n') tan(phi),
            sigma_n' = sigma_n + alpha p   (tension positive),
        sigma_n the joint's (total) normal traction, alpha p the mean over
        the joint's two elements of Biot's alpha times the pore pressure
        (p > 0 compressive). Both criteria act on the effective traction
        (Terzaghi's principle), through the effective opening
        delta_n' = delta_n + alpha p h/k_n (trial sigma_n' = k_n delta_n'/h,
        capped at f_t), while the joint transmits the total traction of
        delta_n, capped in tension at z max(f_t - alpha p, 0): elastic, the
        same as without pore pressure. A pore pressure lowers the
        effective compression, so the frictional part of the shear
        strength, and one raised by a compression (undrained) starts
        damage in a joint whose total traction is still compressive (a
        crack starts; it opens only when the total traction pulls). The
        pore water does not push the faces apart: the undrained p does
        not fall as a crack opens, so such a push would do unbounded work.
        Past the peak the total cap softens as z max(f_t - alpha p, 0), so
        the work to separate a joint in mode I is G_I max(f_t - alpha p,
        0)/f_t: a compressive pore pressure lowers it, a suction (bounded
        by the pore water's cavitation, biotUndrained pMin) raises it.
        alpha p is held within a step: its change at fixed D moves stored
        energy that is not booked as dissipation (waterJet2DConfined:
        energy balance within 1.1e-4 of the external work).

    Peak openings / slips (elastic penalty up to the peak)
        delta_np = h f_t/k_n,   delta_tp = h f_s/k_t

    Softening lengths, so that the whole area under the traction-separation
    curve (elastic part + softening) equals the fracture energy:
        G_I  = f_t delta_np/2 + f_t Delta_n I_z,
        G_II = f_s delta_tp/2 + f_s Delta_t I_z,
        Delta = delta_c - delta_p,   I_z = int_0^1 z(D) dD
    (I_z computed once numerically, Simpson 4000 intervals: Munjiza 0.38631,
    linear 0.5). G_I below the elastic energy at the peak f_t^2 h/(2k_n)
    throws fdem::error (checkJointSize); Delta_t >= 1e-3 delta_tp under
    extreme confinement.

    Damage (irreversible: the largest D per pair is kept)
        D_I  = max(0, (delta_n' - delta_np)/Delta_n),
        D_II = kappa/Delta_t,
        D    = max over history of sqrt(D_I^2 + D_II^2),
    kappa the accumulated plastic slip (below);
    the pair is broken at D >= 1, and its joint with it (the solid marks
    the joint broken, jointBroken(); a broken joint transmits nothing:
    compression and residual Coulomb friction across it are the contact's,
    src/fdem/contact, so nothing is counted twice; without a contact
    model a broken joint's faces pass through each other).

    Traction (tension positive), z = z(D):
        sigma = (k_n/h) delta_n                      delta_n <= 0 (kept)
        sigma = min((k_n/h) delta_n, z f_t*)         delta_n > 0
        f_t* = max(f_t - alpha p, 0)
        tau   = (k_t/h) s_e,  |tau| <= z f_s        (elastoplastic)
    s_e = delta_t - s_p the elastic slip, s_p the plastic slip (in the
    joint's current plane): where the trial |tau| exceeds z f_s the slip
    beyond is plastic (return mapping), kappa += its length. The normal
    part is elastic up to the (softened) strength, then on the softening
    curve, and unloading at fixed D follows the same curve back, so its
    stored energy is a potential at fixed D: its dissipation is
    psi_n(delta; D_old) - psi_n(delta; D_new) when D grows. The shear part
    stores only its elastic energy (k_t/h) s_e^2/2; plastic slip
    dissipates its work at the mean of the last and the new traction
    (the explicit step's trapezoid; the trial elastic energy would count
    half a step's slip twice where a step slips as far as the elastic
    range, as in a brittle collapse). So a shear strength that rises
    with the compression, or a slip that reverses, creates no energy (a
    shear cap on the total slip did: tests/unit/fracture). All of psi is
    dissipated when the joint breaks. The work to separate in pure shear
    is G_II (f_s fixed).

    Softening curves (word 'softening'):
        munjiza: z(D) = [1 - (a+b-1)/(a+b) exp(D (a+cb)/((a+b)(1-a-b)))]
                        [a(1-D) + b(1-D)^c],   a = 0.63, b = 1.8, c = 6.0
        linear:  z(D) = 1 - D

    Failure mode of a broken pair, from its damage parts at breaking:
        D_II/D < modeThreshold: tensile (1);  D_I/D < modeThreshold: shear
        (2);  otherwise mixed (3).  Default modeThreshold 0.1.

    Coefficients (cohesiveCoeffs): kn [Pa] > 0; kt [Pa] (optional, < 0 or
    absent: kn); ft [Pa] > 0; c [Pa] > 0; phi [deg] in [0, 90) or kMu =
    tan(phi) >= 0 (one of them, default 0); GI, GII [J/m^2] > 0; softening
    (munjiza | linear, default munjiza); modeThreshold in (0, 0.5).

SourceFiles
    cohesiveJoint.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_cohesiveJoint_H
#define fdem_cohesiveJoint_H

#include "jointKernel.H"

#include <cmath>
#include <type_traits>

namespace fdem
{

class cohesiveJoint final
:
    public jointLawKernel<cohesiveJoint>
{
public:

    //- History of one matched node pair (damage variables, irreversible)
    struct pairState
    {
        //- Largest combined damage D = sqrt(D_I^2 + D_II^2) reached [-];
        //  D >= 1: the pair (and so its joint) is broken
        double D = 0;

        //- Opening and slip parts D_I, D_II at the state where D was
        //  reached
        double DI = 0;
        double DII = 0;

        //- Plastic (frictional) slip vector [m], in the joint's plane, the
        //  accumulated plastic slip [m] and the joint's normal when sp was
        //  last updated (sp turns with it)
        double sp[3] = {0, 0, 0};
        double kappa = 0;
        double nSp[3] = {0, 0, 0};

        //- Length of the elastic slip at the last evaluation [m] (for the
        //  plastic work over a step)
        double seLast = 0;
    };

    //- A pair's state in the joints' state array (a struct of doubles
    //  only, so that the array's doubles are its members)
    static pairState& stateOf(double* p)
    {
        static_assert
        (
            std::is_standard_layout<pairState>::value
         && std::is_trivially_copyable<pairState>::value
         && sizeof(pairState) == 11*sizeof(double),
            "cohesiveJoint::pairState: 11 doubles"
        );
        return *reinterpret_cast<pairState*>(p);
    }

    static double damageOf(const pairState& st) { return st.D; }

    //- Softening curves
    enum class softeningCurve { munjiza, linear };

private:

    // Private data

        //- Penalties [Pa]
        double kn_, kt_;

        //- Tensile strength, cohesion [Pa], friction coefficient tan(phi)
        double ft_, c_, tanPhi_;

        //- Fracture energies [J/m^2]
        double GI_, GII_;

        //- Softening curve and its integral I_z
        softeningCurve curve_;
        double Iz_;

        //- Failure-mode threshold
        double modeThreshold_;


    // Private member functions

        //- Turn v by the rotation that takes the unit normal a to the unit
        //  normal b (Rodrigues, c = a x b), and set a = b
        static inline void rotateWithNormal(double v[3], double a[3], const double b[3])
        {
            const double c[3] =
            {
                a[1]*b[2] - a[2]*b[1],
                a[2]*b[0] - a[0]*b[2],
                a[0]*b[1] - a[1]*b[0]
            };
            const double ab = a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
            if (ab > -0.5)
            {
                const double cv[3] =
                {
                    c[1]*v[2] - c[2]*v[1],
                    c[2]*v[0] - c[0]*v[2],
                    c[0]*v[1] - c[1]*v[0]
                };
                const double ccv[3] =
                {
                    c[1]*cv[2] - c[2]*cv[1],
                    c[2]*cv[0] - c[0]*cv[2],
                    c[0]*cv[1] - c[1]*cv[0]
                };
                for (int i = 0; i < 3; ++i) v[i] += cv[i] + ccv[i]/(1 + ab);
            }
            for (int i = 0; i < 3; ++i) a[i] = b[i];
        }

        //- Stored energy of one component (opening x > 0 or slip) at
        //  stiffness k/h = a and cap sc
        static inline double capEnergy(double x, double a, double sc)
        {
            const double xc = sc/a;
            return x <= xc ? 0.5*a*x*x : sc*(x - 0.5*xc);
        }

public:

    //- Munjiza's constants
    static constexpr double za = 0.63, zb = 1.8, zc = 6.0;

    //- From coefficients; throws fdem::error on invalid entries
    explicit cohesiveJoint(const modelCoeffs& c);

    //- Softening curve z(D), D clipped to [0, 1]
    static inline double z(softeningCurve curve, double D)
    {
        if (D <= 0) return 1;
        if (D >= 1) return 0;
        if (curve == softeningCurve::linear) return 1 - D;
        const double ab = za + zb;
        const double e =
            std::exp(D*(za + zc*zb)/(ab*(1 - ab)));
        const double r = 1 - D;
        return (1 - (ab - 1)/ab*e)*(za*r + zb*std::pow(r, zc));
    }

    //- int_0^1 z dD (Simpson, 4000 intervals)
    static double integral(softeningCurve curve);

    std::string type() const override { return "cohesive"; }

    //- Traction t [Pa] on side A of a pair from the opening
    //  delta = x_b - x_a [m], the current unit normal n (A to B), the joint
    //  size h [m] and the pore-pressure shift alphaP = alpha p [Pa] (mean
    //  of the two elements; effective normal stress = sigma_n + alphaP,
    //  tension positive). Updates the pair history st; returns the stored
    //  energy per area [J/m^2] and sets dissipated [J/m^2] to the energy
    //  dissipated by damage growth and plastic slip in this evaluation.
    double traction
    (
        const double delta[3],
        const double n[3],
        double h,
        double alphaP,
        pairState& st,
        double t[3],
        double& dissipated
    ) const
    {
        dissipated = 0;
        if (st.D >= 1)
        {
            t[0] = t[1] = t[2] = 0;
            return 0;
        }
        const double dnTotal = delta[0]*n[0] + delta[1]*n[1] + delta[2]*n[2];
        const double an = kn_/h, at = kt_/h;

        // Elastic slip: the slip less the plastic slip, both in the
        // current plane; the plastic slip turns with the joint (the
        // rotation taking its last normal to this one)
        if (st.kappa > 0) rotateWithNormal(st.sp, st.nSp, n);
        const double spn = st.sp[0]*n[0] + st.sp[1]*n[1] + st.sp[2]*n[2];
        double se[3];
        for (int i = 0; i < 3; ++i)
        {
            se[i] = (delta[i] - dnTotal*n[i]) - (st.sp[i] - spn*n[i]);
        }
        const double s = std::sqrt(se[0]*se[0] + se[1]*se[1] + se[2]*se[2]);

        // The criteria see the effective normal stress sigma_n + alpha p
        // (Terzaghi): the opening it corresponds to. What the joint
        // transmits stays the total traction of dnTotal: a pore push on
        // the faces would do unbounded work as the joint opens, since the
        // undrained p does not fall with the crack's volume
        const double dn = dnTotal + alphaP/an;

        // Strengths (Mohr-Coulomb on the effective normal stress)
        const double sn = dn <= 0 ? an*dn : std::min(an*dn, ft_);
        const double fs = c_ + std::max(0.0, -sn)*tanPhi_;

        // Damage parts: opening past the peak, plastic slip (the slip
        // past the peak, accumulated)
        const double dnp = ft_/an, dtp = fs/at;
        const double Dn = (GI_/ft_ - 0.5*dnp)/Iz_;
        const double Dt = std::max((GII_/fs - 0.5*dtp)/Iz_, 1e-3*dtp);
        const double DI = std::max(0.0, (dn - dnp)/Dn);
        const double D0 = st.D;
        const double kTrial =
            st.kappa + std::max(0.0, s - z(curve_, D0)*fs/at);
        const double DII = kTrial/Dt;
        const double Dc = std::sqrt(DI*DI + DII*DII);
        if (Dc > D0)
        {
            st.D = Dc;
            st.DI = DI;
            st.DII = DII;
        }

        // Normal traction on the (softened) curve
        const double zz = z(curve_, st.D);
        // Tensile cap on the total traction: effective f_t less alpha p
        const double cap = std::max(ft_ - alphaP, 0.0);
        const double sig =
            dnTotal <= 0 ? an*dnTotal : std::min(an*dnTotal, zz*cap);

        // Shear: elastic up to the softened strength z f_s, plastic slip
        // beyond (return mapping at the new damage); friction dissipates,
        // so a strength that rises with the compression stores nothing
        const double sMax = zz*fs/at;
        const double sNew = std::min(s, sMax);
        if (s > sNew)
        {
            const double dk = s - sNew;
            st.kappa += dk;
            for (int i = 0; i < 3; ++i)
            {
                st.sp[i] = (st.sp[i] - spn*n[i]) + dk*se[i]/s;
                st.nSp[i] = n[i];
            }
        }
        const double ts = s > 0 ? at*sNew/s : 0;
        for (int i = 0; i < 3; ++i) t[i] = sig*n[i] + ts*se[i];

        // Stored energy at the new state: the normal part a potential at
        // fixed D and alpha p, the shear part elastic. Dissipated: the
        // normal part's drop by damage growth at this opening, and the
        // elastic shear energy of the trial slip that plastic slip
        // released
        const double psiN = dnTotal <= 0
          ? 0.5*an*dnTotal*dnTotal : capEnergy(dnTotal, an, zz*cap);
        const double psiT = 0.5*at*sNew*sNew;
        if (st.D > D0)
        {
            const double z0 = z(curve_, D0);
            const double psiN0 = dnTotal <= 0
              ? 0.5*an*dnTotal*dnTotal : capEnergy(dnTotal, an, z0*cap);
            dissipated = psiN0 - psiN;
        }
        // Plastic work over the step with the traction's mean (the
        // explicit step's trapezoid): the slip the step added at the
        // mean of the last and the new elastic traction, which is
        // exact both for steady sliding and for a strength that drops
        // at rest
        dissipated += 0.5*at*(st.seLast + sNew)*(s - sNew);
        st.seLast = sNew;
        return psiN + psiT;
    }

    double maxPenalty() const override { return kn_ > kt_ ? kn_ : kt_; }

    //- Stored energy per area [J/m^2] of the pair's compression (opening
    //  delta.n < 0): released, not as fracture, when the joint breaks
    //  closed
    double compressionEnergy
    (
        const double delta[3],
        const double n[3],
        const double h
    ) const
    {
        const double dn = delta[0]*n[0] + delta[1]*n[1] + delta[2]*n[2];
        return dn < 0 ? 0.5*kn_/h*dn*dn : 0;
    }

    void inSituOffset
    (
        const double t0[3],
        const double n[3],
        const double h,
        double offset[3],
        double& energy
    ) const override
    {
        penaltyInSituOffset(1/kn_, 1/kt_, t0, n, h, offset, energy);
    }

    double strengthRatio
    (
        const double sigmaN,
        const double tau,
        double& ft,
        double& fs
    ) const override
    {
        ft = ft_;
        fs = c_ + std::max(0.0, -sigmaN)*tanPhi_;
        return std::max(sigmaN/ft, std::abs(tau)/fs);
    }

    //- Failure mode of a pair broken with history st
    failureMode modeOf(const pairState& st) const
    {
        const double D = std::sqrt(st.DI*st.DI + st.DII*st.DII);
        if (!(D > 0)) return failureMode::intact;
        if (st.DII < modeThreshold_*D) return failureMode::tensile;
        if (st.DI < modeThreshold_*D) return failureMode::shear;
        return failureMode::mixed;
    }

    void checkJointSize(double h) const override;


    // Access

        double kn() const { return kn_; }
        double kt() const { return kt_; }
        double ft() const { return ft_; }
        double cohesion() const { return c_; }
        double tanPhi() const { return tanPhi_; }
        double GI() const { return GI_; }
        double GII() const { return GII_; }
        softeningCurve curve() const { return curve_; }
        double Iz() const { return Iz_; }

        //- Peak opening, critical opening delta_c = delta_p + Delta for a
        //  joint of size h [m]
        double peakOpening(double h) const { return h*ft_/kn_; }
        double criticalOpening(double h) const
        {
            const double dp = peakOpening(h);
            return dp + (GI_/ft_ - 0.5*dp)/Iz_;
        }

        //- Peak slip, critical slip at shear strength fs [Pa]
        double peakSlip(double h, double fs) const { return h*fs/kt_; }
        double criticalSlip(double h, double fs) const
        {
            const double dp = peakSlip(h, fs);
            return dp + std::max((GII_/fs - 0.5*dp)/Iz_, 1e-3*dp);
        }
};

} // End namespace fdem

#endif
