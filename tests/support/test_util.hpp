#pragma once
// Shared test helpers: mechanisms with known answers, seeded random mechanisms,
// and subspace comparisons. Seeded randomness only.
#include <Eigen/Dense>
#include <array>
#include <random>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb::test {

constexpr double kTight = 1e-9;  // invariants that are exact up to rounding

/// Orthogonal projector onto range(A), counting singular values above
/// tol·max(1, σ_max) (the matrices compared here are O(1) or dimensionless).
inline Eigen::MatrixXd Projector(const Eigen::MatrixXd& A, double tol = 1e-10) {
  if (A.cols() == 0) return Eigen::MatrixXd::Zero(A.rows(), A.rows());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU);
  int r = 0;
  const double top = std::max(1.0, svd.singularValues()(0));
  while (r < svd.singularValues().size() && svd.singularValues()(r) > tol * top) ++r;
  const Eigen::MatrixXd U = svd.matrixU().leftCols(r);
  return U * U.transpose();
}

inline double Gap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return (Projector(A) - Projector(B)).norm();
}

/// The cubic S-P-S hexapod (edge 100 mm, struts inset 10 %) at home.
inline Mechanism CubicHexapod(JointType base = JointType::kSpherical, double edge = 100,
                              JointType top = JointType::kSpherical) {
  const HexapodSpec spec = MakeCubicHexapod(edge, 0.1, base, top);
  Mechanism m = BuildHexapod(spec, spec.home, "cubic");
  m.length_unit = "mm";
  return m;
}

/// Every strut of `spec` with a stroke of ±`stroke`, a force limit [−50, 60] and a
/// rate limit ±1 (the capacity tests' actuators).
inline void LimitStruts(HexapodSpec& spec, double stroke) {
  for (StrutSpec& s : spec.struts) {
    s.stroke = std::array<double, 2>{-stroke, stroke};
    s.force_limit = Range{-50, 60};
    s.velocity_limit = Range{-1, 1};
  }
}

/// A 2 kg payload with a disturbance box, and ±0.01 rates on the two task rows.
inline void AddLoadAndRates(Mechanism& m) {
  PayloadLoad load;
  load.mass = 2;
  load.disturbance << 10, 10, 5, 1, 1, 1;
  m.load = load;
  m.task_rates.setConstant(2, 0.01);
}

/// A general n-strut platform: base points on a circle of radius 1, top points
/// on one of radius 0.6 at height 0.8, angles jittered by the seed.
inline HexapodSpec RandomPlatform(int struts, std::mt19937& rng,
                                  JointType base = JointType::kSpherical) {
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  HexapodSpec spec;
  spec.home.p_BP_B = Vector3d(0, 0, 0.8);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < struts; ++i) {
    const double a = 2 * pi * i / struts + jitter(rng);
    const double b = 2 * pi * (i + 0.5) / struts + jitter(rng) + (i % 2 ? 0.6 : -0.6);
    StrutSpec s;
    s.name = "strut" + std::to_string(i + 1);
    s.p_BB_B = Vector3d(std::cos(a), std::sin(a), 0.05 * jitter(rng));
    s.p_PT_P = Vector3d(0.6 * std::cos(b), 0.6 * std::sin(b), 0.05 * jitter(rng));
    s.base_joint = base;
    spec.struts.push_back(s);
  }
  return spec;
}

inline Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

/// A random mechanism: 2–4 chains of 4–7 one-axis joints from every joint type,
/// one or two active one-axis joints per chain.
inline Mechanism RandomMechanism(std::mt19937& rng) {
  std::uniform_int_distribution<int> chains(2, 4), type(0, 4), coin(0, 1);
  std::uniform_real_distribution<double> box(-1, 1);
  Mechanism m;
  m.name = "random";
  m.p_BO_B = Vector3d(box(rng), box(rng), 1 + box(rng));
  const int k = chains(rng);
  for (int c = 0; c < k; ++c) {
    Chain chain;
    chain.name = "c" + std::to_string(c + 1);
    int axes = 0, actives = 0;
    const int target = 4 + (coin(rng) ? 2 : 0) + coin(rng);
    while (axes < target) {
      const std::string name = "j" + std::to_string(chain.joints.size() + 1);
      const Vector3d p(box(rng), box(rng), box(rng) + 0.5);
      const bool active = actives < 2 && coin(rng);
      switch (type(rng)) {
        case 0: chain.joints.push_back(MakeRevolute(name, RandomUnit(rng), p, active)); break;
        case 1: chain.joints.push_back(MakePrismatic(name, RandomUnit(rng), active)); break;
        case 2: {
          const Vector3d u1 = RandomUnit(rng);
          chain.joints.push_back(MakeUniversal(name, p, u1, u1.cross(RandomUnit(rng)).normalized()));
          break;
        }
        case 3: chain.joints.push_back(MakeSpherical(name, p)); break;
        default: chain.joints.push_back(MakeCylindrical(name, RandomUnit(rng), p)); break;
      }
      actives += chain.joints.back().IsActive() ? 1 : 0;
      axes += static_cast<int>(chain.joints.back().axes.size());
    }
    if (actives == 0) chain.joints.insert(chain.joints.begin(), MakePrismatic("act", RandomUnit(rng), true));
    m.chains.push_back(chain);
  }
  m.characteristic_length = DefaultCharacteristicLength(m);
  return m;
}

