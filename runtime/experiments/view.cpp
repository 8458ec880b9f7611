#include "runtime/experiments/view.hpp"

#include <ostream>

#include "frontend/errors.hpp"
#include "runtime/experiments/view_input.hpp"
#include "runtime/experiments/view_page.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::experiments {
namespace {

constexpr const char* kTitleMark = "__SAFEMOTION_TITLE__";
constexpr const char* kSceneMark = "__SAFEMOTION_SCENE__";

std::string html_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// TEMPLATE with its one MARK replaced by TEXT.
std::string filled(std::string page, const std::string& mark, const std::string& text) {
  const size_t at = page.find(mark);
  if (at == std::string::npos || page.find(mark, at + 1) != std::string::npos)
    throw InternalError(std::string("view_page.html: expected ") + mark + " once");
  return page.replace(at, mark.size(), text);
}

}  // namespace

std::string view_html(const nlohmann::ordered_json& scene, const std::string& title) {
  // "</" would end the script element wherever it stood; inside JSON it is only in strings,
  // where "<\/" means the same.
  std::string json = scene.dump();
  for (size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3))
    json.replace(at, 2, "<\\/");
  const std::string page(view_page_template());
  return filled(filled(page, kTitleMark, html_text(title)), kSceneMark, json);
}

int run_view(const ViewOptions& o, std::ostream& out) {
  if (o.settings.samples < 2) throw UserError("--samples: expected at least 2 per step");
  if (o.settings.box_splits < 1) throw UserError("--box-splits: expected at least 1");
  if (o.output.empty()) throw UserError("view: expected the page to write (-o PAGE.html)");
  check_output_location(o.output);
  const ViewInput input = read_view_input(o.input);
  const nlohmann::ordered_json scene = view_scene(input, o.settings);
  write_file_atomically(o.output, view_html(scene, "safemotion view: " + input.file));

  out << "wrote " << o.output << ": " << (input.walk ? "a walk of " : "") << input.steps.size()
      << (input.steps.size() == 1 ? " step, " : " steps, ") << fixed(input.duration(), 3) << " s, "
      << o.settings.samples << " samples per step\n";
  for (const auto& step : scene["steps"]) {
    out << "  " << step["name"].get<std::string>() << ": stance " << step["root"].get<std::string>()
        << ", "
        << (step["method"].get<std::string>().empty() ? "unknown"
                                                      : step["method"].get<std::string>())
        << " plan, ";
    if (step.contains("boxes"))
      out << step["boxes"]["items"].size() << " ZMP boxes ("
          << step["boxes"]["setting"].get<std::string>() << ")";
    else
      out << "no certificate, no ZMP boxes";
    out << (step["soles_assumed"].get<bool>() ? "; soles assumed (none in the file)" : "") << "\n";
  }
  return 0;
}

}  // namespace safemotion::experiments
