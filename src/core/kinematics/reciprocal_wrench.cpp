#include "core/kinematics/reciprocal_wrench_impl.hpp"

#include "core/kinematics/kinematics_internal.hpp"

#include <algorithm>

#include "core/kinematics/strut_basis.hpp"
#include "core/numerics/small_qr.hpp"
#include "core/numerics/small_svd.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

namespace {

using small::Index;

// The columns `ids` of a chain Jacobian, on the stack when there are at most small::kMax.
MatrixXd Columns(const MatrixXd& J, const std::vector<int>& ids) {
  MatrixXd out(6, ids.size());
  for (size_t j = 0; j < ids.size(); ++j) out.col(j) = J.col(ids[j]);
  return out;
}
small::SixByN StackColumns(const MatrixXd& J, const std::vector<int>& ids) {
  small::SixByN out(6, static_cast<Index>(ids.size()));
  for (size_t j = 0; j < ids.size(); ++j) out.col(static_cast<Index>(j)) = J.col(ids[j]);
  return out;
}

// J_ip's rank r and W (orthonormal rows spanning N(J_ipᵀ)) from a QR
// J_ip P = Q [R11 R12; 0 X22] (P = I unless pivoting is needed), when the
// decision is clear: σ_r ≥ 1/‖R11⁻¹‖_F lies above, and σ_{r+1} ≤ ‖X22‖_F below,
// the ill-conditioned band by a factor 2, with σ_max between the largest column
// norm and ‖J_ip‖_F. False otherwise. `Work` is 6 × J_ip's columns, of fixed
// size for up to six columns (the common chains), so the loops unroll.
template <class Work>
bool ClearPassiveBasis(const Work& J_p, double tol, int* rank, PassiveBasis* W) {
  Work X = J_p;
  const double largest = X.colwise().norm().maxCoeff(), upper = X.norm();
  small::Vector tau = small::Vector::Zero(6);  // (zeroed: GCC cannot see FactorUnpivoted fill it)
  double rest = 0;
  Index r = small::FactorUnpivoted(X, tol * largest, tau, &rest);
  if (r < 0) {  // a dependent column before independent ones: pivot
    X = J_p;
    Eigen::Matrix<int, Eigen::Dynamic, 1, 0, small::kMax, 1> order;
    r = small::FactorPivoted(X, tol * largest, tau, order, &rest);
  }
  if (!(rest < tol / kClearOfBand * largest)) return false;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Work::MaxColsAtCompileTime, Work::MaxColsAtCompileTime>
      R_inverse;
  if (r > 0 && !(small::InvertTriangle(X, r, R_inverse) > kClearOfBand * tol * upper)) return false;
  PassiveBasis::PlainObject Q2t = PassiveBasis::Zero(6 - r, 6);  // the last 6 − r columns of Q, transposed
  Q2t.rightCols(6 - r).setIdentity();
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> Q2 = Q2t.transpose();
  small::MultiplyQ(X, r, tau, Q2);
  *W = Q2.transpose();
  *rank = static_cast<int>(r);
  return true;
}

template <int C>
bool ClearPassiveBasisOf(const MatrixXd& J, const std::vector<int>& ids, double tol, int* rank, PassiveBasis* W) {
  Eigen::Matrix<double, 6, C> J_p;
  for (int j = 0; j < C; ++j) J_p.col(j) = J.col(ids[static_cast<size_t>(j)]);
  return ClearPassiveBasis(J_p, tol, rank, W);
}

// ClearPassiveBasis on the columns `ids` of the chain Jacobian J.
bool ClearPassiveBasis(const MatrixXd& J, const std::vector<int>& ids, double tol, int* rank, PassiveBasis* W) {
  switch (ids.size()) {
    case 0:
      *rank = 0;
      *W = PassiveBasis::Identity(6, 6);
      return true;
    case 1: return ClearPassiveBasisOf<1>(J, ids, tol, rank, W);
    case 2: return ClearPassiveBasisOf<2>(J, ids, tol, rank, W);
    case 3: return ClearPassiveBasisOf<3>(J, ids, tol, rank, W);
    case 4: return ClearPassiveBasisOf<4>(J, ids, tol, rank, W);
    case 5: return ClearPassiveBasisOf<5>(J, ids, tol, rank, W);
    case 6: return ClearPassiveBasisOf<6>(J, ids, tol, rank, W);
    default: return ClearPassiveBasis(StackColumns(J, ids), tol, rank, W);
  }
}

}  // namespace

