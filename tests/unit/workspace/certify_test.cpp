// `ocmb certify`'s search (docs/certify.md): random poses inside
// certified boxes of the shipped hexapods and of random platforms are
// tolerated for every fault set of the universe (the dense path, and the fast
// path on larger universes); every witness fails on the dense path; the
// certified volume is ≥ 90 % of the tolerated fraction sampled on the same
// box; a loosened bound certifies a box holding a failing pose; the edges.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/units.hpp"
#include "ocmb/workspace/certify.hpp"
#include "test_paths.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

io::LoadedMechanism Shipped(const std::string& name) {
  return io::LoadMechanismFile(std::string(test::kSourceDir) + "/mechanisms/" + name);
}

// A box of ± `translation` (length unit) and ± `rotation` (rad) on every axis.
PoseBox SixAxes(double translation, double rotation) {
  PoseBox box;
  for (size_t k = 0; k < 6; ++k) box[k] = k < 3 ? Interval(-rotation, rotation) : Interval(-translation, translation);
  return box;
}

CertifyOptions Over(const PoseBox& box, int K, const std::vector<std::string>& only, double resolution) {
  CertifyOptions o;
  o.box = box;
  o.scan.max_faults = K;
  o.scan.only = only;
  o.scan.threads = 1;
  o.resolution = resolution;
  return o;
}

// Every set of up to K faults of the universe, contradictions skipped (as the scan).
std::vector<FaultSet> Sets(const Mechanism& m, const ScanOptions& o) {
  const std::vector<Fault> universe = FaultUniverse(m, o);
  std::vector<FaultSet> out{{}};
  std::vector<FaultSet> last{{}};
  std::vector<size_t> last_index{0};
  for (int k = 1; k <= o.max_faults; ++k) {
    std::vector<FaultSet> next;
    std::vector<size_t> next_index;
    for (size_t s = 0; s < last.size(); ++s)
      for (size_t i = (k == 1 ? 0 : last_index[s] + 1); i < universe.size(); ++i) {
        FaultSet set = last[s];
        set.push_back(universe[i]);
        next.push_back(set);
        next_index.push_back(i);
      }
    for (const FaultSet& s : next)
      if (Contradiction(m, s).empty()) out.push_back(s);
    last = next;
    last_index = next_index;
  }
  return out;
}

// Poses drawn inside the certified boxes, each box picked with its volume's
// weight; corners and faces as well as insides.
std::vector<std::array<double, 6>> InsideCertified(const Certification& c, int count, std::mt19937& rng) {
  std::vector<double> weights;
  for (const CertifiedBox& b : c.boxes) {
    double v = b.status == BoxStatus::kCertified ? 1 : 0;
    for (size_t k = 0; k < 6; ++k)
      if (c.options.box[k].hi > c.options.box[k].lo) v *= b.bounds[k].hi - b.bounds[k].lo;
    weights.push_back(v);
  }
  std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::array<double, 6>> out;
  for (int i = 0; i < count; ++i) {
    const PoseBox& b = c.boxes[pick(rng)].bounds;
    std::array<double, 6> offset{};
    for (size_t k = 0; k < 6; ++k) {
      const double t = i % 10 == 0 ? std::round(unit(rng)) : unit(rng);
      offset[k] = b[k].lo + (b[k].hi - b[k].lo) * t;
    }
    out.push_back(offset);
  }
  return out;
}

// The dense path's verdict of every set at `pose`: SolveDense and FiguresOf, what a dense scan decides.
int DenseFailures(const Mechanism& m, const HexapodSpec& spec, const Pose& pose, const std::vector<FaultSet>& sets) {
  Options dense;
  dense.method = Method::kDense;
  const Mechanism at = RebuildHexapod(m, spec, pose);
  const FaultedState none = ApplyFaults(at, {});
  const Kinematics nominal = SolveDense(at, none, dense);
  const TaskReference ref = MakeTaskReference(at, nominal, dense.rank_tol);
  int failures = 0;
  for (const FaultSet& set : sets) {
    const FaultedState state = ApplyFaults(at, set);
    failures += !FiguresOf(at, state, set.empty() ? nominal : SolveDense(at, state, dense), ref, dense.rank_tol)
                     .tolerated();
  }
  return failures;
}

