// What the figure-experiment tests share: a scratch directory, running safeplan, reading the
// outputs back (PNG signature, SVG parsed as XML with libxml2, the gnuplot data blocks), and the
// ZMP and a physical step's conditions evaluated independently of runtime/experiments/ (from the
// point kernel's ground wrench and tip pose: x = -n_y / f_z, not its ZMP output; corner heights
// from the sole's outline, not the constraint rows).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace safemotion::experiments::testing {

/// A fresh directory under $TMPDIR (or /tmp), removed with everything in it.
struct TempDir {
  std::string path;
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

struct Outcome {
  int code = -1;  // exit code, or 128 + signal
  std::string out, err;
};

/// Runs SAFEPLAN_BINARY with ARGS (stdout and stderr captured through files in SCRATCH);
/// PATH_VARIABLE replaces $PATH when not empty.
Outcome safeplan(const std::string& scratch, const std::vector<std::string>& args,
                 const std::string& path_variable = "");

std::string file_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);
/// The names in DIR (hidden ones too), sorted.
std::vector<std::string> directory_names(const std::string& dir);

/// Empty when PATH is a PNG file (signature, then an IHDR chunk with a non-zero size), else why
/// not.
std::string png_problem(const std::string& path);
/// Empty when PATH parses as XML with the root element <svg> (SVG namespace), else why not. Counts
/// the elements named ELEMENT (anywhere under the root) into *COUNT when given.
std::string svg_problem(const std::string& path, const std::string& element = "",
                        int* count = nullptr);

/// The numeric rows of each data block of a gnuplot data file (blocks end at two blank lines;
/// comment lines and blank lines inside a block are skipped).
using Rows = std::vector<std::vector<double>>;
std::vector<Rows> data_blocks(const std::string& path);

/// The ZMP x of trajectory FILE at normalised times S, from the ground wrench.
std::vector<double> zmp_from_wrench(const std::string& file, const std::vector<double>& s);

/// The point kernel's tip pose (root frame) and ZMP (from the ground wrench: x = -n_y / f_z,
/// y = n_x / f_z) of trajectory FILE at normalised times S.
struct TipAndZmp {
  std::array<double, 3> position{};
  std::array<double, 9> rotation{};  // row-major, tip frame to root frame
  double zmp_x = 0.0, zmp_y = 0.0;
};
std::vector<TipAndZmp> tip_and_zmp(const std::string& file, const std::vector<double>& s);

/// A physical step's conditions at an instant, from the point kernel's tip pose and ground
/// wrench and the file's problem.swing.sole (not from its constraint rows).
struct StepValues {
  double lowest_corner = 0.0;  // the lowest swing-sole corner's height, m
  double fz = 0.0, fx = 0.0;   // the ground's force on the stance sole, N
  double zmp = 0.0;            // -n_y / f_z, m
};
std::vector<StepValues> step_values(const std::string& file, const std::vector<double>& s);

}  // namespace safemotion::experiments::testing
