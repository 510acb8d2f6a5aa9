// The search of the certified workspace (include/ocmb/workspace/certify.hpp):
// boxes split, widest relative side first, until each is certified by the
// bound, holds a witness, or is smaller than the resolution.
#include "ocmb/workspace/certify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

std::string ToString(BoxStatus status) {
  static const char* const kNames[] = {"certified", "failing", "undecided"};
  return kNames[static_cast<int>(status)];
}

bool CertifyOptions::IsValid(std::string* error) const {
  bool named = false;
  for (int k = 0; k < 6; ++k) {
    const Interval& a = box[static_cast<size_t>(k)];
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || !(a.lo <= a.hi)) {
      *error = std::string("--box ") + kTaskCoordinateNames[static_cast<size_t>(k)] +
               ": give lo:hi with lo ≤ hi, finite, e.g. x=-0.01:0.01";
      return false;
    }
    named = named || a.hi > a.lo;
  }
  if (!named) {
    *error = "--box: name at least one axis with lo < hi, e.g. --box x=-0.01:0.01,y=-0.01:0.01";
    return false;
  }
  if (!(resolution > 0 && resolution <= 1)) {
    *error = "--resolution must lie in (0, 1] (a box's smallest side relative to the whole box), e.g. 0.03";
    return false;
  }
  if (!(time_limit >= 0) || !std::isfinite(time_limit)) {
    *error = "--time-limit must be a number of seconds ≥ 0 (0: no limit)";
    return false;
  }
  if (!(loosen >= 0 && loosen <= 1)) {
    *error = "loosen must lie in [0, 1]";
    return false;
  }
  return scan.IsValid(error);
}

namespace {

using Clock = std::chrono::steady_clock;

struct FaultSetCase {
  FaultSet faults;
  StrutFaults struts;
  std::uint64_t transmitting = 0;  ///< bit i: strut i still transmits a force (not free, not lost)
};

std::uint64_t Transmitting(const StrutFaults& f) {
  std::uint64_t bits = 0;
  for (size_t i = 0; i < f.state.size() && i < 64; ++i)
    if (f.state[i] != StrutState::kFree && f.state[i] != StrutState::kLost) bits |= std::uint64_t{1} << i;
  return bits;
}

// Every set of up to K faults of the universe, in the scan's order (size, then
// lexicographic), contradictions skipped as the scan skips them.
std::vector<FaultSetCase> FaultSets(const Mechanism& m, const std::vector<Fault>& universe, int K) {
  std::vector<FaultSetCase> out;
  const int n = static_cast<int>(universe.size());
  for (int k = 0; k <= std::min(K, n); ++k) {
    std::vector<int> pick(static_cast<size_t>(k));
    for (int i = 0; i < k; ++i) pick[static_cast<size_t>(i)] = i;
    while (true) {
      FaultSet set;
      for (int i : pick) set.push_back(universe[static_cast<size_t>(i)]);
      if (Contradiction(m, set).empty()) {
        const StrutFaults struts = ToStrutFaults(m, set);
        out.push_back({set, struts, Transmitting(struts)});
      }
      int i = k - 1;
      while (i >= 0 && pick[static_cast<size_t>(i)] == n - k + i) --i;
      if (i < 0) break;
      ++pick[static_cast<size_t>(i)];
      for (int j = i + 1; j < k; ++j) pick[static_cast<size_t>(j)] = pick[static_cast<size_t>(j - 1)] + 1;
    }
  }
  return out;
}

std::array<double, 6> Mid(const PoseBox& box) {
  std::array<double, 6> m{};
  for (size_t k = 0; k < 6; ++k) m[k] = box[k].mid();
  return m;
}

// A box's share of the whole box's volume, over the named axes.
double Fraction(const PoseBox& box, const PoseBox& whole) {
  double f = 1;
  for (size_t k = 0; k < 6; ++k)
    if (whole[k].hi > whole[k].lo) f *= (box[k].hi - box[k].lo) / (whole[k].hi - whole[k].lo);
  return f;
}

// The named axis whose side is widest relative to the whole box, and that relative side.
std::pair<int, double> Widest(const PoseBox& box, const PoseBox& whole) {
  int axis = -1;
  double widest = 0;
  for (size_t k = 0; k < 6; ++k) {
    if (!(whole[k].hi > whole[k].lo)) continue;
    const double r = (box[k].hi - box[k].lo) / (whole[k].hi - whole[k].lo);
    if (r > widest) {
      widest = r;
      axis = static_cast<int>(k);
    }
  }
  return {axis, widest};
}

struct Leaf {
  CertifiedBox box;
  std::optional<Witness> witness;
};

class Search {
 public:
  Search(const Mechanism& m, const HexapodSpec& spec, const Pose& pose, const CertifyOptions& o)
      : m_(m), spec_(spec), pose_(pose), o_(o), universe_(FaultUniverse(m, o.scan)),
        sets_(FaultSets(m, universe_, o.scan.max_faults)), margin_(CertifyMargin(o.scan.analysis.rank_tol)),
        global_cause_(UnboundedCriterion(m)) {
    SetEvaluator at_file(m, o.scan.analysis);
    task_rows_ = at_file.Reference().rows;
  }

