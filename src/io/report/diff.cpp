#include "ocmb/io/report/diff.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "common/number_text.hpp"
#include "io/load/line_column.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/file_text.hpp"
#include "ocmb/numerics/exact_sum.hpp"
#include "ocmb/numerics/linalg.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

std::string Difference::ToString() const {
  return path + ": " + a + " vs " + b + (note.empty() ? "" : " (" + note + ")");
}

namespace {

constexpr size_t kNowhere = std::string::npos;
const char* const kAbsent = "(absent)";
const char* const kWriteOne = "; an ocmb report is what 'ocmb analyze FILE --format json' writes";

// ---- reading -------------------------------------------------------------------


// Byte offset of the value of top-level key `key` in valid JSON text, or kNowhere:
// nlohmann keeps no positions, so errors about a key's value find it here.
size_t TopLevelValueOffset(const std::string& text, const std::string& key) {
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    } else if (c == '"') {
      const size_t start = i + 1;
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      if (depth != 1 || text.compare(start, i - start, key) != 0 || i - start != key.size()) continue;
      size_t j = i + 1;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || text[j] != ':') continue;  // a value, not a key
      for (++j; j < text.size() && std::isspace(static_cast<unsigned char>(text[j])); ++j) {}
      return j;
    }
  }
  return kNowhere;
}

std::string TypeName(const ordered_json& v) {
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_number()) return "a number";
  if (v.is_boolean()) return "a boolean";
  return "null";
}

// ---- printing ------------------------------------------------------------------

// Two numbers with just enough digits (12 to 17) to tell them apart.
std::pair<std::string, std::string> ShowPair(double a, double b) {
  for (int digits = 12; digits < 17; ++digits) {
    std::string sa = Significant(a, digits), sb = Significant(b, digits);
    if (sa != sb) return {sa, sb};
  }
  return {Significant(a, 17), Significant(b, 17)};
}

std::string Show(const ordered_json& v) {
  if (v.is_number_float()) return Significant(v.get<double>(), 12);
  std::string s = v.dump();
  if (!v.is_structured() || s.size() <= 80) return s;
  size_t n = 76;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // keep UTF-8 whole
  return s.substr(0, n) + "...";
}

std::string Index(Eigen::Index i) { return "[" + std::to_string(i) + "]"; }

