#include "description/robot_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "description/planar_form.h"
#include "description/rigid_body.h"
#include "description/units.h"

namespace underact::description {

const char* task_coordinate_name(int c, bool spatial) {
  static const char* planar[] = {"x", "y", "phi"};
  static const char* spatial_names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  if (spatial) return (c >= 0 && c < 6) ? spatial_names[c] : "?";
  return (c >= 0 && c < 3) ? planar[c] : "?";
}

int RobotSpec::find_joint(std::string_view name) const {
  for (int i = 0; i < dof(); ++i)
    if (joints[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

int RobotSpec::actuated_count() const {
  return static_cast<int>(
      std::count_if(joints.begin(), joints.end(), [](const JointSpec& j) { return j.actuated; }));
}

std::array<double, 2> JointSpec::range() const {
  return limits.value_or(std::array<double, 2>{-kPi, kPi});
}

std::vector<int> RobotSpec::actuated_joints() const {
  std::vector<int> a;
  for (int i = 0; i < dof(); ++i)
    if (joints[i].actuated) a.push_back(i);
  return a;
}

std::vector<int> RobotSpec::passive_joints() const {
  std::vector<int> p;
  for (int i = 0; i < dof(); ++i)
    if (!joints[i].actuated) p.push_back(i);
  return p;
}

std::vector<int> RobotSpec::driving_joints() const {
  std::vector<int> d;
  for (int i : actuated_joints())
    if (std::find(controlled.begin(), controlled.end(), i) == controlled.end()) d.push_back(i);
  return d;
}

bool RobotSpec::has_general_geometry() const {
  return std::any_of(joints.begin(), joints.end(), [](const JointSpec& j) {
    return j.axis != 1 || j.zero_offset != 0.0 || j.link.length_across != 0.0 ||
           j.link.com_across != 0.0;
  });
}

bool RobotSpec::has_zero_offsets() const {
  return std::any_of(joints.begin(), joints.end(),
                     [](const JointSpec& j) { return j.zero_offset != 0.0; });
}

bool RobotSpec::has_length_across() const {
  return std::any_of(joints.begin(), joints.end(),
                     [](const JointSpec& j) { return j.link.length_across != 0.0; });
}

bool RobotSpec::has_com_across() const {
  return std::any_of(joints.begin(), joints.end(),
                     [](const JointSpec& j) { return j.link.com_across != 0.0; });
}

namespace {

// The spatial form (docs/spec.md, "Spatial arms"). A joint is written in it when it has one
// of these keys, or an `axis` that is a sequence; the first joint decides a spec's form.
constexpr std::array<const char*, 2> kSpatialJointKeys{"type", "origin"};

/// The key that marks joint map `n` as the spatial form, or nullptr for the planar form.
const char* spatial_key(const Node& n) {
  if (!n.is_map()) return nullptr;
  for (const char* k : kSpatialJointKeys)
    if (n.has(k)) return k;
  if (n.has("axis") && n["axis"].is_sequence()) return "axis";
  return nullptr;
}

std::array<double, 3> read_vector3(const Node& n, double max) {
  n.expect_sequence(3);
  return {n.at(0).as_bounded(max), n.at(1).as_bounded(max), n.at(2).as_bounded(max)};
}

/// A frame `{xyz, rpy_deg}` and no other key.
Transform read_frame(const Node& n) {
  n.expect_map({}, {"xyz", "rpy_deg"});
  return read_frame_keys(n);
}

/// A spatial link: `{mass, com: [x, y, z], inertia: {ixx, iyy, izz, ixy, ixz, iyz}}`.
void read_spatial_link(const Node& n, JointSpec& j) {
  n.expect_map({"mass", "com", "inertia"}, {});
  j.link.mass = n["mass"].as_positive(kMaxMass);
  SpatialJointSpec& s = j.spatial;
  s.com = read_vector3(n["com"], kMaxLength);
  const Node in = n["inertia"];
  if (!in.is_map())
    in.fail(
        fmt::format("a spatial link's inertia is a map {{ixx, iyy, izz, ixy, ixz, iyz}} "
                    "(kg·m², about the COM in the link frame's axes), got {}",
                    in.describe()));
  in.expect_map({"ixx", "iyy", "izz"}, {"ixy", "ixz", "iyz"});
  auto entry = [&](const char* key) { return in.has(key) ? in[key].as_bounded(kMaxInertia) : 0.0; };
  s.inertia = {entry("ixx"), entry("ixy"), entry("ixz"), entry("iyy"), entry("iyz"), entry("izz")};
  if (const std::string why = inertia_problem(s.inertia); !why.empty()) in.fail(why);
  if (s.type == JointType::revolute && !(moment_about_axis(j.link.mass, s) > 0.0))
    in.fail(fmt::format("the link's moment about its joint's axis must be positive, got {}",
                        moment_about_axis(j.link.mass, s)));
}

/// The spatial joint's own keys: type, origin, axis and the stops (limits_deg, degrees, of a
/// revolute joint; limits, m, of a prismatic one).
void read_spatial_joint(const Node& n, JointSpec& j) {
  SpatialJointSpec& s = j.spatial;
  if (n.has("type")) {
    const Node t = n["type"];
    const std::string type = t.as_string();
    if (type == "prismatic")
      s.type = JointType::prismatic;
    else if (type != "revolute")
      t.fail(fmt::format("must be revolute or prismatic, got {}", t.describe()));
  }
  if (n.has("origin")) s.origin = read_frame(n["origin"]);
  const Node a = n["axis"];
  if (!a.is_sequence())
    a.fail(
        fmt::format("a spatial joint's axis is [x, y, z] in its own frame, got {}", a.describe()));
  s.axis = read_vector3(a, kMaxLength);
  if (!normalise_axis(s.axis)) a.fail("must be a non-zero direction, got [0, 0, 0]");
  const bool sliding = s.type == JointType::prismatic;
  if (n.has(sliding ? "limits_deg" : "limits"))
    n[sliding ? "limits_deg" : "limits"].fail_at_key(
        sliding ? "a prismatic joint's stops are `limits: [lower, upper]`, m"
                : "a revolute joint's stops are `limits_deg: [lower, upper]`, degrees");
  if (sliding && n.has("limits")) {
    const Node l = n["limits"];
    l.expect_sequence(2);
    const double lo = l.at(0).as_bounded(kMaxLength), hi = l.at(1).as_bounded(kMaxLength);
    if (!(lo < hi))
      l.fail(fmt::format("the lower limit must be below the upper, got [{}, {}]", lo, hi));
    j.limits = std::array<double, 2>{lo, hi};
  }
}

// The COM: a number is along the link (>= 0, the paper's l_ci); [along, across] anywhere.
void read_planar_com(const Node& com, LinkSpec& l) {
  if (com.is_sequence()) {
    com.expect_sequence(2);
    l.com = com.at(0).as_bounded(kMaxLength);
    l.com_across = com.at(1).as_bounded(kMaxLength);
  } else {
    l.com = com.as_non_negative(kMaxLength);
    l.com_across = 0.0;
  }
}

LinkSpec read_link(const Node& n) {
  n.expect_map({"mass", "inertia", "length", "com"}, {});
  LinkSpec l;
  l.mass = n["mass"].as_positive(kMaxMass);
  l.inertia = n["inertia"].as_positive(kMaxInertia);
  // The next joint: a number is along the link (> 0); [along, across] anywhere in the plane,
  // along any sign but the point not on the joint's own axis.
  const Node len = n["length"];
  if (len.is_sequence()) {
    len.expect_sequence(2);
    l.length = len.at(0).as_bounded(kMaxLength);
    l.length_across = len.at(1).as_bounded(kMaxLength);
    if (std::hypot(l.length, l.length_across) == 0.0)
      len.fail("the next joint may not lie on this joint's axis (got [0, 0])");
  } else {
    l.length = len.as_positive(kMaxLength);
  }
  read_planar_com(n["com"], l);
  return l;
}

// A joint in the planar form, or (`spatial`) in the spatial form, whose keys a planar joint
// does not have and whose `axis` is a direction.
JointSpec read_joint(const Node& n, bool spatial) {
  if (spatial)
    n.expect_map({"name", "actuated", "link", "axis"},
                 {"torque_limit", "friction", "type", "origin", "limits_deg", "limits"});
  else
    n.expect_map({"name", "actuated", "link"},
                 {"torque_limit", "friction", "axis", "zero_offset_deg", "limits_deg"});
  JointSpec j;
  const Node name = n["name"];
  j.name = name.as_string();
  if (j.name.empty()) name.fail("must not be empty");
  j.actuated = n["actuated"].as_bool();
  if (n.has("torque_limit")) {
    const Node t = n["torque_limit"];
    if (!j.actuated) t.fail_at_key("a passive joint has no actuator, so no torque limit");
    j.torque_limit = t.as_positive(kMaxTorque);
  }
  if (n.has("friction")) read_friction_keys(n["friction"], j.friction);
  if (spatial) {
    read_spatial_joint(n, j);
  } else if (n.has("axis")) {
    const Node a = n["axis"];
    const double v = a.as_double();
    if (v != 1.0 && v != -1.0) a.fail(fmt::format("must be 1 or -1, got {}", a.describe()));
    j.axis = static_cast<int>(v);
  }
  if (n.has("zero_offset_deg")) j.zero_offset = n["zero_offset_deg"].as_bounded(360.0) * kRadPerDeg;
  if (n.has("limits_deg") && j.spatial.type == JointType::revolute) {
    const Node l = n["limits_deg"];
    l.expect_sequence(2);
    const double lo = l.at(0).as_bounded(kMaxJointLimitDeg),
                 hi = l.at(1).as_bounded(kMaxJointLimitDeg);
    if (!(lo < hi))
      l.fail(fmt::format("the lower limit must be below the upper, got [{}, {}]", lo, hi));
    j.limits = std::array<double, 2>{lo * kRadPerDeg, hi * kRadPerDeg};
  }
  if (spatial)
    read_spatial_link(n["link"], j);
  else
    j.link = read_link(n["link"]);
  return j;
}

int joint_index(const RobotSpec& spec, const Node& n) {
  const std::string name = n.as_string();
  if (const int i = spec.find_joint(name); i >= 0) return i;
  n.fail(fmt::format("'{}' is not a joint of this robot", name));
}

// q_c, eq. (5): by default the r - p actuated joints nearest the base, then every passive joint
// (the rule of the paper's §2; eq. (4) is its example), so that q_d holds p actuated joints and
// M_pd can be inverted.
std::vector<int> read_controlled(const RobotSpec& spec, const Node* n) {
  const int r = spec.actuated_count();
  const int p = spec.passive_count();
  std::vector<int> qc;
  if (!n) {
    for (int i : spec.actuated_joints())
      if (static_cast<int>(qc.size()) < r - p) qc.push_back(i);
    for (int i : spec.passive_joints()) qc.push_back(i);
    return qc;
  }
  n->expect_sequence();
  if (n->size() != r)
    n->fail(fmt::format("must list r = {} joints (one per actuator), got {}", r, n->size()));
  for (int k = 0; k < n->size(); ++k) {
    const Node e = n->at(k);
    const int i = joint_index(spec, e);
    if (std::find(qc.begin(), qc.end(), i) != qc.end())
      e.fail(fmt::format("joint '{}' is listed twice", spec.joints[i].name));
    qc.push_back(i);
  }
  for (int i : spec.passive_joints())
    if (std::find(qc.begin(), qc.end(), i) == qc.end())
      n->fail(
          fmt::format("must contain every passive joint; '{}' is missing", spec.joints[i].name));
  return qc;
}

// x_a of eq. (9). Planar arms: r of the first n task coordinates (x, y, phi), by default the
// first r, none when n > 3 (eq. (8) inverts the n x n Jacobian). Spatial arms: r of the tip's
// position (x, y, z) and orientation (roll, pitch, yaw: all three or none) for any n (eq. (12)
// is then solved in joint space: docs/spatial.md), by default the first r when r <= 3.
std::vector<int> read_cartesian(const RobotSpec& spec, const Node* n) {
  const int r = spec.actuated_count();
  const int coords = spec.spatial ? 6 : std::min(spec.dof(), 3);
  std::vector<int> xa;
  if (!n) {
    if (spec.spatial ? r <= 3 : spec.dof() <= 3)
      for (int c = 0; c < r; ++c) xa.push_back(c);
    return xa;
  }
  if (spec.spatial && r > 6)
    n->fail_at_key(fmt::format(
        "the Cartesian law of a spatial arm controls r <= 6 task coordinates (x, y, z, roll, "
        "pitch, yaw), this robot has r = {} actuated joints",
        r));
  if (!spec.spatial && spec.dof() > 3)
    n->fail_at_key(
        fmt::format("the Cartesian law needs n <= 3 task coordinates (x, y, phi), this robot has "
                    "n = {}",
                    spec.dof()));
  n->expect_sequence();
  if (n->size() != r)
    n->fail(
        fmt::format("must list r = {} task coordinates (one per actuator), got {}", r, n->size()));
  for (int k = 0; k < n->size(); ++k) {
    const Node e = n->at(k);
    const std::string s = e.as_string();
    int c = -1;
    for (int t = 0; t < coords; ++t)
      if (s == task_coordinate_name(t, spec.spatial)) c = t;
    if (c < 0) {
      std::string allowed;
      for (int t = 0; t < coords; ++t)
        allowed += fmt::format("{}{}", t ? ", " : "", task_coordinate_name(t, spec.spatial));
      e.fail(spec.spatial
                 ? fmt::format("'{}' is not a task coordinate of a spatial arm (one of: "
                               "{})",
                               s, allowed)
                 : fmt::format("'{}' is not a task coordinate of an n = {} arm (one of: {})", s,
                               spec.dof(), allowed));
    }
    if (std::find(xa.begin(), xa.end(), c) != xa.end())
      e.fail(fmt::format("'{}' is listed twice", s));
    xa.push_back(c);
  }
  const auto orientation = std::count_if(xa.begin(), xa.end(), [](int c) { return c >= 3; });
  if (orientation != 0 && orientation != 3)
    n->fail(
        "lists some of roll, pitch, yaw: the tip's orientation is controlled as one rotation "
        "(its error a quaternion's), so list all three or none");
  return xa;
}

}  // namespace

Transform read_frame_keys(const Node& n) {
  Transform t;
  if (n.has("xyz")) t.xyz = read_vector3(n["xyz"], kMaxLength);
  if (n.has("rpy_deg")) {
    const std::array<double, 3> a = read_vector3(n["rpy_deg"], 360.0);
    t.rotation = rpy_rotation(a[0] * kRadPerDeg, a[1] * kRadPerDeg, a[2] * kRadPerDeg);
  }
  return t;
}

void read_friction_keys(const Node& f, FrictionSpec& out) {
  f.expect_map({}, {"viscous", "coulomb"});
  if (f.has("viscous")) out.viscous = f["viscous"].as_non_negative(kMaxFriction);
  if (f.has("coulomb")) out.coulomb = f["coulomb"].as_non_negative(kMaxFriction);
}

void read_link_inertial(const Node& n, JointSpec& j, bool spatial) {
  if (spatial) {
    read_spatial_link(n, j);
    return;
  }
  n.expect_map({"mass", "inertia", "com"}, {});
  j.link.mass = n["mass"].as_positive(kMaxMass);
  j.link.inertia = n["inertia"].as_positive(kMaxInertia);
  read_planar_com(n["com"], j.link);
}

std::string read_spec_name(const Node& n) {
  const std::string name = n.as_string();
  auto lower = [](char c) { return c >= 'a' && c <= 'z'; };
  const bool c_prefix =
      !name.empty() && lower(name[0]) && std::all_of(name.begin(), name.end(), [&](char c) {
        return lower(c) || (c >= '0' && c <= '9') || c == '_';
      });
  if (!c_prefix)
    n.fail(fmt::format("must match [a-z][a-z0-9_]* (it is a C prefix), got {}", n.describe()));
  return name;
}

std::string arity_problem(const RobotSpec& spec) {
  if (spec.dof() < 2)
    return fmt::format("an underactuated arm needs n >= 2 joints, got {}", spec.dof());
  const int r = spec.actuated_count();
  const int p = spec.passive_count();
  if (r < p)
    return fmt::format(
        "fewer actuated than passive joints (r = {}, p = {}): r >= p is needed to control the "
        "passive joints (Arai and Tachi, 1991)",
        r, p);
  return "";
}

void read_control(RobotSpec& spec, const Node* control) {
  std::optional<Node> controlled, cartesian;
  if (control) {
    control->expect_map({}, {"controlled", "cartesian"});
    if (control->has("controlled")) controlled = (*control)["controlled"];
    if (control->has("cartesian")) cartesian = (*control)["cartesian"];
  }
  spec.controlled = read_controlled(spec, controlled ? &*controlled : nullptr);
  spec.cartesian = read_cartesian(spec, cartesian ? &*cartesian : nullptr);
}

RobotSpec read_robot_spec(const Node& root) {
  RobotSpec spec;
  // The first joint's form is the spec's; a joint of the other form is an error at the key that
  // shows it (or, a planar joint in a spatial spec, at its axis or the joint).
  if (root.is_map() && root.has("joints")) {
    const Node js = root["joints"];
    spec.spatial = js.is_sequence() && js.size() > 0 && spatial_key(js.at(0)) != nullptr;
  }
  if (!spec.spatial && root.is_map() && root.has("tip"))
    root["tip"].fail_at_key(
        "a planar spec has no tip frame (its tip is the last link's "
        "length); `tip` belongs to a spatial spec (docs/spec.md, \"Spatial "
        "arms\")");
  if (spec.spatial)
    root.expect_map({"name", "joints"}, {"gravity", "control", "tip"});
  else
    root.expect_map({"name", "joints"}, {"gravity", "control"});
  spec.file = root.file();
  spec.sources = {root.file()};
  spec.name = read_spec_name(root["name"]);

  const Node joints = root["joints"];
  joints.expect_sequence();
  if (joints.size() > kMaxJoints)
    joints.fail(fmt::format("at most {} joints, got {}", kMaxJoints, joints.size()));

  if (root.has("gravity")) {
    const Node g = root["gravity"];
    if (spec.spatial) {
      spec.gravity3 = read_vector3(g, kMaxGravity);
    } else {
      g.expect_sequence(2);
      spec.gravity = {g.at(0).as_bounded(kMaxGravity), g.at(1).as_bounded(kMaxGravity)};
    }
  }
  if (root.has("tip")) spec.tip = read_frame(root["tip"]);

  for (int i = 0; i < joints.size(); ++i) {
    const Node jn = joints.at(i);
    if (i > 0 && jn.is_map()) {
      if (const char* key = spatial_key(jn); key && !spec.spatial)
        jn[key].fail_at_key(
            fmt::format("a key of the spatial form, but joint 1 is in the planar "
                        "form: a spec's joints are all planar or all spatial "
                        "(docs/spec.md, \"Spatial arms\")"));
      if (spec.spatial && !spatial_key(jn))
        (jn.has("axis") ? jn["axis"] : jn)
            .fail(
                "a joint in the planar form, but joint 1 is in the spatial form: a spec's "
                "joints are all planar or all spatial; a spatial joint needs axis: [x, y, z]");
    }
    JointSpec j = read_joint(jn, spec.spatial);
    for (const auto& other : spec.joints)
      if (other.name == j.name) jn["name"].fail(fmt::format("duplicate joint name '{}'", j.name));
    spec.joints.push_back(std::move(j));
  }
  if (const std::string problem = arity_problem(spec); !problem.empty()) joints.fail(problem);
  // A planar arm written in the spatial form is the planar spec of that arm (its kernels).
  if (spec.spatial)
    if (std::optional<RobotSpec> planar = planar_form(spec)) spec = std::move(*planar);

  if (root.has("control")) {
    const Node c = root["control"];
    read_control(spec, &c);
  } else {
    read_control(spec, nullptr);
  }
  return spec;
}

RobotSpec parse_robot_spec(const std::string& yaml, const std::string& file) {
  return read_robot_spec(parse_yaml(yaml, file));
}

RobotSpec load_robot_spec(const std::string& path) { return read_robot_spec(load_yaml_file(path)); }

}  // namespace underact::description
