// What a person wants to know about a planned step, sampled densely (information, not part of
// any verdict: the certificate and `safeplan verify` decide safety): the smallest normal force
// at the stance sole (and its share of the robot's weight), the largest friction ratio
// |f_x| / f_z (3-D: max(|f_x|, |f_y|) / f_z, the friction pyramid's measure), the lowest
// swing-sole corner over the whole motion, and how high the lowest
// corner gets (its highest point, and its height at the lift instant when a lift is asked).
// Taken from the dense check's samples (StepFigureSampler::observer), ends included.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/bound/constraints.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/planner/certify.hpp"
#include "runtime/trajectory/trajectory.hpp"

namespace safemotion::planner {

struct StepFigures {
  struct At {
    double value = 0.0, s = 0.0;
  };
  std::optional<At> min_normal_force;    // newtons, with contact rows
  double weight = 0.0;                   // the chain's weight, newtons
  std::optional<At> max_friction_ratio;  // max |f_x| / f_z (3-D: max(|f_x|, |f_y|) / f_z, the
                                         // pyramid's measure), with friction rows
  bool planar = true;                    // a sagittal chain (f_x only)
  std::optional<At> lowest_corner;       // min over s of the lowest swing-sole corner, metres
  std::optional<At> highest_lift;        // max over s of the lowest corner's height
  std::optional<At> lift_at_instant;     // the lowest corner at the lift instant (swing.lift)
};

/// Collects the figures from samples of a trajectory, using the rows CONSTRAINTS has (contact
/// rows give the force figures, swing_clearance rows the corner heights, swing_lift rows the
/// lift instant). Feed it the dense check's pass: dense_check(..., sampler.observer()).
class StepFigureSampler {
 public:
  StepFigureSampler(const Model& model, const KernelSet& kernels,
                    const std::vector<Constraint>& constraints);
  void add(double s, const std::vector<double>& signals);
  SampleObserver observer() {
    return [this](double s, const std::vector<double>& v) { add(s, v); };
  }
  /// The figures of the samples added, with the lift instant evaluated on TRAJECTORY.
  StepFigures finish(const Trajectory& trajectory) const;

 private:
  const KernelSet& kernels_;
  int fx_ = 0, fy_ = 0, fz_ = 0;
  bool contact_ = false, friction_ = false;
  std::vector<const Constraint*> corners_, lifts_;
  StepFigures f_;
};

nlohmann::ordered_json step_figures_json(const StepFigures& f);

/// Summary lines ("  contact ..." and "  swing sole ..."), empty when there is nothing to say.
std::string step_figures_lines(const StepFigures& f, double duration);

}  // namespace safemotion::planner
