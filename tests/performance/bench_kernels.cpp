// The generated kernels of the shipped HOAP-3 chains against KDL, in one process, on the same
// states. For each chain (hoap3_sagittal: 6 pitch joints, hoap3_legs: 12 joints, both from
// l_sole to r_sole):
//
//   BM_KDL_RNE_torques/NAME  KDL::ChainIdSolver_RNE, joint torques only
//   BM_values/NAME           the double kernel: torques, base wrench, ZMP, tip pose, energy
//   BM_jacobian/NAME         the forward-mode kernel: the same outputs and their Jacobian
//   BM_interval/NAME         the interval kernel on boxes of radius kBoxRadius around the states
//   BM_interpreter/NAME      codegen::interpret on the same instruction list (for reference)
//
// Every benchmark cycles through the same kStates pre-generated random states (q within the URDF
// limits, qd and qdd in [-5, 5]) so the branch predictor cannot learn one input. KDL's chain is
// built by the test oracle (tests/correctness/kdl_from_urdf.hpp) from the URDF re-rooted at
// l_sole, so it descends the tree; the re-rooting keeps joint values and torques the same
// numbers. Before anything is timed, the kernels' torques are checked against KDL's on every
// state, so both sides provably compute the same physical chain. docs/PERFORMANCE.md has the
// figures and how to reproduce them.
#include <benchmark/benchmark.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "codegen/interpreter.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"
#include "hoap3_legs.h"
#include "hoap3_sagittal.h"
#include "runtime/numeric/interval.hpp"
#include "tests/correctness/kdl_from_urdf.hpp"

namespace safemotion::bench {
namespace {

constexpr int kStates = 1024;        // a power of two: the index wraps with a mask
constexpr double kBoxRadius = 1e-3;  // interval boxes: every input +- this
constexpr unsigned kSeed = 4242;
constexpr double kAgreement = 1e-9;  // kernel vs KDL torques, relative (the oracle tests: 1e-10)

struct KernelSet {
  const char* name;
  bool sagittal;
  int inputs, outputs;
  void (*values)(const double* in, double* out);
  void (*jacobian)(const double* in, double* out, double* jacobian);
  void (*interval)(const Interval* in, Interval* out);
};

const KernelSet kKernelSets[] = {
    {"hoap3_sagittal", true, hoap3_sagittal_input_count, hoap3_sagittal_output_count,
     hoap3_sagittal_values, hoap3_sagittal_jacobian, hoap3_sagittal_interval},
    {"hoap3_legs", false, hoap3_legs_input_count, hoap3_legs_output_count, hoap3_legs_values,
     hoap3_legs_jacobian, hoap3_legs_interval},
};

/// One chain: its kernels, the KDL chain, the instruction list and the states in every form the
/// benchmarks need, so no benchmark loop converts or allocates.
struct Workload {
  const KernelSet* kernels = nullptr;
  int nq = 0;
  double gravity = 0.0;  // m/s^2 along -z of the root frame, as the model has it
  KDL::Chain chain;
  codegen::Program program;
  std::vector<double> inputs;                  // kStates x kernels->inputs: [q, qd, qdd]
  std::vector<Interval> boxes;                 // the same, widened by kBoxRadius
  std::vector<std::vector<double>> interp_in;  // the same, one vector per state
  std::vector<KDL::JntArray> q, qd, qdd;       // the same, for KDL
  double max_torque_error = 0.0;               // kernel vs KDL over every state

