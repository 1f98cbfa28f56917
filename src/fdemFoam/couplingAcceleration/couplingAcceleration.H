/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::couplingAcceleration

Description
    The fixed-point iteration of the strong fluid-solid coupling, x = H(x):
    x the fluid force applied to the solid's nodes, H(x) the fluid's force
    on the solid once the solid has been advanced with x and the fluid
    solved again. The residual r = H(x) - x; converged when |r| <= tol |H|.
    Methods (the update of x from the iterates of one time step):
      - aitken: x+ = x + w r, w from Aitken's Delta^2 (Kuettler and Wall
        2008), one factor for all nodes;
      - IQNILS: the interface quasi-Newton method with an inverse Jacobian
        from a least-squares model (Degroote, Bathe and Vierendeels 2009):
        x+ = H(x) + W c, c = argmin |V c + r|, the columns of V and W the
        differences of the residuals and of H between the iterates of the
        step. It converges where one relaxation factor cannot: many
        loosened fragments each with its own added mass.
    The first update of a step is a relaxation by the first factor.

SourceFiles
    couplingAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef couplingAcceleration_H
#define couplingAcceleration_H

#include "scalar.H"
#include "word.H"
#include "dictionary.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class couplingAcceleration
{
public:

    enum class method { aitken, IQNILS };

private:

    // Private data

        method method_;

        //- First relaxation factor, in (0, 1]
        scalar relaxation_;

        //- Iterates of this step: residuals, H values; Aitken's factor
        std::vector<std::vector<double>> r_;
        std::vector<std::vector<double>> h_;
        scalar omega_;

public:

    //- From the strong-coupling coefficients (method, relaxation):
    //  FatalIOError on an unknown method or a relaxation outside (0, 1]
    explicit couplingAcceleration(const dictionary& dict);

    //- A new time step
    void start();

    //- The next x from the present x and H(x); returns the relative
    //  residual |H - x|/|H|
    scalar update(std::vector<double>& x, const std::vector<double>& H);

    //- The method's name
    word methodName() const;

    scalar relaxation() const { return relaxation_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