ReciprocalWrenchSolver::Impl::Impl(const Mechanism& mechanism, const Options& options)
    : mechanism_(mechanism), options_(options), cache_(mechanism.chains.size()),
      last_key_(mechanism.chains.size()),
      last_variant_(mechanism.chains.size(), nullptr) {
  OCMB_DEMAND(mechanism.characteristic_length > 0);
  J_.reserve(mechanism.chains.size());
  variants_.reserve(mechanism.chains.size());
  for (const Chain& c : mechanism.chains) {
    J_.push_back(ChainJacobian(c, mechanism.p_BO_B, mechanism.characteristic_length));
    strut_shape_.push_back(HasStrutShape(c));
  }
  active_axes_.reserve(static_cast<size_t>(mechanism.AxisCount()));
}

void ReciprocalWrenchSolver::Impl::Refresh() {
  for (size_t c = 0; c < mechanism_.chains.size(); ++c)
    ChainJacobian(mechanism_.chains[c], mechanism_.p_BO_B, mechanism_.characteristic_length, J_[c]);
  ++generation_;
}

ReciprocalWrenchSolver::Impl::Variant ReciprocalWrenchSolver::Impl::MakeVariant(int chain, const std::vector<bool>& stuck,
                                                const std::vector<bool>& active) const {
  Variant v;
  const auto n_active = std::count(active.begin(), active.end(), true);
  v.active_axes.reserve(n_active);
  v.passive_axes.reserve(J_[chain].cols() - n_active);
  FillVariant(chain, stuck, active, v);
  return v;
}

void ReciprocalWrenchSolver::Impl::FillVariant(int chain, const std::vector<bool>& stuck, const std::vector<bool>& active,
                               Variant& v) const {
  const int n = static_cast<int>(J_[chain].cols());
  v.active_axes.clear();  // refilled in place: allocates nothing once reserved
  v.passive_axes.clear();
  v.stuck_slots.clear();
  for (int a = 0; a < n; ++a) {
    if (active[a]) {
      if (stuck[a]) v.stuck_slots.push_back(static_cast<int>(v.active_axes.size()));
      v.active_axes.push_back(a);
    } else if (!stuck[a]) {
      v.passive_axes.push_back(a);
    }
  }
  FactorVariant(chain, v);
}

void ReciprocalWrenchSolver::Impl::FactorVariant(int chain, Variant& v) const {
  const MatrixXd& J_i = J_[chain];
  v.exact_margins = v.complete = v.chain_factors.made = false;
  v.generation = generation_;
  const bool on_stack = v.passive_axes.size() <= small::kMax && v.active_axes.size() <= small::kMax;
  Eigen::Matrix<double, 1, 6> line;
  if (strut_shape_[chain] && StrutLine(mechanism_.chains[chain], mechanism_.p_BO_B, mechanism_.characteristic_length,
                                       J_i, v.passive_axes, options_.rank_tol, &line)) {
    v.W = line;  // eq. (29)'s row: rank J_ip = 5, certified
    v.rank_passive.rank = 5;
  } else if (!on_stack || !ClearPassiveBasis(J_i, v.passive_axes, options_.rank_tol, &v.rank_passive.rank, &v.W)) {
    const MatrixXd J_p = Columns(J_i, v.passive_axes);
    const Svd svd = FullSvd(J_p);  // not clear: the SVD decides, margins and all
    v.rank_passive = DecideRank("passive_mobility", "J_ip", svd.s, SpectralNorm(J_p), options_.rank_tol);
    v.W = LeftAnnihilator(svd, v.rank_passive.rank);
    v.exact_margins = true;
  }
  if (on_stack) {
    const small::SixByN J_a = StackColumns(J_i, v.active_axes);
    v.B = v.W * J_a;
    v.active_norm = J_a.cols() == 1 ? J_a.norm()
                    : J_a.cols() == 0 ? 0.0
                                      : small::Svd(small::Matrix(J_a)).singularValues()(0);
  } else {
    const MatrixXd J_a = Columns(J_i, v.active_axes);
    v.B = v.W * J_a;
    v.active_norm = SpectralNorm(J_a);
  }
}

