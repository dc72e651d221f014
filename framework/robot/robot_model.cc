#include "framework/robot/robot_model.h"

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/text_position.h"
#include "framework/robot/inverse_kinematics.h"

namespace rpd::robot {

double GripperParams::CountsFromWidth(double width) const {
  return std::round(counts_offset + counts_per_metre * width);
}

double GripperParams::WidthFromCounts(double counts) const {
  return (counts - counts_offset) / counts_per_metre;
}

namespace {

struct Where {
  int row = 0;
  int col = 0;
};

class Loader {
 public:
  explicit Loader(std::string file) : file_(std::move(file)) {}

  RobotModel Load(const std::string& xml) {
    CheckXml(xml);
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    if (!model) {
      throw ParseError(
          fmt::format("{}: urdfdom rejected the description (its reason is printed above)", file_));
    }
    RobotModel out;
    out.name = model->getName();
    out.source = file_;
    BuildChain(*model, &out);
    return out;
  }

 private:
  std::string At(const TiXmlElement* e) const {
    return e ? FormatLocation(file_, e->Row(), e->Column()) : file_;
  }
  std::string AtJoint(const std::string& name) const {
    auto it = joint_where_.find(name);
    return it == joint_where_.end() ? file_ : FormatLocation(file_, it->second.row, it->second.col);
  }
  std::string AtLink(const std::string& name) const {
    auto it = link_where_.find(name);
    return it == link_where_.end() ? file_ : FormatLocation(file_, it->second.row, it->second.col);
  }

  // file:line:col just past the last character of xml (columns count bytes from 1, as TinyXML's)
  std::string EndOfFile(const std::string& xml) const {
    const auto [line, column] = core::LineColumnAt(xml, xml.size());
    return FormatLocation(file_, line, column);
  }

  static double ParseNumber(const std::string& where, const std::string& what, const char* text) {
    std::istringstream in(text);
    double v = 0.0;
    in >> v;
    if (in.fail() || !in.eof()) {
      throw ParseError(fmt::format("{}: {}: expected a number; got '{}'", where, what, text));
    }
    return v;
  }

