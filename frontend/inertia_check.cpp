#include "frontend/inertia_check.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "frontend/errors.hpp"

// Why lumping an impossible inertia can still give a sound model. The dynamics see each chain
// body's mass, centre of mass and inertia about it, never the links that body was lumped from.
// About its centre of mass, a (mass, inertia) pair belongs to some real rigid body exactly when
// the inertia is positive semi-definite with each principal moment at most the sum of the other
// two: then S = tr(I)/2 - I (the second moment of the mass) is positive semi-definite, and six
// point masses m/6 at +-sqrt(3 S_kk / m) along the principal axes have that mass, centre and
// inertia. So when every chain body passes inertia_defect(), the model is the dynamics of a robot
// that can exist, the one whose bodies have these figures, and what is certified holds for it;
// it differs from the URDF's own (impossible) description by the defect the warning reports, an
// error of the kind in every measured inertia. A chain body that is itself impossible is refused
// (no rigid body has its dynamics) unless the user accepts it. Bodies lumped from rigid bodies'
// inertias only need no check: those inertias, with the parallel-axis terms (a point mass's),
// form a convex cone, so their sum is a rigid body's inertia too.

namespace safemotion {
namespace {

constexpr const char* kRigidBody =
    "the inertia of a rigid body (positive semi-definite, its largest principal moment at most "
    "the sum of the other two)";

std::string fmt(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

bool accepted(const ChainOptions& options, const std::string& link) {
  return std::find(options.accept_inertia.begin(), options.accept_inertia.end(), link) !=
         options.accept_inertia.end();
}

/// Where the acceptance of LINK was written: the flag, or the model block of a file.
std::string acceptance(const ChainOptions& options, const std::string& link) {
  return options.locks_file.empty() ? "--accept-inertia " + link
                                    : "model.accept_inertia of " + options.locks_file;
}

/// How to accept LINK's inertia, for the hint of an error.
std::string how_to_accept(const ChainOptions& options, const std::string& link) {
  return options.locks_file.empty() ? "--accept-inertia " + link
                                    : "model.accept_inertia: [" + link + "] (in " +
                                          options.locks_file + ") or --accept-inertia " + link;
}

std::string element(const std::string& link) { return "link '" + link + "' <inertial>"; }

}  // namespace

std::array<double, 3> symmetric_eigenvalues(const Mat3<double>& m) {
  double a[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = 0.5 * (m(r, c) + m(c, r));
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // rotate columns p, q
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // rotate rows p, q
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::array<double, 3> ev = {a[0][0], a[1][1], a[2][2]};
  std::sort(ev.begin(), ev.end());
  return ev;
}

std::string inertia_defect(const Mat3<double>& inertia) {
  const auto ev = symmetric_eigenvalues(inertia);
  const double tol = 1e-9 * std::max({std::fabs(ev[0]), std::fabs(ev[2]), 1e-300});
  const std::string moments =
      "principal moments " + fmt(ev[0]) + ", " + fmt(ev[1]) + ", " + fmt(ev[2]);
  if (ev[0] < -tol) return moments + ": one is negative (not positive semi-definite)";
  const double others = ev[0] + ev[1];
  if (ev[2] <= others + tol) return "";
  const std::string by =
      others > 0.0 ? " by " + fmt(100.0 * (ev[2] - others) / others, 2) + "%" : "";
  return moments + ": the largest exceeds the sum of the other two" + by +
         " (the triangle inequality)";
}

void check_inertias(const std::vector<DefectiveInertia>& defective, const std::string& urdf_path,
                    const ChainOptions& options, Model& model) {
  std::set<std::string> defective_links;
  for (const DefectiveInertia& d : defective) {
    defective_links.insert(d.link);
    const std::string body_link = model.bodies[d.body].links.front();
    const std::string body_defect = inertia_defect(model.bodies[d.body].inertia_com);
    const std::string said = urdf_path + ": " + element(d.link) + ": " + d.defect;
    const std::string body_too = body_defect.empty()
                                     ? ""
                                     : "; the chain body of link '" + body_link +
                                           "' it is lumped into is no rigid body either (" +
                                           body_defect + ")";
    if (accepted(options, d.link)) {
      model.warnings.push_back(said + "; used as given (" + acceptance(options, d.link) + ")" +
                               body_too);
    } else if (d.on_chain) {
      const std::string fix = d.defect.find("negative") != std::string::npos
                                  ? "check the signs of ixx, iyy, izz and the size of the "
                                    "products; "
                                  : "";
      throw UserError(describe(urdf_path, element(d.link), kRigidBody, d.defect,
                               fix + "the link is on the chain from '" + options.root + "' to '" +
                                   options.tip + "' (off it, it would be lumped with a warning); " +
                                   how_to_accept(options, d.link) + " uses it as given"));
    } else if (!body_defect.empty()) {
      // Accepting another link of the same body does not accept this one: each impossible
      // inertia that makes a chain body impossible is accepted by name, or refused.
      throw UserError(describe(
          urdf_path, element(d.link), kRigidBody,
          d.defect + "; lumped off the chain into the body of link '" + body_link +
              "', it makes that body's inertia impossible too (" + body_defect + ")",
          "fix the link's inertia; " + how_to_accept(options, d.link) + " uses it as given"));
    } else {
      const std::string lumped = "; off the chain: lumped as given into the chain body of link '";
      model.warnings.push_back(said + lumped + body_link + "'" + body_too);
    }
  }
  std::set<std::string> told;
  for (const std::string& link : options.accept_inertia)
    if (!defective_links.count(link) && told.insert(link).second)
      model.warnings.push_back(urdf_path + ": " + element(link) +
                               ": a rigid body's inertia (or no mass): " +
                               acceptance(options, link) + " has nothing to accept");
}

}  // namespace safemotion
