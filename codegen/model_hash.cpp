#include "codegen/model_hash.hpp"

#include <cstdint>
#include <cstdio>

namespace safemotion::codegen {
namespace {

void put(std::string& s, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, " %a", v);
  s += buf;
}
void put(std::string& s, const Vec3<double>& v) {
  for (double x : v.v) put(s, x);
}
void put(std::string& s, const Mat3<double>& m) {
  for (double x : m.m) put(s, x);
}
void put(std::string& s, const Transform<double>& t) {
  put(s, t.rot);
  put(s, t.pos);
}

}  // namespace

std::string canonical_model_text(const Model& m) {
  std::string s = "safemotion-model/1\nrobot " + m.robot_name + "\nroot " + m.options.root +
                  "\ntip " + m.options.tip + "\ngravity";
  put(s, m.gravity);
  s += "\n";
  for (const ChainJoint& j : m.joints) {
    s += "joint " + j.name + " " + j.urdf_type + (j.reversed ? " reversed" : " forward");
    put(s, j.placement);
    put(s, j.axis);
    put(s, j.limits.lower);
    put(s, j.limits.upper);
    put(s, j.limits.velocity);
    put(s, j.limits.effort);
    s += j.limits.has_position ? " bounded\n" : " unbounded\n";
  }
  for (const Body& b : m.bodies) {
    s += "body";
    put(s, b.mass);
    put(s, b.com);
    put(s, b.inertia_com);
    s += "\n";
  }
  s += "tip";
  put(s, m.tip_placement);
  s += "\n";
  for (const LockedJoint& l : m.locked) {
    s += "locked " + l.name;
    put(s, l.value);
    s += "\n";
  }
  return s;
}

std::string model_hash(const Model& m) { return hash_text(canonical_model_text(m)); }

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace safemotion::codegen
