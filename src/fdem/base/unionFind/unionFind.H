/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Function
    fdem::findRoot

Description
    The root of i in a union-find forest (parent[i] == i at a root), with
    path halving: the components of the broken-joint fragments, of the
    wet crack network, of the mesh's boundary facets (its holes).

\*---------------------------------------------------------------------------*/

#ifndef fdem_unionFind_H
#define fdem_unionFind_H

#include <vector>

namespace fdem
{

inline int findRoot(std::vector<int>& parent, int i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

} // End namespace fdem

#endif
