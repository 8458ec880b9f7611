// What the figure experiments share: loading a trajectory with its model, kernels and stated
// constraints; the double kernel's signals at an instant; and writing the outputs of a run into
// a directory: text files (data, gnuplot script, notes) staged and renamed into place, and the
// gnuplot figures drawn into temporary files renamed into place, so a failed or interrupted run
// never leaves a half-written file.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::experiments {

struct ExperimentTrajectory {
  std::string file;
  TrajectoryDocument doc;
  ModelWithKernels mk;
  std::vector<Constraint> constraints;  // the file's, with their real limits
  ConstraintOptions options;            // what those rows were built from
  /// The x range the ZMP must stay in, if the file states one: problem.zmp.x within the x
  /// extent of problem.contact.sole (zmp_x_range).
  std::optional<std::pair<double, double>> zmp_x;
  std::string method;  // method.name ("classical", "safe") or ""
};

/// Reads FILE and builds its model and kernels (shipped ones). Throws UserError naming the file.
ExperimentTrajectory load_experiment_trajectory(const std::string& file);
/// The same for a document already read (a step of a walk document): its URDF path is relative to
/// BASE_DIR, SOURCE names it in messages ("walk.json: steps[2]"), and NEEDS says which kernels
/// beyond the values it needs (the Taylor ones for the Taylor form).
ExperimentTrajectory load_experiment_trajectory(TrajectoryDocument doc, const std::string& source,
                                                const std::string& base_dir,
                                                const KernelNeeds& needs = {});

/// The signals (piece_enclosure.hpp numbering: q, q-dot, q-ddot, kernel outputs) at S, from the
/// double kernel.
std::vector<double> signals_at(const ExperimentTrajectory& t, double s);
/// The signal number of the ZMP x.
int zmp_signal(const ExperimentTrajectory& t);

/// An integer of the file's "method" block, or FALLBACK when absent (0: required, UserError).
int method_int(const ExperimentTrajectory& t, const char* key, int fallback);

/// N evenly spaced instants s_i = i / (N - 1), both ends included (N >= 2): the dense samples.
std::vector<double> dense_points(int n);
/// The classical planner's N grid points s_k = k / (N - 1), or 0.5 alone for N = 1 (the same
/// points as runtime/planner/nlp.cpp).
std::vector<double> classical_grid(int n);

/// How a figure bounds a safe plan: K intervals, each by IntervalBounder::uniform with SETTINGS.
struct IntervalSetting {
  int intervals = 0;
  BoundSettings settings;
  std::string label;  // "K = 5 intervals, N_b = 8, taylor4"
};
/// K, N_b, the form and its Taylor order from the command line where given (> 0, non-empty),
/// else from T's "method" block (K required; N_b 128, the natural form and order 2 when absent).
/// Throws UserError naming the file for a bad method.form or a missing K.
IntervalSetting interval_setting(const ExperimentTrajectory& t, int intervals, int splits,
                                 const std::string& form, int order);

/// Throws UserError unless NAME (the --name option) is a plain file stem: letters, digits, '_',
/// '-' and '.', not starting with '.'.
void check_output_name(const std::string& name);

/// "%.9g", or NaN for a non-finite value (gnuplot skips it): numbers in scripts and labels.
std::string num(double x);
/// X with DIGITS decimals: numbers in tables and legends.
std::string fixed(double x, int digits);
/// "%.17g" (reads back as the same double), or NaN: numbers in data files, so a guaranteed bound
/// written there still encloses what it encloses.
std::string exact(double x);
/// Enclosure bounds for a data file: infinite ends become +-1e6 (far outside every plot range;
/// gnuplot clips them), the data file's header says so.
double clamp_for_plot(double x);

/// A figure drawn by gnuplot from the data file NAME.dat: the script reads it from the variable
/// `data` (default: `dir`/NAME.dat, `dir` default ".") and writes NAME.png and NAME.svg beside it
/// (or the files named by the variables `png` and `svg`); gnuplot_preamble and
/// gnuplot_terminals write those lines.
struct GnuplotFigure {
  std::string name;
  std::string script;
};

/// Writes TEXT_FILES (name, content) and each figure's script DIR/NAME.gp into DIR (created),
/// and draws each figure into DIR/NAME.png and DIR/NAME.svg, all or nothing: every file is
/// staged under a temporary name and the whole set is renamed into place only once gnuplot has
/// drawn every figure. Throws UserError when DIR cannot be written or gnuplot is not installed,
/// and InternalError when gnuplot fails on a script; nothing is left behind then.
void write_outputs(const std::string& dir,
                   const std::vector<std::pair<std::string, std::string>>& text_files,
                   const std::vector<GnuplotFigure>& figures);

/// The first lines of the script of figure NAME: its banner (WHAT, from the command COMMAND),
/// how to redraw it, and the variables `dir` and `data`.
std::string gnuplot_preamble(const std::string& name, const std::string& what,
                             const std::string& command);

/// The gnuplot lines that select PNG (term 1) or SVG (term 2) output at SIZE ("W,H") inside a
/// `do for [term = 1:2] { ... }` loop, with the default output names of figure NAME.
std::string gnuplot_terminals(const std::string& name, const std::string& size);

/// TEXT inside a double-quoted gnuplot string: quotes and backslashes escaped. Draw it with
/// `noenhanced` (file names such as reference_step.json would otherwise show a subscript, and
/// gnuplot's SVG terminal writes an enhanced-mode '&' unescaped, which is not XML).
std::string gnuplot_literal(const std::string& text);

}  // namespace safemotion::experiments
