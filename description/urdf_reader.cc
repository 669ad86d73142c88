#include "description/urdf_reader.h"

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "description/units.h"

namespace underact::description {

namespace {

/// Joint limits as the YAML's limits_deg bound them.
constexpr double kMaxJointLimit = kMaxJointLimitDeg * kRadPerDeg;

using Eigen::Vector3d;

// --- The XML document: every element's line, the tree's structure -------------------------

struct XmlJoint {
  const TiXmlElement* element = nullptr;
  std::string type, parent, child;
};

/// The text as TinyXML (here and inside urdfdom) is given it: followed by NULs. TinyXML 2.6's
/// UTF-8 parsing skips a multi-byte character's whole length from its lead byte, so a lead byte
/// at the end of the text steps it past the terminating NUL and reads beyond the buffer (found
/// by fuzz_urdf); with kTinyXmlPadding NULs after the text every such read stays inside it.
constexpr std::size_t kTinyXmlPadding = 16;
std::string padded_for_tinyxml(const std::string& xml) {
  std::string p = xml;
  p.append(kTinyXmlPadding, '\0');
  return p;
}

/// The parsed document and an index of its links and joints (document order kept).
class Document {
 public:
  Document(const std::string& xml, std::string file) : file_(std::move(file)) {
    doc_.Parse(padded_for_tinyxml(xml).c_str());
    if (doc_.Error())
      throw SpecError(file_, std::max(doc_.ErrorRow(), 1), std::max(doc_.ErrorCol(), 1),
                      fmt::format("malformed XML: {}", doc_.ErrorDesc()));
    robot_ = doc_.RootElement();
    if (!robot_) throw SpecError(file_, 1, 1, "malformed XML: no root element");
    if (robot_->ValueStr() != "robot")
      fail(robot_,
           fmt::format("the root element is <{}>; a URDF's is <robot>", robot_->ValueStr()));
    for (const TiXmlElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string& tag = e->ValueStr();
      if (tag == "link") {
        const std::string name = required_attribute(e, "name", "<link>");
        if (links_.count(name)) fail(e, fmt::format("link '{}' is defined twice", name));
        links_[name] = e;
        link_order_.push_back(name);
      } else if (tag == "joint") {
        const std::string name = required_attribute(e, "name", "<joint>");
        if (joints_.count(name)) fail(e, fmt::format("joint '{}' is defined twice", name));
        XmlJoint j;
        j.element = e;
        j.type = required_attribute(e, "type", fmt::format("joint '{}'", name));
        if (j.type != "revolute" && j.type != "continuous" && j.type != "fixed")
          fail(e, fmt::format("joint '{}' is {}: underact models revolute and continuous joints "
                              "only (and fixed ones, which join links into one body)",
                              name, j.type));
        if (const TiXmlElement* m = e->FirstChildElement("mimic"); m && j.type != "fixed")
          fail(m, fmt::format("joint '{}' mimics joint '{}': underact models joints that move "
                              "independently (make it fixed, or drop the <mimic>)",
                              name, m->Attribute("joint") ? m->Attribute("joint") : ""));
        if (j.type == "revolute" && !e->FirstChildElement("limit"))
          fail(e, fmt::format("joint '{}' is revolute but has no <limit lower upper effort "
                              "velocity> (a joint without stops is type=\"continuous\")",
                              name));
        j.parent = link_of(e, name, "parent");
        j.child = link_of(e, name, "child");
        joints_[name] = j;
        joint_order_.push_back(name);
      } else if (tag == "transmission") {
        transmissions_.push_back(e);
      } else if (tag == "ros2_control") {
        ros2_control_.push_back(e);
      }
    }
    check_tree();
  }

  const std::string& file() const { return file_; }
  const TiXmlElement* robot() const { return robot_; }
  const TiXmlElement* link(const std::string& name) const { return links_.at(name); }
  const XmlJoint& joint(const std::string& name) const { return joints_.at(name); }
  bool has_link(const std::string& name) const { return links_.count(name) > 0; }
  bool has_joint(const std::string& name) const { return joints_.count(name) > 0; }
  const std::string& root() const { return root_; }
  /// The joints whose parent is `link`, in document order.
  const std::vector<std::string>& children(const std::string& link) const {
    static const std::vector<std::string> none;
    const auto it = children_.find(link);
    return it == children_.end() ? none : it->second;
  }
  const std::vector<const TiXmlElement*>& transmissions() const { return transmissions_; }
  const std::vector<const TiXmlElement*>& ros2_control() const { return ros2_control_; }

