// The strut's closed-form constraint (src/core/kinematics/strut_basis.hpp): the σ_5 bound
// holds against the SVD on random geometry and is not vacuous; W is the left
// null space of J_ip; the certificate refuses what it cannot decide.
#include "core/kinematics/strut_basis.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/numerics/linalg.hpp"
#include "test_util.hpp"

using namespace ocmb;
using Eigen::Matrix3d;

namespace {

Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

// A strut chain (base spherical or universal, prismatic, top spherical) with
// random end-joint axes; points relative to the payload origin at 0.
Chain RandomStrut(bool spherical_base, const Vector3d& b, const Vector3d& t, std::mt19937& rng) {
  Chain c;
  c.name = "strut";
  const Matrix3d R = RandomRotation(rng);
  c.joints.push_back(spherical_base ? MakeSpherical("base", b, R)
                                    : MakeUniversal("base", b, R.col(0), R.col(1)));
  c.joints.push_back(MakePrismatic("actuator", (t - b).normalized(), true));
  c.joints.push_back(MakeSpherical("top", t, RandomRotation(rng)));
  return c;
}

std::vector<int> EndAxes(const Chain& c) {
  std::vector<int> ids;
  const int n_base = static_cast<int>(c.joints[0].axes.size());
  for (int j = 0; j < n_base + 3; ++j) ids.push_back(j < n_base ? j : j + 1);
  return ids;
}

Eigen::MatrixXd Passive(const Chain& c, double L) {
  const Eigen::MatrixXd J = ChainJacobian(c, Vector3d::Zero(), L);
  const std::vector<int> ids = EndAxes(c);
  Eigen::MatrixXd J_p(6, ids.size());
  for (size_t j = 0; j < ids.size(); ++j) J_p.col(static_cast<Eigen::Index>(j)) = J.col(ids[j]);
  return J_p;
}

}  // namespace

TEST_CASE("the strut's sigma_5 bound holds against the SVD and is not vacuous") {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> box(-2, 2), scale(-3, 1);
  for (bool spherical_base : {true, false}) {
    std::vector<double> tightness;
    for (int trial = 0; trial < 2000; ++trial) {
      const Vector3d b(box(rng), box(rng), box(rng));
      const Vector3d t = b + std::pow(10.0, scale(rng)) * test::RandomUnit(rng);  // ℓ from 1e-3 to 10
      const Chain c = RandomStrut(spherical_base, b, t, rng);
      const Eigen::MatrixXd J_p = Passive(c, 1.0);
      const Eigen::VectorXd s = FullSvd(J_p).s;
      const Vector3d d = (t - b).normalized();
      const double cosine =
          spherical_base ? 1.0 : std::abs(c.joints[0].axes[0].u_B.cross(c.joints[0].axes[1].u_B).dot(d));
      const double bound = StrutSigmaBound(b, t, cosine, spherical_base);
      CHECK(s(4) >= bound * (1 - 1e-12));
      tightness.push_back(bound / s(4));
    }
    std::sort(tightness.begin(), tightness.end());
    CHECK(tightness[tightness.size() / 2] > 0.05);  // the median bound is within a factor 20
  }
}

TEST_CASE("StrutLine gives the left null space of J_ip where it certifies, and refuses what it cannot decide") {
  std::mt19937 rng(7);
  int certified = 0;
  for (JointType base : {JointType::kSpherical, JointType::kUniversal}) {
    for (int trial = 0; trial < 50; ++trial) {
      const HexapodSpec spec = test::RandomPlatform(6 + trial % 7, rng, base);
      const Mechanism m = BuildHexapod(spec, spec.home, "random");
      for (const Chain& c : m.chains) {
        REQUIRE(HasStrutShape(c));
        const Eigen::MatrixXd J = ChainJacobian(c, m.p_BO_B, m.characteristic_length);
        const std::vector<int> ids = EndAxes(c);
        Eigen::Matrix<double, 1, 6> W;
        if (!StrutLine(c, m.p_BO_B, m.characteristic_length, J, ids, 1e-9, &W)) continue;
        ++certified;
        Eigen::MatrixXd J_p(6, ids.size());
        for (size_t j = 0; j < ids.size(); ++j) J_p.col(static_cast<Eigen::Index>(j)) = J.col(ids[j]);
        CHECK(std::abs(W.norm() - 1) < 1e-12);
        CHECK((W * J_p).norm() < 1e-12);
        const Svd svd = FullSvd(J_p);
        CHECK(svd.s(4) > 1e-6 * svd.s(0));  // rank 5, clear of the band
        if (J_p.cols() == 6) CHECK(svd.s(5) < 1e-12 * svd.s(0));
        CHECK(test::Gap(W.transpose(), LeftAnnihilator(svd, 5).transpose()) < 1e-9);
      }
    }
  }
  CHECK(certified > 500);  // the platforms' struts take the closed form

  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  Mechanism m = BuildHexapod(spec, spec.home, "cubic");
  const Chain& c = m.chains[0];
  const Eigen::MatrixXd J = ChainJacobian(c, m.p_BO_B, m.characteristic_length);
  Eigen::Matrix<double, 1, 6> W;
  std::vector<int> ids = EndAxes(c);
  REQUIRE(StrutLine(c, m.p_BO_B, m.characteristic_length, J, ids, 1e-9, &W));
  ids.pop_back();  // a stuck top axis: not the strut's passive set
  CHECK_FALSE(StrutLine(c, m.p_BO_B, m.characteristic_length, J, ids, 1e-9, &W));
  CHECK_FALSE(StrutLine(c, m.p_BO_B, m.characteristic_length, J, EndAxes(c), 0.5, &W));  // a huge tolerance
  Chain shifted = c;  // an axis off its joint's point: J_ip is no longer the strut's
  shifted.joints[2].axes[1].p_BQ_B += Vector3d(1, 0, 0);
  const Eigen::MatrixXd J_shifted = ChainJacobian(shifted, m.p_BO_B, m.characteristic_length);
  CHECK_FALSE(StrutLine(shifted, m.p_BO_B, m.characteristic_length, J_shifted, EndAxes(c), 1e-9, &W));

  std::mt19937 rng2(3);  // a universal whose normal is across the strut: c ≈ 0, no certificate
  const Vector3d b(0, 0, 0), t(0, 0, 1);
  Chain u = RandomStrut(false, b, t, rng2);
  u.joints[0].axes[0].u_B = Vector3d(0, 0, 1);
  u.joints[0].axes[1].u_B = Vector3d(1, 0, 0);  // normal (0, 1, 0) ⊥ d = (0, 0, 1)
  CHECK_FALSE(StrutLine(u, Vector3d::Zero(), 1.0, ChainJacobian(u, Vector3d::Zero(), 1.0), EndAxes(u), 1e-9, &W));
}
