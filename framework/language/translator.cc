#include "framework/language/translator.h"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/text_format.h"

namespace rpd::language {

Eigen::Quaterniond ToolDownOrientation() {
  return Eigen::Quaterniond(0.0, 0.0, 1.0, 0.0);  // w, x, y, z: a half turn about y
}

namespace {

const Frame& DestinationFrame(const BasicOperation& bo, size_t index) {
  if (bo.destination.kind() != Term::Kind::kFrame) {
    throw rpd::DataError(fmt::format(
        "translate: BO {} ({}): expected a frame as destination; got '{}' (instantiate the "
        "program first)",
        index + 1, trace::BoName(bo.kind), FormatTerm(bo.destination)));
  }
  return bo.destination.frame();
}

Eigen::Quaterniond OrientationOf(const Frame& f, const TranslationOptions& options) {
  return f.q_WT ? f.q_WT->normalized() : options.default_q_WT;
}

// h > 0 when `upper` lies straight above `lower` (same x, y within tolerance, same orientation)
// and the tool points down there, so that VAL II's tool-z offsets (APPRO, DEPARTS) reach it
std::optional<double> HeightAbove(const Frame& upper, const Frame& lower,
                                  const TranslationOptions& options) {
  const Eigen::Vector3d tool_z = OrientationOf(lower, options) * Eigen::Vector3d::UnitZ();
  if (tool_z.dot(-Eigen::Vector3d::UnitZ()) < std::cos(kOrientationTolerance)) return std::nullopt;
  const Eigen::Vector3d d = upper.p_WT - lower.p_WT;
  if (std::hypot(d.x(), d.y()) > kPositionTolerance || d.z() <= kPositionTolerance) {
    return std::nullopt;
  }
  const bool same_orientation =
      upper.q_WT.has_value() == lower.q_WT.has_value() &&
      (!upper.q_WT || upper.q_WT->angularDistance(*lower.q_WT) <= kOrientationTolerance);
  if (!same_orientation) return std::nullopt;
  return d.z();
}

std::string Fixed(double x) {
  std::string s = fmt::format("{:.3f}", x);
  if (s == "-0.000") s = "0.000";
  return s;
}

void CheckValIIName(std::string_view name) {
  bool ok = !name.empty() && name.size() <= 15 &&
            ((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= 'A' && name[0] <= 'Z'));
  for (char c : name) {
    ok = ok &&
         ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.');
  }
  if (!ok) {
    throw rpd::ConfigError(fmt::format(
        "VAL II program name: expected a letter followed by at most 14 letters, digits or '.'; "
        "got '{}'",
        name));
  }
}

// a number rounded to an integer, never "-0"
std::string Rounded(double x) {
  std::string s = fmt::format("{:.0f}", x);
  if (s == "-0") s = "0";
  return s;
}

// a term for a comment: frames and positions rounded (mm, degrees), anything else as the text
// format prints it
std::string CommentTerm(const Term& t) {
  if (t.kind() == Term::Kind::kFrame) {
    const Frame& f = t.frame();
    std::string out = fmt::format("({},{},{}", Rounded(f.p_WT.x() * 1000.0),
                                  Rounded(f.p_WT.y() * 1000.0), Rounded(f.p_WT.z() * 1000.0));
    if (f.q_WT) {
      const Eigen::Vector3d oat = ValIIAnglesFromRotation(*f.q_WT) * 180.0 / M_PI;
      out += fmt::format(",{},{},{}", Rounded(oat.x()), Rounded(oat.y()), Rounded(oat.z()));
    }
    out += ")";
    return out;
  }
  if (t.kind() == Term::Kind::kPosition) {
    return fmt::format("({} {} {})", Rounded(t.position().x() * 1000.0),
                       Rounded(t.position().y() * 1000.0), Rounded(t.position().z() * 1000.0));
  }
  return FormatTerm(t);
}

// a BO as the seed's Figure 8 prints it: transfer((220,92,378),(220,223,402)),
// grip((220,223,429),(2692)); the object of a grip/ungrip by name (its selection condition left
// out: the program is instantiated)
std::string CommentOf(const BasicOperation& bo) {
  std::string out(BoName(bo.kind));
  out += "(";
  if (bo.is_motion()) {
    out += fmt::format("{},{}", CommentTerm(bo.source), CommentTerm(bo.destination));
  } else {
    std::vector<std::string> parts;
    if (bo.object) parts.push_back(CommentTerm(*bo.object));
    if (bo.frame) parts.push_back(CommentTerm(*bo.frame));
    if (bo.width_counts) parts.push_back(fmt::format("({})", Rounded(*bo.width_counts)));
    out += fmt::format("{}", fmt::join(parts, ","));
  }
  out += ")";
  return out;
}

}  // namespace

Eigen::Vector3d ValIIAnglesFromRotation(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double sin_a = std::hypot(R(2, 0), R(2, 1));
  const double a = std::atan2(sin_a, R(2, 2));
  if (sin_a > 1e-9) {
    return {std::atan2(R(1, 2), R(0, 2)), a, std::atan2(R(2, 1), -R(2, 0))};
  }
  if (R(2, 2) > 0) return {0.0, 0.0, std::atan2(R(1, 0), R(0, 0))};
  return {0.0, M_PI, std::atan2(R(1, 0), -R(0, 0))};
}

std::vector<RobotCommand> ToCommands(const Program& program, const TranslationOptions& options) {
  std::vector<RobotCommand> out;
  out.reserve(program.size());
  for (size_t i = 0; i < program.size(); ++i) {
    const BasicOperation& bo = program[i];
    RobotCommand c;
    switch (bo.kind) {
      case trace::BoKind::kTransfer:
      case trace::BoKind::kApproach:
      case trace::BoKind::kDepart: {
        const Frame& f = DestinationFrame(bo, i);
        c.kind = bo.kind == trace::BoKind::kTransfer ? RobotCommand::Kind::kMoveJoint
                                                     : RobotCommand::Kind::kMoveLinear;
        c.p_WT = f.p_WT;
        c.q_WT = OrientationOf(f, options);
        break;
      }
      case trace::BoKind::kGrip:
        c.kind = RobotCommand::Kind::kCloseGripper;
        c.width_counts = bo.width_counts;
        break;
      case trace::BoKind::kUngrip:
        c.kind = RobotCommand::Kind::kOpenGripper;
        break;
    }
    out.push_back(c);
  }
  return out;
}

std::string ValIITranslator::Translate(const Program& program,
                                       std::string_view program_name) const {
  CheckValIIName(program_name);
  std::vector<Frame> locations;
  auto location = [&](const Frame& f) {
    for (size_t k = 0; k < locations.size(); ++k) {
      if (TermsMatch(Term::FrameTerm(locations[k]), Term::FrameTerm(f))) {
        return fmt::format("l{}", k + 1);
      }
    }
    locations.push_back(f);
    return fmt::format("l{}", locations.size());
  };

  std::vector<std::string> body;
  for (size_t i = 0; i < program.size(); ++i) {
    const BasicOperation& bo = program[i];
    body.push_back(fmt::format("    ; {} {}", i + 1, CommentOf(bo)));
    switch (bo.kind) {
      case trace::BoKind::kTransfer: {
        const Frame& d = DestinationFrame(bo, i);
        // transfer to a point straight above the next approach's goal: APPRO the goal
        if (i + 1 < program.size() && program[i + 1].kind == trace::BoKind::kApproach &&
            program[i + 1].source.kind() == Term::Kind::kFrame &&
            TermsMatch(program[i + 1].source, bo.destination)) {
          const Frame& goal = DestinationFrame(program[i + 1], i + 1);
          if (auto h = HeightAbove(d, goal, options_)) {
            body.push_back(fmt::format("    APPRO {}, {}", location(goal), Fixed(*h * 1000.0)));
            break;
          }
        }
        body.push_back(fmt::format("    MOVE {}", location(d)));
        break;
      }
      case trace::BoKind::kApproach:
        body.push_back(fmt::format("    MOVES {}", location(DestinationFrame(bo, i))));
        break;
      case trace::BoKind::kDepart: {
        const Frame& d = DestinationFrame(bo, i);
        if (bo.source.kind() == Term::Kind::kFrame) {
          if (auto h = HeightAbove(d, bo.source.frame(), options_)) {
            body.push_back(fmt::format("    DEPARTS {}", Fixed(*h * 1000.0)));
            break;
          }
        }
        body.push_back(fmt::format("    MOVES {}", location(d)));
        break;
      }
      case trace::BoKind::kGrip:
        body.push_back("    CLOSEI");
        break;
      case trace::BoKind::kUngrip:
        body.push_back("    OPENI");
        break;
    }
  }

  std::string out = fmt::format(".PROGRAM {}\n", program_name);
  out += fmt::format("    ; generated by rpd from {} basic operations\n", program.size());
  out += "    ; locations: x, y, z in mm, O, A, T in degrees, robot base frame\n";
  for (size_t k = 0; k < locations.size(); ++k) {
    const Frame& f = locations[k];
    const Eigen::Vector3d oat = ValIIAnglesFromRotation(OrientationOf(f, options_)) * 180.0 / M_PI;
    out += fmt::format("    SET l{} = TRANS({}, {}, {}, {}, {}, {})\n", k + 1,
                       Fixed(f.p_WT.x() * 1000.0), Fixed(f.p_WT.y() * 1000.0),
                       Fixed(f.p_WT.z() * 1000.0), Fixed(oat.x()), Fixed(oat.y()), Fixed(oat.z()));
  }
  for (const auto& line : body) out += line + "\n";
  out += ".END\n";
  return out;
}

std::string CommandListTranslator::Translate(const Program& program,
                                             std::string_view program_name) const {
  std::string out = fmt::format("# commands {}\n", program_name);
  for (const RobotCommand& c : ToCommands(program, options_)) {
    switch (c.kind) {
      case RobotCommand::Kind::kMoveJoint:
      case RobotCommand::Kind::kMoveLinear:
        out += fmt::format("{} ({},{},{}) ({},{},{},{})\n",
                           c.kind == RobotCommand::Kind::kMoveJoint ? "move_joint" : "move_linear",
                           FormatMillimetres(c.p_WT.x()), FormatMillimetres(c.p_WT.y()),
                           FormatMillimetres(c.p_WT.z()), FormatNumber(c.q_WT.w()),
                           FormatNumber(c.q_WT.x()), FormatNumber(c.q_WT.y()),
                           FormatNumber(c.q_WT.z()));
        break;
      case RobotCommand::Kind::kCloseGripper:
        out += c.width_counts ? fmt::format("close {}\n", FormatNumber(*c.width_counts))
                              : std::string("close\n");
        break;
      case RobotCommand::Kind::kOpenGripper:
        out += "open\n";
        break;
    }
  }
  return out;
}

std::vector<std::string> TranslatorNames() { return {"commands", "val2"}; }

std::unique_ptr<ProgramTranslator> MakeTranslator(std::string_view language,
                                                  const TranslationOptions& options) {
  if (language == "val2") return std::make_unique<ValIITranslator>(options);
  if (language == "commands") return std::make_unique<CommandListTranslator>(options);
  throw rpd::ConfigError(
      fmt::format("translator: expected one of [commands, val2]; got '{}'", language));
}

}  // namespace rpd::language