  const std::vector<Fault>& universe() const { return universe_; }
  size_t sets() const { return sets_.size(); }

  // Decides `box`: a leaf, or two halves to look at.
  bool Decide(const PoseBox& box, Leaf& leaf, std::array<PoseBox, 2>& halves) const {
    leaf.box.bounds = box;
    const Pose centre = OffsetPose(pose_, Mid(box));
    std::vector<size_t> pending;  // sets the bound did not prove
    bool strokes = false;
    std::string cause = global_cause_;
    std::optional<StrutLineBounds> whole;  // the box's enclosures (when the bound applies)
    if (cause.empty()) {
      PoseBox bounded = box;
      for (Interval& side : bounded) {  // loosen < 1 (tests only): a smaller box than the one decided
        const double mid = side.mid(), half = 0.5 * (side.hi - side.lo) * o_.loosen;
        side = o_.loosen == 1 ? side : Interval(mid - half, mid + half);
      }
      whole = BoundStrutLines(spec_, pose_, bounded, m_.characteristic_length);
      const StrutLineBounds& bounds = *whole;
      const auto lines = StrutLinesAt(spec_, centre, m_.characteristic_length);
      strokes = StrokesProven(m_, bounds);
      std::map<std::uint64_t, bool> stable;  // by the struts that still transmit: shared by many sets
      for (size_t s = 0; s < sets_.size(); ++s) {
        const StrutFaults& f = sets_[s].struts;
        bool proven = f.unbounded.empty();
        if (proven) {
          const auto [it, fresh] = stable.try_emplace(sets_[s].transmitting, false);
          if (fresh) it->second = StabilityProven(f, bounds, lines, margin_ * o_.loosen);
          proven = it->second && TaskProven(f, task_rows_, bounds, lines, margin_ * o_.loosen);
        }
        if (!proven) pending.push_back(s);
      }
      if (strokes && pending.empty()) {
        leaf.box.status = BoxStatus::kCertified;
        return true;
      }
    } else {
      for (size_t s = 0; s < sets_.size(); ++s) pending.push_back(s);
    }
    // The centre first on its own (a box of zero width): a set proven there
    // needs no look for a witness; the others go to the fast path.
    std::vector<size_t> suspects;
    const auto lines = StrutLinesAt(spec_, centre, m_.characteristic_length);
    StrutLineBounds point;
    for (const auto& line : lines) {
      point.lines.push_back({});
      for (size_t j = 0; j < 6; ++j) point.lines.back()[j] = Interval(line[j]);
    }
    for (size_t s : pending)
      if (!ConditionsProven(sets_[s].struts, task_rows_, point, lines, margin_)) suspects.push_back(s);
    const bool centre_strokes = strokes || WithinStrokes(spec_, centre);
    const auto [axis, widest] = Widest(box, o_.box);
    size_t failed = 0;
    if ((!centre_strokes || !suspects.empty()) && FindWitness(centre, box, centre_strokes, suspects, leaf, &failed)) {
      // Failing. A box whose centre is out of a stroke is split on (each look
      // is cheap: the stroke rule) unless a strut is out all over it, so that
      // the failing volume follows the strokes' ends; a box failing a fault
      // set is failing whole (each witness costs a dense analysis).
      const bool whole_box = failed != kStroke || (whole && StrokesOutAll(*whole));
      if (whole_box || widest <= o_.resolution || !cause.empty()) return true;
      leaf = Leaf{};
      leaf.box.bounds = box;
      return Split(box, axis, halves);
    }
    // Splitting cannot prove what the bound does not handle: undecided now.
    bool bounded = cause.empty();
    for (size_t s : pending) bounded = bounded && sets_[s].struts.unbounded.empty();
    if (widest <= o_.resolution || !bounded) {
      leaf.box.status = BoxStatus::kUndecided;
      if (cause.empty()) {
        for (size_t s : pending)
          if (cause.empty() && !sets_[s].struts.unbounded.empty())
            cause = "a passive joint's fault is not bounded (" + sets_[s].struts.unbounded + ")";
      }
      if (cause.empty()) cause = !strokes ? "resolution: a strut length near its stroke's end"
                                          : "resolution: a strut-line condition near its margin";
      leaf.box.cause = cause;
      return true;
    }
    return Split(box, axis, halves);
  }

