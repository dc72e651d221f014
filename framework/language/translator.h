#pragma once

// Translators from an instantiated BO program (a flat list of BOs with concrete frames) to robot
// languages, and to a neutral command list for the simulator (seed section 3.3: "only the module
// performing the transformation from the planning BOs to the desired language has to be added").
// Adding a robot language means adding one ProgramTranslator subclass (and a name in
// MakeTranslator).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/language/operator.h"

namespace rpd::language {

/// The tool pointing down (world -z): a half turn about the world y axis. In VAL II's O, A, T
/// (Z-Y-Z Euler angles) it is (0°, 180°, 0°).
Eigen::Quaterniond ToolDownOrientation();

struct TranslationOptions {
  /// Orientation used for frames that carry none (the seed's motions are translational).
  Eigen::Quaterniond default_q_WT = ToolDownOrientation();
};

/// One command of the neutral command list.
struct RobotCommand {
  enum class Kind { kMoveJoint, kMoveLinear, kOpenGripper, kCloseGripper };
  Kind kind = Kind::kMoveJoint;
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();            // moves: target TCP position, metres
  Eigen::Quaterniond q_WT = Eigen::Quaterniond::Identity();  // moves: target TCP orientation
  std::optional<double> width_counts;  // close: the demonstrated encoder reading, if known
};

/// transfer -> kMoveJoint to the destination; approach, depart -> kMoveLinear to the destination;
/// grip -> kCloseGripper; ungrip -> kOpenGripper. Throws rpd::DataError (naming the BO's index)
/// when a motion's destination is not a frame.
std::vector<RobotCommand> ToCommands(const Program& program,
                                     const TranslationOptions& options = {});

/// Turns a program into the text of one robot language.
class ProgramTranslator {
 public:
  virtual ~ProgramTranslator() = default;
  /// The name used by MakeTranslator ("val2", "commands").
  virtual std::string language() const = 0;
  /// File name extension of the output, with the dot (".v2").
  virtual std::string extension() const = 0;
  /// The program text. Throws rpd::DataError when the program is not instantiated (a motion
  /// without frames) and rpd::ConfigError when `program_name` is not valid in the language.
  virtual std::string Translate(const Program& program, std::string_view program_name) const = 0;
};

/// VAL II (Unimation PUMA controllers). Output: `.PROGRAM name`, comment lines `; ...`, one
/// `SET lN = TRANS(x, y, z, o, a, t)` per distinct location (millimetres, degrees, robot base
/// frame, Z-Y-Z Euler angles O, A, T), then the motions and `.END`:
///   transfer(s,a) followed by approach(a,g) with a straight above g by h: `APPRO lg, h` then
///   `MOVES lg`; any other transfer: `MOVE ld`; approach: `MOVES ld`; depart(s,d) with d straight
///   above s by h: `DEPARTS h`, otherwise `MOVES ld`; grip: `CLOSEI`; ungrip: `OPENI`.
/// Each BO is preceded by a comment that prints it as the seed's Figure 8 does: positions in whole
/// millimetres, a frame's orientation (when it has one) as O, A, T in whole degrees, grip widths
/// in whole encoder counts, objects by name: `; 3 grip(cyl1,(220,223,429,0,180,30),(2692))`.
class ValIITranslator : public ProgramTranslator {
 public:
  explicit ValIITranslator(TranslationOptions options = {}) : options_(options) {}
  std::string language() const override { return "val2"; }
  std::string extension() const override { return ".v2"; }
  std::string Translate(const Program& program, std::string_view program_name) const override;

 private:
  TranslationOptions options_;
};

/// The neutral command list as text, one command per line:
/// `move_joint (x,y,z) (qw,qx,qy,qz)`, `move_linear ...` (millimetres), `close [width_counts]`,
/// `open`; the first line is `# commands NAME`.
class CommandListTranslator : public ProgramTranslator {
 public:
  explicit CommandListTranslator(TranslationOptions options = {}) : options_(options) {}
  std::string language() const override { return "commands"; }
  std::string extension() const override { return ".cmd"; }
  std::string Translate(const Program& program, std::string_view program_name) const override;

 private:
  TranslationOptions options_;
};

/// Names accepted by MakeTranslator, sorted.
std::vector<std::string> TranslatorNames();
/// "val2" or "commands"; throws rpd::ConfigError listing the valid names otherwise.
std::unique_ptr<ProgramTranslator> MakeTranslator(std::string_view language,
                                                  const TranslationOptions& options = {});

/// Z-Y-Z Euler angles (O, A, T) of a rotation, radians, as VAL II uses them: R = Rz(O) Ry(A)
/// Rz(T); at the singularities (A = 0 or 180°) O is set to 0.
Eigen::Vector3d ValIIAnglesFromRotation(const Eigen::Quaterniond& q);

}  // namespace rpd::language
