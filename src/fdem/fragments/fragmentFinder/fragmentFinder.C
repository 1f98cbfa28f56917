/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "fragmentFinder.H"
#include "discretisation.H"
#include "error.H"
#include "unionFind.H"

#include <numeric>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::fragmentFinder::fragmentFinder
(
    const int nElements,
    const std::vector<std::array<int, 2>>& jointElements
)
:
    nElements_(nElements),
    jointElements_(jointElements)
{
    for (const auto& j : jointElements_)
    {
        if (j[0] < 0 || j[0] >= nElements_ || j[1] < 0 || j[1] >= nElements_)
        {
            throw error(msg("fragmentFinder: joint element (", j[0], ", ",
                j[1], "): allowed 0..", nElements_ - 1));
        }
    }
}


fdem::fragmentFinder::fragmentFinder(const discretisation& d)
:
    nElements_(d.nElements_)
{
    const int nv = d.dim_ + 1;
    jointElements_.resize(d.nJoints_);
    for (int j = 0; j < d.nJoints_; ++j)
    {
        const int* jn = &d.jointNodes_[size_t(j)*2*d.dim_];
        jointElements_[j] = {{jn[0]/nv, jn[1]/nv}};
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

fdem::fragmentInfo fdem::fragmentFinder::find
(
    const std::vector<char>& jointBroken,
    const std::vector<double>& elementVolume,
    const std::vector<char>& anchored
) const
{
    const int nJ = int(jointElements_.size());
    if (!jointBroken.empty() && int(jointBroken.size()) != nJ)
    {
        throw error(msg("fragmentFinder: jointBroken has ", jointBroken.size(),
            " entries: allowed ", nJ, " or none"));
    }
    if (int(elementVolume.size()) != nElements_)
    {
        throw error(msg("fragmentFinder: elementVolume has ",
            elementVolume.size(), " entries: allowed ", nElements_));
    }
    if (!anchored.empty() && int(anchored.size()) != nElements_)
    {
        throw error(msg("fragmentFinder: anchored has ", anchored.size(),
            " entries: allowed ", nElements_, " or none"));
    }

    // Union-find, the smaller index as root: deterministic
    std::vector<int> root(nElements_);
    std::iota(root.begin(), root.end(), 0);
    for (int j = 0; j < nJ; ++j)
    {
        if (!jointBroken.empty() && jointBroken[j]) continue;
        const int a = findRoot(root, jointElements_[j][0]);
        const int b = findRoot(root, jointElements_[j][1]);
        if (a != b) root[std::max(a, b)] = std::min(a, b);
    }

    fragmentInfo fi;
    fi.elementFragment.assign(nElements_, -1);
    std::vector<int> label(nElements_, -1);
    for (int e = 0; e < nElements_; ++e)
    {
        const int r = findRoot(root, e);
        if (label[r] < 0)
        {
            label[r] = fi.nFragments++;
            fi.volume.push_back(0);
            fi.anchored.push_back(0);
        }
        const int f = label[r];
        fi.elementFragment[e] = f;
        fi.volume[f] += elementVolume[e];
        if (!anchored.empty() && anchored[e]) fi.anchored[f] = 1;
    }

    bool anyAnchored = false;
    double anchoredVolume = 0;
    for (int f = 0; f < fi.nFragments; ++f)
    {
        fi.totalVolume += fi.volume[f];
        if (fi.largest < 0 || fi.volume[f] > fi.volume[fi.largest])
        {
            fi.largest = f;
        }
        if (fi.anchored[f])
        {
            anyAnchored = true;
            anchoredVolume += fi.volume[f];
        }
    }
    fi.detachedVolume = anyAnchored
        ? fi.totalVolume - anchoredVolume
        : (fi.largest < 0 ? 0 : fi.totalVolume - fi.volume[fi.largest]);
    fi.detached.resize(fi.nFragments);
    for (int f = 0; f < fi.nFragments; ++f)
    {
        fi.detached[f] = anyAnchored ? !fi.anchored[f] : f != fi.largest;
    }
    return fi;
}


// ************************************************************************* //
