#pragma once

// A VAL II reader for the subset ValIITranslator writes (and a little more of the language's
// motion instructions), and the commands a program stands for. No robot dependency: the program
// runs on the simulated PUMA through framework/execution (valii_runner.h).
//   in:  VAL II text (`.PROGRAM name` ... `.END`), a file name for messages;
//   out: ValIIProgram (the statements with their FILE:LINE:COL), ValIICommands (the motions as
//        TCP poses in metres, the gripper commands, each with its statement);
//   errors: rpd::ParseError "FILE:LINE:COL: expected ...; got '...'" for anything outside the
//        subset (unknown instruction, a location used before its SET, a missing `.END`, text
//        after it, a number out of range).
// The subset (keywords case-insensitive, as in VAL II; one statement per line; `;` starts a
// comment anywhere on a line):
//   .PROGRAM name              the first statement; name: a letter, then letters, digits, '.'
//                              (at most 15 characters); an empty parameter list `()` is allowed
//   SET l = TRANS(x, y, z, o, a, t)
//                              location l: x, y, z in mm, o, a, t in degrees, Z-Y-Z Euler angles
//                              (R = Rz(o) Ry(a) Rz(t)), robot base frame; a location may be set
//                              again
//   MOVE l / MOVES l           joint-interpolated / straight-line motion to l
//   APPRO l, d / APPROS l, d   to l displaced by -d mm along l's tool z (above l when the tool
//                              points down)
//   DEPART d / DEPARTS d       from the current location, -d mm along its tool z
//   OPENI / CLOSEI             open / close the gripper, waiting for it (OPEN / CLOSE: the same,
//                              in this simulator: there is no motion to overlap them with)
//   SPEED s                    motion speed in percent of the nominal limits for the motions
//                              that follow (0 < s <= 100; 100 at the start)
//   .END                       the last statement; only blank lines and comments may follow

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace rpd::language {

struct ValIIStatement {
  enum class Kind {
    kSet,
    kMove,
    kMoves,
    kAppro,
    kAppros,
    kDepart,
    kDeparts,
    kOpen,
    kClose,
    kSpeed,
  };
  Kind kind = Kind::kMove;
  int line = 0;                          // 1-based
  int column = 0;                        // 1-based, of the keyword
  std::string location;                  // SET, MOVE(S), APPRO(S): the location's name
  double trans[6] = {0, 0, 0, 0, 0, 0};  // SET: x, y, z (mm), o, a, t (degrees)
  double value = 0.0;                    // APPRO(S), DEPART(S): distance (mm); SPEED: percent
  bool immediate = false;                // OPENI, CLOSEI
  std::string text;                      // the statement as written (without its comment)
};

struct ValIIProgram {
  std::string file;  // for messages
  std::string name;
  std::vector<ValIIStatement> statements;  // between .PROGRAM and .END
};

/// Parses `text`; `file` names it in messages. Throws rpd::ParseError.
ValIIProgram ParseValII(std::string_view text, std::string_view file);
/// Reads and parses a file (rpd::IoError when it cannot be read).
ValIIProgram LoadValII(const std::string& path);

/// One thing the robot does.
struct ValIICommand {
  enum class Kind { kJoint, kStraight, kOpen, kClose };
  Kind kind = Kind::kJoint;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  // motions: the target TCP pose, metres
  double speed = 100.0;                       // percent of the nominal motion limits (SPEED)
  bool depart = false;                        // a DEPART / DEPARTS (for naming the motion)
  const ValIIStatement* statement = nullptr;  // into the program
  /// "FILE:LINE:COL" of the statement.
  std::string Where(const ValIIProgram& program) const;
};

/// The commands of `program` in order, the robot starting at `X_WT_start` (DEPART is relative to
/// the location the previous motion went to, the start for the first). SET and SPEED produce no
/// command (SPEED sets `speed` of the following ones). The commands point into `program`.
std::vector<ValIICommand> ValIICommands(const ValIIProgram& program,
                                        const Eigen::Isometry3d& X_WT_start);

/// The rotation of VAL II's O, A, T (degrees): Rz(o) Ry(a) Rz(t).
Eigen::Quaterniond RotationFromValIIAngles(double o_deg, double a_deg, double t_deg);

}  // namespace rpd::language
