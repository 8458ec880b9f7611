// The baseline for the interval kernel: the generic-library route to a natural inclusion, the
// templated Newton-Euler of frontend/newton_euler.hpp evaluated with boost::numeric::interval,
// against the generated interval kernel (hoap3_sagittal), in one run, on the same boxes:
//
//   BM_generated/NB       the generated interval kernel (runtime/numeric/interval.hpp arithmetic)
//   BM_boost_widened/NB   newton_euler<boost::numeric::interval<double, P>> with P a rounding
//                         policy that, like runtime/numeric/interval.hpp, computes in
//                         round-to-nearest and steps each bound one double outward (sin/cos: libm
//                         widened by the same 4 steps as runtime/numeric/interval.hpp): sound in
//                         any rounding mode, no mode switches
//   BM_boost_std/NB       the same with Boost's own hardware-rounding policy,
//                         save_state<rounded_transc_std<double>> (over rounded_arith_std<double>):
//                         every operation switches the rounding mode (fesetround). Its sin/cos
//                         trust libm to round in the current mode, which glibc does not promise,
//                         and docs/DESIGN.md (section 5) does not trust mode switching under gcc,
//                         so this row is for speed only; its boxes are checked for containment all
//                         the same
//
// The boxes: the exact ranges of q, q-dot, q-ddot (runtime/trajectory/input_ranges.hpp) of the
// reference step (models/hoap3/reference_step.json) over NB equal sub-intervals of [0, 1], NB = 8
// and 128: the boxes the planner's bounder evaluates. Each iteration evaluates every one of the NB
// boxes. Counters: the mean enclosure width over the boxes of the ZMP x (zmp_width_mm) and of the
// six torques (torque_width_Nm), and the same as a ratio to the generated kernel's widths
// (width_x); before the timed runs every enclosure is checked to contain the double kernel's value
// at 9 points of its sub-interval (the program exits 1 otherwise). docs/PERFORMANCE.md has the
// figures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <boost/numeric/interval.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iterator>
#include <string>
#include <vector>

