// Built by check_hostile_names.sh against two kernel sets of the same dynamics: `hostile`, from
// a URDF whose names would inject code if written raw into comments, and `plain`, from
// pendulum2.urdf. Every entry point must give the same bits for the same inputs: escaping the
// names changed comments only. Prints the first difference; exit 0 when there is none.
#include <cstdio>
#include <cstring>

#include "hostile.h"
#include "plain.h"

using safemotion::Interval;

namespace {

constexpr int kIn = hostile_input_count;
constexpr int kOut = hostile_output_count;
static_assert(kIn == plain_input_count && kOut == plain_output_count, "layouts differ");

bool same(const void* a, const void* b, std::size_t bytes, const char* what) {
  if (std::memcmp(a, b, bytes) == 0) return true;
  std::printf("hostile_names: %s differs between the hostile and the plain kernels\n", what);
  return false;
}

template <int K>
bool same_taylor(void (*hostile)(const Interval*, Interval*),
                 void (*plain)(const Interval*, Interval*), const char* what) {
  Interval in[kIn * (K + 1)], out_h[kOut * (K + 1)], out_p[kOut * (K + 1)];
  for (int i = 0; i < kIn * (K + 1); ++i) in[i] = Interval(0.05 * i - 0.3, 0.05 * i - 0.28);
  hostile(in, out_h);
  plain(in, out_p);
  return same(out_h, out_p, sizeof out_h, what);
}

}  // namespace

int main() {
  double in[kIn], out_h[kOut], out_p[kOut], jac_h[kOut * kIn], jac_p[kOut * kIn];
  for (int i = 0; i < kIn; ++i) in[i] = 0.37 * (i + 1) - 0.9;
  bool ok = true;
  hostile_values(in, out_h);
  plain_values(in, out_p);
  ok = same(out_h, out_p, sizeof out_h, "values") && ok;
  hostile_jacobian(in, out_h, jac_h);
  plain_jacobian(in, out_p, jac_p);
  ok = same(out_h, out_p, sizeof out_h, "jacobian values") && ok;
  ok = same(jac_h, jac_p, sizeof jac_h, "jacobian") && ok;
  Interval box[kIn], set_h[kOut], set_p[kOut];
  for (int i = 0; i < kIn; ++i) box[i] = Interval(in[i] - 0.01, in[i] + 0.02);
  hostile_interval(box, set_h);
  plain_interval(box, set_p);
  ok = same(set_h, set_p, sizeof set_h, "interval") && ok;
  ok = same_taylor<1>(hostile_taylor1, plain_taylor1, "taylor1") && ok;
  ok = same_taylor<2>(hostile_taylor2, plain_taylor2, "taylor2") && ok;
  ok = same_taylor<3>(hostile_taylor3, plain_taylor3, "taylor3") && ok;
  ok = same_taylor<4>(hostile_taylor4, plain_taylor4, "taylor4") && ok;
  return ok ? 0 : 1;
}