void ReciprocalWrenchSolver::Impl::Complete(int chain, Variant& v) const {
  if (v.complete) return;
  const MatrixXd& J_i = J_[chain];
  const double tol = options_.rank_tol;
  if (!v.exact_margins) {  // the certificate decided the rank; the report shows the SVD's margins
    const MatrixXd J_p = Columns(J_i, v.passive_axes);
    const RankDecision exact = DecideRank("passive_mobility", "J_ip", FullSvd(J_p).s, SpectralNorm(J_p), tol);
    OCMB_DEMAND(exact.rank == v.rank_passive.rank && !exact.ill_conditioned);
    v.rank_passive = exact;
    v.exact_margins = true;
  }
  std::vector<int> free = v.passive_axes;  // every non-stuck axis: the columns of J_i'
  for (size_t j = 0; j < v.active_axes.size(); ++j)
    if (!v.IsStuck(static_cast<int>(j))) free.push_back(v.active_axes[j]);
  std::sort(free.begin(), free.end());
  const MatrixXd J_free = Columns(J_i, free);
  const Svd svd_free = FullSvd(J_free);
  v.free_axes = static_cast<int>(free.size());
  v.free_rank = DecideRank("resolvability", "J_i'", svd_free.s, SpectralNorm(J_free), tol).rank;
  v.W_all = LeftAnnihilator(svd_free, v.free_rank);
  v.complete = true;
}

ReciprocalWrenchSolver::Impl::Variant& ReciprocalWrenchSolver::Impl::ChainVariant(int chain, const std::vector<bool>& stuck,
                                                  const std::vector<bool>& active) {
  // Key: stuck bits, then active bits; chains of more than 32 axes are not cached.
  const size_t n = stuck.size();
  if (n > 32) {
    if (uncached_.empty()) uncached_.resize(mechanism_.chains.size());  // only when needed: large
    FillVariant(chain, stuck, active, uncached_[chain]);
    return uncached_[chain];
  }
  std::uint64_t key = 0;
  for (size_t a = 0; a < n; ++a)
    key |= (std::uint64_t{stuck[a]} << a) | (std::uint64_t{active[a]} << (32 + a));
  Variant* v = last_variant_[chain];
  if (!v || last_key_[chain] != key) {  // most chains repeat the last one
    auto& cache = cache_[chain];
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, MakeVariant(chain, stuck, active)).first;
    last_key_[chain] = key;
    v = last_variant_[chain] = &it->second;
  }
  if (v->generation != generation_) FactorVariant(chain, *v);  // the pose moved: same axes, new J_i
  return *v;
}

namespace {

// Stability (the fast path's eq. 6 and 13): N(W) is the payload motion with every actuator locked.
void Stability(const StackedChains& s, const Svd& svd_W, double tol, Kinematics& k) {
  k.rank_unactuated = DecideRank("unactuated_motion", "W", svd_W.s, svd_W.s.size() > 0 ? svd_W.s(0) : 0.0, tol);
  k.unactuated_task_motion = RightAnnihilator(svd_W, k.rank_unactuated.rank);
  if (s.W.rows() == 0) k.unactuated_task_motion = MatrixXd::Identity(6, 6);
  FixSigns(k.unactuated_task_motion);
  k.rank_unactuated.rank = static_cast<int>(k.unactuated_task_motion.cols());
  k.stable = k.unactuated_task_motion.cols() == 0;
}

// Constrained active joints (eq. 7, 9, 25 with ᴸJ̃_Cp J_Ca replaced by [ᴸW̃ B; E]):
// B θ̇_a must lie in range(W), and the stuck actuators stay at rest.
void ConstrainedActuators(const StackedChains& s, const Svd& svd_W, int rank_W, double tol, Kinematics& k) {
  const Eigen::Index n_a = s.B.cols(), stuck = static_cast<Eigen::Index>(s.stuck_actives.size());
  const MatrixXd L_W_B = LeftAnnihilatorTimes(svd_W, rank_W, s.B);  // ᴸW̃ B, ᴸW̃ never formed (rows²)
  const Eigen::Index rows = L_W_B.rows();
  MatrixXd A(rows + stuck, n_a);
  A.topRows(rows) = L_W_B;
  A.bottomRows(stuck).setZero();
  for (Eigen::Index i = 0; i < stuck; ++i) A(rows + i, s.stuck_actives[static_cast<size_t>(i)]) = 1.0;
  const Svd svd_A = RightSvd(std::move(A));  // T and the τ_η directions are right singular vectors
  const double scale_A = rows + stuck == 0 ? 0 : std::max(s.active_norm, stuck == 0 ? 0.0 : 1.0);
  k.rank_constrained = DecideRank("constrained_actuators", "[L(W)*B; E]", svd_A.s, scale_A, tol);
  k.redundant_constraints = k.rank_constrained.rank;
  k.case_number = k.redundant_constraints == 0 ? 1 : 2;
  k.T = k.redundant_constraints == 0 ? MatrixXd::Identity(n_a, n_a) : RightAnnihilator(svd_A, k.redundant_constraints);
  k.tau_eta_directions = svd_A.V.leftCols(k.redundant_constraints);  // range(ᴸT̃ᵀ), eq. (18)
  FixSigns(k.tau_eta_directions);
}

// Eq. (10): J̄ = J T with J = W⁺ B, the minimum-norm twist, orthogonal to any unactuated motion.
void ConstrainedJacobian(const StackedChains& s, const Svd& svd_W, int rank_W, double tol, Kinematics& k) {
  k.J = PseudoInverse(svd_W, rank_W) * s.B;
  k.Jbar = k.J * k.T;
  CanonicalBasis(k.T, k.Jbar);
  // Product rule: J = W⁺ B is scaled by ‖W⁺‖ ‖B‖, not by its own (possibly noise) norm.
  k.scale_J = rank_W > 0 ? s.active_norm / svd_W.s[rank_W - 1] : 0.0;
  k.rank_Jbar = DecideRank("dof", "Jbar", SingularValues(k.Jbar), k.scale_J, tol);
  k.dof = k.rank_Jbar.rank;
}

// Eq. (11), (20): internal force is resolvable iff N(J_Cᵀ) = {0}. dim N(J_C) =
// dim ∩ range(J_i') + Σ dim N(J_i'); N(J_Cᵀ) follows from J_C's row count.
void Resolvability(const StackedChains& s, int stuck_rows, double tol, Kinematics& k) {
  const VectorXd s_all = SingularValues(s.W_all);
  k.rank_J_C = DecideRank("resolvability", "W_all", s_all, s_all.size() > 0 ? s_all(0) : 0.0, tol);
  const int intersection = 6 - k.rank_J_C.rank;
  const int theta = static_cast<int>(k.joint_names.size());
  const int constraints = 6 * std::max(s.chains - 1, 0) + stuck_rows;
  const int rank_J_C = theta - (intersection + s.free_dims);
  k.dependent_constraints = s.chains == 0 ? 0 : constraints - rank_J_C;
  k.constraint_rows = constraints;
}

}  // namespace