#include "frontend/newton_euler.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/numeric/interval.hpp"
#include "runtime/trajectory/input_ranges.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::bench {
namespace {

namespace bi = boost::numeric::interval_lib;

/// The arithmetic half of a Boost rounding policy (the members rounded_arith_std has): round to
/// nearest, then one double outward. The exact result of +, -, *, / and sqrt is within half an ulp
/// of the rounded one (in any rounding mode, within one ulp), so the next double outward bounds it
/// (runtime/numeric/interval.hpp, docs/INTERVALS.md). No rounding mode is read or set.
template <class T>
struct widened_arith {
  static T down(const T& x) { return fp::next_down(x); }
  static T up(const T& x) { return fp::next_up(x); }
  template <class U>
  T conv_down(const U& v) {
    return down(static_cast<T>(v));
  }
  template <class U>
  T conv_up(const U& v) {
    return up(static_cast<T>(v));
  }
  T add_down(const T& x, const T& y) { return down(x + y); }
  T add_up(const T& x, const T& y) { return up(x + y); }
  T sub_down(const T& x, const T& y) { return down(x - y); }
  T sub_up(const T& x, const T& y) { return up(x - y); }
  T mul_down(const T& x, const T& y) { return down(x * y); }
  T mul_up(const T& x, const T& y) { return up(x * y); }
  T div_down(const T& x, const T& y) { return down(x / y); }
  T div_up(const T& x, const T& y) { return up(x / y); }
  T median(const T& x, const T& y) { return (x + y) / 2; }
  T sqrt_down(const T& x) { return down(std::sqrt(x)); }
  T sqrt_up(const T& x) { return up(std::sqrt(x)); }
  T int_down(const T& x) { return std::floor(x); }  // exact
  T int_up(const T& x) { return std::ceil(x); }
};

/// The transcendental half, on top of ARITH (as rounded_transc_std is on rounded_arith_std): libm's
/// cos widened by detail::kLibmSteps steps and clamped to [-1, 1], as runtime/numeric/interval.hpp
/// does. Boost's interval cos calls these on the endpoints of a monotone piece (its argument
/// reduced by fmod with the arithmetic above) and its sin is cos(x - pi/2), so cos_down and cos_up
/// are the only members Boost needs for sin and cos; the other functions (exp, tan, ...) are left
/// out so that using one is a compile error rather than an unwidened result.
template <class T, class Arith = widened_arith<T>>
struct widened_transc : Arith {
  T cos_down(const T& x) { return std::max(T(-1), fp::step_down(std::cos(x), detail::kLibmSteps)); }
  T cos_up(const T& x) { return std::min(T(1), fp::step_up(std::cos(x), detail::kLibmSteps)); }
};

/// The Rounding of policies<Rounding, Checking>: Boost constructs one per operation and, inside
/// its own functions, switches to Rounding::unprotected_rounding. There is no rounding mode to
/// save or restore, so save_state_nothing (which declares unprotected_rounding as itself) is the
/// wrapper, not save_state.
using WidenedRounding = bi::save_state_nothing<widened_transc<double>>;

using BoostWidened =
    boost::numeric::interval<double, bi::policies<WidenedRounding, bi::checking_base<double>>>;
/// Boost's own hardware rounding: rounded_transc_std<double> (over rounded_arith_std<double>, its
/// default) switches the mode for every bound; save_state restores the caller's mode afterwards.
using BoostStd =
    boost::numeric::interval<double, bi::policies<bi::save_state<bi::rounded_transc_std<double>>,
                                                  bi::checking_base<double>>>;

constexpr int kBoxSets[] = {8, 128};
constexpr int kChecksPerBox = 9;

struct Workload {
  ModelWithKernels mk;
  int n = 0;
  std::vector<std::vector<Interval>> boxes;                   // [set][box * 3n + input]
  std::vector<std::vector<std::pair<double, double>>> spans;  // [set][box]: [s0, s1]
};

Workload& workload() {
  static Workload w = [] {
    Workload w;
    const std::string file =
        std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
    const TrajectoryDocument doc = read_trajectory_file(file);
    w.mk = load_model_with_kernels(doc.model, std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3",
                                   file, shipped_kernels());
    w.n = w.mk.model.nq();
    const InputEnclosures inputs(doc.trajectory);
    for (int nb : kBoxSets) {
      std::vector<Interval> set;
      std::vector<std::pair<double, double>> spans;
      for (int i = 0; i < nb; ++i) {
        const double s0 = split_point(0.0, 1.0, i, nb), s1 = split_point(0.0, 1.0, i + 1, nb);
        const std::vector<InputRange> r = inputs.ranges(s0, s1);
        std::vector<Interval> box(static_cast<size_t>(3 * w.n));
        for (int j = 0; j < w.n; ++j) {
          box[j] = r[j].q;
          box[w.n + j] = r[j].qd;
          box[2 * w.n + j] = r[j].qdd;
        }
        set.insert(set.end(), box.begin(), box.end());
        spans.push_back({s0, s1});
      }
      w.boxes.push_back(std::move(set));
      w.spans.push_back(std::move(spans));
    }
    return w;
  }();
  return w;
}

/// ZMP x and the torques of one box: the generated kernel.
struct Outputs {
  Interval zmp;
  std::vector<Interval> torque;
};

Outputs generated(const Workload& w, const Interval* box, std::vector<Interval>& out) {
  const KernelSet& k = *w.mk.kernels;
  k.interval(box, out.data());
  Outputs o{out[k.layout.zmp], {}};
  for (int j = 0; j < w.n; ++j) o.torque.push_back(out[k.layout.torque + j]);
  return o;
}

template <class B>
Outputs boost_ne(const Workload& w, const Interval* box, std::vector<B>& in,
                 NewtonEulerData<B>& d) {
  for (int i = 0; i < 3 * w.n; ++i) in[i] = B(box[i].lo, box[i].hi);
  newton_euler(w.mk.model, in.data(), in.data() + w.n, in.data() + 2 * w.n, d);
  Outputs o{{d.zmp_x.lower(), d.zmp_x.upper()}, {}};
  for (int j = 0; j < w.n; ++j) o.torque.push_back({d.torque[j].lower(), d.torque[j].upper()});
  return o;
}

/// The method's outputs on every box of set SET.
template <class Eval>
std::vector<Outputs> all_boxes(const Workload& w, int set, Eval eval) {
  std::vector<Outputs> r;
  const int m = 3 * w.n;
  for (size_t b = 0; b < w.spans[set].size(); ++b) r.push_back(eval(&w.boxes[set][b * m]));
  return r;
}

double zmp_width(const std::vector<Outputs>& r) {
  double s = 0;
  for (const Outputs& o : r) s += width(o.zmp);
  return s / r.size();
}
double torque_width(const std::vector<Outputs>& r) {
  double s = 0;
  for (const Outputs& o : r)
    for (const Interval& t : o.torque) s += width(t);
  return s / (r.size() * r[0].torque.size());
}

/// Every enclosure contains the double kernel's values at points of its sub-interval.
bool contains_samples(const Workload& w, int set, const std::vector<Outputs>& r, const char* who) {
  const std::string file = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
  static const TrajectoryDocument doc = read_trajectory_file(file);
  const KernelSet& k = *w.mk.kernels;
  std::vector<double> in(static_cast<size_t>(k.inputs())), out(static_cast<size_t>(k.outputs()));
  for (size_t b = 0; b < r.size(); ++b)
    for (int c = 0; c < kChecksPerBox; ++c) {
      const auto [s0, s1] = w.spans[set][b];
      const double s = split_point(s0, s1, c, kChecksPerBox - 1);
      const TrajectorySample x = doc.trajectory.sample(s);
      for (int j = 0; j < w.n; ++j)
        in[j] = x.q[j], in[w.n + j] = x.qd[j], in[2 * w.n + j] = x.qdd[j];
      k.values(in.data(), out.data());
      bool ok = contains(r[b].zmp, out[k.layout.zmp]);
      for (int j = 0; j < w.n; ++j) ok = ok && contains(r[b].torque[j], out[k.layout.torque + j]);
      if (!ok) {
        std::fprintf(stderr, "bench_boost_interval: %s misses the value at s = %.17g (box %zu)\n",
                     who, s, b);
        return false;
      }
    }
  return true;
}

void report(benchmark::State& state, const std::vector<Outputs>& r,
            const std::vector<Outputs>& reference) {
  state.counters["boxes"] = static_cast<double>(r.size());
  state.counters["zmp_width_mm"] = 1e3 * zmp_width(r);
  state.counters["torque_width_Nm"] = torque_width(r);
  state.counters["zmp_width_x"] = zmp_width(r) / zmp_width(reference);
  state.counters["torque_width_x"] = torque_width(r) / torque_width(reference);
}

void BM_generated(benchmark::State& state, int set) {
  const Workload& w = workload();
  std::vector<Interval> out(static_cast<size_t>(w.mk.kernels->outputs()));
  const int m = 3 * w.n;
  for (auto _ : state)
    for (size_t b = 0; b < w.spans[set].size(); ++b) {
      w.mk.kernels->interval(&w.boxes[set][b * m], out.data());
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  const auto r = all_boxes(w, set, [&](const Interval* box) { return generated(w, box, out); });
  report(state, r, r);
}

template <class B>
void BM_boost(benchmark::State& state, int set) {
  const Workload& w = workload();
  std::vector<B> in(static_cast<size_t>(3 * w.n));
  NewtonEulerData<B> d(w.mk.model);
  const int m = 3 * w.n;
  for (auto _ : state)
    for (size_t b = 0; b < w.spans[set].size(); ++b) {
      for (int i = 0; i < m; ++i) in[i] = B(w.boxes[set][b * m + i].lo, w.boxes[set][b * m + i].hi);
      newton_euler(w.mk.model, in.data(), in.data() + w.n, in.data() + 2 * w.n, d);
      benchmark::DoNotOptimize(d.torque.data());
      benchmark::DoNotOptimize(d.zmp_x);
      benchmark::ClobberMemory();
    }
  std::vector<Interval> out(static_cast<size_t>(w.mk.kernels->outputs()));
  const auto ref = all_boxes(w, set, [&](const Interval* box) { return generated(w, box, out); });
  report(state, all_boxes(w, set, [&](const Interval* box) { return boost_ne(w, box, in, d); }),
         ref);
}

}  // namespace
}  // namespace safemotion::bench