  const double* input(int i) const {
    return &inputs[static_cast<std::size_t>(i) * kernels->inputs];
  }
  const Interval* box(int i) const { return &boxes[static_cast<std::size_t>(i) * kernels->inputs]; }
};

KDL::JntArray to_jnt(const std::vector<double>& v) {
  KDL::JntArray out(static_cast<unsigned>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<unsigned>(i)) = v[i];
  return out;
}

Workload make_workload(const KernelSet& k, const urdf::ModelInterface& rerooted) {
  Workload w;
  w.kernels = &k;
  const oracle::KdlChain kdl = oracle::kdl_chain(rerooted, {"l_sole", "r_sole", k.sagittal, {}});
  const Model model = build_chain(load_urdf(oracle::source_path("models/hoap3/hoap3.urdf")),
                                  ChainOptions{"l_sole", "r_sole", k.sagittal, {}});
  w.nq = model.nq();
  w.gravity = model.gravity;
  if (3 * w.nq != k.inputs || static_cast<int>(kdl.joints.size()) != w.nq)
    throw std::runtime_error(std::string(k.name) + ": kernel, model and KDL chain sizes differ");
  for (int j = 0; j < w.nq; ++j)
    if (model.joints[j].name != kdl.joints[j])
      throw std::runtime_error(std::string(k.name) + ": joint " + std::to_string(j) + " is " +
                               model.joints[j].name + " in the model, " + kdl.joints[j] +
                               " in the KDL chain");
  w.chain = kdl.chain;
  w.program = codegen::compile(model).program;
  if (w.program.size() == 0 || static_cast<int>(w.program.inputs.size()) != k.inputs)
    throw std::runtime_error(std::string(k.name) + ": the instruction list has the wrong inputs");

  std::mt19937 rng(kSeed);
  for (int i = 0; i < kStates; ++i) {
    const oracle::State s = oracle::random_state(rerooted, kdl.joints, rng);
    std::vector<double> in = s.q;
    in.insert(in.end(), s.qd.begin(), s.qd.end());
    in.insert(in.end(), s.qdd.begin(), s.qdd.end());
    w.inputs.insert(w.inputs.end(), in.begin(), in.end());
    for (double x : in) w.boxes.emplace_back(x - kBoxRadius, x + kBoxRadius);
    w.interp_in.push_back(in);
    w.q.push_back(to_jnt(s.q));
    w.qd.push_back(to_jnt(s.qd));
    w.qdd.push_back(to_jnt(s.qdd));
  }

  // Both sides compute the same torques on every state, or nothing is timed.
  KDL::ChainIdSolver_RNE rne(w.chain, KDL::Vector(0.0, 0.0, -w.gravity));
  const KDL::Wrenches no_external(w.chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(static_cast<unsigned>(w.nq));
  std::vector<double> out(static_cast<std::size_t>(k.outputs));
  for (int i = 0; i < kStates; ++i) {
    if (rne.CartToJnt(w.q[i], w.qd[i], w.qdd[i], no_external, tau) != 0)
      throw std::runtime_error(std::string(k.name) + ": KDL RNE failed");
    k.values(w.input(i), out.data());
    for (int j = 0; j < w.nq; ++j)
      w.max_torque_error = std::max(w.max_torque_error, oracle::relative_error(out[j], tau(j)));
  }
  if (!(w.max_torque_error <= kAgreement))
    throw std::runtime_error(std::string(k.name) + ": kernel and KDL torques differ by " +
                             std::to_string(w.max_torque_error) + " (relative)");
  return w;
}

int next(int i) { return (i + 1) & (kStates - 1); }

void BM_KDL_RNE_torques(benchmark::State& state, const Workload& w) {
  KDL::ChainIdSolver_RNE rne(w.chain, KDL::Vector(0.0, 0.0, -w.gravity));
  const KDL::Wrenches no_external(w.chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(static_cast<unsigned>(w.nq));
  int i = 0;
  for (auto _ : state) {
    int status = rne.CartToJnt(w.q[i], w.qd[i], w.qdd[i], no_external, tau);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
    i = next(i);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_values(benchmark::State& state, const Workload& w) {
  std::vector<double> out(static_cast<std::size_t>(w.kernels->outputs));
  int i = 0;
  for (auto _ : state) {
    const double* in = w.input(i);
    benchmark::DoNotOptimize(in);
    w.kernels->values(in, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = next(i);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_jacobian(benchmark::State& state, const Workload& w) {
  const KernelSet& k = *w.kernels;
  std::vector<double> out(static_cast<std::size_t>(k.outputs));
  // The kernel writes the structural nonzeros only; the zeros stay from here.
  std::vector<double> jacobian(static_cast<std::size_t>(k.outputs) * k.inputs, 0.0);
  int i = 0;
  for (auto _ : state) {
    const double* in = w.input(i);
    benchmark::DoNotOptimize(in);
    k.jacobian(in, out.data(), jacobian.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::ClobberMemory();
    i = next(i);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_interval(benchmark::State& state, const Workload& w) {
  std::vector<Interval> out(static_cast<std::size_t>(w.kernels->outputs));
  int i = 0;
  for (auto _ : state) {
    const Interval* in = w.box(i);
    benchmark::DoNotOptimize(in);
    w.kernels->interval(in, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = next(i);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_interpreter(benchmark::State& state, const Workload& w) {
  int i = 0;
  for (auto _ : state) {
    std::vector<double> out = codegen::interpret(w.program, w.interp_in[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = next(i);
  }
  state.SetItemsProcessed(state.iterations());
}

void register_benchmarks(const Workload& w) {
  using Fn = void (*)(benchmark::State&, const Workload&);
  const std::pair<const char*, Fn> all[] = {
      {"BM_KDL_RNE_torques", BM_KDL_RNE_torques},
      {"BM_values", BM_values},
      {"BM_jacobian", BM_jacobian},
      {"BM_interval", BM_interval},
      {"BM_interpreter", BM_interpreter},
  };
  for (const auto& [name, fn] : all) {
    const std::string full = std::string(name) + "/" + w.kernels->name;
    benchmark::RegisterBenchmark(full.c_str(), [fn = fn, &w](benchmark::State& s) { fn(s, w); });
  }
}

}  // namespace
}  // namespace safemotion::bench

int main(int argc, char** argv) {
  namespace bench = safemotion::bench;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  std::vector<bench::Workload> workloads;
  try {
    const urdf::ModelInterfaceSharedPtr rerooted = urdf::parseURDFFile(SAFEMOTION_HOAP3_REROOTED);
    if (!rerooted) throw std::runtime_error("cannot parse " SAFEMOTION_HOAP3_REROOTED);
    for (const bench::KernelSet& k : bench::kKernelSets)
      workloads.push_back(bench::make_workload(k, *rerooted));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_kernels: %s\n", e.what());
    return 1;
  }
  benchmark::AddCustomContext(
      "states", std::to_string(bench::kStates) + " (seed " + std::to_string(bench::kSeed) + ")");
  benchmark::AddCustomContext("interval_box_radius", std::to_string(bench::kBoxRadius));
  for (const bench::Workload& w : workloads) {
    char error[32];
    std::snprintf(error, sizeof error, "%.3g", w.max_torque_error);
    benchmark::AddCustomContext(std::string("kdl_torque_rel_error/") + w.kernels->name, error);
    benchmark::AddCustomContext(std::string("instructions/") + w.kernels->name,
                                std::to_string(w.program.size()));
    benchmark::AddCustomContext(std::string("kdl_segments/") + w.kernels->name,
                                std::to_string(w.chain.getNrOfSegments()) + " (" +
                                    std::to_string(w.chain.getNrOfJoints()) + " joints)");
    bench::register_benchmarks(w);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
