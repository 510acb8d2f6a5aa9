#include "core/numerics/small_svd.hpp"

template class Eigen::JacobiSVD<ocmb::small::Matrix>;
