/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::poreChambers

Description
    The water in the rock's enclosed pores: every hole of the solid mesh
    (a closed surface of boundary facets that encloses void, a pore or a
    void grain of voronoiGrains) holds water that has no way out but
    through the rock, a chamber whose pressure follows its volume:

        V = -(1/dim) sum_f (c_f - xbar) . S_f     (the hole's volume)
        p = p0 + K_f (W - V)/W

    c_f, S_f the centroid and the solid's outward area vector of each of
    its facets, xbar a reference point (the walls' mean at the start), W
    the chamber's water (its volume at p0, the mean initial pore pressure
    of its points: V at the start), K_f the water's bulk modulus; p is
    absolute, compression positive, as the fluid's load it replaces. Its
    walls get max(p, pMin) dV/dx on each facet node, the water's push
    (vapour below pMin): -p S_f/dim where the copies of a wall point
    coincide, and the exact gradient where a joint's elasticity parts
    them, so the water's energy K_f (W - V)^2/(2W) is kept. Every solid
    sub-step: the water is a stiff spring on the walls (a period of ~0.3
    us for a 0.25 mm pore) that the fluid's once-a-step exchange does not
    resolve (it diverged at 12.9 us in the porous microscale jet:
    waterJetMicro/README.md), and the solid's sub-step resolves with room
    to spare (its stiffness K_f h/r of the wall's is a few % of the
    rock's for a pore of radius r and elements of size h: the stable
    step is unchanged).

    The chamber's water leaves it by the rock's cracks: its points are
    points of imposed pressure, p, for the crack flow (fdem::poreFlow),
    so a crack started at the pore's wall fills from it, and the water
    it takes leaves the chamber (pore breakthrough: the pore's water
    driven along the grain boundaries). A chamber whose water the fluid
    reaches (its wall broken through into the open water,
    Foam::fluidCoupling) is open: from then on it is the fluid's.

    Holes are found once, on the reference mesh: the components of the
    boundary facets, joined through their mesh points, whose enclosed
    volume is positive seen from outside the solid (the outer surface's
    is negative; a pore cut by the outer surface is part of it, open).

SourceFiles
    poreChambers.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_poreChambers_H
#define fdem_poreChambers_H

#include "discretisation.H"
#include "solidSettings.H"

#include <algorithm>
#include <array>
#include <vector>

namespace fdem
{

//- The energy of water x [m^3; m^2 in 2D] beyond its room in a storage S
//  [m^3/Pa] at a reference pressure p0: p0 x + x^2/(2S), whose derivative
//  is its pressure p0 + x/S; continued linearly below pMin, where it is
//  vapour and pushes with pMin (the pore and crack water's, one formula)
inline double storedWaterEnergy
(
    const double x,
    const double S,
    const double p0,
    const double pMin
)
{
    const double xMin = (pMin - p0)*S;
    auto e = [&](const double y) { return p0*y + y*y/(2*S); };
    return x >= xMin ? e(x) : e(xMin) + pMin*(x - xMin);
}


class poreChambers
{
    // Private data

        //- The discretisation
        const discretisation& d_;

        //- The water's bulk modulus and cavitation pressure [Pa]
        double bulkModulus_;
        double pMin_;

        //- Boundary facets of each chamber (CSR), and its mesh points
        std::vector<int> facetStart_, facet_;
        std::vector<int> pointStart_, point_;

        //- Chamber of each boundary facet and of each mesh point (-1: none)
        std::vector<int> facetChamber_, pointChamber_;

        //- Reference point of each chamber (the mean of its facet nodes
        //  at the start) [m]
        std::array<std::vector<double>, 3> xbar_;

        //- Per chamber: reference pressure p0 [Pa], water W (its volume at
        //  p0) and volume V [m^3; m^2 in 2D], pressure p (not bounded by
        //  cavitation) [Pa], open (the fluid's)
        std::vector<double> p0_, W_, V_, p_;
        std::vector<char> open_;

        //- Water that left the chambers through the cracks since the
        //  start [m^3; m^2 in 2D]
        double given_;


    // Private member functions

        //- Facet f's share of chamber c's volume on the coordinates x,
        //  and its gradient by each of the facet's nodes
        void facetVolume
        (
            int c,
            int f,
            const std::array<std::vector<double>, 3>& x,
            double& V,
            double g[3][3]
        ) const;

        //- Volume of chamber c on the coordinates x
        double volume(int c, const std::array<std::vector<double>, 3>& x) const;


public:

    //- Find the chambers of a discretisation; pInit the initial pore
    //  pressure of each mesh point [Pa]
    poreChambers
    (
        const discretisation& d,
        const poreFluidSettings& fluid,
        const std::vector<double>& pInit
    );


    // Every solid step

        //- Volumes and pressures at the positions x
        void update(const std::array<std::vector<double>, 3>& x);

        //- The closed chambers' water push on their walls, added to f
        void addForces
        (
            const std::array<std::vector<double>, 3>& x,
            std::array<std::vector<double>, 3>& f
        ) const;

        //- Water dW [m^3; m^2 in 2D] left chamber c (into the cracks)
        void give(int c, double dW);


    // Opening

        //- Chamber c is open water from now on (the fluid's)
        void open(int c) { open_[c] = 1; }


    // Access

        int nChambers() const { return int(p0_.size()); }
        int nClosed() const;

        //- The closed chamber of boundary facet f, or of mesh point i
        //  (-1: none, or open)
        int closedChamberOfFacet(int f) const
        {
            const int c = facetChamber_[f];
            return c >= 0 && !open_[c] ? c : -1;
        }
        int closedChamberOfPoint(int i) const
        {
            const int c = pointChamber_[i];
            return c >= 0 && !open_[c] ? c : -1;
        }

        //- Pressure on the walls of chamber c, the cavitation bound
        //  applied [Pa]
        double pressure(int c) const { return std::max(p_[c], pMin_); }

        //- Largest and smallest pressure of the closed chambers (0, 0
        //  without any) [Pa]
        std::array<double, 2> pressureRange() const;

        //- Water, and volume, of chamber c
        double water(int c) const { return W_[c]; }
        double chamberVolume(int c) const { return V_[c]; }

        //- Water that left the chambers through the cracks since the start
        double given() const { return given_; }

        //- The closed chambers' water energy [J; J/m in 2D]: p0 (W - V) +
        //  K_f (W - V)^2/(2W), linear below pMin (its derivative by V is
        //  -max(p, pMin))
        double waterEnergy() const;

        //- The mesh points of the chambers' walls
        const std::vector<int>& points() const { return point_; }


    // State (restart)

        template<class Archive>
        void transferState(Archive& ar)
        {
            ar(W_);
            ar(V_);
            ar(p_);
            ar(open_);
            ar(given_);
        }
};

} // End namespace fdem

#endif