  /// Throws a SpecError at `e`'s line and column.
  [[noreturn]] void fail(const TiXmlNode* e, const std::string& message) const {
    throw SpecError(file_, e ? std::max(e->Row(), 1) : 1, e ? std::max(e->Column(), 1) : 1,
                    message);
  }
  /// `e`'s first child element `tag`, or `e` itself when it has none (for messages).
  static const TiXmlElement* child_or_self(const TiXmlElement* e, const char* tag) {
    const TiXmlElement* c = e->FirstChildElement(tag);
    return c ? c : e;
  }

 private:
  std::string required_attribute(const TiXmlElement* e, const char* attribute,
                                 const std::string& what) const {
    const char* v = e->Attribute(attribute);
    if (!v || !*v) fail(e, fmt::format("{} has no {}=\"…\"", what, attribute));
    return v;
  }

  std::string link_of(const TiXmlElement* e, const std::string& joint, const char* tag) const {
    const TiXmlElement* c = e->FirstChildElement(tag);
    if (!c) fail(e, fmt::format("joint '{}' has no <{} link=\"…\"/>", joint, tag));
    return required_attribute(c, "link", fmt::format("joint '{}' <{}>", joint, tag));
  }

  // A URDF is one tree: every joint joins two links that exist, no link is the child of two
  // joints (a closed chain), exactly one link is no joint's child (the root), and every link
  // hangs from it (one that does not sits on a cycle of joints).
  void check_tree() {
    std::map<std::string, std::string> parent_joint;
    for (const std::string& name : joint_order_) {
      const XmlJoint& j = joints_.at(name);
      for (const auto* which : {&j.parent, &j.child})
        if (!links_.count(*which))
          fail(child_or_self(j.element, which == &j.parent ? "parent" : "child"),
               fmt::format("joint '{}' names link '{}', which is not defined", name, *which));
      if (j.parent == j.child)
        fail(j.element,
             fmt::format("joint '{}' joins link '{}' to itself: a kinematic loop", name, j.child));
      if (const auto it = parent_joint.find(j.child); it != parent_joint.end())
        fail(j.element,
             fmt::format("link '{}' is the child of joint '{}' (line {}) and of joint '{}': a "
                         "kinematic loop (a URDF is a tree; underact models a serial chain)",
                         j.child, it->second, joints_.at(it->second).element->Row(), name));
      parent_joint[j.child] = name;
      children_[j.parent].push_back(name);
    }
    std::vector<std::string> roots;
    for (const std::string& name : link_order_)
      if (!parent_joint.count(name)) roots.push_back(name);
    if (links_.empty()) fail(robot_, "the robot has no <link>");
    if (roots.empty())
      fail(robot_, "every link is some joint's child, so there is no root: a kinematic loop");
    if (roots.size() > 1)
      fail(links_.at(roots[1]),
           fmt::format("more than one root link: '{}' (line {}) and '{}' are no joint's child; a "
                       "URDF is one tree",
                       roots[0], links_.at(roots[0])->Row(), roots[1]));
    root_ = roots[0];
    std::set<std::string> reached{root_};
    std::vector<std::string> stack{root_};
    while (!stack.empty()) {
      const std::string l = stack.back();
      stack.pop_back();
      for (const std::string& j : children(l))
        if (reached.insert(joints_.at(j).child).second) stack.push_back(joints_.at(j).child);
    }
    for (const std::string& name : link_order_)
      if (!reached.count(name))
        fail(links_.at(name),
             fmt::format("link '{}' does not hang from the root '{}': its joints form a kinematic "
                         "loop",
                         name, root_));
  }