 private:
  static constexpr size_t kStroke = static_cast<size_t>(-1);  ///< FindWitness: out of a stroke

  static bool Split(const PoseBox& box, int axis, std::array<PoseBox, 2>& halves) {
    halves = {box, box};
    const double cut = box[static_cast<size_t>(axis)].mid();
    halves[0][static_cast<size_t>(axis)].hi = cut;
    halves[1][static_cast<size_t>(axis)].lo = cut;
    return false;
  }

  // Some strut beyond its stroke (and the rule's slack, twice) at every pose of the box.
  bool StrokesOutAll(const StrutLineBounds& bounds) const {
    for (size_t i = 0; i < m_.hexapod->struts.size(); ++i) {
      const StrutGeometry& g = m_.hexapod->struts[i];
      if (!g.stroke) continue;
      const Interval d = bounds.lengths[i] - Interval(g.home_length);
      const double slack = 2 * kStrokeSlack * g.home_length;
      if (d.lo > (*g.stroke)[1] + slack || d.hi < (*g.stroke)[0] - slack) return true;
    }
    return false;
  }


  // The centre of the box, for the sets the bound did not prove (the nominal
  // set first when the strokes are not proven): a set the fast path does not
  // tolerate, re-checked by Analyze on the dense path, makes the box failing.
  bool FindWitness(const Pose& centre, const PoseBox& box, bool strokes, const std::vector<size_t>& pending,
                   Leaf& leaf, size_t* failed) const {
    Mechanism at;
    try {
      at = RebuildHexapod(m_, spec_, centre);
    } catch (const InputError&) {
      return false;  // a degenerate strut at the centre: split, and say so at the resolution
    }
    if (!strokes && !WithinStrokes(at).value_or(true)) {
      // Out of a stroke at the centre: every set fails there, by the one stroke
      // rule (WithinStrokes of the mechanism, as Analyze's verdict decides it),
      // whatever the kinematics; the nominal set is the witness.
      Witness w;
      w.offset = Mid(box);
      w.pose = centre;
      leaf.box.status = BoxStatus::kFailing;
      leaf.box.cause = "out of stroke";
      leaf.witness = w;
      *failed = kStroke;
      return true;
    }
    SetEvaluator analyzer(at, o_.scan.analysis);
    const TaskReference ref = analyzer.Reference();
    const std::vector<size_t>& order = pending;
    Options dense = o_.scan.analysis;
    dense.method = Method::kDense;
    for (size_t s : order) {
      const FaultSet& faults = sets_[s].faults;
      if (analyzer.Evaluate(ApplyFaults(at, faults), ref).tolerated()) continue;
      const Analysis check = Analyze(at, faults, dense);
      if (check.verdict.tolerated()) continue;
      Witness w;
      w.offset = Mid(box);
      w.pose = centre;
      w.faults = check.faults;
      w.status = check.verdict.status;
      leaf.box.status = BoxStatus::kFailing;
      leaf.box.cause = faults.empty() ? std::string("the nominal set") : Join(check.faults);
      leaf.witness = w;
      *failed = s;
      return true;
    }
    return false;
  }

