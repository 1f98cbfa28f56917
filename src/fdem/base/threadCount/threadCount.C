/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "threadCount.H"

#include <omp.h>
#include <sched.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace
{

double wallNow()
{
    return std::chrono::duration<double>
        (std::chrono::steady_clock::now().time_since_epoch()).count();
}

int affinityCpus()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0)
    {
        return std::max(1, CPU_COUNT(&set));
    }
    return std::max(1, int(std::thread::hardware_concurrency()));
}

} // End anonymous namespace


fdem::threadCount::threadCount(const double interval)
:
    allowed_(affinityCpus()),
    interval_(interval),
    wall_(0),
    ownCpu_(0),
    idle_(0),
    total_(0),
    readable_(false)
{
    readable_ = sample(wall_, idle_, total_, ownCpu_);
}


bool fdem::threadCount::sample
(
    double& wall,
    unsigned long long& idle,
    unsigned long long& total,
    double& ownCpu
) const
{
    wall = wallNow();
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    ownCpu = ru.ru_utime.tv_sec + 1e-6*ru.ru_utime.tv_usec
        + ru.ru_stime.tv_sec + 1e-6*ru.ru_stime.tv_usec;

    // First line: cpu user nice system idle iowait irq softirq steal ...
    std::ifstream is("/proc/stat");
    std::string line, name;
    if (!std::getline(is, line)) return false;
    std::istringstream ls(line);
    ls >> name;
    if (name != "cpu") return false;
    unsigned long long v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int i = 0; i < 8 && (ls >> v[i]); ++i) {}
    idle = v[3] + v[4];
    total = 0;
    for (const auto x : v) total += x;
    return total > 0;
}


int fdem::threadCount::measure(const double seconds)
{
    if (!readable_) return allowed_;
    double wall0 = 0, own0 = 0;
    unsigned long long idle0 = 0, total0 = 0;
    sample(wall0, idle0, total0, own0);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    wall_ = wall0;
    ownCpu_ = own0;
    idle_ = idle0;
    total_ = total0;
    return update(0);
}


int fdem::threadCount::update()
{
    return update(interval_);
}


int fdem::threadCount::update(const double minInterval)
{
    if (!readable_) return minInterval > 0 ? 0 : allowed_;
    double wall = 0, own = 0;
    unsigned long long idle = 0, total = 0;
    if (wallNow() - wall_ < minInterval) return 0;
    if (!sample(wall, idle, total, own) || total <= total_ || wall <= wall_)
    {
        return minInterval > 0 ? 0 : allowed_;
    }
    const int nCpus = std::max(1, int(std::thread::hardware_concurrency()));
    const double idleCpus = nCpus*double(idle - idle_)/double(total - total_);
    const double ownCpus = (own - ownCpu_)/(wall - wall_);
    wall_ = wall;
    ownCpu_ = own;
    idle_ = idle;
    total_ = total;
    // A CPU counts as free when at least 2/3 of it is (a core half taken
    // by another job is no place for a thread that must meet barriers)
    const int free = int(std::floor(idleCpus + ownCpus + 1.0/3));
    return std::min(std::max(free, 1), allowed_);
}


int fdem::threadCount::threads()
{
    return omp_get_max_threads();
}


void fdem::threadCount::setThreads(const int n)
{
    omp_set_num_threads(std::max(n, 1));
}
