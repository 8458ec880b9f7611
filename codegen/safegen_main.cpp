// safegen: the safemotion compiler. `generate` emits C++ kernels for a URDF chain, `eval`
// interprets the same instruction list at one state, `info` summarises the chain.
#include <filesystem>
#include <iostream>

#include "codegen/chain_report.hpp"
#include "codegen/cli_common.hpp"
#include "codegen/generate.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/errors.hpp"

using namespace safemotion;

namespace {

Model load_model(const ChainArgs& args) {
  const LoadedUrdf urdf = load_urdf(args.urdf);
  for (const std::string& w : urdf.warnings) std::cerr << "safegen: warning: " << w << "\n";
  Model model = build_chain(urdf, args.options());
  for (const std::string& w : model.warnings) std::cerr << "safegen: warning: " << w << "\n";
  return model;
}

std::vector<double> state_vector(const std::string& text, const std::string& flag,
                                 const Model& model) {
  if (text.empty()) return std::vector<double>(model.nq(), 0.0);
  std::vector<double> v = parse_number_list(text, flag);
  if (static_cast<int>(v.size()) != model.nq()) {
    std::string names;
    for (const ChainJoint& j : model.joints) names += (names.empty() ? "" : ",") + j.name;
    throw UserError(flag + ": expected " + std::to_string(model.nq()) + " values (joints " + names +
                    "), got " + std::to_string(v.size()));
  }
  return v;
}

/// The command line as the banner shows it: the URDF by file name, no output directory, so the
/// same model generates the same bytes wherever it is run from.
std::string normalised_command(const ChainArgs& a, const std::string& name) {
  std::string c = "safegen generate " + std::filesystem::path(a.urdf).filename().string() +
                  " --root " + a.root + " --tip " + a.tip;
  if (!a.plane.empty()) c += " --plane " + a.plane;
  for (const std::string& l : a.locks) c += " --lock " + l;
  for (const std::string& f : a.frames) c += " --frame " + f;
  if (a.allow_out_of_range_locks) c += " --allow-out-of-range-locks";
  for (const std::string& link : a.accept_inertia) c += " --accept-inertia " + link;
  return c + " --name " + name + " -o DIR";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"safegen: compile a URDF chain into safe-motion kernels", "safegen"};
  app.require_subcommand(1);

  ChainArgs gen_args, info_args, eval_args;
  std::string name, out_dir, dump_after;
  bool timing = false;
  CLI::App* generate = app.add_subcommand(
      "generate", "emit C++ kernels (double, Jacobian, interval) and a manifest");
  gen_args.add_to(*generate);
  generate->add_option("--name", name, "kernel name: a C identifier prefixing every symbol")
      ->required();
  generate->add_option("-o,--output", out_dir, "output directory")->required();
  generate
      ->add_option("--dump-after", dump_after,
                   "print the graph or instruction list after STAGE to stderr")
      ->check(CLI::IsMember(codegen::stage_names()));
  generate->add_flag("--timing", timing, "print each stage's time and size to stderr");

  bool json = false;
  CLI::App* info = app.add_subcommand("info", "summarise the chain between two links of a URDF");
  info_args.add_to(*info);
  info->add_flag("--json", json, "print JSON instead of the human summary");

  std::string q, qd, qdd;
  CLI::App* eval =
      app.add_subcommand("eval", "evaluate torques, base wrench, ZMP and tip pose at one state");
  eval_args.add_to(*eval);
  eval->add_option("--q", q, "joint positions, chain order: a,b,...")->required();
  eval->add_option("--qd", qd, "joint velocities (default 0)");
  eval->add_option("--qdd", qdd, "joint accelerations (default 0)");

  if (int code = parse_command_line(app, argc, argv); code >= 0) return code;
  return run_guarded("safegen", [&] {
    if (generate->parsed()) {
      if (!codegen::is_identifier(name))
        throw UserError(
            "--name '" + name +
            "': expected a C identifier (letters, digits, _; not starting with a digit)");
      const Model model = load_model(gen_args);
      codegen::PipelineOptions options;
      options.dump_after = dump_after;
      options.dump = &std::cerr;
      const codegen::Compiled compiled = codegen::compile(model, options);
      const auto files =
          codegen::generate_kernels(model, compiled, name, normalised_command(gen_args, name));
      codegen::write_files(out_dir, files);
      if (timing) {
        for (const codegen::StageReport& s : compiled.stages)
          std::fprintf(stderr, "  %-9s %9.3f ms  %7zu nodes\n", s.name.c_str(), s.seconds * 1e3,
                       s.nodes);
        for (const auto& f : files) {
          const long lines = std::count(f.text.begin(), f.text.end(), '\n');
          std::fprintf(stderr, "  %-28s %7ld lines\n", f.name.c_str(), lines);
        }
      }
    } else if (info->parsed()) {
      const Model model = load_model(info_args);
      if (json)
        std::cout << json_text(chain_json(model)) << "\n";
      else
        std::cout << chain_summary(model);
    } else {
      const Model model = load_model(eval_args);
      const codegen::Compiled compiled = codegen::compile(model);
      std::cout << json_text(evaluation_json(model, compiled.program, state_vector(q, "--q", model),
                                             state_vector(qd, "--qd", model),
                                             state_vector(qdd, "--qdd", model)))
                << "\n";
    }
    return 0;
  });
}