/// A random grasp or team of `chains` chains on one payload: fingers of three
/// actuated joints and a point contact (spherical: 3 wrench rows, 3 actuators),
/// fingers of four and a universal contact (4 rows, 4 actuators) and arms of six
/// actuated revolutes holding the payload rigidly (6 rows, 6 actuators), in turn;
/// chain 2 a passive S-S link (1 constraint row) and chain 4 a finger of two
/// actuated joints and a point contact (1 constraint row): 4 DOF.
inline Mechanism RandomGrasp(int chains, std::mt19937& rng) {
  std::uniform_real_distribution<double> box(-1, 1);
  Mechanism m;
  m.name = "random grasp";
  m.p_BO_B = Vector3d(0, 0, 0.5);
  for (int c = 0; c < chains; ++c) {
    Chain chain;
    chain.name = "c" + std::to_string(c + 1);
    const Vector3d u = RandomUnit(rng), contact = m.p_BO_B + 0.1 * u;
    const Vector3d base = contact + 0.3 * u + Vector3d(0.1 * box(rng), 0.1 * box(rng), -0.3);
    // Joints off the line to the contact, or the tip could not move along it.
    auto along = [&](double t) { return (base + t * (contact - base) + 0.05 * RandomUnit(rng)).eval(); };
    const int kind = c == 1 ? 3 : c == 3 ? 4 : c % 3;
    const int actuated = std::vector<int>{3, 4, 6, 0, 2}[static_cast<size_t>(kind)];
    for (int j = 0; j < actuated; ++j) {
      const std::string name = "j" + std::to_string(j + 1);
      if (j == 1 && kind != 2) chain.joints.push_back(MakePrismatic(name, RandomUnit(rng), true));
      else chain.joints.push_back(MakeRevolute(name, RandomUnit(rng), along(0.15 * j), true));
    }
    if (kind == 1) {
      const Vector3d u1 = RandomUnit(rng);
      chain.joints.push_back(MakeUniversal("contact", contact, u1, u1.cross(RandomUnit(rng)).normalized()));
    } else if (kind == 3) {
      chain.joints.push_back(MakeSpherical("foot", base));
      chain.joints.push_back(MakeSpherical("contact", contact));
    } else if (kind != 2) {
      chain.joints.push_back(MakeSpherical("contact", contact));
    }
    m.chains.push_back(chain);
  }
  m.characteristic_length = DefaultCharacteristicLength(m);
  return m;
}

/// A random fault set of 0–3 faults that does not contradict itself.
inline FaultSet RandomFaults(const Mechanism& m, std::mt19937& rng) {
  std::uniform_int_distribution<int> count(0, 3), kind(0, 5);
  FaultSet faults;
  const int n = count(rng);
  for (int tries = 0; static_cast<int>(faults.size()) < n && tries < 20; ++tries) {
    Fault f;
    f.chain = std::uniform_int_distribution<int>(0, static_cast<int>(m.chains.size()) - 1)(rng);
    const Chain& chain = m.chains[f.chain];
    f.joint = std::uniform_int_distribution<int>(0, static_cast<int>(chain.joints.size()) - 1)(rng);
    const int k = kind(rng);
    if (k == 0) { f.kind = FaultKind::kLost; f.joint = -1; }
    else if (k == 1 && chain.joints[f.joint].IsActive()) f.kind = FaultKind::kTorque;
    else f.kind = FaultKind::kStuck;
    FaultSet candidate = faults;
    candidate.push_back(f);
    if (Contradiction(m, candidate).empty()) faults = candidate;
  }
  return faults;
}

// Random asymmetric limits on every strut, a load with a disturbance box, rates on 1–3 task rows.
inline void RandomRequirements(Mechanism& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> low(0.3, 3), unit(-1, 1);
  for (Chain& c : m.chains)
    for (Joint& j : c.joints)
      for (Axis& a : j.axes)
        if (a.active) {
          a.force_limit = Range{-low(rng), low(rng)};
          a.velocity_limit = Range{-low(rng), low(rng)};
        }
  PayloadLoad load;
  load.mass = 0.2;
  for (int i = 0; i < 6; ++i) load.wrench_B[i] = 0.5 * unit(rng);
  for (int d = 0; d < 2; ++d) load.disturbance[std::uniform_int_distribution<int>(0, 5)(rng)] = 0.2 * low(rng);
  m.load = load;
  m.task_required = {0, 1, 5};
  m.task_rates = Eigen::Vector3d(0.5 * low(rng), 0.5 * low(rng), 0.5 * low(rng));
}

}  // namespace ocmb::test
