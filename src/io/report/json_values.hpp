#pragma once
// JSON spellings of numbers, vectors and matrices shared by the report writers:
// the reported digits, rounding noise written as 0, non-finite as null (number_text.hpp).
#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "common/number_text.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io {

inline nlohmann::ordered_json Number(double x) {
  if (!std::isfinite(x)) return nullptr;
  return RoundedToReported(SnapToZero(x));
}

inline nlohmann::ordered_json Vector(const Eigen::VectorXd& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(Number(v[i]));
  return out;
}

/// A matrix as a list of its rows.
inline nlohmann::ordered_json Rows(const Eigen::MatrixXd& M) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) out.push_back(Vector(M.row(r).transpose()));
  return out;
}

/// A set of directions (matrix columns) as a list of vectors.
inline nlohmann::ordered_json Directions(const Eigen::MatrixXd& M) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index c = 0; c < M.cols(); ++c) out.push_back(Vector(M.col(c)));
  return out;
}

/// Task coordinate indices as their names (rx … z).
inline nlohmann::ordered_json Names(const std::vector<int>& coordinates) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int c : coordinates) out.push_back(kTaskCoordinateNames[c]);
  return out;
}

}  // namespace ocmb::io