  std::string file_;
  TiXmlDocument doc_;
  const TiXmlElement* robot_ = nullptr;
  std::map<std::string, const TiXmlElement*> links_;
  std::map<std::string, XmlJoint> joints_;
  std::vector<std::string> link_order_, joint_order_;
  std::map<std::string, std::vector<std::string>> children_;
  std::vector<const TiXmlElement*> transmissions_, ros2_control_;
  std::string root_;
};

/// Collects urdfdom's log (console_bridge) while it parses, instead of printing it: its first
/// error becomes the SpecError's message.
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && error.empty()) error = text;
  }
  std::string error;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const Document& doc) {
  static std::mutex mutex;  // console_bridge's handler is one global
  std::lock_guard<std::mutex> lock(mutex);
  ConsoleCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(padded_for_tinyxml(xml));  // its c_str() is what TinyXML reads
  } catch (const std::exception& e) {
    if (capture.error.empty()) capture.error = e.what();
  }
  if (!model)
    doc.fail(doc.robot(), fmt::format("urdfdom rejects the file: {}",
                                      capture.error.empty() ? "no reason given" : capture.error));
  return model;
}

// --- Geometry ------------------------------------------------------------------------------

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

/// The plane of motion: its normal (joint 1's axis) and the base frame's x and y axes, all in
/// the URDF root frame.
struct Plane {
  Vector3d normal, ex, ey;
  Vector3d project(const Vector3d& v) const { return v - v.dot(normal) * normal; }
  /// A vector's components (x, y) in the base frame.
  std::array<double, 2> in_base(const Vector3d& v) const { return {v.dot(ex), v.dot(ey)}; }
  double angle(const Vector3d& v) const { return std::atan2(v.dot(ey), v.dot(ex)); }
};

