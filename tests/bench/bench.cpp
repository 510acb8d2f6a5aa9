// ocmb benchmarks (docs/performance.md): prints one `name: value` line per figure.
// Run through scripts/bench; never a timed test.
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/control/controller.hpp"
#include "ocmb/faults/reliability.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/workspace/certify.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

Mechanism Platform(int struts) {
  if (struts == 6) {
    const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
    Mechanism m = BuildHexapod(spec, spec.home);
    m.task_required = {0, 1};
    return m;
  }
  HexapodSpec spec;
  spec.home.p_BP_B = Vector3d(0, 0, 0.8);
  for (int i = 0; i < struts; ++i) {
    const double a = 2 * 3.14159265358979 * i / struts, b = a + (i % 2 ? 0.5 : -0.5);
    StrutSpec s;
    s.name = "s" + std::to_string(i + 1);
    s.p_BB_B = Vector3d(std::cos(a), std::sin(a), 0);
    s.p_PT_P = Vector3d(0.6 * std::cos(b), 0.6 * std::sin(b), 0);
    spec.struts.push_back(s);
  }
  Mechanism m = BuildHexapod(spec, spec.home);
  m.task_required = {0, 1};
  return m;
}

// One fault-set analysis with the per-chain work cached, as in a scan.
void BM_AnalysisFast(benchmark::State& state) {
  const Mechanism m = Platform(static_cast<int>(state.range(0)));
  SetEvaluator analyzer(m, {});
  const TaskReference ref = MakeTaskReference(m, analyzer.solver().Solve(ApplyFaults(m, {})), 1e-9);
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, m.chains[3].name + "-top"));
  analyzer.Evaluate(faulted, ref);  // warm the cache
  for (auto _ : state) benchmark::DoNotOptimize(analyzer.Evaluate(faulted, ref));
}

// Large platforms (docs/performance.md): one fault set's figures, strut 4's
// actuator stuck, per-chain work cached, as in a scan.
void BM_AnalysisLarge(benchmark::State& state) {
  const Mechanism m = Platform(static_cast<int>(state.range(0)));
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, m.chains[3].name + "-actuator"));
  analyzer.Evaluate(faulted, ref);
  for (auto _ : state) benchmark::DoNotOptimize(analyzer.Evaluate(faulted, ref));
}
constexpr int kLargeStruts[] = {6, 12, 24, 50, 100, 200, 500, 1000, 2000};

// Grasps and teams (tests/support/test_util.hpp RandomGrasp: fingers of 3 and 4
// actuators, arms of 6): one fault set's figures, finger 1's first actuator
// stuck, per-chain work cached. Beyond 10 chains the stack cannot hold them.
void BM_AnalysisGrasp(benchmark::State& state) {
  std::mt19937 rng(3);
  const Mechanism m = test::RandomGrasp(static_cast<int>(state.range(0)), rng);
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, "c1-j1"));
  analyzer.Evaluate(faulted, ref);
  for (auto _ : state) benchmark::DoNotOptimize(analyzer.Evaluate(faulted, ref));
}
constexpr int kGraspChains[] = {10, 30, 100, 300, 1000};

// A whole analysis of one fault set from the mechanism, nothing cached.
void BM_AnalysisCold(benchmark::State& state) {
  const Mechanism m = Platform(static_cast<int>(state.range(0)));
  const FaultSet faults = ParseFaultList(m, m.chains[3].name + "-top");
  for (auto _ : state) {
    SetEvaluator analyzer(m, {});
    const TaskReference ref = analyzer.Reference();
    benchmark::DoNotOptimize(analyzer.Evaluate(ApplyFaults(m, faults), ref));
  }
}

// The paper's dense form for the same fault set.
void BM_AnalysisDense(benchmark::State& state) {
  const Mechanism m = Platform(static_cast<int>(state.range(0)));
  const TaskReference ref = MakeTaskReference(m, SolveDense(m, ApplyFaults(m, {}), {}), 1e-9);
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, m.chains[3].name + "-top"));
  for (auto _ : state) {
    const Kinematics k = SolveDense(m, faulted, {});
    benchmark::DoNotOptimize(EvaluateTask(k, ref, 1e-9));
  }
}