StackedChains ReciprocalWrenchSolver::Impl::Stack(const FaultedState& state) {
  StackedChains s;
  std::vector<const Variant*> variants;
  std::vector<int> first_active;  // per present chain: its first column in θ̇_a
  int rows = 0, n_a = 0, all_rows = 0;
  s.passive.what = "passive_mobility";
  s.passive.matrix = "J_ip (worst chain)";
  s.passive.smallest_kept = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < mechanism_.chains.size(); ++c) {
    if (state.chain_lost[c]) continue;
    Variant& v = ChainVariant(static_cast<int>(c), state.stuck[c], state.active[c]);
    Complete(static_cast<int>(c), v);
    variants.push_back(&v);
    first_active.push_back(n_a);
    rows += static_cast<int>(v.W.rows());
    all_rows += static_cast<int>(v.W_all.rows());
    n_a += static_cast<int>(v.active_axes.size());
    s.free_dims += v.free_axes - v.free_rank;
    s.passive.smallest_kept = std::min(s.passive.smallest_kept, v.rank_passive.smallest_kept);
    s.passive.largest_dropped = std::max(s.passive.largest_dropped, v.rank_passive.largest_dropped);
    s.passive.ill_conditioned = s.passive.ill_conditioned || v.rank_passive.ill_conditioned;
    s.active_norm = std::max(s.active_norm, v.active_norm);
  }
  s.chains = static_cast<int>(variants.size());
  s.W.resize(rows, 6);
  s.B = MatrixXd::Zero(rows, n_a);
  s.W_all.resize(all_rows, 6);
  for (size_t i = 0, r = 0, ra = 0; i < variants.size(); ++i) {
    const Variant& v = *variants[i];
    s.W.middleRows(r, v.W.rows()) = v.W;
    s.B.block(r, first_active[i], v.B.rows(), v.B.cols()) = v.B;
    s.W_all.middleRows(ra, v.W_all.rows()) = v.W_all;
    for (int j : v.stuck_slots) s.stuck_actives.push_back(first_active[i] + j);
    r += v.W.rows();
    ra += v.W_all.rows();
  }
  return s;
}

