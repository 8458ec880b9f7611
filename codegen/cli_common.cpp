#include "codegen/cli_common.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(value);
}

}  // namespace

void ChainArgs::add_to(CLI::App& command) {
  command.add_option("URDF", urdf, "robot description (URDF file)")->required();
  command
      .add_option("--root", root, "root link of the chain (the stance sole, fixed to the ground)")
      ->required();
  command.add_option("--tip", tip, "tip link of the chain (the swing sole)")->required();
  command.add_option("--plane", plane, "keep only the chain joints whose axis is the root y axis")
      ->check(CLI::IsMember({"sagittal"}));
  command.add_option("--lock", locks, "lock a joint at a value: JOINT=RAD (or metres); repeatable");
  command.add_option(
      "--frame", frames,
      "add a frame (a massless link on a fixed joint) usable as --root or --tip: "
      "NAME=PARENT:X,Y,Z[:ROLL,PITCH,YAW], metres and radians in PARENT's frame "
      "(a link or another --frame, in any order), as a problem file's frames: block; "
      "repeatable");
  command.add_flag("--allow-out-of-range-locks", allow_out_of_range_locks,
                   "hold joints outside their URDF <limit> range (a posture the robot cannot "
                   "take); refused otherwise");
  command
      .add_option("--accept-inertia", accept_inertia,
                  "use LINK's inertia as given although no rigid body has it (refused on the "
                  "chain otherwise; off the chain it is lumped with a warning); repeatable")
      ->type_name("LINK");
}

ChainOptions ChainArgs::options() const {
  ChainOptions o;
  o.root = root;
  o.tip = tip;
  o.sagittal = plane == "sagittal";
  o.allow_out_of_range_locks = allow_out_of_range_locks;
  o.accept_inertia = accept_inertia;
  for (const std::string& lock : locks) {
    const size_t eq = lock.find('=');
    double value = 0.0;
    if (eq == std::string::npos || eq == 0 || !parse_number(lock.substr(eq + 1), value))
      throw UserError("--lock '" + lock +
                      "': expected JOINT=VALUE with a finite number, e.g. --lock l_hip_roll=0.1");
    o.locks.emplace_back(lock.substr(0, eq), value);
  }
  for (const std::string& frame : frames) o.frames.push_back(parse_frame_flag(frame));
  return o;
}

FrameSpec parse_frame_flag(const std::string& text) {
  const std::string form =
      "NAME=PARENT:X,Y,Z[:ROLL,PITCH,YAW] (metres, radians), e.g. --frame "
      "l_sole=l_ankle:0.04,0,-0.07";
  const std::string usage = "expected " + form;
  const size_t eq = text.find('=');
  const size_t last = text.rfind(':');
  if (eq == std::string::npos || eq == 0 || last == std::string::npos || last < eq)
    throw UserError("--frame '" + text + "': " + usage);
  FrameSpec f;
  f.name = text.substr(0, eq);
  const std::string flag = "--frame " + f.name;
  auto triple = [&](const std::string& s, const char* what) {
    const std::vector<double> v = parse_number_list(s, flag + " " + what);
    if (v.size() != 3)
      throw UserError(flag + " " + what + ": expected 3 numbers, got " + std::to_string(v.size()) +
                      " in '" + s + "'; hint: " + form);
    return std::array<double, 3>{v[0], v[1], v[2]};
  };
  // The numbers are the one or two last ':' fields (a link name may itself contain ':'): the
  // field before the last is the xyz when it is a list of numbers.
  std::string parent = text.substr(eq + 1, last - eq - 1);
  const std::string tail = text.substr(last + 1);
  const size_t before = parent.rfind(':');
  bool with_rpy = false;
  if (before != std::string::npos) {
    try {
      parse_number_list(parent.substr(before + 1), flag);
      with_rpy = true;
    } catch (const UserError&) {
      // not numbers: a ':' inside the parent's name
    }
  }
  if (with_rpy) {
    f.xyz = triple(parent.substr(before + 1), "xyz");
    f.rpy = triple(tail, "rpy");
    parent.erase(before);
  } else {
    f.xyz = triple(tail, "xyz");
  }
  if (parent.empty()) throw UserError("--frame '" + text + "': " + usage + " (no PARENT)");
  f.parent = parent;
  return f;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v = 0.0;
    if (!parse_number(item, v))
      throw UserError(flag + ": expected comma-separated finite numbers, got '" + item + "' in '" +
                      text + "'");
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int run_guarded(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UserError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error: " << e.what()
              << "\nThis is a bug in safemotion; please report it.\n";
    return 3;
  }
}

int parse_command_line(CLI::App& app, int argc, char** argv) {
  if (argc > 1 && argv[1][0] != '-' && !app.get_subcommands({}).empty()) {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << app.get_name() << ": error: unknown command '" << argv[1]
                << "'; expected one of " << known << "\nRun '" << app.get_name()
                << " --help' for usage.\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\nRun '" << app.get_name()
              << " --help' for usage.\n";
    return 2;
  }
  return -1;
}

}  // namespace safemotion
