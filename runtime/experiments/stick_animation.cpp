// The animated stick figure: plain SVG 1.1 with SMIL <animate> elements (browsers play them; a
// viewer without SMIL shows the first frame). Coordinates: metres in the stance-sole frame scaled
// to pixels, z up.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#include "runtime/experiments/stick_figure.hpp"

namespace safemotion::experiments {
namespace {

constexpr double kPixelsPerMetre = 1100.0;
constexpr double kMargin = 40.0;  // px around each figure
constexpr double kHeader = 70.0;  // px above the figures (title, labels)
constexpr double kFooter = 90.0;  // px below the ground (progress bar, legend)

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string escaped(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

struct Extent {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, z1 = -x0;
  void add(Point2 p) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    z1 = std::max(z1, p.z);
  }
};

Extent extent_of(const std::vector<StickMotion>& motions) {
  Extent e;
  for (const StickMotion& m : motions)
    for (const StickFrame& f : m.frames) {
      for (Point2 p : f.chain) e.add(p);
      for (Point2 p : {f.stance_heel, f.stance_toe, f.swing_heel, f.swing_toe, f.trunk_com})
        e.add(p);
      e.add({f.zmp, 0.0});
    }
  return e;
}

}  // namespace

std::string animated_svg(const std::vector<StickMotion>& motions, double slowdown) {
  const Extent e = extent_of(motions);
  const double panel = (e.x1 - e.x0) * kPixelsPerMetre + 2 * kMargin;
  const double ground = kHeader + kMargin + e.z1 * kPixelsPerMetre;
  const double width = std::max(panel * motions.size(), 820.0), height = ground + kFooter;
  auto X = [&](double x) { return px(kMargin + (x - e.x0) * kPixelsPerMetre); };
  auto Z = [&](double z) { return px(ground - z * kPixelsPerMetre); };
  auto points = [&](const std::vector<Point2>& ps) {
    std::string s;
    for (size_t i = 0; i < ps.size(); ++i) s += (i ? " " : "") + X(ps[i].x) + "," + Z(ps[i].z);
    return s;
  };
  // An animated polyline: the first key frame as its static points, then every key frame.
  auto polyline = [&](const StickMotion& m, const std::string& style, auto pick) {
    std::string values;
    for (size_t i = 0; i < m.frames.size(); ++i)
      values += (i ? ";" : "") + points(pick(m.frames[i]));
    return "    <polyline fill=\"none\" " + style + " points=\"" + points(pick(m.frames[0])) +
           "\">\n      <animate attributeName=\"points\" dur=\"" + px(m.duration * slowdown) +
           "s\" repeatCount=\"indefinite\" values=\"" + values + "\"/>\n    </polyline>\n";
  };
  auto circle = [&](const StickMotion& m, const std::string& style, double r, auto pick) {
    std::string cx, cz;
    for (size_t i = 0; i < m.frames.size(); ++i) {
      cx += (i ? ";" : "") + X(pick(m.frames[i]).x);
      cz += (i ? ";" : "") + Z(pick(m.frames[i]).z);
    }
    const std::string dur = "dur=\"" + px(m.duration * slowdown) + "s\" repeatCount=\"indefinite\"";
    const Point2 p0 = pick(m.frames[0]);
    return "    <circle r=\"" + px(r) + "\" " + style + " cx=\"" + X(p0.x) + "\" cy=\"" + Z(p0.z) +
           "\">\n      <animate attributeName=\"cx\" " + dur + " values=\"" + cx +
           "\"/>\n      <animate attributeName=\"cy\" " + dur + " values=\"" + cz +
           "\"/>\n    </circle>\n";
  };

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- written by `safeplan experiment stick`: the motions as animated stick figures (SMIL) "
       "-->\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << px(width)
    << "\" height=\"" << px(height) << "\" viewBox=\"0 0 " << px(width) << " " << px(height)
    << "\" font-family=\"sans-serif\">\n"
    << "  <title>Planned steps in the sagittal plane, animated</title>\n"
    << "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "  <text x=\"" << px(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
    << "The planned steps (stance-sole frame, x forward, z up), " << px(slowdown)
    << " times slower than real time</text>\n";
  for (size_t k = 0; k < motions.size(); ++k) {
    const StickMotion& m = motions[k];
    const double bar = panel - 2 * kMargin;
    const double offset = (width - panel * motions.size()) / 2 + k * panel;
    o << "  <g transform=\"translate(" << px(offset) << ",0)\">\n"
      << "    <text x=\"" << px(panel / 2) << "\" y=\"50\" text-anchor=\"middle\" font-size=\"14\">"
      << escaped(m.label) << "</text>\n"
      << "    <line x1=\"" << px(kMargin / 2) << "\" y1=\"" << Z(0) << "\" x2=\""
      << px(panel - kMargin / 2) << "\" y2=\"" << Z(0)
      << "\" stroke=\"#888888\" stroke-width=\"1.5\"/>\n"
      << "    <line x1=\"" << X(m.frames[0].stance_heel.x) << "\" y1=\"" << Z(0) << "\" x2=\""
      << X(m.frames[0].stance_toe.x) << "\" y2=\"" << Z(0)
      << "\" stroke=\"#444444\" stroke-width=\"6\"/>\n"
      << polyline(m, "stroke=\"#444444\" stroke-width=\"6\"",
                  [](const StickFrame& f) {
                    return std::vector<Point2>{f.swing_heel, f.swing_toe};
                  })
      << polyline(m, "stroke=\"#1f4e9c\" stroke-width=\"4\" stroke-linejoin=\"round\"",
                  [](const StickFrame& f) {
                    return std::vector<Point2>(f.chain.begin(), f.chain.begin() + f.hip + 1);
                  })
      << polyline(m, "stroke=\"#2ca02c\" stroke-width=\"4\" stroke-linejoin=\"round\"",
                  [](const StickFrame& f) {
                    return std::vector<Point2>(f.chain.begin() + f.hip, f.chain.end());
                  })
      << polyline(m, "stroke=\"#8c564b\" stroke-width=\"6\"",
                  [](const StickFrame& f) {
                    return std::vector<Point2>{f.trunk_base, f.trunk_com};
                  })
      << circle(m, "fill=\"#8c564b\"", 9, [](const StickFrame& f) { return f.trunk_com; })
      << circle(m, "fill=\"#d62728\"", 6,
                [](const StickFrame& f) {
                  return Point2{f.zmp, 0.0};
                })
      // The progress bar: the elapsed share of the step.
      << "    <rect x=\"" << px(kMargin) << "\" y=\"" << px(ground + 22) << "\" width=\"" << px(bar)
      << "\" height=\"8\" fill=\"none\" stroke=\"#999999\"/>\n"
      << "    <rect x=\"" << px(kMargin) << "\" y=\"" << px(ground + 22)
      << "\" width=\"0\" height=\"8\" fill=\"#1f4e9c\">\n      <animate attributeName=\"width\" "
         "dur=\""
      << px(m.duration * slowdown) << "s\" repeatCount=\"indefinite\" values=\"0;" << px(bar)
      << "\"/>\n    </rect>\n"
      << "    <text x=\"" << px(kMargin) << "\" y=\"" << px(ground + 46)
      << "\" font-size=\"12\">progress of the step: T = " << px(1000 * m.duration)
      << " ms, looping</text>\n"
      << "  </g>\n";
  }
  // The legend, one entry per drawn element, left to right: a mark MARK px wide, then its text
  // (about 7 px per character at 12 px).
  const double ly = height - 16;
  struct Entry {
    const char* colour;
    int stroke;     // 0: a dot
    double length;  // px
    std::string text;
  };
  const std::vector<Entry> legend = {
      {"#1f4e9c", 4, 24, "stance leg"}, {"#2ca02c", 4, 24, "swing leg"},
      {"#444444", 6, 24, "soles"},      {"#8c564b", 6, 24, "trunk to its centre of mass"},
      {"#d62728", 0, 12, "ZMP"},        {"#000000", 2, 0.1 * kPixelsPerMetre, "10 cm"}};
  double lx = 20;
  o << "  <g font-size=\"12\">\n";
  for (const Entry& e : legend) {
    o << "    ";
    if (e.stroke > 0)
      o << "<line x1=\"" << px(lx) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(lx + e.length)
        << "\" y2=\"" << px(ly - 4) << "\" stroke=\"" << e.colour << "\" stroke-width=\""
        << e.stroke << "\"/>";
    else
      o << "<circle cx=\"" << px(lx + e.length / 2) << "\" cy=\"" << px(ly - 4)
        << "\" r=\"6\" fill=\"" << e.colour << "\"/>";
    o << "<text x=\"" << px(lx + e.length + 6) << "\" y=\"" << px(ly) << "\">" << e.text
      << "</text>\n";
    lx += e.length + 6 + 7.0 * static_cast<double>(e.text.size()) + 18;
  }
  o << "  </g>\n</svg>\n";
  return o.str();
}

}  // namespace safemotion::experiments