// Viewed from where joint 1's axis points (the axis towards the viewer), counter-clockwise
// positive: y is the world's up (the root frame's +z) projected on the plane, unless the plane
// lies within 30 degrees of horizontal; then x is the root frame's x projected on it.
Plane make_plane(const Vector3d& axis) {
  Plane p;
  p.normal = axis.normalized();
  const Vector3d up = p.project(Vector3d::UnitZ());
  if (up.norm() >= 0.5) {
    p.ey = up.normalized();
    p.ex = p.ey.cross(p.normal);
  } else {
    p.ex = p.project(Vector3d::UnitX()).normalized();
    p.ey = p.normal.cross(p.ex);
  }
  return p;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

// --- The chain -----------------------------------------------------------------------------

/// One moving body: the link a revolute joint turns and every link fixed to it.
struct Body {
  std::string joint;               ///< the revolute or continuous joint that turns it
  std::string head;                ///< its child link
  std::vector<std::string> links;  ///< head first, then the links fixed to it
};

struct Overlay {
  std::optional<std::string> name;
  Vector3d gravity{0.0, 0.0, -kUrdfGravity};
  std::optional<Node> gravity_node, passive, tip, control;
};

class Converter {
 public:
  Converter(const std::string& xml, const std::string& file, const Overlay& overlay)
      : doc_(xml, file), overlay_(overlay), model_(parse_with_urdfdom(xml, doc_)) {}

  RobotSpec convert() {
    walk_chain();
    RobotSpec spec;
    spec.file = doc_.file();
    spec.sources = {doc_.file()};
    spec.name = overlay_.name
                    ? *overlay_.name
                    : sanitise_spec_name(
                          doc_.robot()->Attribute("name") ? doc_.robot()->Attribute("name") : "");
    const Vector3d& g = overlay_.gravity;
    spec.gravity = plane_.in_base(g);
    for (double c : spec.gravity)
      if (std::abs(c) > kMaxGravity)
        overlay_.gravity_node->fail(fmt::format(
            "in the plane of motion its components are [{}, {}], beyond the limit of {}",
            spec.gravity[0], spec.gravity[1], kMaxGravity));
    const std::vector<bool> actuated = actuation();
    double previous_angle = 0.0;
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      JointSpec j = joint_values(bodies_[k], actuated[k]);
      j.zero_offset = wrap_angle(angles_[k] - previous_angle);
      previous_angle = angles_[k];
      j.link = link_values(k);
      spec.joints.push_back(std::move(j));
    }
    if (const std::string problem = arity_problem(spec); !problem.empty()) {
      if (overlay_.passive) overlay_.passive->fail(problem);
      doc_.fail(doc_.robot(), problem + actuation_source_);
    }
    read_control(spec, overlay_.control ? &*overlay_.control : nullptr);
    return spec;
  }

 private:
  const urdf::Joint& joint(const std::string& name) const { return *model_->getJoint(name); }
  const TiXmlElement* joint_element(const std::string& name) const {
    return doc_.joint(name).element;
  }

  // Splits the tree into bodies (links joined by fixed joints) from the root: the root's body
  // is the base; each body's one revolute or continuous child joint starts the next. Every
  // link's pose at q = 0 in the root frame, every joint axis, the plane.
  void walk_chain() {
    poses_[doc_.root()] = Eigen::Isometry3d::Identity();
    local_[doc_.root()] = Eigen::Isometry3d::Identity();
    std::vector<std::string> moving;
    collect(doc_.root(), moving);
    while (!moving.empty()) {
      if (moving.size() > 1)
        doc_.fail(joint_element(moving[1]),
                  fmt::format("a branch: joints '{}' (line {}, from link '{}') and '{}' (from link "
                              "'{}') both move links of one body; underact models a serial chain",
                              moving[0], joint_element(moving[0])->Row(),
                              joint(moving[0]).parent_link_name, moving[1],
                              joint(moving[1]).parent_link_name));
      if (bodies_.size() >= static_cast<std::size_t>(kMaxJoints))
        doc_.fail(joint_element(moving[0]),
                  fmt::format("more than {} moving joints (the limit of a spec)", kMaxJoints));
      Body b;
      b.joint = moving[0];
      b.head = joint(b.joint).child_link_name;
      std::vector<std::string> next;
      b.links = collect(b.head, next);
      bodies_.push_back(std::move(b));
      moving = std::move(next);
    }
    if (bodies_.empty()) doc_.fail(doc_.robot(), "no revolute or continuous joint: nothing moves");
    for (std::size_t k = 0; k < bodies_.size(); ++k) axis_of(k);
    plane_ = make_plane(axes_[0]);
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Vector3d& a = axes_[k];
      const double angle = std::atan2(a.cross(plane_.normal).norm(), a.dot(plane_.normal));
      const double off = std::min(angle, kPi - angle);
      if (off > kAxisParallelTolerance)
        doc_.fail(
            Document::child_or_self(joint_element(bodies_[k].joint), "axis"),
            fmt::format("joint '{}' turns about ({:.6g}, {:.6g}, {:.6g}) in the root frame, "
                        "{:.3g} degrees from joint '{}''s ({:.6g}, {:.6g}, {:.6g}) (tolerance "
                        "{:g} rad): underact models planar arms, whose joint axes are all "
                        "parallel",
                        bodies_[k].joint, a.x(), a.y(), a.z(), off * kDegPerRad, bodies_[0].joint,
                        axes_[0].x(), axes_[0].y(), axes_[0].z(), kAxisParallelTolerance));
      signs_.push_back(a.dot(plane_.normal) > 0.0 ? 1 : -1);
      angles_.push_back(plane_.angle(link_x(bodies_[k].head)));
    }
  }

  // The links fixed to `head` (head first, then depth first in document order); poses of each;
  // the moving joints leaving them.
  std::vector<std::string> collect(const std::string& head, std::vector<std::string>& moving) {
    std::vector<std::string> links, stack{head};
    while (!stack.empty()) {
      const std::string l = stack.back();
      stack.pop_back();
      links.push_back(l);
      const std::size_t first_child = stack.size();
      for (const std::string& name : doc_.children(l)) {
        const urdf::Joint& j = joint(name);
        if (!finite(j.parent_to_joint_origin_transform))
          doc_.fail(Document::child_or_self(joint_element(name), "origin"),
                    fmt::format("joint '{}' <origin>: not a finite pose", name));
        const Eigen::Isometry3d origin = to_isometry(j.parent_to_joint_origin_transform);
        poses_[j.child_link_name] = poses_.at(l) * origin;
        // In its body's head frame; the next body's head, in this body's head frame.
        local_[j.child_link_name] =
            j.type == urdf::Joint::FIXED ? local_.at(l) * origin : Eigen::Isometry3d::Identity();
        if (j.type != urdf::Joint::FIXED) next_head_[j.child_link_name] = local_.at(l) * origin;
        switch (j.type) {
          case urdf::Joint::FIXED:
            stack.push_back(j.child_link_name);
            break;
          case urdf::Joint::REVOLUTE:
          case urdf::Joint::CONTINUOUS:
            moving.push_back(name);
            break;
          default:  // the document allowed no other type
            doc_.fail(joint_element(name), fmt::format("joint '{}': unexpected type", name));
        }
      }
      std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first_child), stack.end());
    }
    return links;
  }

  void axis_of(std::size_t k) {
    const std::string& name = bodies_[k].joint;
    const urdf::Vector3& a = joint(name).axis;
    const Vector3d v(a.x, a.y, a.z);
    if (!v.allFinite() || v.norm() < 1e-9)
      doc_.fail(Document::child_or_self(joint_element(name), "axis"),
                fmt::format("joint '{}' <axis>: must be a non-zero finite direction", name));
    // The axis is in the joint's frame, which is its child link's.
    axes_.push_back((poses_.at(bodies_[k].head).linear() * v).normalized());
  }

  // A link's reference direction in the plane: its frame's x axis projected on the plane, or
  // its y axis when x lies within 30 degrees of the normal (projects shorter than 1/2; then y
  // does not).
  Vector3d link_x(const std::string& link) const {
    const Eigen::Matrix3d& r = poses_.at(link).linear();
    const Vector3d x = plane_.project(r.col(0));
    return x.norm() >= 0.5 ? x.normalized() : plane_.project(r.col(1)).normalized();
  }

  // Actuated joints: the overlay's `passive:` list, else the <ros2_control> blocks (a joint
  // with a <command_interface> is actuated, every other one passive), else the <transmission>
  // elements (a joint of a transmission with an <actuator> is actuated), else every joint.
  std::vector<bool> actuation() {
    std::set<std::string> active;
    auto index = [&](const std::string& name) {
      for (std::size_t k = 0; k < bodies_.size(); ++k)
        if (bodies_[k].joint == name) return static_cast<int>(k);
      return -1;
    };
    auto check_named = [&](const TiXmlElement* e, const char* where) {
      const char* name = e->Attribute("name");
      if (!name || !doc_.has_joint(name))
        doc_.fail(e, fmt::format("{} <joint name=\"{}\">: not a joint of this URDF", where,
                                 name ? name : ""));
      return std::string(name);
    };
    std::vector<bool> actuated(bodies_.size(), true);
    if (overlay_.passive) {
      const Node& list = *overlay_.passive;
      list.expect_sequence();
      std::set<int> seen;
      for (int i = 0; i < list.size(); ++i) {
        const Node e = list.at(i);
        const int k = index(e.as_string());
        if (k < 0)
          e.fail(fmt::format("'{}' is not a revolute or continuous joint of the chain",
                             e.as_string()));
        if (!seen.insert(k).second) e.fail(fmt::format("'{}' is listed twice", e.as_string()));
        actuated[k] = false;
      }
      return actuated;
    }
    if (!doc_.ros2_control().empty()) {
      actuation_source_ =
          " (passive: the joints without a <command_interface> in <ros2_control>; an overlay's "
          "passive: sets them)";
      for (const TiXmlElement* block : doc_.ros2_control())
        for (const TiXmlElement* j = block->FirstChildElement("joint"); j;
             j = j->NextSiblingElement("joint")) {
          const std::string name = check_named(j, "<ros2_control>");
          if (j->FirstChildElement("command_interface")) active.insert(name);
        }
    } else if (!doc_.transmissions().empty()) {
      actuation_source_ =
          " (passive: the joints without a <transmission> <actuator>; an overlay's passive: sets "
          "them)";
      for (const TiXmlElement* t : doc_.transmissions()) {
        const bool has_actuator = t->FirstChildElement("actuator") != nullptr;
        for (const TiXmlElement* j = t->FirstChildElement("joint"); j;
             j = j->NextSiblingElement("joint")) {
          const std::string name = check_named(j, "<transmission>");
          if (has_actuator) active.insert(name);
        }
      }
    } else {
      return actuated;
    }
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      actuated[k] = active.count(bodies_[k].joint) > 0;
    return actuated;
  }

  JointSpec joint_values(const Body& b, bool actuated) const {
    const urdf::Joint& uj = joint(b.joint);
    const TiXmlElement* e = joint_element(b.joint);
    JointSpec j;
    j.name = b.joint;
    j.actuated = actuated;
    j.axis = signs_[&b - bodies_.data()];
    auto bad = [&](const char* tag, const std::string& what) {
      doc_.fail(Document::child_or_self(e, tag),
                fmt::format("joint '{}' <{}>: {}", b.joint, tag, what));
    };
    if (uj.limits) {
      const urdf::JointLimits& l = *uj.limits;
      if (!std::isfinite(l.effort) || l.effort < 0.0 || l.effort > kMaxTorque)
        bad("limit",
            fmt::format("effort must be within [0, {:g}] N·m, got {}", kMaxTorque, l.effort));
      // effort="0" (URDF requires the attribute) is read as "no limit given".
      if (actuated && l.effort > 0.0) j.torque_limit = l.effort;
      if (uj.type == urdf::Joint::REVOLUTE) {
        if (!std::isfinite(l.lower) || !std::isfinite(l.upper) ||
            std::abs(l.lower) > kMaxJointLimit || std::abs(l.upper) > kMaxJointLimit)
          bad("limit", fmt::format("lower and upper must be finite and within ±{:.6g} rad, got "
                                   "[{}, {}]",
                                   kMaxJointLimit, l.lower, l.upper));
        if (!(l.lower < l.upper))
          bad("limit", fmt::format("lower must be below upper, got [{}, {}] (a joint without "
                                   "stops is type=\"continuous\")",
                                   l.lower, l.upper));
        j.limits = std::array<double, 2>{l.lower, l.upper};
      }
    }
    if (uj.dynamics) {
      for (double v : {uj.dynamics->damping, uj.dynamics->friction})
        if (!std::isfinite(v) || v < 0.0 || v > kMaxFriction)
          bad("dynamics", fmt::format("damping and friction must be within [0, {:g}], got "
                                      "damping {} and friction {}",
                                      kMaxFriction, uj.dynamics->damping, uj.dynamics->friction));
      j.friction.viscous = uj.dynamics->damping;
      j.friction.coulomb = uj.dynamics->friction;
    }
    return j;
  }

  // Link k's values in its planar frame: mass, COM and inertia of the body (its links merged),
  // and the next joint (or the tip).
  LinkSpec link_values(std::size_t k) const {
    const Body& b = bodies_[k];
    // Points are composed in the head link's frame (so that the values a file writes come out
    // exactly where its frames are not rotated), then turned into the root frame.
    const Eigen::Matrix3d& head_rotation = poses_.at(b.head).linear();
    const Vector3d ex = link_x(b.head);
    const Vector3d ey = plane_.normal.cross(ex);
    auto in_link = [&](const Vector3d& p) {
      const Vector3d d = plane_.project(head_rotation * p);
      return std::array<double, 2>{d.dot(ex), d.dot(ey)};
    };
    struct Mass {
      double m, inertia;  // inertia about the plane's normal through its own COM
      Vector3d com;
    };
    std::vector<Mass> parts;
    for (const std::string& name : b.links) {
      const urdf::LinkConstSharedPtr l = model_->getLink(name);
      const TiXmlElement* e = doc_.link(name);
      if (!l->inertial) {
        if (l->visual || l->collision || !l->visual_array.empty() || !l->collision_array.empty())
          doc_.fail(e, fmt::format("link '{}' has geometry (<visual> or <collision>) but no "
                                   "<inertial>: a mesh-only link; underact needs its mass, centre "
                                   "of mass and inertia",
                                   name));
        continue;  // a frame with neither geometry nor mass (a tool point, a sensor frame)
      }
      const urdf::Inertial& in = *l->inertial;
      const TiXmlElement* ie = Document::child_or_self(e, "inertial");
      if (!std::isfinite(in.mass) || in.mass <= 0.0 || in.mass > kMaxMass)
        doc_.fail(Document::child_or_self(ie, "mass"),
                  fmt::format("link '{}' <mass>: must be positive and at most {:g} kg, got {}",
                              name, kMaxMass, in.mass));
      if (!finite(in.origin))
        doc_.fail(Document::child_or_self(ie, "origin"),
                  fmt::format("link '{}' <inertial> <origin>: not a finite pose", name));
      Eigen::Matrix3d tensor;
      tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!tensor.allFinite())
        doc_.fail(Document::child_or_self(ie, "inertia"),
                  fmt::format("link '{}' <inertia>: every entry must be finite", name));
      const Eigen::Isometry3d frame = local_.at(name) * to_isometry(in.origin);
      const Eigen::Matrix3d turn = head_rotation * frame.linear();
      const Eigen::Matrix3d world = turn * tensor * turn.transpose();
      const double about_normal = plane_.normal.dot(world * plane_.normal);
      if (about_normal < 0.0)
        doc_.fail(Document::child_or_self(ie, "inertia"),
                  fmt::format("link '{}' <inertia>: its moment about the joint axis is negative "
                              "({})",
                              name, about_normal));
      parts.push_back({in.mass, about_normal, frame.translation()});
    }
    if (parts.empty())
      doc_.fail(doc_.link(b.head),
                fmt::format("link '{}' (moved by joint '{}') has no <inertial>: underact needs its "
                            "mass, centre of mass and inertia",
                            b.head, b.joint));
    // One rigid body: masses add, the COM is their weighted mean, the inertias about the normal
    // move to it by the parallel-axis theorem (only the distance within the plane counts).
    LinkSpec link;
    Vector3d com = Vector3d::Zero();
    for (const Mass& p : parts) {
      link.mass += p.m;
      com += p.m * p.com;
    }
    com /= link.mass;
    for (const Mass& p : parts)
      link.inertia += p.inertia + p.m * plane_.project(head_rotation * (p.com - com)).squaredNorm();
    const TiXmlElement* head = doc_.link(b.head);
    if (link.mass > kMaxMass)
      doc_.fail(head, fmt::format("link '{}': its body's mass {} kg is beyond the limit of {:g}",
                                  b.head, link.mass, kMaxMass));
    if (!(link.inertia > 0.0) || link.inertia > kMaxInertia)
      doc_.fail(Document::child_or_self(Document::child_or_self(head, "inertial"), "inertia"),
                fmt::format("link '{}': the inertia about the joint axis through the centre of "
                            "mass must be positive and at most {:g} kg·m², got {}",
                            b.head, kMaxInertia, link.inertia));
    const std::array<double, 2> c = in_link(com), next = in_link(next_point(k));
    link.com = c[0];
    link.com_across = c[1];
    link.length = next[0];
    link.length_across = next[1];
    for (double v : {link.com, link.com_across, link.length, link.length_across})
      if (std::abs(v) > kMaxLength)
        doc_.fail(head, fmt::format("link '{}': a length or centre-of-mass offset of {} m is "
                                    "beyond the limit of {:g}",
                                    b.head, v, kMaxLength));
    if (std::hypot(link.length, link.length_across) < 1e-12) {
      if (k + 1 < bodies_.size())
        doc_.fail(joint_element(bodies_[k + 1].joint),
                  fmt::format("joint '{}' lies on joint '{}''s axis: coaxial joints are not a "
                              "planar chain's links",
                              bodies_[k + 1].joint, b.joint));
      doc_.fail(tip_element(), fmt::format("the tip lies on joint '{}''s axis", b.joint));
    }
    return link;
  }

  /// The next joint's point after body k, or the tip's for the last body, in body k's head
  /// frame.
  Vector3d next_point(std::size_t k) const {
    if (k + 1 < bodies_.size()) return next_head_.at(bodies_[k + 1].head).translation();
    return tip_point();
  }

  // The tip: the overlay's `tip:` (a link of the last body, with an optional xyz in its frame),
  // else the one link fixed to the last moving link with no child (a tool or tip frame).
  Vector3d tip_point() const {
    const Body& last = bodies_.back();
    if (overlay_.tip) {
      const Node& t = *overlay_.tip;
      Vector3d xyz = Vector3d::Zero();
      std::optional<Node> link_node;
      if (t.is_map()) {
        t.expect_map({"link"}, {"xyz"});
        link_node = t["link"];
        if (t.has("xyz")) {
          const Node x = t["xyz"];
          x.expect_sequence(3);
          for (int i = 0; i < 3; ++i) xyz[i] = x.at(i).as_bounded(kMaxLength);
        }
      } else {
        link_node = t;
      }
      const std::string name = link_node->as_string();
      if (std::find(last.links.begin(), last.links.end(), name) == last.links.end())
        link_node->fail(
            fmt::format("'{}' is not link '{}' or a link fixed to it (the last moving "
                        "link)",
                        name, last.head));
      return local_.at(name) * xyz;
    }
    const std::vector<std::string> leaves = tip_candidates();
    if (leaves.size() == 1) return local_.at(leaves[0]).translation();
    std::string names;
    for (const std::string& l : leaves)
      names += fmt::format("{}'{}'", names.empty() ? "" : ", ", l);
    doc_.fail(doc_.link(last.head),
              leaves.empty()
                  ? fmt::format("no tip: link '{}' (the last moving link) has no link fixed to it "
                                "to mark the tip; add one (a fixed <joint> to a link at the tip) "
                                "or name one with `tip:` in an overlay (docs/spec.md, \"URDF\")",
                                last.head)
                  : fmt::format("which is the tip? links {} are all fixed to link '{}' (the last "
                                "moving link); name one with `tip:` in an overlay (docs/spec.md, "
                                "\"URDF\")",
                                names, last.head));
  }

  std::vector<std::string> tip_candidates() const {
    std::vector<std::string> leaves;
    for (const std::string& l : bodies_.back().links)
      if (l != bodies_.back().head && doc_.children(l).empty()) leaves.push_back(l);
    return leaves;
  }

  const TiXmlElement* tip_element() const {
    const std::vector<std::string> leaves = tip_candidates();
    return doc_.link(leaves.size() == 1 ? leaves[0] : bodies_.back().head);
  }

  Document doc_;
  const Overlay& overlay_;
  urdf::ModelInterfaceSharedPtr model_;
  std::map<std::string, Eigen::Isometry3d> poses_;      // every link's frame at q = 0, root frame
  std::map<std::string, Eigen::Isometry3d> local_;      // every link's frame in its body's head's
  std::map<std::string, Eigen::Isometry3d> next_head_;  // a body's head in the previous head's
  std::vector<Body> bodies_;
  std::vector<Vector3d> axes_;  // root frame, unit
  std::vector<int> signs_;
  std::string actuation_source_;  // for messages: where actuated and passive came from
  std::vector<double> angles_;    // each link's reference direction at q = 0, base frame
  Plane plane_;
};

}  // namespace

