/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::threadCount

Description
    How many OpenMP threads the solid runs on: what is free of the CPUs
    this process may use, so that a run on a shared machine (another job
    on one of the cores) does not put two threads on one core, where
    OpenMP's barriers make it many times slower than one thread.

    Free CPUs are the idle share of the machine's CPUs (Linux /proc/stat)
    plus those this process itself keeps busy (its CPU time, getrusage),
    over an interval, capped by the affinity mask. update() re-measures
    over the time since the last measurement once at least `interval`
    seconds have passed, so the count follows a load that comes or goes
    during the run.

\*---------------------------------------------------------------------------*/

#ifndef fdem_threadCount_H
#define fdem_threadCount_H

namespace fdem
{

class threadCount
{
    //- The CPUs this process may run on
    int allowed_;

    //- Seconds between measurements in update()
    double interval_;

    //- Last sample: wall time, machine idle and total jiffies, own CPU
    //  seconds
    double wall_, ownCpu_;
    unsigned long long idle_, total_;

    //- Whether /proc/stat could be read
    bool readable_;

    //- Take a sample; false where /proc/stat cannot be read
    bool sample(double& wall, unsigned long long& idle,
        unsigned long long& total, double& ownCpu) const;

    //- Free CPUs since the last sample if minInterval seconds have
    //  passed (else 0), and that sample the new last one
    int update(double minInterval);

public:

    //- interval: seconds between measurements in update()
    explicit threadCount(double interval = 5);

    //- The CPUs this process may run on (its affinity mask)
    int allowed() const { return allowed_; }

    //- Free CPUs over the next `seconds` (sleeps that long): at least 1,
    //  at most allowed(); allowed() where /proc/stat cannot be read
    int measure(double seconds);

    //- Free CPUs since the last measurement if at least `interval`
    //  seconds have passed, else 0
    int update();

    //- OpenMP's thread count for the next parallel regions, and setting it
    static int threads();
    static void setThreads(int n);
};

} // End namespace fdem

#endif