  // the pre-check: everything urdfdom would reject (or silently default), with positions
  void CheckXml(const std::string& text) {
    // XML reads a lone carriage return as a line end, which TinyXML counts as a line and rpd's
    // positions do not: as a space (what XML makes of a line end in an attribute value) the rows
    // and columns TinyXML names are rpd's
    std::string xml = text;
    for (std::size_t i = 0; i < xml.size(); ++i) {
      if (xml[i] == '\r' && (i + 1 == xml.size() || xml[i + 1] != '\n')) xml[i] = ' ';
    }
    TiXmlDocument doc;
    // byte columns, as every rpd message has them: tabs count one, and no UTF-8 decoding (a
    // malformed multi-byte sequence made TinyXML step over a line end and name a column past it)
    doc.SetTabSize(1);
    doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_LEGACY);
    if (doc.Error()) {
      // TinyXML gives no position when the text ends inside a comment, a tag or an attribute
      // value (a truncated file): name the end of the file
      if (doc.ErrorRow() <= 0) {
        throw ParseError(fmt::format("{}: malformed XML: unexpected end of file (truncated?): {}",
                                     EndOfFile(xml), doc.ErrorDesc()));
      }
      throw ParseError(fmt::format("{}: malformed XML: {}",
                                   FormatLocation(file_, doc.ErrorRow(), doc.ErrorCol()),
                                   doc.ErrorDesc()));
    }
    const TiXmlElement* robot = doc.RootElement();
    if (!robot) {
      throw ParseError(fmt::format("{}: no <robot> element before the end of the file (truncated?)",
                                   EndOfFile(xml)));
    }
    if (std::string(robot->Value()) != "robot") {
      throw ParseError(
          fmt::format("{}: expected a <robot> root element; got <{}>", At(robot), robot->Value()));
    }
    if (!robot->Attribute("name")) {
      throw ParseError(fmt::format("{}: <robot> lacks the 'name' attribute", At(robot)));
    }
    for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
         e = e->NextSiblingElement("link")) {
      const char* name = e->Attribute("name");
      if (!name) throw ParseError(fmt::format("{}: <link> lacks the 'name' attribute", At(e)));
      if (links_.count(name))
        throw ParseError(fmt::format("{}: link '{}' defined twice", At(e), name));
      links_[name] = e;
      link_where_[name] = {e->Row(), e->Column()};
      if (const TiXmlElement* in = e->FirstChildElement("inertial")) {
        if (!in->FirstChildElement("mass") || !in->FirstChildElement("mass")->Attribute("value")) {
          throw ParseError(
              fmt::format("{}: link '{}': <inertial> lacks <mass value=...>", At(in), name));
        }
        const TiXmlElement* inertia = in->FirstChildElement("inertia");
        if (!inertia) {
          throw ParseError(fmt::format("{}: link '{}': <inertial> lacks <inertia>", At(in), name));
        }
        for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
          const char* v = inertia->Attribute(key);
          if (!v) {
            throw ParseError(
                fmt::format("{}: link '{}': <inertia> lacks '{}'", At(inertia), name, key));
          }
          ParseNumber(At(inertia), fmt::format("link '{}': <inertia> {}", name, key), v);
        }
        ParseNumber(At(in), fmt::format("link '{}': <mass> value", name),
                    in->FirstChildElement("mass")->Attribute("value"));
      }
    }
    std::set<std::string> children;
    for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint")) {
      const char* name = e->Attribute("name");
      if (!name) throw ParseError(fmt::format("{}: <joint> lacks the 'name' attribute", At(e)));
      if (joint_where_.count(name)) {
        throw ParseError(fmt::format("{}: joint '{}' defined twice", At(e), name));
      }
      joint_where_[name] = {e->Row(), e->Column()};
      const char* type_c = e->Attribute("type");
      if (!type_c)
        throw ParseError(fmt::format("{}: joint '{}': lacks the 'type' attribute", At(e), name));
      const std::string type = type_c;
      if (type == "floating" || type == "planar") {
        throw ParseError(
            fmt::format("{}: joint '{}': unsupported joint type '{}' (expected revolute, "
                        "continuous, prismatic or "
                        "fixed)",
                        At(e), name, type));
      }
      if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
        throw ParseError(fmt::format(
            "{}: joint '{}': unknown joint type '{}' (expected revolute, continuous, prismatic or "
            "fixed)",
            At(e), name, type));
      }
      for (const char* tag : {"parent", "child"}) {
        const TiXmlElement* p = e->FirstChildElement(tag);
        if (!p || !p->Attribute("link")) {
          throw ParseError(fmt::format("{}: joint '{}': missing <{} link=...>", At(e), name, tag));
        }
        if (!links_.count(p->Attribute("link"))) {
          throw ParseError(fmt::format("{}: joint '{}': {} link '{}' is not defined", At(p), name,
                                       tag, p->Attribute("link")));
        }
      }
      const std::string child = e->FirstChildElement("child")->Attribute("link");
      if (!children.insert(child).second) {
        throw DataError(fmt::format("{}: joint '{}': link '{}' already has a parent joint", At(e),
                                    name, child));
      }
      if (type == "revolute" || type == "prismatic") {
        const TiXmlElement* limit = e->FirstChildElement("limit");
        if (!limit) throw ParseError(fmt::format("{}: joint '{}': missing <limit>", At(e), name));
        for (const char* key : {"lower", "upper"}) {
          const char* v = limit->Attribute(key);
          if (!v) {
            throw ParseError(
                fmt::format("{}: joint '{}': <limit> lacks '{}'", At(limit), name, key));
          }
          ParseNumber(At(limit), fmt::format("joint '{}': <limit> {}", name, key), v);
        }
      }
      if (const TiXmlElement* limit = e->FirstChildElement("limit")) {
        // URDF requires both; urdfdom rejects a limit without them
        for (const char* key : {"effort", "velocity"}) {
          const char* v = limit->Attribute(key);
          if (!v) {
            throw ParseError(
                fmt::format("{}: joint '{}': <limit> lacks '{}'", At(limit), name, key));
          }
          ParseNumber(At(limit), fmt::format("joint '{}': <limit> {}", name, key), v);
        }
      }
      if (type != "fixed") {
        const TiXmlElement* child_link = links_.at(child);
        if (!child_link->FirstChildElement("inertial")) {
          moving_links_without_inertial_.push_back(child);
        }
      }
    }
    // rpd extensions
    if (const TiXmlElement* tool = robot->FirstChildElement("rpd:tool")) {
      const char* link = tool->Attribute("link");
      if (!link || !links_.count(link)) {
        throw ParseError(
            fmt::format("{}: <rpd:tool> needs link=\"...\" naming a defined link", At(tool)));
      }
      tool_link_ = link;
    }
    if (const TiXmlElement* ik = robot->FirstChildElement("rpd:ik")) {
      const char* solver = ik->Attribute("solver");
      const std::string s = solver ? solver : "";
      if (s != "auto" && s != "closed_form" && s != "numeric") {
        throw ParseError(fmt::format(
            "{}: <rpd:ik> solver: expected one of [auto, closed_form, numeric]; got '{}'", At(ik),
            s));
      }
      ik_solver_ = s;
      ik_where_ = At(ik);
    }
    if (const TiXmlElement* home = robot->FirstChildElement("rpd:home")) {
      home_where_ = At(home);
      if (home->NextSiblingElement("rpd:home")) {
        throw ParseError(fmt::format("{}: <rpd:home>: expected one; got a second at {}",
                                     home_where_, At(home->NextSiblingElement("rpd:home"))));
      }
      for (const TiXmlAttribute* a = home->FirstAttribute(); a != nullptr; a = a->Next()) {
        if (std::string(a->Name()) != "q") {
          throw ParseError(fmt::format("{}: <rpd:home>: unknown attribute '{}' (expected q)",
                                       home_where_, a->Name()));
        }
      }
      const char* q = home->Attribute("q");
      if (!q) {
        throw ParseError(fmt::format(
            "{}: <rpd:home> needs q=\"...\" (one value per joint of the chain)", home_where_));
      }
      std::istringstream in(q);
      std::string token;
      std::vector<double> values;
      while (in >> token) {
        values.push_back(ParseNumber(home_where_, "<rpd:home> q", token.c_str()));
      }
      home_q_ = values;
    }
    if (const TiXmlElement* g = robot->FirstChildElement("rpd:gripper")) {
      GripperParams p;
      const std::string where = At(g);
      auto number = [&](const char* key, double* out) {
        if (const char* v = g->Attribute(key)) {
          *out = ParseNumber(where, fmt::format("<rpd:gripper> {}", key), v);
        }
      };
      number("max_width", &p.max_width);
      number("min_width", &p.min_width);
      number("speed", &p.speed);
      number("counts_offset", &p.counts_offset);
      number("counts_per_metre", &p.counts_per_metre);
      number("finger_length", &p.finger_length);
      number("finger_depth", &p.finger_depth);
      if (const char* axis = g->Attribute("closing_axis")) {
        std::istringstream in(axis);
        in >> p.closing_axis_T.x() >> p.closing_axis_T.y() >> p.closing_axis_T.z();
        if (in.fail() || p.closing_axis_T.norm() < 1e-9) {
          throw ParseError(
              fmt::format("{}: <rpd:gripper> closing_axis: expected three numbers, "
                          "not all zero; got '{}'",
                          where, axis));
        }
        p.closing_axis_T.normalize();
      }
      if (const char* jaws = g->Attribute("jaw_joints")) {
        std::istringstream in(jaws);
        std::string name;
        while (in >> name) {
          if (!joint_where_.count(name)) {
            throw ParseError(fmt::format("{}: <rpd:gripper> jaw_joints: joint '{}' is not defined",
                                         where, name));
          }
          p.jaw_joints.push_back(name);
        }
      }
      if (!(p.min_width >= 0.0 && p.max_width > p.min_width && p.speed > 0.0 &&
            p.counts_per_metre != 0.0 && p.finger_length > 0.0 && p.finger_depth > 0.0)) {
        throw DataError(
            fmt::format("{}: <rpd:gripper>: expected 0 <= min_width < max_width, speed > 0, "
                        "counts_per_metre != 0 "
                        "and positive finger sizes",
                        where));
      }
      gripper_ = p;
    }
    links_.clear();  // the elements die with `doc`
  }

  static Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
    double x = 0, y = 0, z = 0, w = 1;
    pose.rotation.getQuaternion(x, y, z, w);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return X;
  }

  // the link's inertial in the link frame (zero mass if it has none)
  Inertial LinkInertial(const urdf::Link& link) const {
    Inertial out;
    if (!link.inertial) return out;
    const urdf::Inertial& in = *link.inertial;
    Inertial local;
    local.mass = in.mass;
    local.I_Cm_B << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
      throw DataError(fmt::format("{}: link '{}': <mass> must be >= 0; got {}", AtLink(link.name),
                                  link.name, in.mass));
    }
    // principal moments must be non-negative and satisfy the triangle inequality
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(local.I_Cm_B);
    const Eigen::Vector3d m = eig.eigenvalues();
    const double tol = 1e-9 * std::max(1e-12, m.cwiseAbs().maxCoeff());
    if (m.minCoeff() < -tol || m[0] + m[1] < m[2] - tol) {
      throw DataError(fmt::format(
          "{}: link '{}': <inertia> is not physical (principal moments {:.6g}, {:.6g}, {:.6g} "
          "must be >= 0 and satisfy the triangle inequality)",
          AtLink(link.name), link.name, m[0], m[1], m[2]));
    }
    return TransformInertial(local, ToIsometry(in.origin));
  }

  bool IsJaw(const std::string& joint) const {
    return gripper_ && std::find(gripper_->jaw_joints.begin(), gripper_->jaw_joints.end(), joint) !=
                           gripper_->jaw_joints.end();
  }

  // every link below `link` (itself included), for folding a jaw subtree
  void CollectSubtree(const urdf::Link& link, const Eigen::Isometry3d& X_BL, Inertial* acc) const {
    *acc = CombineInertials(*acc, TransformInertial(LinkInertial(link), X_BL));
    for (const auto& l : link.child_links) {
      CollectSubtree(*l, X_BL * ToIsometry(l->parent_joint->parent_to_joint_origin_transform), acc);
    }
  }

  void BuildChain(const urdf::ModelInterface& model, RobotModel* out) {
    const urdf::LinkConstSharedPtr root = model.getRoot();
    if (!root) throw ParseError(fmt::format("{}: no root link", file_));
    if (gripper_) {
      for (const std::string& jaw : gripper_->jaw_joints) {
        const urdf::JointConstSharedPtr j = model.getJoint(jaw);
        if (!j || j->type != urdf::Joint::PRISMATIC) {
          throw DataError(
              fmt::format("{}: joint '{}': a gripper jaw must be prismatic", AtJoint(jaw), jaw));
        }
      }
    }
    std::vector<ChainJoint> joints;
    std::vector<Inertial> bodies;
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();  // current link in the current body
    Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
    bool tool_found = false;
    std::string tool_link;
    urdf::LinkConstSharedPtr link = root;
    while (true) {
      if (tool_link_.empty() ? false : link->name == tool_link_) {
        tool_found = true;
        X_LT = X_BL;
        tool_link = link->name;
      }
      // the link's children: jaws are folded, at most one other joint continues the chain
      urdf::JointConstSharedPtr next;
      urdf::LinkConstSharedPtr next_link;
      for (const auto& l : link->child_links) {
        const urdf::JointConstSharedPtr j = l->parent_joint;
        if (IsJaw(j->name)) {
          if (!bodies.empty()) {
            Inertial jaw;
            CollectSubtree(*l, X_BL * ToIsometry(j->parent_to_joint_origin_transform), &jaw);
            bodies.back() = CombineInertials(bodies.back(), jaw);
          }
          continue;
        }
        if (next) {
          throw DataError(fmt::format(
              "{}: link '{}' has two child joints ('{}' and '{}'): the tree is not a serial chain "
              "(gripper jaws must be listed in <rpd:gripper jaw_joints>)",
              AtLink(link->name), link->name, next->name, j->name));
        }
        next = j;
        next_link = l;
      }
      if (!next) break;
      if (tool_found && next->type != urdf::Joint::FIXED) {
        throw DataError(fmt::format("{}: joint '{}': moving joint beyond the tool link '{}'",
                                    AtJoint(next->name), next->name, tool_link_));
      }
      const Eigen::Isometry3d X_PJ = X_BL * ToIsometry(next->parent_to_joint_origin_transform);
      if (next->type == urdf::Joint::FIXED) {
        X_BL = X_PJ;
        if (!bodies.empty()) {
          bodies.back() =
              CombineInertials(bodies.back(), TransformInertial(LinkInertial(*next_link), X_BL));
        }
      } else {
        ChainJoint cj;
        cj.name = next->name;
        cj.child_link = next_link->name;
        cj.X_PJ = X_PJ;
        cj.axis = Eigen::Vector3d(next->axis.x, next->axis.y, next->axis.z);
        if (cj.axis.norm() < 1e-12) {
          throw DataError(fmt::format("{}: joint '{}': <axis> is zero", AtJoint(cj.name), cj.name));
        }
        cj.axis.normalize();
        cj.type =
            next->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
        if (next->type == urdf::Joint::CONTINUOUS) {
          cj.continuous = true;
          cj.lower = -std::numeric_limits<double>::infinity();
          cj.upper = std::numeric_limits<double>::infinity();
        } else {
          cj.lower = next->limits->lower;
          cj.upper = next->limits->upper;
          if (!(cj.lower < cj.upper)) {
            throw DataError(fmt::format("{}: joint '{}': <limit> lower {} must be below upper {}",
                                        AtJoint(cj.name), cj.name, cj.lower, cj.upper));
          }
        }
        if (next->limits) {
          cj.velocity_limit = next->limits->velocity;
          cj.effort_limit = next->limits->effort;
        }
        if (next->dynamics) cj.damping = next->dynamics->damping;
        const Inertial body = LinkInertial(*next_link);
        if (!next_link->inertial) {
          throw ParseError(
              fmt::format("{}: link '{}': missing <inertial> (it is moved by joint '{}')",
                          AtLink(next_link->name), next_link->name, cj.name));
        }
        if (!(body.mass > 0.0)) {
          throw DataError(fmt::format("{}: link '{}': <mass> must be > 0 for a moving link; got {}",
                                      AtLink(next_link->name), next_link->name, body.mass));
        }
        joints.push_back(cj);
        bodies.push_back(body);
        X_BL = Eigen::Isometry3d::Identity();
      }
      link = next_link;
    }
    if (joints.empty()) {
      throw DataError(
          fmt::format("{}: the chain from link '{}' has no moving joint", file_, root->name));
    }
    if (!tool_link_.empty() && !tool_found) {
      throw DataError(fmt::format("{}: <rpd:tool> link '{}' is not on the chain from '{}'", file_,
                                  tool_link_, root->name));
    }
    if (tool_link_.empty()) {
      X_LT = X_BL;
      tool_link = link->name;
    }
    out->chain = KinematicChain(root->name, std::move(joints), std::move(bodies), X_LT, tool_link);
    out->gripper = gripper_;
    const bool closed_form_possible = HasSphericalWristStructure(out->chain);
    if (ik_solver_ == "closed_form" && !closed_form_possible) {
      throw DataError(
          fmt::format("{}: <rpd:ik solver=\"closed_form\">: the chain is not a 6R arm with "
                      "intersecting axes 1-2 "
                      "and a spherical wrist",
                      ik_where_));
    }
    out->ik_solver = (ik_solver_ != "numeric" && closed_form_possible)
                         ? IkSolverKind::kClosedFormSphericalWrist
                         : IkSolverKind::kNumeric;
    out->home = HomeConfiguration(out->chain);
  }

  // <rpd:home q="...">: one value per chain joint, each within its joint's limits; absent: zeros
  // clamped into the limits
  Eigen::VectorXd HomeConfiguration(const KinematicChain& chain) const {
    const int n = chain.num_joints();
    if (!home_q_) return chain.Clamp(Eigen::VectorXd::Zero(n));
    if (static_cast<int>(home_q_->size()) != n) {
      throw DataError(fmt::format(
          "{}: <rpd:home> q: expected {} values (one per joint of the chain {} -> {}); got {}",
          home_where_, n, chain.base_link(), chain.tool_link(), home_q_->size()));
    }
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = chain.joint(i);
      q[i] = (*home_q_)[static_cast<size_t>(i)];
      if (!(q[i] >= j.lower && q[i] <= j.upper)) {
        throw DataError(
            fmt::format("{}: <rpd:home> q: value {} ({}) is outside joint '{}''s "
                        "limits [{}, {}]",
                        home_where_, i + 1, q[i], j.name, j.lower, j.upper));
      }
    }
    return q;
  }

  std::string file_;
  std::map<std::string, const TiXmlElement*> links_;
  std::map<std::string, Where> link_where_, joint_where_;
  std::vector<std::string> moving_links_without_inertial_;
  std::string tool_link_;
  std::string ik_solver_ = "auto";
  std::string ik_where_;
  std::optional<GripperParams> gripper_;
  std::optional<std::vector<double>> home_q_;
  std::string home_where_;
};

}  // namespace

RobotModel LoadRobotModel(const std::string& path) {
  const std::string xml = core::ReadFile(path);
  // messages name the file as given, shortened to its base name when it is a long path
  return ParseRobotModel(xml, path);
}

RobotModel ParseRobotModel(const std::string& urdf_xml, const std::string& file_label) {
  return Loader(file_label).Load(urdf_xml);
}

}  // namespace rpd::robot