  static std::string Join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  const Mechanism& m_;
  const HexapodSpec& spec_;
  const Pose& pose_;
  const CertifyOptions& o_;
  std::vector<Fault> universe_;
  std::vector<FaultSetCase> sets_;
  double margin_;
  std::string global_cause_;
  std::vector<int> task_rows_;
};

bool BoundsLess(const PoseBox& a, const PoseBox& b) {
  for (size_t k = 0; k < 6; ++k) {
    if (a[k].lo != b[k].lo) return a[k].lo < b[k].lo;
    if (a[k].hi != b[k].hi) return a[k].hi < b[k].hi;
  }
  return false;
}

}  // namespace

Certification Certify(const Mechanism& mechanism, const HexapodSpec& spec, const Pose& pose,
                      const CertifyOptions& options,
                      const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error);
  if (!mechanism.hexapod || mechanism.chains.size() != spec.struts.size())
    throw InputError("certify needs a hexapod file: the platform is rebuilt at each pose of the box");
  const auto start = Clock::now();
  const Search search(mechanism, spec, pose, options);
  if (search.universe().empty()) throw InputError("the fault universe is empty: no fault matches --kinds and --only");
  Certification out;
  out.options = options;
  out.centre = pose;
  for (const Fault& f : search.universe()) out.universe.push_back(FaultName(mechanism, f));
  out.fault_sets = search.sets();

  std::deque<PoseBox> queue{options.box};
  std::vector<Leaf> leaves;
  std::mutex lock;  // guards queue, busy, leaves, decided, error and the progress callback
  std::condition_variable changed;
  int busy = 0;
  double decided = 0;
  bool timed_out = false;
  std::exception_ptr failure;
  const auto expired = [&] {
    return options.time_limit > 0 &&
           std::chrono::duration<double>(Clock::now() - start).count() > options.time_limit;
  };
  const auto run = [&] {
    std::unique_lock<std::mutex> guard(lock);
    while (true) {
      changed.wait(guard, [&] { return !queue.empty() || busy == 0 || failure; });
      if (failure || (queue.empty() && busy == 0)) break;
      const PoseBox box = queue.front();
      queue.pop_front();
      ++busy;
      guard.unlock();
      Leaf leaf;
      std::array<PoseBox, 2> halves;
      bool is_leaf = true;
      try {
        if (expired()) {
          leaf.box.bounds = box;
          leaf.box.status = BoxStatus::kUndecided;
          leaf.box.cause = "time limit";
        } else {
          is_leaf = search.Decide(box, leaf, halves);
        }
      } catch (...) {
        guard.lock();
        if (!failure) failure = std::current_exception();
        --busy;
        changed.notify_all();
        break;
      }
      guard.lock();
      --busy;
      if (is_leaf) {
        timed_out = timed_out || leaf.box.cause == "time limit";
        decided += Fraction(box, options.box);
        leaves.push_back(std::move(leaf));
        if (progress) progress(static_cast<std::uint64_t>(decided * 1e6), 1000000);
      } else {
        queue.push_back(halves[0]);
        queue.push_back(halves[1]);
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < ThreadCount(options.scan.threads); ++t) pool.emplace_back(run);
  run();
  for (std::thread& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);

  std::sort(leaves.begin(), leaves.end(),
            [](const Leaf& a, const Leaf& b) { return BoundsLess(a.box.bounds, b.box.bounds); });
  std::set<std::string> causes;
  for (Leaf& leaf : leaves) {
    const double f = Fraction(leaf.box.bounds, options.box);
    if (leaf.box.status == BoxStatus::kCertified) out.certified += f;
    if (leaf.box.status == BoxStatus::kFailing) {
      out.failing += f;
      leaf.box.witness = static_cast<int>(out.witnesses.size());
      out.witnesses.push_back(*leaf.witness);
    }
    if (leaf.box.status == BoxStatus::kUndecided) {
      out.undecided += f;
      causes.insert(leaf.box.cause);
    }
    out.boxes.push_back(leaf.box);
  }
  out.undecided_causes.assign(causes.begin(), causes.end());
  out.timed_out = timed_out;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace ocmb
