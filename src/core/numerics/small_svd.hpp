#pragma once
// Eigen's JacobiSVD on the fast path's stack matrices (the SVD route and the
// rank-deficient task map), instantiated once, in small_svd.cpp, for one
// matrix type: each instantiation costs about ten seconds of compile time.
// Six-row matrices go through it too (small::Svd(small::Matrix(X))).
#include <Eigen/SVD>

#include "core/numerics/small_qr.hpp"

extern template class Eigen::JacobiSVD<ocmb::small::Matrix>;

namespace ocmb::small {
using Svd = Eigen::JacobiSVD<Matrix>;
}  // namespace ocmb::small