// For comparison: the fast method's full kinematics (names, T, J̄, margins), as `ocmb analyze` uses.
void BM_SolveFast(benchmark::State& state) {
  const Mechanism m = Platform(static_cast<int>(state.range(0)));
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, m.chains[3].name + "-top"));
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateTask(analyzer.solver().Solve(faulted), ref, 1e-9));
}

// Limits on every strut, a payload with a 6-D disturbance box (64 vertices) and,
// with `rates`, ± rates about x and y: what a capacity scan evaluates per set.
Mechanism WithCapacity(Mechanism m, bool rates) {
  for (Chain& c : m.chains) {
    c.joints[1].axes[0].force_limit = Range{-1500, 2000};
    c.joints[1].axes[0].velocity_limit = Range{-0.01, 0.01};
  }
  PayloadLoad load;
  load.mass = 50;
  load.p_PC_P = Vector3d(0.01, 0.02, 0.1);
  load.disturbance << 20, 20, 10, 100, 100, 50;
  m.load = load;
  if (rates) m.task_rates.setConstant(2, 0.02);
  return m;
}

// One fault set's figures with the capacity criteria, per-chain work cached, as in a scan.
void BM_Capacity(benchmark::State& state) {
  const Mechanism m = WithCapacity(Platform(static_cast<int>(state.range(0))), state.range(1) != 0);
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const FaultedState faulted = ApplyFaults(m, ParseFaultList(m, m.chains[3].name + "-top"));
  analyzer.Evaluate(faulted, ref);
  for (auto _ : state) benchmark::DoNotOptimize(analyzer.Evaluate(faulted, ref));
}

// One control cycle (include/ocmb/control/controller.hpp): pose update, fault-state
// evaluation, T, J̄ and the command map T (S J̄)⁺ in file units, strut 4's top stuck.
void BM_ControllerCycle(benchmark::State& state) {
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  Mechanism m = BuildHexapod(spec, spec.home);
  m.task_required = {0, 1};
  Controller controller(m, ParseFaultList(m, "strut4-top"));
  int i = 0;
  for (auto _ : state) {
    Pose p = spec.home;
    p.rpy = Vector3d(1e-4 * (i % 10), -1e-4 * (i % 7), 0);
    ++i;
    controller.SetPose(p);
    benchmark::DoNotOptimize(controller.Evaluate().command_map(0, 0));
  }
}

BENCHMARK(BM_AnalysisFast)->Arg(6)->Arg(8)->Arg(12)->Arg(24);
BENCHMARK(BM_ControllerCycle);
BENCHMARK(BM_AnalysisGrasp)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Arg(1000);
BENCHMARK(BM_AnalysisLarge)->Arg(6)->Arg(12)->Arg(24)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000);
BENCHMARK(BM_Capacity)->Args({6, 0})->Args({8, 0})->Args({6, 1})->Args({8, 1})->Args({12, 0})->Args({24, 0})
    ->Args({50, 0})->Args({50, 1});
BENCHMARK(BM_SolveFast)->Arg(6);
BENCHMARK(BM_AnalysisCold)->Arg(6)->Arg(8)->Arg(12)->Arg(24);
BENCHMARK(BM_AnalysisDense)->Arg(6)->Arg(8)->Arg(12)->Arg(24)->Arg(200);

class Collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) us[r.benchmark_name()] = r.GetAdjustedRealTime() / 1e3;  // ns → µs
  }
  std::map<std::string, double> us;
};

