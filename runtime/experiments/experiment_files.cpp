#include "runtime/experiments/experiment_files.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::experiments {
namespace {

namespace fs = std::filesystem;

constexpr double kPlotInfinity = 1e6;

/// Runs `gnuplot -e VARIABLES SCRIPT`; returns its exit status, 127 when it cannot be started.
int run_gnuplot(const std::string& variables, const std::string& script) {
  const pid_t pid = ::fork();
  if (pid < 0) throw InternalError(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    const char* argv[] = {"gnuplot", "-e", variables.c_str(), script.c_str(), nullptr};
    ::execvp("gnuplot", const_cast<char* const*>(argv));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InternalError(std::string("waitpid failed: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

bool non_empty(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  return !ec && size > 0;
}

/// A gnuplot single-quoted string (no escapes inside single quotes; a quote is doubled).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

ExperimentTrajectory load_experiment_trajectory(const std::string& file) {
  const std::string dir = fs::path(file).parent_path().string();
  return load_experiment_trajectory(read_trajectory_file(file), file, dir.empty() ? "." : dir);
}

ExperimentTrajectory load_experiment_trajectory(TrajectoryDocument doc, const std::string& file,
                                                const std::string& base_dir,
                                                const KernelNeeds& needs) {
  ModelWithKernels mk =
      load_model_with_kernels(doc.model, base_dir, file, shipped_kernels(), needs);
  planner::DocumentConstraints c = planner::document_constraints(doc, mk, file);
  std::string method;
  const auto m = doc.extra.find("method");
  if (m != doc.extra.end() && m->is_object() && m->contains("name") && (*m)["name"].is_string())
    method = (*m)["name"].get<std::string>();
  const auto zmp_x = zmp_x_range(c.options);
  return {file,  std::move(doc), std::move(mk), std::move(c.checked), std::move(c.options),
          zmp_x, method};
}

std::vector<double> signals_at(const ExperimentTrajectory& t, double s) {
  const KernelSet& k = *t.mk.kernels;
  const TrajectorySample x = t.doc.trajectory.sample(s);
  std::vector<double> v = x.q;
  v.insert(v.end(), x.qd.begin(), x.qd.end());
  v.insert(v.end(), x.qdd.begin(), x.qdd.end());
  v.resize(static_cast<size_t>(k.inputs() + k.outputs()));
  k.values(v.data(), v.data() + k.inputs());
  return v;
}

int zmp_signal(const ExperimentTrajectory& t) {
  return signal_output(t.mk.model.nq(), t.mk.kernels->layout.zmp);
}

int method_int(const ExperimentTrajectory& t, const char* key, int fallback) {
  const auto m = t.doc.extra.find("method");
  if (m != t.doc.extra.end() && m->is_object() && m->contains(key)) {
    const auto& v = (*m)[key];
    if (!v.is_number_integer() || v.get<long>() < 1)
      throw UserError(
          describe(t.file, std::string("method.") + key, "a positive integer", v.dump()));
    return v.get<int>();
  }
  if (fallback > 0) return fallback;
  throw UserError(describe(t.file, std::string("method.") + key, "a positive integer",
                           "nothing (the file has no such key)",
                           std::string("give it on the command line (--") + key + ")"));
}

std::vector<double> dense_points(int n) {
  std::vector<double> s;
  for (int i = 0; i < n; ++i) s.push_back(split_point(0.0, 1.0, i, n - 1));
  return s;
}

std::vector<double> classical_grid(int n) {
  return n == 1 ? std::vector<double>{0.5} : dense_points(n);
}

IntervalSetting interval_setting(const ExperimentTrajectory& t, int intervals, int splits,
                                 const std::string& form, int order) {
  IntervalSetting r;
  r.intervals = intervals > 0 ? intervals : method_int(t, "intervals", 0);
  r.settings.splits = splits > 0 ? splits : method_int(t, "splits", 128);
  std::string name = form;
  if (name.empty()) {
    const auto m = t.doc.extra.find("method");
    name =
        m != t.doc.extra.end() && m->is_object() && m->contains("form") && (*m)["form"].is_string()
            ? (*m)["form"].get<std::string>()
            : "natural";
  }
  try {
    r.settings.form = parse_form(name);
  } catch (const std::invalid_argument&) {
    throw UserError(describe(t.file, "method.form", "natural, centered or taylor", name));
  }
  r.settings.order = order > 0 ? order : method_int(t, "order", 2);
  r.label = "K = " + std::to_string(r.intervals) +
            " intervals, N_b = " + std::to_string(r.settings.splits) + ", " + name +
            (r.settings.form == Form::Taylor ? std::to_string(r.settings.order) : "");
  return r;
}

void check_output_name(const std::string& name) {
  const bool plain =
      !name.empty() && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!plain)
    throw UserError(describe("--name", "\"" + name + "\"", "a plain file stem", "\"" + name + "\"",
                             "letters, digits, '_', '-' and '.', not starting with '.'; the "
                             "directory is -o"));
}

std::string num(double x) {
  if (!std::isfinite(x)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string fixed(double x, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << x;
  return o.str();
}

std::string exact(double x) {
  if (!std::isfinite(x)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

double clamp_for_plot(double x) {
  if (std::isnan(x)) return x;
  return std::max(-kPlotInfinity, std::min(kPlotInfinity, x));
}

std::string gnuplot_preamble(const std::string& name, const std::string& what,
                             const std::string& command) {
  return "# " + what + ", from " + name + ".dat (written by `" + command +
         "`).\n# Redraw: gnuplot -e \"dir='DIR'\" DIR/" + name +
         ".gp\nif (!exists(\"dir\")) dir = \".\"\nif (!exists(\"data\")) data = dir . \"/" + name +
         ".dat\"\n";
}

std::string gnuplot_terminals(const std::string& name, const std::string& size) {
  return "  if (term == 1) {\n"
         "    set terminal pngcairo size " +
         size +
         " font \"Sans,10\"\n"
         "    set output (exists(\"png\") ? png : dir . \"/" +
         name +
         ".png\")\n"
         "  } else {\n"
         "    set terminal svg size " +
         size +
         " font \"Sans,10\" dynamic\n"
         "    set output (exists(\"svg\") ? svg : dir . \"/" +
         name + ".svg\")\n  }\n";
}

std::string gnuplot_literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void write_outputs(const std::string& dir,
                   const std::vector<std::pair<std::string, std::string>>& text_files,
                   const std::vector<GnuplotFigure>& figures) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(describe(dir, "-o", "a directory that can be created", ec.message()));

  // Every output under a hidden temporary name first (temporary, final), renamed at the end.
  // Each temporary is created new (write_temporary_file), gnuplot's outputs too before gnuplot
  // writes them, so no symbolic link planted in DIR is ever written through.
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ignored);
  };
  auto write_text = [&](const std::string& name, const std::string& text) {
    const fs::path final_path = fs::path(dir) / name;
    try {
      const std::string prefix = (fs::path(dir) / ("." + name + ".tmp-")).string();
      staged.emplace_back(write_temporary_file(prefix, text, final_path.string()), final_path);
    } catch (const UserError&) {
      discard();
      throw;
    }
    return staged.back().first;
  };

  std::map<std::string, fs::path> data_files;  // final name -> staged path
  for (const auto& [name, text] : text_files) data_files[name] = write_text(name, text);
  for (const GnuplotFigure& f : figures) {
    const fs::path script = write_text(f.name + ".gp", f.script);
    const fs::path png = write_text(f.name + ".png", ""), svg = write_text(f.name + ".svg", "");
    const auto data = data_files.find(f.name + ".dat");
    const std::string variables =
        "dir=" + quoted(dir) + "; png=" + quoted(png.string()) + "; svg=" + quoted(svg.string()) +
        (data != data_files.end() ? "; data=" + quoted(data->second.string()) : std::string());
    const int status = run_gnuplot(variables, script.string());
    const bool made = non_empty(png) && non_empty(svg);
    if (status != 0 || !made) {
      discard();
      if (status == 127)
        throw UserError(describe(dir, f.name + ".png", "gnuplot to draw the figure",
                                 "no gnuplot on the PATH",
                                 "install it (Debian: apt-get install gnuplot-nox); nothing was "
                                 "written"));
      throw InternalError("gnuplot failed (status " + std::to_string(status) + ") on " +
                          (fs::path(dir) / (f.name + ".gp")).string() +
                          (status == 0 ? " without drawing both outputs" : ""));
    }
  }
  for (const auto& [tmp, final_path] : staged) {
    fs::rename(tmp, final_path, ec);
    if (ec) {
      const std::string message = ec.message();
      discard();
      throw UserError(describe(final_path.string(), "output file", "a writable location", message));
    }
  }
}

}  // namespace safemotion::experiments
