#include <nlohmann/json.hpp>

#include "codegen/emit/emitters.hpp"
#include "codegen/emit/manifest.hpp"

namespace safemotion::codegen {

std::string emit_manifest(const KernelSource& k, const Model& m) {
  const Program& p = *k.program;
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const ChainJoint& j : m.joints) {
    nlohmann::ordered_json limits;
    if (j.limits.has_position) {
      limits["lower"] = j.limits.lower;
      limits["upper"] = j.limits.upper;
    }
    limits["velocity"] = j.limits.velocity;
    limits["effort"] = j.limits.effort;
    joints.push_back(
        {{"name", j.name}, {"type", j.urdf_type}, {"reversed", j.reversed}, {"limits", limits}});
  }
  nlohmann::ordered_json locks = nlohmann::ordered_json::object();
  for (const auto& [name, value] : m.options.locks) locks[name] = value;
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
  nlohmann::ordered_json groups = nlohmann::ordered_json::object();
  for (size_t o = 0; o < p.outputs.size(); ++o) {
    outputs.push_back(p.outputs[o].name);
    const std::string& g = p.outputs[o].group;
    if (!groups.contains(g)) groups[g] = {{"offset", o}, {"size", 0}};
    groups[g]["size"] = groups[g]["size"].get<int>() + 1;
  }
  nlohmann::ordered_json manifest = {{"format", "safemotion-kernels/1"},
                                     {"name", k.name},
                                     {"generator", k.generator},
                                     {"input_hash", k.input_hash},
                                     {"command", k.command},
                                     {"model",
                                      {{"robot", m.robot_name},
                                       {"root", m.options.root},
                                       {"tip", m.options.tip},
                                       {"plane", m.options.sagittal ? "sagittal" : "3d"},
                                       {"locks", locks},
                                       {"planar", m.planar},
                                       {"gravity", m.gravity},
                                       {"total_mass", m.total_mass()}}},
                                     {"joints", joints},
                                     {"inputs", p.inputs},
                                     {"outputs", outputs},
                                     {"output_groups", groups},
                                     {"sizes",
                                      {{"joints", m.nq()},
                                       {"inputs", p.inputs.size()},
                                       {"outputs", p.outputs.size()},
                                       {"jacobian", p.inputs.size() * p.outputs.size()},
                                       {"instructions", p.code.size()}}},
                                     {"functions",
                                      {{"values", k.name + "_values"},
                                       {"jacobian", k.name + "_jacobian"},
                                       {"interval", k.name + "_interval"}}},
                                     {"files",
                                      {k.name + ".h", k.name + "_values.cpp",
                                       k.name + "_jacobian.cpp", k.name + "_interval.cpp"}}};
  if (!m.options.frames.empty()) {  // only then: the shipped manifests stay as they were
    nlohmann::ordered_json frames = nlohmann::ordered_json::object();
    for (const FrameSpec& f : m.options.frames)
      frames[f.name] = {{"parent", f.parent}, {"xyz", f.xyz}, {"rpy", f.rpy}};
    manifest["model"]["frames"] = frames;
  }
  // urdfdom takes names as bytes, valid UTF-8 or not, and JSON text must be UTF-8: a byte that is
  // not part of valid UTF-8 is written as U+FFFD (nlohmann would throw). The exact bytes are in
  // the model text of the kernels (NAME_model_text()).
  return manifest.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace safemotion::codegen