// The fast path's (the scan's) verdict of every set at `pose`.
int FastFailures(const Mechanism& m, const HexapodSpec& spec, const Pose& pose, const std::vector<FaultSet>& sets) {
  const Mechanism at = RebuildHexapod(m, spec, pose);
  SetEvaluator analyzer(at, {});
  const TaskReference ref = analyzer.Reference();
  int failures = 0;
  for (const FaultSet& set : sets) failures += !analyzer.Evaluate(ApplyFaults(at, set), ref).tolerated();
  return failures;
}

double Sum(const Certification& c) { return c.certified + c.failing + c.undecided; }

// A random platform (seven struts: a free or lost strut is tolerable) with a stroke, task rx ry.
struct Platform {
  HexapodSpec spec;
  Mechanism m;
};
Platform RandomPlatform(std::mt19937& rng, int trial, int struts) {
  Platform p;
  p.spec = test::RandomPlatform(struts, rng, trial % 2 ? JointType::kUniversal : JointType::kSpherical);
  for (StrutSpec& s : p.spec.struts) s.stroke = std::array<double, 2>{-0.08, 0.08};
  p.m = BuildHexapod(p.spec, p.spec.home);
  p.m.task_required = {0, 1};
  return p;
}

}  // namespace

// Poses drawn in the certified boxes of `c`, each checked on the dense path for every set of `sets`.
void DenseSoundness(const Mechanism& m, const HexapodSpec& spec, const Pose& pose, const Certification& c,
                    const std::vector<FaultSet>& sets, int count, std::mt19937& rng, int& poses, int& checked,
                    int& failures) {
  for (const auto& offset : InsideCertified(c, count, rng)) {
    failures += DenseFailures(m, spec, OffsetPose(pose, offset), sets);
    ++poses;
    checked += static_cast<int>(sets.size());
  }
}

TEST_CASE("certify soundness on the dense path: the UW hexapod, stuck actuators 1 and 4", "[certify]") {
  // The paper's two stuck actuators: 4 sets (with the nominal one) per pose; a 6-D box.
  std::mt19937 rng(1);
  const io::LoadedMechanism uw = Shipped("uw_hexapod.yaml");
  const CertifyOptions o =
      Over(SixAxes(0.012, 0.12 * kRadiansPerDegree), 2, {"strut1-actuator", "strut4-actuator"}, 0.125);
  const Certification c = Certify(uw.mechanism, *uw.hexapod_spec, uw.pose, o);
  REQUIRE(c.certified > 0.9);
  const std::vector<FaultSet> all = Sets(uw.mechanism, o.scan);
  REQUIRE(all.size() == 4);
  int poses = 0, sets = 0, failures = 0;
  DenseSoundness(uw.mechanism, *uw.hexapod_spec, uw.pose, c, all, 1000, rng, poses, sets, failures);
  WARN("dense soundness, UW hexapod: " << poses << " poses, " << sets << " fault sets, failures " << failures);
  CHECK(failures == 0);
}

TEST_CASE("certify soundness on the dense path: the general 6-6 platform, nominal set and strokes", "[certify]") {
  // Task: all six coordinates, so no single fault is tolerated; K = 0 proves the
  // nominal verdict (stable, task, strokes) over a 6-D box that reaches past the strokes.
  std::mt19937 rng(2);
  const io::LoadedMechanism g = Shipped("general_6_6_hexapod.yaml");
  const CertifyOptions o = Over(SixAxes(20, 3 * kRadiansPerDegree), 0, {"*-actuator"}, 0.125);
  const Certification c = Certify(g.mechanism, *g.hexapod_spec, g.pose, o);
  REQUIRE(c.certified > 0.5);
  REQUIRE(c.failing > 0);
  int poses = 0, sets = 0, failures = 0;
  DenseSoundness(g.mechanism, *g.hexapod_spec, g.pose, c, {{}}, 4000, rng, poses, sets, failures);
  WARN("dense soundness, general 6-6: " << poses << " poses, " << sets << " fault sets, failures " << failures);
  CHECK(failures == 0);
}