std::string sanitise_spec_name(const std::string& urdf_name) {
  std::string s;
  for (char c : urdf_name) {
    const char l = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    s += ((l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') || l == '_') ? l : '_';
  }
  if (s.empty()) return "robot";
  return (s[0] >= 'a' && s[0] <= 'z') ? s : "urdf_" + s;
}

RobotSpec parse_urdf(const std::string& xml, const std::string& file) {
  const Overlay defaults;
  return Converter(xml, file, defaults).convert();
}

void fail_at_urdf_robot(const std::string& xml, const std::string& file,
                        const std::string& message) {
  const Document doc(xml, file);
  doc.fail(doc.robot(), message);
}

bool is_urdf_overlay(const Node& root) { return root.is_map() && root.has("urdf"); }

RobotSpec read_urdf_overlay(const Node& root) {
  root.expect_map({"urdf"}, {"name", "gravity", "passive", "tip", "control"});
  Overlay o;
  if (root.has("name")) o.name = read_spec_name(root["name"]);
  if (root.has("gravity")) {
    const Node g = root["gravity"];
    g.expect_sequence(3);
    for (int i = 0; i < 3; ++i) o.gravity[i] = g.at(i).as_bounded(kMaxGravity);
    o.gravity_node = g;
  }
  if (root.has("passive")) o.passive = root["passive"];
  if (root.has("tip")) o.tip = root["tip"];
  if (root.has("control")) o.control = root["control"];
  std::string xml;
  const std::string path = root["urdf"].read_named_file("URDF", xml);
  RobotSpec spec = Converter(xml, path, o).convert();
  spec.file = root.file();
  spec.sources = {root.file(), path};
  return spec;
}

}  // namespace underact::description
