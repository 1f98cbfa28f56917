/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "couplingAcceleration.H"
#include "error.H"
#include "fdemProperties.H"

#include <Eigen/Dense>

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingAcceleration::couplingAcceleration(const dictionary& dict)
:
    method_(method::IQNILS),
    relaxation_(fdemProperties::getAboveOrDefault(dict, "relaxation", 0.5, 0)),
    omega_(relaxation_)
{
    const word m = dict.getOrDefault<word>("method", "IQNILS");
    if (m == "aitken") method_ = method::aitken;
    else if (m == "IQNILS") method_ = method::IQNILS;
    else
    {
        FatalIOErrorInFunction(dict)
            << "entry 'method' = " << m << " in " << dict.name()
            << ": allowed aitken, IQNILS" << exit(FatalIOError);
    }
    if (relaxation_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'relaxation' = " << relaxation_ << " in " << dict.name()
            << ": allowed 0 < relaxation <= 1 (the first update's factor)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingAcceleration::start()
{
    r_.clear();
    h_.clear();
    omega_ = relaxation_;
}


Foam::word Foam::couplingAcceleration::methodName() const
{
    return method_ == method::aitken ? "aitken" : "IQNILS";
}


Foam::scalar Foam::couplingAcceleration::update
(
    std::vector<double>& x,
    const std::vector<double>& H
)
{
    const size_t n = x.size();
    std::vector<double> r(n);
    double r2 = 0, h2 = 0;
    for (size_t i = 0; i < n; ++i)
    {
        r[i] = H[i] - x[i];
        r2 += r[i]*r[i];
        h2 += H[i]*H[i];
    }
    const scalar res = std::sqrt(r2/std::max(h2, 1e-300));

    if (r_.empty())
    {
        for (size_t i = 0; i < n; ++i) x[i] += relaxation_*r[i];
    }
    else if (method_ == method::aitken)
    {
        const std::vector<double>& r0 = r_.back();
        double num = 0, den = 0;
        for (size_t i = 0; i < n; ++i)
        {
            const double d = r[i] - r0[i];
            num += r0[i]*d;
            den += d*d;
        }
        if (den > 0) omega_ = std::min(std::max(-omega_*num/den, 1e-3), 1.0);
        for (size_t i = 0; i < n; ++i) x[i] += omega_*r[i];
    }
    else
    {
        // Columns: differences to the newest iterate, newest first
        const int k = int(r_.size());
        Eigen::MatrixXd V(n, k), W(n, k);
        for (int c = 0; c < k; ++c)
        {
            const std::vector<double>& rc = r_[k - 1 - c];
            const std::vector<double>& hc = h_[k - 1 - c];
            for (size_t i = 0; i < n; ++i)
            {
                V(i, c) = r[i] - rc[i];
                W(i, c) = H[i] - hc[i];
            }
        }
        Eigen::Map<const Eigen::VectorXd> rv(r.data(), n);
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
        qr.setThreshold(1e-10);
        const Eigen::VectorXd c = qr.solve(-rv);
        const Eigen::VectorXd dx = W*c;
        for (size_t i = 0; i < n; ++i) x[i] = H[i] + dx[i];
    }
    r_.push_back(r);
    h_.push_back(H);
    return res;
}


// ************************************************************************* //