// Random platforms: six struts with one stuck actuator, or seven with one free
// (torque failure) or lost strut, which the six others must then hold.
void RandomDenseSoundness(int struts, unsigned seed) {
  std::mt19937 rng(seed);
  int poses = 0, sets = 0, failures = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const Platform p = RandomPlatform(rng, trial, struts);
    const std::string strut = p.spec.struts[static_cast<size_t>(trial % struts)].name;
    const std::string fault = struts == 6 ? strut + "-actuator" : trial % 2 ? strut + "-actuator:torque" : strut + ":lost";
    const CertifyOptions o = Over(SixAxes(0.005, 0.008), 1, {fault}, 0.125);
    const Certification c = Certify(p.m, p.spec, p.spec.home, o);
    const std::vector<FaultSet> all = Sets(p.m, o.scan);
    REQUIRE(all.size() == 2);
    REQUIRE(c.certified > 0.3);
    DenseSoundness(p.m, p.spec, p.spec.home, c, all, 500, rng, poses, sets, failures);
  }
  WARN("dense soundness, random " << struts << "-strut platforms: " << poses << " poses, " << sets
                                  << " fault sets, failures " << failures);
  CHECK(poses == 2500);
  CHECK(failures == 0);
}

TEST_CASE("certify soundness on the dense path: random six-strut platforms, a stuck actuator", "[certify]") {
  RandomDenseSoundness(6, 5);
}

TEST_CASE("certify soundness on the dense path: random seven-strut platforms, a free or lost strut", "[certify]") {
  RandomDenseSoundness(7, 6);
}

TEST_CASE("certify soundness on the fast path: larger universes, 10 000 poses", "[certify]") {
  std::mt19937 rng(3);
  int poses = 0, sets = 0, failures = 0;
  const io::LoadedMechanism uw = Shipped("uw_hexapod.yaml");
  const CertifyOptions o = Over(SixAxes(0.012, 0.12 * kRadiansPerDegree), 3, {"*-actuator"}, 0.125);
  CertifyOptions stuck = o;
  stuck.scan.torque = stuck.scan.lost = false;
  const Certification c = Certify(uw.mechanism, *uw.hexapod_spec, uw.pose, stuck);
  const std::vector<FaultSet> all = Sets(uw.mechanism, stuck.scan);
  REQUIRE(all.size() == 42);
  for (const auto& offset : InsideCertified(c, 5000, rng)) {
    failures += FastFailures(uw.mechanism, *uw.hexapod_spec, OffsetPose(uw.pose, offset), all);
    ++poses;
    sets += static_cast<int>(all.size());
  }
  // Random seven-strut platforms, every single fault of the actuators and the
  // struts; a platform whose worst set is too ill-conditioned to certify much
  // (undecided: correct, but no poses to draw) is passed over.
  int used = 0;
  for (int trial = 0; trial < 40 && poses < 10000; ++trial) {
    const Platform p = RandomPlatform(rng, trial, 7);
    const CertifyOptions any = Over(SixAxes(0.002, 0.003), 1, {"*-actuator*", "*:lost"}, 0.25);
    const Certification pc = Certify(p.m, p.spec, p.spec.home, any);
    const std::vector<FaultSet> every = Sets(p.m, any.scan);
    REQUIRE(every.size() == 22);
    if (pc.certified < 0.3) continue;
    ++used;
    for (const auto& offset : InsideCertified(pc, 500, rng)) {
      failures += FastFailures(p.m, p.spec, OffsetPose(p.spec.home, offset), every);
      ++poses;
      sets += static_cast<int>(every.size());
    }
  }
  CHECK(used >= 5);
  WARN("fast soundness: " << poses << " poses, " << sets << " fault sets, failures " << failures);
  CHECK(poses == 10000);
  CHECK(failures == 0);
}

TEST_CASE("certify witnesses fail on the dense path and lie in their boxes", "[certify]") {
  const io::LoadedMechanism uw = Shipped("uw_hexapod.yaml");
  Options dense;
  dense.method = Method::kDense;
  int witnesses = 0;
  // Four stuck actuators fail at home; the box past the strokes fails in its corners.
  for (const CertifyOptions& o :
       {Over([] { PoseBox b; b[3] = Interval(-0.004, 0.012); b[4] = Interval(-0.004, 0.012); return b; }(), 4,
                {"*-actuator"}, 1.0 / 64),
        Over([] { PoseBox b; b[3] = Interval(-0.05, 0.05); b[4] = Interval(-0.05, 0.05); return b; }(), 1,
             {"*-actuator"}, 0.125)}) {
    CertifyOptions stuck = o;
    stuck.scan.torque = stuck.scan.lost = false;
    const Certification c = Certify(uw.mechanism, *uw.hexapod_spec, uw.pose, stuck);
    REQUIRE(c.failing > 0);
    CHECK(Sum(c) == Approx(1).epsilon(1e-12));
    for (const CertifiedBox& b : c.boxes) {
      if (b.status != BoxStatus::kFailing) continue;
      REQUIRE(b.witness >= 0);
      const Witness& w = c.witnesses[static_cast<size_t>(b.witness)];
      for (size_t k = 0; k < 6; ++k) CHECK(b.bounds[k].Contains(w.offset[k]));
      const Mechanism at = RebuildHexapod(uw.mechanism, *uw.hexapod_spec, w.pose);
      FaultSet set;
      for (const std::string& name : w.faults) set.push_back(ParseFault(at, name));
      CHECK_FALSE(Analyze(at, set, dense).verdict.tolerated());
      ++witnesses;
    }
  }
  CHECK(witnesses > 10);
}