int main(int argc, char** argv) {
  namespace bench = safemotion::bench;
  try {
    const bench::Workload& w = bench::workload();
    for (int set = 0; set < static_cast<int>(std::size(bench::kBoxSets)); ++set) {
      std::vector<safemotion::Interval> out(static_cast<size_t>(w.mk.kernels->outputs()));
      std::vector<bench::BoostWidened> in(static_cast<size_t>(3 * w.n));
      safemotion::NewtonEulerData<bench::BoostWidened> d(w.mk.model);
      std::vector<bench::BoostStd> in_std(static_cast<size_t>(3 * w.n));
      safemotion::NewtonEulerData<bench::BoostStd> d_std(w.mk.model);
      const bool ok =
          bench::contains_samples(w, set,
                                  bench::all_boxes(w, set,
                                                   [&](const safemotion::Interval* b) {
                                                     return bench::generated(w, b, out);
                                                   }),
                                  "the generated kernel") &&
          bench::contains_samples(w, set,
                                  bench::all_boxes(w, set,
                                                   [&](const safemotion::Interval* b) {
                                                     return bench::boost_ne(w, b, in, d);
                                                   }),
                                  "Boost (widened)") &&
          bench::contains_samples(w, set,
                                  bench::all_boxes(w, set,
                                                   [&](const safemotion::Interval* b) {
                                                     return bench::boost_ne(w, b, in_std, d_std);
                                                   }),
                                  "Boost (rounded_transc_std)");
      if (!ok) return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_boost_interval: %s\n", e.what());
    return 1;
  }
  for (int set = 0; set < static_cast<int>(std::size(bench::kBoxSets)); ++set) {
    const std::string nb = std::to_string(bench::kBoxSets[set]);
    benchmark::RegisterBenchmark(("BM_generated/" + nb).c_str(), bench::BM_generated, set)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_boost_widened/" + nb).c_str(),
                                 bench::BM_boost<bench::BoostWidened>, set)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_boost_std/" + nb).c_str(), bench::BM_boost<bench::BoostStd>,
                                 set)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
