#pragma once
// Eigen's JacobiSVD on the fast path's stack matrices (the SVD route and the
// rank-deficient task map), instantiated once, in small_svd.cpp: each
// instantiation costs about ten seconds of compile time in every file using it.
#include <Eigen/SVD>

#include "small_qr.hpp"

extern template class Eigen::JacobiSVD<ocmb::small::SixRows>;
extern template class Eigen::JacobiSVD<ocmb::small::Matrix>;