TEST_CASE("certify tightness: certified volume at least 90 % of the sampled tolerated fraction", "[certify]") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  struct Case {
    std::string file;
    CertifyOptions options;
  };
  const std::vector<Case> cases = {
      {"uw_hexapod.yaml", Over(SixAxes(0.013, 0.13 * kRadiansPerDegree), 2, {"*-actuator"}, 0.125)},
      {"general_6_6_hexapod.yaml", Over(SixAxes(20, 3 * kRadiansPerDegree), 0, {"*-actuator"}, 0.125)}};
  for (const Case& k : cases) {
    const io::LoadedMechanism f = Shipped(k.file);
    CertifyOptions o = k.options;
    o.scan.torque = o.scan.lost = false;
    const Certification c = Certify(f.mechanism, *f.hexapod_spec, f.pose, o);
    const std::vector<FaultSet> all = Sets(f.mechanism, o.scan);
    int tolerated = 0;
    const int samples = 3000;
    for (int i = 0; i < samples; ++i) {
      std::array<double, 6> offset{};
      for (size_t a = 0; a < 6; ++a) offset[a] = o.box[a].lo + (o.box[a].hi - o.box[a].lo) * unit(rng);
      tolerated += FastFailures(f.mechanism, *f.hexapod_spec, OffsetPose(f.pose, offset), all) == 0;
    }
    const double fraction = static_cast<double>(tolerated) / samples;
    WARN(k.file << ": certified " << c.certified << ", failing " << c.failing << ", undecided " << c.undecided
                << ", sampled tolerated " << fraction << ", ratio " << c.certified / fraction);
    CHECK(fraction < 1);  // the box reaches where a set fails: the ratio means something
    CHECK(c.certified >= 0.9 * fraction);
    CHECK(c.certified <= fraction + 0.02);  // sampling noise: a certified volume is tolerated
  }
}

TEST_CASE("a loosened bound certifies a box holding a failing pose", "[certify]") {
  // A 6-D box of the UW hexapod whose corners lie past the strokes. With the
  // bound taken at the centre alone and no margin (loosen 0) the whole box is
  // "proven"; the sound bound does not prove it, and the dense path fails at a
  // corner: the soundness tests above would catch a bound this loose.
  const io::LoadedMechanism uw = Shipped("uw_hexapod.yaml");
  CertifyOptions o = Over(SixAxes(0.03, 0.3 * kRadiansPerDegree), 2, {"*-actuator"}, 0.25);
  o.scan.torque = o.scan.lost = false;
  const std::vector<FaultSet> all = Sets(uw.mechanism, o.scan);
  std::array<double, 6> corner{};
  for (size_t k = 0; k < 6; ++k) corner[k] = o.box[k].hi;
  REQUIRE(DenseFailures(uw.mechanism, *uw.hexapod_spec, OffsetPose(uw.pose, corner), all) > 0);
  o.loosen = 0;
  const Certification loose = Certify(uw.mechanism, *uw.hexapod_spec, uw.pose, o);
  CHECK(loose.certified == 1);
  o.loosen = 1;
  const Certification sound = Certify(uw.mechanism, *uw.hexapod_spec, uw.pose, o);
  CHECK(sound.certified < 1);
  for (const CertifiedBox& b : sound.boxes) {
    bool holds_corner = true;
    for (size_t k = 0; k < 6; ++k) holds_corner = holds_corner && b.bounds[k].Contains(corner[k]);
    if (holds_corner) CHECK(b.status != BoxStatus::kCertified);
  }
}