std::string Shape(const MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

std::string Plural(Eigen::Index n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---- numbers as matrices ---------------------------------------------------------

// A list of rows, all numbers and of one length, as a matrix; [] is 0×0.
std::optional<MatrixXd> Rows(const ordered_json& v) {
  if (!v.is_array()) return std::nullopt;
  const size_t rows = v.size();
  if (rows > 0 && !v[0].is_array()) return std::nullopt;
  const size_t cols = rows > 0 ? v[0].size() : 0;
  MatrixXd M(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < rows; ++r) {
    if (!v[r].is_array() || v[r].size() != cols) return std::nullopt;
    for (size_t c = 0; c < cols; ++c) {
      if (!v[r][c].is_number()) return std::nullopt;
      M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = v[r][c].get<double>();
    }
  }
  return M;
}

std::optional<VectorXd> Numbers(const ordered_json& v) {
  if (!v.is_array()) return std::nullopt;
  VectorXd x(static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) return std::nullopt;
    x[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  }
  return x;
}

double MaxAbs(const MatrixXd& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

// The orthogonal projector onto the span of the first `rank` left singular
// vectors of C, and how well C fixes that span: σ_1 / σ_rank (1 when rank is 0).
struct Span {
  MatrixXd P;
  double condition = 1;
};
Span SpanOf(const MatrixXd& C, Eigen::Index rank) {
  Span span;
  if (rank == 0 || C.cols() == 0) {
    span.P = MatrixXd::Zero(C.rows(), C.rows());
    return span;
  }
  const Svd svd = FullSvd(C);
  const MatrixXd U = svd.U.leftCols(rank);
  span.P = U * U.transpose();
  const double smallest = svd.s[rank - 1];
  span.condition = smallest > 0 ? svd.s[0] / smallest : std::numeric_limits<double>::infinity();
  return span;
}

// Numeric rank for reports that do not state it: σ > 1e-9 σ_1 (reports carry 12 digits).
Eigen::Index NumericRank(const MatrixXd& C) {
  if (C.size() == 0) return 0;
  const Svd svd = FullSvd(C);
  Eigen::Index r = 0;
  while (r < svd.s.size() && svd.s[r] > 1e-9 * svd.s[0]) ++r;
  return r;
}

// ---- the comparison ------------------------------------------------------------

// Differences within this relative amount are tied: the worst entry shown is the
// first of them, whatever the rounding of the factorizations behind the two.
constexpr double kTie = 1e-9;

class Differ {
 public:
  Differ(const ordered_json& a, const ordered_json& b, const DiffOptions& options)
      : root_a_(a), root_b_(b), o_(options) {}

  std::vector<Difference> Run() {
    Value("", root_a_, root_b_);
    return std::move(out_);
  }

 private:
  void Add(const std::string& path, std::string a, std::string b, std::string note = "") {
    out_.push_back({path, std::move(a), std::move(b), std::move(note)});
  }

  bool Close(double a, double b, double scale) const {
    return a == b || std::abs(a - b) <= o_.atol + o_.rtol * scale;
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // The value of `key` in a top-level object of a report, or null.
  static const ordered_json& Find(const ordered_json& root, const std::string& parent,
                                  const std::string& key) {
    static const ordered_json kNull;
    const ordered_json* object = &root;
    if (!parent.empty()) {
      const auto p = root.find(parent);
      if (p == root.end()) return kNull;
      object = &*p;
    }
    if (!object->is_object()) return kNull;
    const auto it = object->find(key);
    return it == object->end() ? kNull : *it;
  }

  // The dispatch: report keys whose raw values are not unique get their own rule.
  void Value(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (path == "faults") return Set(path, a, b);
    if (path == "T") return T(a, b);
    if (path == "Jbar") return Jbar(a, b);
    if (path == "T_projector" || path == "hexapod.inverse_jacobian") return PlainMatrix(path, a, b);
    if (path == "unactuated_task_motion" || path == "force_ellipsoid.unbounded_axes" ||
        path == "internal_force.actuator_null_directions" || path == "lost_motion")
      return DirectionSet(path, a, b);
    if (path == "unactuated_screws" || path == "lost_screws") return Screws(path, a, b);
    if (path == "velocity_ellipsoid.axes") return EllipsoidAxes("velocity_ellipsoid", a, b, true);
    if (path == "force_ellipsoid.axes") return EllipsoidAxes("force_ellipsoid", a, b, false);
    if (path == "task.axes") return EllipsoidAxes("task", a, b, false);
    if (path == "hexapod.residual_M_Jbar_minus_T") return Residual(path, a, b);
    if (path == "verdict.reasons" && Find(root_a_, "verdict", "codes").is_array() &&
        Find(root_b_, "verdict", "codes").is_array())
      return;  // sentences: their codes and the numbers behind them are compared
    if (path == "capacity.limiting" || path == "capacity.worst_load_vertex")
      return AtWorstVertex(path, "load_utilization", a, b);
    if (path == "capacity.rate_limiting" || path == "capacity.worst_rate_vertex")
      return AtWorstVertex(path, "rate_utilization", a, b);
    if (EndsWith(path, ".exact_sum")) return ExactSums(path, a, b);
    if (!o_.strict_margins && path == "method") return;
    if (!o_.strict_margins && path == "rank_margins") return RankMargins(path, a, b);
    Generic(path, a, b);
  }

  // Which vertex is the worst, and which actuators limit there, is a tie-break
  // when the utilizations agree: compared only when `utilization` differs.
  void AtWorstVertex(const std::string& path, const std::string& utilization, const ordered_json& a,
                     const ordered_json& b) {
    const ordered_json& x = Find(root_a_, "capacity", utilization);
    const ordered_json& y = Find(root_b_, "capacity", utilization);
    const bool tie = (x.is_number() && y.is_number() &&
                      Close(x.get<double>(), y.get<double>(), std::max(std::abs(x.get<double>()), std::abs(y.get<double>())))) ||
                     (x.is_null() && y.is_null());  // both unbounded
    if (!tie) Generic(path, a, b);
  }

  static bool EndsWith(const std::string& text, const std::string& tail) {
    return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
  }

  // A scan's exact sums (hex integers, for merging shards) compare by their values, like the means.
  void ExactSums(const std::string& path, const ordered_json& a, const ordered_json& b) {
    ExactSum x, y;
    if (!a.is_string() || !b.is_string() || !ExactSum::FromHex(a.get<std::string>(), &x) ||
        !ExactSum::FromHex(b.get<std::string>(), &y))
      return Generic(path, a, b);
    Generic(path, ordered_json(x.Value()), ordered_json(y.Value()));
  }

  // Screw axes of a set of directions: unique for one direction; for more they
  // depend on the basis (the directions themselves are compared as a set).
  void Screws(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (a.is_array() && b.is_array() && a.size() == b.size() && a.size() > 1) return;
    Generic(path, a, b);
  }

  // Plain JSON: numbers within tolerance, integers and everything else exactly.
  void Generic(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (a.is_number() && b.is_number()) {
      if (a.is_number_integer() && b.is_number_integer()) {
        if (a != b) Add(path, Show(a), Show(b));
        return;
      }
      const double x = a.get<double>(), y = b.get<double>();
      if (!Close(x, y, std::max(std::abs(x), std::abs(y)))) {
        const auto [sx, sy] = ShowPair(x, y);
        Add(path, sx, sy);
      }
      return;
    }
    if (a.is_object() && b.is_object()) return Object(path, a, b);
    if (a.is_array() && b.is_array()) return Array(path, a, b);
    if (a != b) Add(path, Show(a), Show(b));
  }

  void Object(const std::string& path, const ordered_json& a, const ordered_json& b) {
    for (const auto& [key, va] : a.items()) {
      const auto vb = b.find(key);
      if (vb == b.end())
        Add(Join(path, key), Show(va), kAbsent);
      else
        Value(Join(path, key), va, *vb);
    }
    for (const auto& [key, vb] : b.items())
      if (a.find(key) == a.end()) Add(Join(path, key), kAbsent, Show(vb));
  }

  void Array(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (a.size() != b.size()) {
      const bool short_enough = a.dump().size() <= 80 && b.dump().size() <= 80;
      if (short_enough)
        Add(path, Show(a), Show(b));
      else
        Add(path, Plural(static_cast<Eigen::Index>(a.size()), "entry", "entries"),
            Plural(static_cast<Eigen::Index>(b.size()), "entry", "entries"));
      return;
    }
    const auto x = Numbers(a), y = Numbers(b);
    if (x && y) return NumberList(path, *x, *y);
    for (size_t i = 0; i < a.size(); ++i) Value(path + Index(static_cast<Eigen::Index>(i)), a[i], b[i]);
  }

  // Entry by entry, each relative to its own size; one line for the worst entry.
  void NumberList(const std::string& path, const VectorXd& x, const VectorXd& y) {
    Eigen::Index worst = -1, count = 0;
    double worst_excess = 0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double scale = std::max(std::abs(x[i]), std::abs(y[i]));
      if (Close(x[i], y[i], scale)) continue;
      ++count;
      const double excess = std::abs(x[i] - y[i]) / (o_.atol + o_.rtol * scale + 1e-300);
      if (worst < 0 || excess > worst_excess * (1 + kTie)) {
        worst = i;
        worst_excess = excess;
      }
    }
    if (count == 0) return;
    const auto [sx, sy] = ShowPair(x[worst], y[worst]);
    Add(path + Index(worst), sx, sy,
        count > 1 ? "and " + Plural(count - 1, "more entry differs", "more entries differ") : "");
  }

  // Matrices entry by entry within atol + rtol·scale; one line for the worst entry.
  void Matrices(const std::string& path, const MatrixXd& A, const MatrixXd& B, double scale,
                const std::string& note = "") {
    const double tol = o_.atol + o_.rtol * scale;
    Eigen::Index count = 0, wi = 0, wj = 0;
    double worst = -1;
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      for (Eigen::Index j = 0; j < A.cols(); ++j) {
        const double d = std::abs(A(i, j) - B(i, j));
        if (d <= tol) continue;
        ++count;
        if (d > worst * (1 + kTie)) {  // a tie (e.g. a projector's ±ΔP on its diagonal) goes to the first
          worst = d;
          wi = i;
          wj = j;
        }
      }
    if (count == 0) return;
    const auto [sa, sb] = ShowPair(A(wi, wj), B(wi, wj));
    std::string why = note;
    if (count > 1)
      why += (why.empty() ? "" : "; ") + std::string("largest of ") +
             Plural(count, "differing entry", "differing entries");
    Add(path + Index(wi) + Index(wj), sa, sb, why);
  }

  bool SameShape(const std::string& path, const MatrixXd& A, const MatrixXd& B) {
    if (A.rows() == B.rows() && A.cols() == B.cols()) return true;
    Add(path + ".shape", Shape(A), Shape(B));
    return false;
  }

  void PlainMatrix(const std::string& path, const ordered_json& a, const ordered_json& b) {
    const auto A = Rows(a), B = Rows(b);
    if (!A || !B) return Generic(path, a, b);
    if (SameShape(path, *A, *B)) Matrices(path, *A, *B, std::max(MaxAbs(*A), MaxAbs(*B)));
  }

  // Two subspaces, each as the span of given vectors: their projectors agree to
  // the precision the vectors fix them (tolerance grows with the conditioning).
  void Subspaces(const std::string& path, const Span& a, const Span& b) {
    const double condition = std::min(std::max(a.condition, b.condition), 1e6);
    Matrices(path, a.P, b.P, condition, "projector; signs and basis ignored");
  }

  // T is unique up to T·Q: compare T Tᵀ (its range projector).
  void T(const ordered_json& a, const ordered_json& b) {
    const auto A = Rows(a), B = Rows(b);
    if (!A || !B) return Generic("T", a, b);
    if (!SameShape("T", *A, *B)) return;
    const MatrixXd Pa = *A * A->transpose(), Pb = *B * B->transpose();
    Matrices("T*T^T", Pa, Pb, std::max({1.0, MaxAbs(Pa), MaxAbs(Pb)}), "basis of T ignored");
  }

  // J̄ is unique up to J̄·Q along with T: compare range(J̄) (dimension dof) and J̄ Tᵀ.
  void Jbar(const ordered_json& a, const ordered_json& b) {
    const auto A = Rows(a), B = Rows(b);
    if (!A || !B) return Generic("Jbar", a, b);
    if (!SameShape("Jbar", *A, *B)) return;
    const std::optional<Eigen::Index> ra = StatedRank(root_a_, *A), rb = StatedRank(root_b_, *B);
    if (ra && rb && *ra == *rb) Subspaces("Jbar.range_projector", SpanOf(*A, *ra), SpanOf(*B, *rb));
    const auto Ta = Rows(Find(root_a_, "", "T")), Tb = Rows(Find(root_b_, "", "T"));
    if (!Ta || !Tb || Ta->rows() != Tb->rows() || Ta->cols() != A->cols() || Tb->cols() != B->cols()) return;
    const MatrixXd Ka = *A * Ta->transpose(), Kb = *B * Tb->transpose();
    Matrices("Jbar*T^T", Ka, Kb, std::max(MaxAbs(Ka), MaxAbs(Kb)), "basis of T and Jbar ignored");
  }

  // rank J̄ = dof when the report states a usable one, else numeric.
  static std::optional<Eigen::Index> StatedRank(const ordered_json& root, const MatrixXd& Jbar) {
    const ordered_json& dof = Find(root, "", "dof");
    if (!dof.is_number_integer()) return NumericRank(Jbar);
    const auto r = dof.get<Eigen::Index>();
    if (r < 0 || r > std::min(Jbar.rows(), Jbar.cols())) return std::nullopt;
    return r;
  }

  // A list of directions stands for their span; signs and basis are free.
  void DirectionSet(const std::string& path, const ordered_json& a, const ordered_json& b) {
    const auto A = Rows(a), B = Rows(b);
    if (!A || !B) return Generic(path, a, b);
    if (A->rows() != B->rows()) {
      Add(path, Plural(A->rows(), "direction", "directions"), Plural(B->rows(), "direction", "directions"));
      return;
    }
    if (A->rows() == 0) return;
    const MatrixXd Ca = A->transpose(), Cb = B->transpose();  // directions as columns
    if (!SameShape(path, Ca, Cb)) return;
    Subspaces(path + ".projector", SpanOf(Ca, Ca.cols()), SpanOf(Cb, Cb.cols()));
  }

  // An ellipsoid's axes are fixed only as the span of each group of equal
  // semi-axes, and that span only as well as its gap to the other semi-axes
  // allows. `zero_beyond`: directions outside the listed axes have semi-axis 0.
  void EllipsoidAxes(const std::string& parent, const ordered_json& a, const ordered_json& b,
                     bool zero_beyond) {
    const std::string path = parent + ".axes";
    const auto A = Rows(a), B = Rows(b);
    const auto sa = Numbers(Find(root_a_, parent, "semi_axes")),
               sb = Numbers(Find(root_b_, parent, "semi_axes"));
    if (!A || !B || !sa || !sb || sa->size() != A->rows() || sb->size() != B->rows() ||
        sa->size() != sb->size())
      return Generic(path, a, b);
    if (A->rows() == 0 && B->rows() == 0) return;
    const MatrixXd Ca = A->transpose(), Cb = B->transpose();
    if (!SameShape(path, Ca, Cb)) return;
    const bool beyond = zero_beyond && Ca.cols() < Ca.rows();
    for (const std::vector<Eigen::Index>& group : Groups(*sa, *sb)) {
      MatrixXd Ga(Ca.rows(), static_cast<Eigen::Index>(group.size())), Gb = Ga;
      std::string name;
      for (size_t k = 0; k < group.size(); ++k) {
        Ga.col(static_cast<Eigen::Index>(k)) = Ca.col(group[k]);
        Gb.col(static_cast<Eigen::Index>(k)) = Cb.col(group[k]);
        name += (k ? "," : "") + std::to_string(group[k]);
      }
      Span pa = SpanOf(Ga, Ga.cols()), pb = SpanOf(Gb, Gb.cols());
      pa.condition = std::max(pa.condition, GapCondition(*sa, group, beyond));
      pb.condition = std::max(pb.condition, GapCondition(*sb, group, beyond));
      Subspaces(path + "[" + name + "].projector", pa, pb);
    }
  }

  // Groups of semi-axes equal within tolerance in a or in b, in order of a's values.
  std::vector<std::vector<Eigen::Index>> Groups(const VectorXd& sa, const VectorXd& sb) const {
    std::vector<Eigen::Index> order(static_cast<size_t>(sa.size()));
    for (Eigen::Index i = 0; i < sa.size(); ++i) order[static_cast<size_t>(i)] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index i, Eigen::Index j) { return sa[i] > sa[j]; });
    std::vector<std::vector<Eigen::Index>> groups;
    for (Eigen::Index k : order) {
      if (!groups.empty()) {
        const Eigen::Index prev = groups.back().back();
        const bool equal_a = Close(sa[prev], sa[k], std::max(std::abs(sa[prev]), std::abs(sa[k])));
        const bool equal_b = Close(sb[prev], sb[k], std::max(std::abs(sb[prev]), std::abs(sb[k])));
        if (equal_a || equal_b) {
          groups.back().push_back(k);
          continue;
        }
      }
      groups.push_back({k});
    }
    return groups;
  }

  // max|s| / (distance from the group's semi-axes to the others): how much a
  // relative change of the numbers can turn the group's span (Davis-Kahan).
  static double GapCondition(const VectorXd& s, const std::vector<Eigen::Index>& group, bool zero_beyond) {
    double gap = std::numeric_limits<double>::infinity();
    for (Eigen::Index i : group) {
      for (Eigen::Index k = 0; k < s.size(); ++k)
        if (std::find(group.begin(), group.end(), k) == group.end())
          gap = std::min(gap, std::abs(s[i] - s[k]));
      if (zero_beyond) gap = std::min(gap, std::abs(s[i]));
    }
    const double scale = s.size() ? s.cwiseAbs().maxCoeff() : 0.0;
    if (gap == std::numeric_limits<double>::infinity()) return 1;
    return gap > 0 ? std::max(1.0, scale / gap) : std::numeric_limits<double>::infinity();
  }

  // ‖M J̄ − T‖ is rounding noise when the relation holds: both small is the same.
  void Residual(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (a.is_number() && b.is_number() && a.get<double>() <= o_.residual_bound &&
        b.get<double>() <= o_.residual_bound)
      return;
    Generic(path, a, b);
  }

  // A decision's margins are singular values of the `matrix` it names,
  // relative to the norms of that method's factors: the fast and the dense
  // method decide on different matrices (and scale even J̄ by different
  // factors), so across methods only the rank of a decision made on a matrix
  // of the same name is compared.
  void RankMargins(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (!a.is_object() || !b.is_object() || Find(root_a_, "", "method") == Find(root_b_, "", "method"))
      return Generic(path, a, b);
    for (const auto& [what, da] : a.items()) {
      const auto db = b.find(what);
      if (db == b.end()) {
        Add(Join(path, what), Show(da), kAbsent);
        continue;
      }
      if (!da.is_object() || !db->is_object() || !da.contains("matrix") || da["matrix"] != (*db)["matrix"])
        continue;
      const std::string rank_path = Join(Join(path, what), "rank");
      if (da.contains("rank") && db->contains("rank")) Generic(rank_path, da["rank"], (*db)["rank"]);
    }
    for (const auto& [what, db] : b.items())
      if (a.find(what) == a.end()) Add(Join(path, what), kAbsent, Show(db));
  }

  // A list of names whose order carries no meaning.
  void Set(const std::string& path, const ordered_json& a, const ordered_json& b) {
    if (!a.is_array() || !b.is_array()) return Generic(path, a, b);
    ordered_json sa = a, sb = b;
    std::sort(sa.begin(), sa.end());
    std::sort(sb.begin(), sb.end());
    if (sa != sb) Add(path, Show(a), Show(b), "compared as sets");
  }

  const ordered_json& root_a_;
  const ordered_json& root_b_;
  DiffOptions o_;
  std::vector<Difference> out_;
};

}  // namespace

