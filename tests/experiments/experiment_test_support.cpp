#include "experiment_test_support.hpp"

#include <fcntl.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::experiments::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/experiments-test-XXXXXX";
  path = ::mkdtemp(pattern.data()) ? pattern : std::string();
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!path.empty()) fs::remove_all(path, ec);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> directory_names(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

Outcome safeplan(const std::string& scratch, const std::vector<std::string>& args,
                 const std::string& path_variable) {
  const std::string out = scratch + "/.stdout", err = scratch + "/.stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (!path_variable.empty()) ::setenv("PATH", path_variable.c_str(), 1);
    std::vector<char*> argv = {const_cast<char*>(SAFEPLAN_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SAFEPLAN_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = file_text(out);
  r.err = file_text(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

std::string png_problem(const std::string& path) {
  const std::string bytes = file_text(path);
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33) return path + ": " + std::to_string(bytes.size()) + " bytes, too short";
  if (bytes.compare(0, 8, kSignature, 8) != 0) return path + ": no PNG signature";
  if (bytes.compare(12, 4, "IHDR") != 0) return path + ": the first chunk is not IHDR";
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  if (be32(16) == 0 || be32(20) == 0) return path + ": a zero image size";
  if (bytes.find("IEND") == std::string::npos) return path + ": no IEND chunk (truncated)";
  return "";
}

namespace {

// The elements named NAME in the tree under NODE.
int count_elements(const xmlNode* node, const std::string& name) {
  int n = 0;
  for (; node; node = node->next)
    if (node->type == XML_ELEMENT_NODE) {
      if (name == reinterpret_cast<const char*>(node->name)) ++n;
      n += count_elements(node->children, name);
    }
  return n;
}

}  // namespace

std::string svg_problem(const std::string& path, const std::string& element, int* count) {
  const std::string text = file_text(path);
  if (text.empty()) return path + ": empty or missing";
  // No network, no external entities; errors are collected, not printed.
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), path.c_str(), nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    return path + ": not XML: " + (e && e->message ? e->message : std::string("parse error")) +
           (e ? " at line " + std::to_string(e->line) : std::string());
  }
  const xmlNode* root = xmlDocGetRootElement(doc);
  std::string problem;
  if (!root || std::string(reinterpret_cast<const char*>(root->name)) != "svg")
    problem = path + ": the root element is not <svg>";
  else if (!root->ns || std::string(reinterpret_cast<const char*>(root->ns->href)) !=
                            "http://www.w3.org/2000/svg")
    problem = path + ": the root <svg> is not in the SVG namespace";
  else if (count)
    *count = count_elements(root, element);
  xmlFreeDoc(doc);
  return problem;
}

std::vector<Rows> data_blocks(const std::string& path) {
  std::vector<Rows> blocks(1);
  std::istringstream in(file_text(path));
  int blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2 && !blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string f; fields >> f;) row.push_back(f == "NaN" ? std::nan("") : std::stod(f));
    blocks.back().push_back(row);
  }
  if (blocks.back().empty()) blocks.pop_back();
  return blocks;
}

namespace {

/// The point kernel's outputs of trajectory FILE at each of SS (one vector each), and its layout.
std::vector<std::vector<double>> kernel_outputs(const std::string& file,
                                                const std::vector<double>& ss,
                                                OutputLayout* layout) {
  const TrajectoryDocument doc = read_trajectory_file(file);
  const std::string dir = fs::path(file).parent_path().string();
  const ModelWithKernels mk =
      load_model_with_kernels(doc.model, dir.empty() ? "." : dir, file, shipped_kernels());
  const KernelSet& k = *mk.kernels;
  *layout = k.layout;
  std::vector<std::vector<double>> out;
  std::vector<double> v(static_cast<size_t>(k.inputs() + k.outputs()));
  for (double s : ss) {
    const TrajectorySample x = doc.trajectory.sample(s);
    std::copy(x.q.begin(), x.q.end(), v.begin());
    std::copy(x.qd.begin(), x.qd.end(), v.begin() + k.joints);
    std::copy(x.qdd.begin(), x.qdd.end(), v.begin() + 2 * k.joints);
    k.values(v.data(), v.data() + k.inputs());
    out.emplace_back(v.begin() + k.inputs(), v.end());
  }
  return out;
}

}  // namespace

std::vector<double> zmp_from_wrench(const std::string& file, const std::vector<double>& ss) {
  OutputLayout l;
  std::vector<double> zmp;
  for (const std::vector<double>& o : kernel_outputs(file, ss, &l))
    zmp.push_back(-o[l.base_wrench + 4] / o[l.base_wrench + 2]);  // force, then moment
  return zmp;
}

std::vector<TipAndZmp> tip_and_zmp(const std::string& file, const std::vector<double>& ss) {
  OutputLayout l;
  std::vector<TipAndZmp> out;
  for (const std::vector<double>& o : kernel_outputs(file, ss, &l)) {
    TipAndZmp v;
    std::copy_n(&o[l.tip_position], 3, v.position.begin());
    std::copy_n(&o[l.tip_rotation], 9, v.rotation.begin());
    const double* w = &o[l.base_wrench];  // force, then moment about the root frame's origin
    v.zmp_x = -w[4] / w[2];
    v.zmp_y = w[3] / w[2];
    out.push_back(v);
  }
  return out;
}

std::vector<StepValues> step_values(const std::string& file, const std::vector<double>& ss) {
  const nlohmann::json doc = nlohmann::json::parse(file_text(file));
  const nlohmann::json& sole = doc.at("problem").at("swing").at("sole");
  OutputLayout l;
  std::vector<StepValues> out;
  for (const std::vector<double>& o : kernel_outputs(file, ss, &l)) {
    // A corner (x, y, 0) of the swing sole's frame is at height p_z + R_zx x + R_zy y.
    const double* p = &o[l.tip_position];
    const double* r = &o[l.tip_rotation];  // row-major, tip frame to root frame
    StepValues v;
    v.lowest_corner = INFINITY;
    for (const auto& c : sole)
      v.lowest_corner =
          std::min(v.lowest_corner, p[2] + r[6] * c[0].get<double>() + r[7] * c[1].get<double>());
    const double* w = &o[l.base_wrench];
    v.fz = w[2];
    v.fx = w[0];
    v.zmp = -w[4] / w[2];
    out.push_back(v);
  }
  return out;
}

}  // namespace safemotion::experiments::testing