TEST_CASE("certify edges: nominal failing, unbounded criteria and faults, unstable sets, threads, time limit",
          "[certify]") {
  const io::LoadedMechanism uw = Shipped("uw_hexapod.yaml");
  const Mechanism& m = uw.mechanism;
  const HexapodSpec& spec = *uw.hexapod_spec;
  SECTION("a box entirely past the strokes: failing, the nominal set the witness") {
    PoseBox box;
    box[5] = Interval(0.05, 0.06);
    const Certification c = Certify(m, spec, uw.pose, Over(box, 1, {"*-actuator"}, 0.25));
    CHECK(c.failing == 1);
    REQUIRE(c.witnesses.size() == 1);
    CHECK(c.witnesses[0].faults.empty());
  }
  SECTION("torque failures of a six-strut platform: unstable, failing at once") {
    PoseBox box;
    box[3] = Interval(-0.001, 0.001);
    CertifyOptions o = Over(box, 1, {"*-actuator:torque"}, 0.25);
    o.scan.stuck = false;
    const Certification c = Certify(m, spec, uw.pose, o);
    CHECK(c.failing == 1);
    REQUIRE(c.witnesses.size() == 1);
    CHECK(c.witnesses[0].faults.size() == 1);
  }
  SECTION("a manipulability threshold: undecided, never certified, the cause said") {
    Mechanism with = m;
    with.min_manipulability_ratio = 0.1;
    PoseBox box;
    box[3] = Interval(-0.001, 0.001);
    const Certification c = Certify(with, spec, uw.pose, Over(box, 1, {"*-actuator"}, 0.25));
    CHECK(c.certified == 0);
    CHECK(c.undecided == 1);
    REQUIRE(c.undecided_causes.size() == 1);
    CHECK(c.undecided_causes[0].find("manipulability") != std::string::npos);
  }
  SECTION("a stuck end joint in the universe: undecided, naming it") {
    PoseBox box;
    box[3] = Interval(-0.001, 0.001);
    const Certification c = Certify(m, spec, uw.pose, Over(box, 1, {"strut4-top"}, 0.25));
    CHECK(c.certified == 0);
    CHECK(c.failing + c.undecided == Approx(1));
    if (c.undecided > 0) CHECK(c.undecided_causes.at(0).find("strut4-top") != std::string::npos);
  }
  SECTION("the same boxes on one thread and on three") {
    const PoseBox box = SixAxes(0.012, 0.12 * kRadiansPerDegree);
    CertifyOptions o = Over(box, 2, {"*-actuator"}, 0.25);
    o.scan.torque = o.scan.lost = false;
    const Certification one = Certify(m, spec, uw.pose, o);
    o.scan.threads = 3;
    const Certification three = Certify(m, spec, uw.pose, o);
    REQUIRE(one.boxes.size() == three.boxes.size());
    for (size_t i = 0; i < one.boxes.size(); ++i) {
      CHECK(one.boxes[i].status == three.boxes[i].status);
      for (size_t k = 0; k < 6; ++k) CHECK(one.boxes[i].bounds[k].lo == three.boxes[i].bounds[k].lo);
    }
    CHECK(one.certified == three.certified);
    CHECK(Sum(one) == Approx(1).epsilon(1e-12));
  }
  SECTION("a time limit: what is left undecided, 'time limit', the fractions still sum to 1") {
    CertifyOptions o = Over(SixAxes(0.013, 0.13 * kRadiansPerDegree), 2, {"*-actuator"}, 1.0 / 1024);
    o.scan.torque = o.scan.lost = false;
    o.time_limit = 0.01;
    const Certification c = Certify(m, spec, uw.pose, o);
    CHECK(c.timed_out);
    CHECK(c.undecided > 0);
    CHECK(std::find(c.undecided_causes.begin(), c.undecided_causes.end(), "time limit") != c.undecided_causes.end());
    CHECK(Sum(c) == Approx(1).epsilon(1e-12));
  }
  SECTION("bad options") {
    CertifyOptions o;
    CHECK_THROWS_AS(Certify(m, spec, uw.pose, o), InputError);  // no axis named
    o.box[3] = Interval(-1, 1);
    o.resolution = 0;
    CHECK_THROWS_AS(Certify(m, spec, uw.pose, o), InputError);
    o.resolution = 0.1;
    o.scan.only = {"nothing-matches"};
    CHECK_THROWS_AS(Certify(m, spec, uw.pose, o), InputError);
  }
}
