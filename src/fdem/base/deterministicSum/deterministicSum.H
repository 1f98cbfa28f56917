/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Function
    fdem::chunkedLoop

Description
    OpenMP loop over [0, n) in fixed chunks that also sums N doubles per
    chunk. The chunking does not depend on the number of threads and the
    chunk sums are added serially in chunk order, so sums (energies) are
    bitwise identical for any thread count, without atomics.

\*---------------------------------------------------------------------------*/

#ifndef fdem_deterministicSum_H
#define fdem_deterministicSum_H

#include <algorithm>
#include <array>
#include <vector>

namespace fdem
{

//- Chunk length: large enough to amortise, small enough to balance
constexpr int loopChunk = 2048;

//- Fewest chunks worth a thread team
constexpr int minParallelChunks = 4;

//- body(i, acc) for i in [0, n); returns the sums of acc
template<int N, class Body>
inline std::array<double, N> chunkedLoop(const int n, Body&& body)
{
    const int nChunks = (n + loopChunk - 1)/loopChunk;
    std::vector<std::array<double, N>> part(nChunks);

    // Few chunks: no thread team, whose start and barrier cost more than
    // the work (and far more when another process holds a core: a spinning
    // thread then takes half of the core the serial part runs on)
    #pragma omp parallel for schedule(static) if(nChunks >= minParallelChunks)
    for (int c = 0; c < nChunks; ++c)
    {
        std::array<double, N> acc{};
        const int end = std::min(n, (c + 1)*loopChunk);
        for (int i = c*loopChunk; i < end; ++i)
        {
            body(i, acc);
        }
        part[c] = acc;
    }

    std::array<double, N> total{};
    for (int c = 0; c < nChunks; ++c)
    {
        for (int k = 0; k < N; ++k) total[k] += part[c][k];
    }
    return total;
}

} // End namespace fdem

#endif
