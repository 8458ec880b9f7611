#include "codegen/model_hash.hpp"

#include <cstdio>

#include "codegen/sha256.hpp"
#include "codegen/text_escape.hpp"

namespace safemotion::codegen {
namespace {

/// NAME in double quotes, with '"', '\', control bytes and bytes above 0x7e as \xHH: names come
/// from the URDF and may hold spaces, quotes or newlines, and must not be able to pass for the
/// fields that follow them (two different models must never write the same text).
std::string quoted(const std::string& name) { return "\"" + hex_escaped(name, "\"\\") + "\""; }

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
  std::string s = "safemotion-model/2\nrobot " + quoted(m.robot_name) + "\nroot " +
                  quoted(m.options.root) + "\ntip " + quoted(m.options.tip) + "\ngravity";
  put(s, m.gravity);
  s += "\n";
  for (const ChainJoint& j : m.joints) {
    s += "joint " + quoted(j.name) + " " + j.urdf_type + (j.reversed ? " reversed" : " forward");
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
    s += "locked " + quoted(l.name);
    put(s, l.value);
    s += "\n";
  }
  return s;
}

std::string model_hash(const Model& m) { return hash_text(canonical_model_text(m)); }

std::string hash_text(const std::string& text) { return sha256_hex(text); }

}  // namespace safemotion::codegen