double ScanSeconds(const Mechanism& m, const ScanOptions& o, std::uint64_t& sets) {
  const auto start = std::chrono::steady_clock::now();
  const FaultScan s = Scan(m, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sets = 0;
  for (const SizeResult& z : s.by_size) sets += z.sets;
  return seconds;
}

// Every axis-level set of up to k faults.
double ScanSeconds(const Mechanism& m, int k, int threads, std::uint64_t& sets) {
  ScanOptions o;
  o.max_faults = k;
  o.granularity = Granularity::kAxis;
  o.threads = threads;
  return ScanSeconds(m, o, sets);
}

// Every set of up to k lost struts, one thread.
double LostScanSeconds(const Mechanism& m, int k, std::uint64_t& sets) {
  ScanOptions o;
  o.max_faults = k;
  o.stuck = o.torque = false;
  return ScanSeconds(m, o, sets);
}

// The peak RSS of a process that builds a platform and analyses one fault set
// (this program run with `flag`, below: --analysis-rss the 2000-strut fast one,
// --dense-rss the 200-strut dense one), in MB.
double AnalysisRssMb(const char* self, const char* flag_text) {
  std::string flag = flag_text;
  char* argv[] = {const_cast<char*>(self), flag.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv, environ) != 0) return -1;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

int AnalyseLargePlatform() {
  const Mechanism m = Platform(2000);
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  const SetFigures f = analyzer.Evaluate(ApplyFaults(m, ParseFaultList(m, "s4-actuator")), ref);
  return f.dof == 5 && analyzer.solver().svd_evaluations() == 0 ? 0 : 1;  // the stuck strut holds one DOF
}

// The paper's dense form on 200 struts: J_C sparse, J_Cp's factors applied, never formed.
int AnalyseDensePlatform() {
  const Mechanism m = Platform(200);
  const Kinematics k = SolveDense(m, ApplyFaults(m, ParseFaultList(m, "s4-actuator")), {});
  return k.dof == 5 && k.redundant_constraints == 195 ? 0 : 1;
}

// docs/reliability.md: the UW (cubic) hexapod, every kind at joint granularity,
// states of up to K failed components, the curve at `steps` times.
double ReliabilitySeconds(const Mechanism& m, int k, int steps, int threads, std::uint64_t& states) {
  FailureRates rates;
  rates.mission_time = 87600;
  rates.passive.stuck = 1e-7;
  rates.actuator.stuck = 1e-6;
  rates.actuator.torque = 3e-6;
  rates.chain.lost = 2e-7;
  ReliabilityOptions o;
  o.max_faults = k;
  o.time_steps = steps;
  o.scan.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  const Reliability r = AnalyzeReliability(m, rates, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  states = r.states;
  return seconds;
}

// docs/certify.md: the cube (Platform(6), edge 100, struts ±0.5
// of stroke, as the UW hexapod's ±0.025 in of 5 in) over a 6-D box, every set of
// up to two stuck actuators, one thread, boxes down to 1/8 of each side.
double CertifySeconds(const Certification*& out) {
  static Certification c;
  HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  for (StrutSpec& s : spec.struts) s.stroke = std::array<double, 2>{-0.5, 0.5};
  Mechanism m = BuildHexapod(spec, spec.home);
  m.task_required = {0, 1};
  CertifyOptions o;
  for (size_t k = 0; k < 6; ++k)
    o.box[k] = k < 3 ? Interval(-0.0021, 0.0021) : Interval(-0.24, 0.24);  // ±0.12°, ±0.24 length units
  o.scan.max_faults = 2;
  o.scan.torque = o.scan.lost = false;
  o.scan.only = {"*-actuator"};
  o.scan.threads = 1;
  o.resolution = 0.125;
  c = Certify(m, spec, spec.home, o);
  out = &c;
  return c.seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--analysis-rss") return AnalyseLargePlatform();
  if (argc == 2 && std::string(argv[1]) == "--dense-rss") return AnalyseDensePlatform();
  // Peak RSS first: a child spawned later inherits the high-water mark of the
  // parent's address space at the spawn (vfork), which the benchmarks below raise.
  const double rss_fast_mb = AnalysisRssMb(argv[0], "--analysis-rss");
  const double rss_dense_mb = AnalysisRssMb(argv[0], "--dense-rss");
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  auto us = [&](const std::string& name) { return collector.us[name]; };
  std::printf("analysis_fast_us: %.3f\n", us("BM_AnalysisFast/6"));
  std::printf("analysis_cold_us: %.3f\n", us("BM_AnalysisCold/6"));
  std::printf("analysis_dense_us: %.3f\n", us("BM_AnalysisDense/6"));
  std::printf("dense_over_fast: %.1f\n", us("BM_AnalysisDense/6") / us("BM_AnalysisFast/6"));
  std::printf("solve_fast_us: %.3f\n", us("BM_SolveFast/6"));
  std::printf("controller_cycle_us: %.3f\n", us("BM_ControllerCycle"));
  for (int n : {8, 12, 24}) {
    const std::string arg = "/" + std::to_string(n);
    std::printf("analysis_fast_us_%d_struts: %.3f\nanalysis_cold_us_%d_struts: %.3f\nanalysis_dense_us_%d_struts: %.3f\n",
                n, us("BM_AnalysisFast" + arg), n, us("BM_AnalysisCold" + arg), n, us("BM_AnalysisDense" + arg));
  }
  for (int n : {6, 8, 12, 24})
    std::printf("capacity_us_%d_struts: %.3f\n", n, us("BM_Capacity/" + std::to_string(n) + "/0"));
  for (int n : {6, 8})
    std::printf("capacity_with_rates_us_%d_struts: %.3f\n", n, us("BM_Capacity/" + std::to_string(n) + "/1"));
  // Beyond the facets' reach: the route by linear programme (docs/capacity.md).
  std::printf("capacity_us_50_actuators: %.3f\n", us("BM_Capacity/50/0"));
  std::printf("capacity_with_rates_us_50_actuators: %.3f\n", us("BM_Capacity/50/1"));
  // Large platforms: the chain route, O(n) a set (docs/performance.md).
  // The cost per set against the struts: the least-squares exponent of t ∝ nᵖ, and
  // the spread of t/n (1 = exactly linear).
  double sx = 0, sy = 0, sxx = 0, sxy = 0, per_strut_min = 1e300, per_strut_max = 0;
  for (int n : kLargeStruts) {
    const double t = us("BM_AnalysisLarge/" + std::to_string(n)), x = std::log(n), y = std::log(t);
    std::printf("analysis_stuck_actuator_us_%d_struts: %.3f\n", n, t);
    if (n >= 200) std::printf("analysis_fast_us_%d_struts: %.3f\n", n, t);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    per_strut_min = std::min(per_strut_min, t / n);
    per_strut_max = std::max(per_strut_max, t / n);
  }
  const double count = std::size(kLargeStruts);
  std::printf("analysis_cost_exponent_6_to_2000_struts: %.2f\n", (count * sxy - sx * sy) / (count * sxx - sx * sx));
  std::printf("analysis_us_per_strut_max_over_min: %.2f\n", per_strut_max / per_strut_min);
  std::printf("analysis_rss_mb_2000_struts: %.1f\n", rss_fast_mb);
  // The dense reference path at scale (docs/performance.md "Large mechanisms").
  std::printf("analysis_dense_s_200_struts: %.3f\n", us("BM_AnalysisDense/200") * 1e-6);
  std::printf("analysis_dense_rss_mb_200_struts: %.1f\n", rss_dense_mb);
  double gx = 0, gy = 0, gxx = 0, gxy = 0, per_chain_min = 1e300, per_chain_max = 0;
  for (int n : kGraspChains) {
    const double t = us("BM_AnalysisGrasp/" + std::to_string(n)), x = std::log(n), y = std::log(t);
    gx += x, gy += y, gxx += x * x, gxy += x * y;
    per_chain_min = std::min(per_chain_min, t / n);
    per_chain_max = std::max(per_chain_max, t / n);
    std::mt19937 rng(3);
    const Mechanism grasp = test::RandomGrasp(n, rng);
    SetEvaluator analyzer(grasp, {});
    const TaskReference ref = analyzer.Reference();
    const std::uint64_t before = analyzer.solver().svd_evaluations();
    analyzer.Evaluate(ApplyFaults(grasp, ParseFaultList(grasp, "c1-j1")), ref);
    int actuators = 0;
    for (const Chain& c : grasp.chains)
      for (const Joint& j : c.joints) actuators += j.IsActive() ? 1 : 0;
    std::printf("analysis_grasp_us_%d_chains: %.3f (%d actuators, %s)\n", n, us("BM_AnalysisGrasp/" + std::to_string(n)),
                actuators, analyzer.solver().svd_evaluations() > before ? "SVD route" : "certified");
  }
  const double grasps = std::size(kGraspChains);
  std::printf("analysis_grasp_cost_exponent_10_to_1000_chains: %.2f\n", (grasps * gxy - gx * gy) / (grasps * gxx - gx * gx));
  std::printf("analysis_grasp_us_per_chain_max_over_min: %.2f\n", per_chain_max / per_chain_min);
  {
    const Mechanism large = Platform(200);
    std::uint64_t lost_sets = 0;
    const double k1 = LostScanSeconds(large, 1, lost_sets);
    std::printf("scan_lost_k1_us_per_set_200_struts: %.3f\n", 1e6 * k1 / static_cast<double>(lost_sets));
    const double k2 = LostScanSeconds(large, 2, lost_sets);
    std::printf("scan_lost_k2_s_200_struts: %.3f (%llu sets, 1 thread)\n", k2,
                static_cast<unsigned long long>(lost_sets));
    ScanOptions stuck;  // every joint stuck: actuators, base and top joints (chains of 1–4 wrench rows)
    stuck.max_faults = 1;
    stuck.lost = stuck.torque = false;
    std::uint64_t stuck_sets = 0;
    const double s1 = ScanSeconds(large, stuck, stuck_sets);
    std::printf("scan_stuck_k1_us_per_set_200_struts: %.3f (%llu sets, 1 thread)\n",
                1e6 * s1 / static_cast<double>(stuck_sets), static_cast<unsigned long long>(stuck_sets));
  }
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Mechanism hexapod = Platform(6);
  {  // which route analysis_fast_us measured: 1 when the certified QR route decided
    SetEvaluator analyzer(hexapod, {});
    const TaskReference ref = analyzer.Reference();
    analyzer.Evaluate(ApplyFaults(hexapod, ParseFaultList(hexapod, hexapod.chains[3].name + "-top")), ref);
    std::printf("analysis_fast_certified: %d\n", analyzer.solver().svd_evaluations() == 0 ? 1 : 0);
  }
  std::uint64_t sets = 0;
  for (int k = 1; k <= 3; ++k) {
    const double s = ScanSeconds(hexapod, k, threads, sets);
    std::printf("scan_axis_k%d_sets: %llu\nscan_axis_k%d_s: %.3f\n", k, static_cast<unsigned long long>(sets), k, s);
  }
  const double s4 = ScanSeconds(hexapod, 4, threads, sets);
  std::printf("scan_axis_k4_sets: %llu\n", static_cast<unsigned long long>(sets));
  std::printf("scan_axis_k4_s: %.3f\n", s4);
  std::printf("scan_sets_per_s: %.0f\n", static_cast<double>(sets) / s4);
  std::printf("threads: %d\n", threads);
  std::uint64_t sets1 = 0;
  const double s4_one = ScanSeconds(hexapod, 4, 1, sets1);
  std::printf("scan_axis_k4_s_1_thread: %.3f\n", s4_one);
  const double s3_capacity = ScanSeconds(WithCapacity(hexapod, true), 3, threads, sets);
  std::printf("scan_axis_k3_capacity_s: %.3f (%llu sets, load box and rates)\n", s3_capacity,
              static_cast<unsigned long long>(sets));
  std::uint64_t states = 0;
  const double reliability_s = ReliabilitySeconds(hexapod, 3, 100, 1, states);
  std::printf("reliability_uw_k3_s: %.3f (%llu states, 100 time steps, 1 thread)\n", reliability_s,
              static_cast<unsigned long long>(states));
  const Certification* certified = nullptr;
  const double certify_s = CertifySeconds(certified);
  std::printf("certify_cube_k2_s: %.3f (%zu boxes, certified %.4f, failing %.4f, undecided %.4f, 1 thread)\n",
              certify_s, certified->boxes.size(), certified->certified, certified->failing, certified->undecided);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak_rss_mb: %.1f\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  return 0;
}