ordered_json ReadReportText(const std::string& text, const std::string& display_name) {
  const ordered_json report = ParseJson(text, display_name, kWriteOne);
  auto where = [&](const std::string& key) {
    const size_t offset = key.empty() ? text.find_first_not_of(" \t\r\n") : TopLevelValueOffset(text, key);
    return LineColumn(text, offset == kNowhere ? 0 : offset);
  };
  auto fail = [&](const std::string& key, const std::string& message) {
    const auto [line, column] = where(key);
    return InputError("not an ocmb report: " + message + kWriteOne, display_name, line, column);
  };
  if (!report.is_object()) throw fail("", "the top level is " + TypeName(report) + ", not an object");
  const auto format = report.find("format");
  if (format == report.end()) throw fail("", "no \"format\" key; expected \"format\": \"ocmb-report\"");
  // Scan reports (ocmb-scan) hold counts and fault names only: their keys are
  // compared as plain JSON values, with the numeric tolerance.
  if (*format != "ocmb-report" && *format != "ocmb-scan")
    throw fail("format", "\"format\" is " + Show(*format) + "; expected \"ocmb-report\" or \"ocmb-scan\"");
  const auto version = report.find("version");
  if (version == report.end()) throw fail("", "no \"version\" key; expected \"version\": 1");
  if (!version->is_number_integer() || *version != 1)
    throw InputError("ocmb-report version " + Show(*version) +
                         "; this ocmb reads version 1: write both reports with the same ocmb",
                     display_name, where("version").first, where("version").second);
  return report;
}

ordered_json ReadReportFile(const std::string& path) { return ReadReportText(ReadFileText(path), DisplayName(path)); }

std::vector<Difference> DiffReports(const ordered_json& a, const ordered_json& b,
                                    const DiffOptions& options) {
  return Differ(a, b, options).Run();
}

}  // namespace ocmb::io
