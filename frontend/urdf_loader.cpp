#include "frontend/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>

#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "frontend/urdf_validation.hpp"
#include "frontend/xml_shape.hpp"

namespace safemotion {
namespace {

/// Collects console_bridge messages while it is alive, so urdfdom's reasons for rejecting a file
/// become part of our error message instead of lines on the terminal.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() {
    previous_ = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(this);
  }
  ~CapturedConsole() override { console_bridge::useOutputHandler(previous_); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors_.push_back(text);
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings_.push_back(text);
  }
  /// urdfdom sometimes logs an error and still returns a model (a mass that is not a number
  /// becomes 0): any error means the file is rejected.
  std::string errors() const {
    std::string out;
    for (const std::string& m : errors_) out += (out.empty() ? "" : "; ") + m;
    return out;
  }
  /// Each warning once, in order of first appearance, with how often it came (urdfdom repeats
  /// one per element, e.g. for every link without an inertial).
  std::vector<std::pair<std::string, int>> distinct_warnings() const {
    std::vector<std::pair<std::string, int>> out;
    for (const std::string& w : warnings_) {
      auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == w; });
      if (it == out.end())
        out.emplace_back(w, 1);
      else
        ++it->second;
    }
    return out;
  }

 private:
  console_bridge::OutputHandler* previous_ = nullptr;
  std::vector<std::string> errors_, warnings_;
};

/// True when XML has a <xacro:...> element outside its comments.
bool has_xacro_element(const std::string& xml) {
  for (size_t at = 0; at < xml.size();) {
    const size_t element = xml.find("<xacro:", at), comment = xml.find("<!--", at);
    if (element == std::string::npos) return false;
    if (comment == std::string::npos || element < comment) return true;
    const size_t end = xml.find("-->", comment + 4);
    if (end == std::string::npos) return false;
    at = end + 3;
  }
  return false;
}

}  // namespace

LoadedUrdf load_urdf_string(const std::string& xml, const std::string& path) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    throw UserError(describe(path, "file", "a URDF document", "an empty file"));
  // xacro's output may keep the xmlns:xacro declaration, never a xacro element (outside comments).
  if (has_xacro_element(xml))
    throw UserError(describe(path, "file", "a URDF document", "a xacro file (<xacro:...> elements)",
                             "expand it first: xacro " + path + " > robot.urdf"));
  check_xml_shape(xml, path);
  LoadedUrdf out;
  out.path = path;
  std::string reason;
  {
    CapturedConsole console;
    try {
      out.model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      out.model = nullptr;
      reason = e.what();
    }
    const std::string errors = console.errors();
    if (!errors.empty()) reason = errors + (reason.empty() ? "" : "; " + reason);
    if (!reason.empty()) out.model = nullptr;
    for (const auto& [w, times] : console.distinct_warnings())
      out.warnings.push_back(path + ": urdfdom: " + w +
                             (times > 1 ? " (" + std::to_string(times) + " times)" : ""));
  }
  if (!out.model)
    throw UserError(path +
                    ": not a valid URDF: " + (reason.empty() ? "urdfdom rejected it" : reason));
  validate_urdf(*out.model, path, out.warnings);
  return out;
}

LoadedUrdf load_urdf(const std::string& path) {
  return load_urdf_string(read_input_file(path, "URDF file", kMaxUrdfBytes), path);
}

}  // namespace safemotion
