#include "description/urdf_actuation.h"

#include <fmt/format.h>

#include <set>

namespace underact::description::urdf_import {

std::vector<bool> actuation(const Document& doc, const std::vector<std::string>& joints,
                            const std::optional<Node>& passive, std::string& source) {
  std::set<std::string> active;
  auto index = [&](const std::string& name) {
    for (std::size_t k = 0; k < joints.size(); ++k)
      if (joints[k] == name) return static_cast<int>(k);
    return -1;
  };
  auto check_named = [&](const TiXmlElement* e, const char* where) {
    const char* name = e->Attribute("name");
    if (!name || !doc.has_joint(name))
      doc.fail(e, fmt::format("{} <joint name=\"{}\">: not a joint of this URDF", where,
                              name ? name : ""));
    return std::string(name);
  };
  std::vector<bool> actuated(joints.size(), true);
  if (passive) {
    const Node& list = *passive;
    list.expect_sequence();
    std::set<int> seen;
    for (int i = 0; i < list.size(); ++i) {
      const Node e = list.at(i);
      const int k = index(e.as_string());
      if (k < 0)
        e.fail(
            fmt::format("'{}' is not a revolute or continuous joint of the chain", e.as_string()));
      if (!seen.insert(k).second) e.fail(fmt::format("'{}' is listed twice", e.as_string()));
      actuated[k] = false;
    }
    return actuated;
  }
  if (!doc.ros2_control().empty()) {
    source =
        " (passive: the joints without a <command_interface> in <ros2_control>; an overlay's "
        "passive: sets them)";
    for (const TiXmlElement* block : doc.ros2_control())
      for (const TiXmlElement* j = block->FirstChildElement("joint"); j;
           j = j->NextSiblingElement("joint")) {
        const std::string name = check_named(j, "<ros2_control>");
        if (j->FirstChildElement("command_interface")) active.insert(name);
      }
  } else if (!doc.transmissions().empty()) {
    source =
        " (passive: the joints without a <transmission> <actuator>; an overlay's passive: sets "
        "them)";
    for (const TiXmlElement* t : doc.transmissions()) {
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
  for (std::size_t k = 0; k < joints.size(); ++k) actuated[k] = active.count(joints[k]) > 0;
  return actuated;
}

}  // namespace underact::description::urdf_import
