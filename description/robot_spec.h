// Robot spec: a serial arm with actuated and passive (braked) joints (docs/spec.md), planar
// (revolute joints about parallel axes, the paper's arms) or spatial (revolute and prismatic
// joints about any axis, docs/spec.md "Spatial arms"). Loaded from YAML or URDF and validated;
// every error is a SpecError naming the file, line, column, key and value.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "description/yaml_node.h"

namespace underact::description {

// Limits on a spec's values (docs/cli.md, "Input files and limits"): beyond them a run is not
// physics any more, and products of them could overflow to infinity. Each is an error at its
// line naming the limit.
inline constexpr int kMaxJoints = 100;
inline constexpr double kMaxMass = 1e6;           ///< kg
inline constexpr double kMaxInertia = 1e6;        ///< kg m^2
inline constexpr double kMaxLength = 1e3;         ///< m (length and com)
inline constexpr double kMaxFriction = 1e6;       ///< N m s/rad (viscous), N m (Coulomb, static)
inline constexpr double kMaxTorque = 1e6;         ///< N m (torque limits, disturbance torques)
inline constexpr double kMaxGravity = 1e3;        ///< m/s^2, per component
inline constexpr double kMaxJointLimitDeg = 1e4;  ///< degrees, each end of limits_deg

/// Link i: mass m_i, inertia I_i about its centre of mass, and in link i's frame (origin on
/// joint i's axis, x axis at angle theta_i, docs/spec.md "Frames") the next joint (l_i along,
/// its across part) and the COM (l_ci along, its across part).
struct LinkSpec {
  double mass = 0.0;           ///< kg
  double inertia = 0.0;        ///< kg·m², about the COM, about the plane's normal
  double length = 0.0;         ///< m, along x: joint axis to the next joint (last: to the tip)
  double com = 0.0;            ///< m, along x: joint axis to the COM
  double length_across = 0.0;  ///< m, along y (x rotated +90°): the next joint's (tip's) offset
  double com_across = 0.0;     ///< m, along y: the COM's offset from the link's x axis
};

/// Joint friction of the plant (the controllers do not know it).
struct FrictionSpec {
  double viscous = 0.0;  ///< N·m·s/rad
  double coulomb = 0.0;  ///< N·m
};

/// A rigid transform from a child frame to its parent: a point p of the child frame is at
/// rotation p + xyz in the parent's.
struct Transform {
  std::array<double, 3> xyz{0.0, 0.0, 0.0};                                     ///< m
  std::array<double, 9> rotation{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};  ///< row-major
};

/// The kinds of joint of a spatial arm.
enum class JointType { revolute, prismatic };

/// Joint i and link i of a spatial arm (docs/spec.md, "Spatial arms"), URDF's convention: link
/// i's frame is joint i's frame; at q_i = 0 it is `origin` in link i-1's frame (the base frame
/// for i = 0), and q_i turns it about `axis` (revolute, rad) or slides it along `axis`
/// (prismatic, m), the axis in link i's own frame. The mass is the JointSpec's link.mass.
struct SpatialJointSpec {
  JointType type = JointType::revolute;
  Transform origin;
  std::array<double, 3> axis{0.0, 0.0, 1.0};  ///< unit
  std::array<double, 3> com{0.0, 0.0, 0.0};   ///< m: link i's centre of mass in its frame
  /// kg·m², about the COM in the axes of link i's frame: ixx, ixy, ixz, iyy, iyz, izz.
  std::array<double, 6> inertia{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

struct JointSpec {
  std::string name;
  bool actuated = true;
  /// +1: q turns link i counter-clockwise about the plane's normal; -1: clockwise (a URDF axis
  /// pointing the other way). theta_i = theta_{i-1} + axis * q_i + zero_offset.
  int axis = 1;
  double zero_offset = 0.0;  ///< rad: link i's angle relative to link i-1's frame at q_i = 0
  /// rad, [lower, upper] in the joint's own coordinate q_i; none = the full circle.
  std::optional<std::array<double, 2>> limits;
  /// The range `underact check` samples: the limits, else the full circle [-pi, pi).
  std::array<double, 2> range() const;
  std::optional<double> torque_limit;  ///< N·m; actuated joints only
  FrictionSpec friction;
  LinkSpec link;             ///< planar arms: all of it; spatial arms: the mass only
  SpatialJointSpec spatial;  ///< spatial arms only
};

/// Task coordinates of the tip, in the order of the task vector: planar (x, y, phi), spatial
/// (x, y, z), the tip's position in the base frame, then (roll, pitch, yaw), its orientation
/// (the rows of J's angular velocity: docs/spatial.md, "Control").
enum TaskCoordinate : int { kTaskX = 0, kTaskY = 1, kTaskPhi = 2, kTaskZ = 2 };
const char* task_coordinate_name(int c, bool spatial = false);

struct RobotSpec {
  std::string file;  ///< where it was loaded from (for messages)
  /// Every file it was read from: the spec or URDF; an overlay, then its URDF. What a result
  /// computed from the description depends on (a sweep's fingerprint hashes their text).
  std::vector<std::string> sources;
  std::string name;                           ///< [a-z][a-z0-9_]*: the C prefix of generated code
  std::array<double, 2> gravity{0.0, -9.81};  ///< m/s² in the base frame (planar arms)
  std::vector<JointSpec> joints;              ///< base to tip
  /// A spatial arm (docs/spec.md, "Spatial arms"): the joints' `spatial`, `gravity3` and
  /// `tip` describe it, and the planar fields (gravity, LinkSpec but its mass, axis,
  /// zero_offset) are unused.
  bool spatial = false;
  std::array<double, 3> gravity3{0.0, 0.0, -9.81};  ///< m/s² in the base frame (spatial arms)
  Transform tip;  ///< spatial arms: the tip frame in link n's frame
  /// q_c of eq. (5): the r joint indices controlled first, in the order of qc_dd.
  std::vector<int> controlled;
  /// x_a of eq. (9): r indices into the task coordinates (x, y, phi), spatial (x, y, z);
  /// empty when n > 3 (no Cartesian law).
  std::vector<int> cartesian;

  int dof() const { return static_cast<int>(joints.size()); }
  int actuated_count() const;
  int passive_count() const { return dof() - actuated_count(); }
  /// Indices of the actuated joints (q_a of eq. (2)), in spec order.
  std::vector<int> actuated_joints() const;
  /// Indices of the passive joints (q_p of eq. (2)), in spec order.
  std::vector<int> passive_joints() const;
  /// The index of the joint called `name`, or -1.
  int find_joint(std::string_view name) const;
  /// q_d of eq. (5): the actuated joints not in q_c, in spec order (p of them).
  std::vector<int> driving_joints() const;
  bool has_cartesian() const { return !cartesian.empty(); }
  /// True when some link has an across offset, or some joint an axis of -1 or a zero offset:
  /// the geometry beyond the paper's links-on-a-line model (docs/spec.md, "Frames").
  bool has_general_geometry() const;
  /// Which of the general geometry's quantities some joint or link uses (docs/abi.md,
  /// "Parameters"): each kind is a run-time parameter of the generated kernels when present,
  /// an exact zero folded in when absent. Axis signs are always folded in (structural).
  bool has_zero_offsets() const;
  bool has_length_across() const;
  bool has_com_across() const;
};

/// The three kinds of offset of the general geometry (docs/abi.md, "Parameters"), in the order
/// the generated NAME_params holds those an arm has: each is absent from an arm (zero for every
/// joint) or present (a run-time parameter of every link).
struct OffsetKind {
  const char* field;                        ///< NAME_params' member: "zero_offset", ...
  const char* what;                         ///< its unit and meaning, for comments
  bool (RobotSpec::*present)() const;       ///< whether an arm has it
  double (*value)(const JointSpec& joint);  ///< its value at a joint
};
inline constexpr std::array<OffsetKind, 3> kOffsetKinds{{
    {"zero_offset", "o_i, rad", &RobotSpec::has_zero_offsets,
     [](const JointSpec& j) { return j.zero_offset; }},
    {"length_across", "m, the next joint's across offset", &RobotSpec::has_length_across,
     [](const JointSpec& j) { return j.link.length_across; }},
    {"com_across", "m, the COM's across offset", &RobotSpec::has_com_across,
     [](const JointSpec& j) { return j.link.com_across; }},
}};

/// Loads and validates a robot spec file (YAML only; load_robot_description in
/// description/robot_description.h takes a URDF too). Throws SpecError on any problem.
RobotSpec load_robot_spec(const std::string& path);
/// Validates a robot spec given as YAML text; `file` names it in messages.
RobotSpec parse_robot_spec(const std::string& yaml, const std::string& file);
/// Validates an already-parsed document (the root node).
RobotSpec read_robot_spec(const Node& root);

// Shared by the YAML spec and the URDF reader (description/urdf_reader.h), so both formats
// apply the same rules.

/// A spec name, `[a-z][a-z0-9_]*` (a C prefix); an error at `n` otherwise.
std::string read_spec_name(const Node& n);
/// Why `spec`'s joints cannot make an underactuated arm (n < 2, or r < p), or "" when they can.
std::string arity_problem(const RobotSpec& spec);
/// Sets spec.controlled and spec.cartesian from a `control:` map (null: the defaults of
/// docs/spec.md, "Defaults of control"). The joints must be set.
void read_control(RobotSpec& spec, const Node* control);

/// The keys `xyz: [x, y, z]` (m) and `rpy_deg: [roll, pitch, yaw]` (degrees about the fixed x,
/// y, z axes, as URDF's rpy) of map `n`, each optional (zero): the frame they give. The map's
/// other keys are the caller's to check.
Transform read_frame_keys(const Node& n);
/// A joint's `friction: {viscous, coulomb}` (each optional, N m s/rad and N m, >= 0) into `f`.
void read_friction_keys(const Node& n, FrictionSpec& f);
/// A link's inertial values without its geometry (a URDF overlay's `joints:`, docs/spec.md):
/// planar `{mass, inertia, com}` (com a number along the link or [along, across]), spatial
/// `{mass, com: [x, y, z], inertia: {ixx, ...}}`, into j.link (and j.spatial). j's other values
/// (a spatial joint's type) must be set.
void read_link_inertial(const Node& n, JointSpec& j, bool spatial);

}  // namespace underact::description
