#include "description/mjcf.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "description/structure_hash.h"

namespace underact::description {

namespace {

// An XML attribute value: the five characters XML reserves, escaped.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    const char* entity = c == '&'    ? "&amp;"
                         : c == '<'  ? "&lt;"
                         : c == '>'  ? "&gt;"
                         : c == '"'  ? "&quot;"
                         : c == '\'' ? "&apos;"
                                     : nullptr;
    if (entity)
      out += entity;
    else
      out += c;
  }
  return out;
}

// A number as MJCF reads it back exactly: the shortest text that round-trips (fmt's default).
std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

std::string mjcf_model(const RobotSpec& spec) {
  const int n = spec.dof();
  // The links are drawn as capsules from joint to joint, of a radius that scales with the arm.
  double reach = 0.0;
  for (const auto& j : spec.joints)
    reach = std::max(reach, std::hypot(j.link.length, j.link.length_across));
  const double radius = 0.03 * reach;

  std::string body, actuators;
  for (int i = 0; i < n; ++i) {
    const JointSpec& j = spec.joints[i];
    const std::string indent(static_cast<std::size_t>(4 + 2 * i), ' ');
    // Link i's frame: at the parent's (length, length_across), turned by the zero offset; the
    // hinge then turns it by axis * q about z (docs/spec.md, "Frames").
    const double px = i == 0 ? 0.0 : spec.joints[i - 1].link.length;
    const double py = i == 0 ? 0.0 : spec.joints[i - 1].link.length_across;
    body +=
        fmt::format("{}<body name=\"link{}\" pos=\"{} {} 0\"{}>\n", indent, i + 1, num(px), num(py),
                    j.zero_offset != 0.0 ? fmt::format(" euler=\"0 0 {}\"", num(j.zero_offset))
                                         : std::string());
    std::string joint =
        fmt::format("<joint name=\"{}\" type=\"hinge\" axis=\"0 0 {}\"", escaped(j.name), j.axis);
    if (j.friction.viscous > 0.0) joint += fmt::format(" damping=\"{}\"", num(j.friction.viscous));
    if (j.friction.coulomb > 0.0)
      joint += fmt::format(" frictionloss=\"{}\"", num(j.friction.coulomb));
    if (j.limits)
      joint += fmt::format(" limited=\"true\" range=\"{} {}\"", num((*j.limits)[0]),
                           num((*j.limits)[1]));
    body += fmt::format("{}  {}/>\n", indent, joint);
    // The inertia about the normal is the spec's; the two in-plane moments never act (every
    // joint turns about z) and are set equal to it, which MuJoCo's triangle inequality accepts.
    const double I = j.link.inertia;
    body += fmt::format("{}  <inertial pos=\"{} {} 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n",
                        indent, num(j.link.com), num(j.link.com_across), num(j.link.mass), num(I),
                        num(I), num(I));
    body += fmt::format(
        "{}  <geom type=\"capsule\" fromto=\"0 0 0 {} {} 0\" size=\"{}\" contype=\"0\" "
        "conaffinity=\"0\"/>\n",
        indent, num(j.link.length), num(j.link.length_across), num(radius));
    if (i + 1 == n)
      body += fmt::format("{}  <site name=\"tip\" pos=\"{} {} 0\" size=\"{}\"/>\n", indent,
                          num(j.link.length), num(j.link.length_across), num(radius));
    if (j.actuated) {
      actuators += fmt::format("    <motor name=\"{}\" joint=\"{}\" gear=\"1\"", escaped(j.name),
                               escaped(j.name));
      if (j.torque_limit)
        actuators += fmt::format(" ctrllimited=\"true\" ctrlrange=\"{} {}\"", num(-*j.torque_limit),
                                 num(*j.torque_limit));
      actuators += "/>\n";
    }
  }
  for (int i = n - 1; i >= 0; --i)
    body += fmt::format("{}</body>\n", std::string(static_cast<std::size_t>(4 + 2 * i), ' '));

  std::string passive;
  for (int i : spec.passive_joints())
    passive += fmt::format("{}{}", passive.empty() ? "" : ", ", spec.joints[i].name);
  // An XML comment may not hold "--".
  std::string note = fmt::format(
      "underact {} from {}: the arm in the x-y plane, gravity in the spec's base frame, hinges "
      "about z. Passive (braked, no motor): {}.",
      kUnderactVersion, spec.file, passive.empty() ? "none" : passive);
  for (std::size_t k; (k = note.find("--")) != std::string::npos;) note.replace(k, 2, "- -");
  return fmt::format(
      "<mujoco model=\"{}\">\n"
      "  <!-- {} -->\n"
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option gravity=\"{} {} 0\" integrator=\"RK4\" timestep=\"0.001\">\n"
      "    <flag contact=\"disable\"/>\n"
      "  </option>\n"
      "  <worldbody>\n"
      "{}"
      "  </worldbody>\n"
      "{}"
      "</mujoco>\n",
      escaped(spec.name), note, num(spec.gravity[0]), num(spec.gravity[1]), body,
      actuators.empty() ? std::string() : "  <actuator>\n" + actuators + "  </actuator>\n");
}

}  // namespace underact::description