Kinematics ReciprocalWrenchSolver::Impl::Solve(const FaultedState& state) {
  const double tol = options_.rank_tol;
  Kinematics k;
  const StackedChains s = Stack(state);
  const int stuck_rows = static_cast<int>(ListAxes(mechanism_, state, k).size());
  k.rank_J_Cp = s.passive;
  k.rank_J_Cp.rank = static_cast<int>(k.passive_ids.size());
  const Svd svd_W = ThinSvd(s.W);  // W: one row per wrench of every chain, 6 columns
  Stability(s, svd_W, tol, k);
  const int rank_W = 6 - k.rank_unactuated.rank;
  ConstrainedActuators(s, svd_W, rank_W, tol, k);
  ConstrainedJacobian(s, svd_W, rank_W, tol, k);
  Resolvability(s, stuck_rows, tol, k);
  return k;
}

bool ReciprocalWrenchSolver::Impl::Assemble(const FaultedState& state) {
  variants_.clear();
  stuck_actives_.clear();
  active_axes_.clear();
  active_norm_ = 0;
  passive_ill_ = false;
  rows_ = 0;
  actives_ = 0;
  for (size_t c = 0; c < mechanism_.chains.size(); ++c) {
    if (state.chain_lost[c]) continue;
    const Variant& v = ChainVariant(static_cast<int>(c), state.stuck[c], state.active[c]);
    variants_.push_back(&v);
    for (int j : v.stuck_slots) stuck_actives_.push_back(actives_ + j);
    for (size_t j = 0; j < v.active_axes.size(); ++j)
      active_axes_.push_back({static_cast<int>(c), v.active_axes[j], v.IsStuck(static_cast<int>(j))});
    rows_ += static_cast<int>(v.W.rows());
    actives_ += static_cast<int>(v.active_axes.size());
    active_norm_ = std::max(active_norm_, v.active_norm);
    passive_ill_ = passive_ill_ || v.rank_passive.ill_conditioned;
  }
  if (rows_ > kMaxStack || 6 + actives_ > kMaxStack || rows_ - 6 + actives_ > kMaxStack) return false;
  WB_.setZero(rows_, 6 + actives_);
  for (int i = 0, r = 0, a = 0; i < static_cast<int>(variants_.size()); ++i) {
    const Variant& v = *variants_[i];
    WB_.block(r, 0, v.W.rows(), 6) = v.W;
    WB_.block(r, 6 + a, v.B.rows(), v.B.cols()) = v.B;
    r += static_cast<int>(v.W.rows());
    a += static_cast<int>(v.B.cols());
  }
  return true;
}

// The public face: every call goes to the implementation.
ReciprocalWrenchSolver::ReciprocalWrenchSolver(const Mechanism& mechanism, const Options& options)
    : impl_((RequireValid(options), std::make_unique<Impl>(mechanism, options))) {}
ReciprocalWrenchSolver::~ReciprocalWrenchSolver() = default;
ReciprocalWrenchSolver::ReciprocalWrenchSolver(ReciprocalWrenchSolver&&) noexcept = default;
ReciprocalWrenchSolver& ReciprocalWrenchSolver::operator=(ReciprocalWrenchSolver&&) noexcept = default;
Kinematics ReciprocalWrenchSolver::Solve(const FaultedState& state) { return impl_->Solve(state); }
bool ReciprocalWrenchSolver::Decide(const FaultedState& state, const std::vector<int>& task_rows, int volume_rank,
                                    Route route, Keep keep, Decision& decision) {
  return impl_->Decide(state, task_rows, volume_rank, route, keep, decision);
}
Eigen::Ref<const MatrixXd> ReciprocalWrenchSolver::T() const {
  if (impl_->T_from_chains_) return impl_->T_chains_;
  return impl_->T_;
}
Eigen::Ref<const MatrixXd> ReciprocalWrenchSolver::Jbar() const { return impl_->Jbar_; }
Eigen::Ref<const MatrixXd> ReciprocalWrenchSolver::unactuated() const { return impl_->unactuated_; }
const std::vector<ReciprocalWrenchSolver::ActiveAxis>& ReciprocalWrenchSolver::active_axes() const {
  return impl_->active_axes_;
}
void ReciprocalWrenchSolver::Refresh() { impl_->Refresh(); }
std::uint64_t ReciprocalWrenchSolver::clear_evaluations() const { return impl_->clear_evaluations_; }
std::uint64_t ReciprocalWrenchSolver::svd_evaluations() const { return impl_->svd_evaluations_; }
const Mechanism& ReciprocalWrenchSolver::mechanism() const { return impl_->mechanism_; }
const Options& ReciprocalWrenchSolver::options() const { return impl_->options_; }

}  // namespace ocmb
