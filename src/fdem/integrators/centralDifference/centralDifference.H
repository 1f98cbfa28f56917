/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::centralDifference

Description
    Explicit central-difference (leapfrog) update of one node component:

        m (v+ - v-)/dt = f_n - alpha m (v+ + v-)/2
        x_{n+1} = x_n + dt v+

    v- = v_{n-1/2}, v+ = v_{n+1/2}; the mass damping is central (time
    centred), so its dissipation is exactly alpha m v_n^2 dt with
    v_n = (v- + v+)/2 and it does not lower the stable step.

\*---------------------------------------------------------------------------*/

#ifndef fdem_centralDifference_H
#define fdem_centralDifference_H

namespace fdem
{

struct centralDifference
{
    //- v_{n+1/2} from v_{n-1/2}, force f_n, mass m, mass damping alpha
    static inline double velocity
    (
        const double vm,
        const double f,
        const double m,
        const double alpha,
        const double dt
    )
    {
        const double a = 0.5*alpha*dt;
        return ((1 - a)*vm + dt*f/m)/(1 + a);
    }
};

} // End namespace fdem

#endif
