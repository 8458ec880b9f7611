// Every kernel set the tests know: the model it was generated from and its entry points, so a
// test can rebuild the same Model and Program and check the compiled code against them.
#pragma once

#include <string>
#include <vector>

#include "arm3d.h"
#include "hoap3_legs.h"
#include "hoap3_sagittal.h"
#include "pendulum2.h"
#include "runtime/numeric/interval.hpp"

namespace safemotion::testing {

struct KernelEntry {
  std::string name;
  std::string urdf;  // relative to the source tree
  std::string root, tip;
  bool sagittal = false;
  int inputs = 0, outputs = 0;
  void (*values)(const double* in, double* out) = nullptr;
  void (*jacobian)(const double* in, double* out, double* jacobian) = nullptr;
  void (*interval)(const Interval* in, Interval* out) = nullptr;

  std::string urdf_path() const { return std::string(SAFEMOTION_SOURCE_DIR) + "/" + urdf; }
};

#define SAFEMOTION_KERNEL(NAME, URDF, ROOT, TIP, SAGITTAL)                                    \
  KernelEntry {                                                                               \
#NAME, URDF, ROOT, TIP, SAGITTAL, NAME##_input_count, NAME##_output_count, NAME##_values, \
        NAME##_jacobian, NAME##_interval                                                      \
  }

inline const std::vector<KernelEntry>& all_kernels() {
  static const std::vector<KernelEntry> kernels = {
      SAFEMOTION_KERNEL(pendulum2, "models/test/pendulum2.urdf", "base", "tip", false),
      SAFEMOTION_KERNEL(arm3d, "models/test/arm3d.urdf", "base_link", "tool", false),
      SAFEMOTION_KERNEL(hoap3_sagittal, "models/hoap3/hoap3.urdf", "l_sole", "r_sole", true),
      SAFEMOTION_KERNEL(hoap3_legs, "models/hoap3/hoap3.urdf", "l_sole", "r_sole", false),
  };
  return kernels;
}

#undef SAFEMOTION_KERNEL

}  // namespace safemotion::testing
