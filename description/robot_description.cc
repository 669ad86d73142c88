#include "description/robot_description.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "description/urdf_reader.h"
#include "description/yaml_node.h"

namespace underact::description {

bool is_urdf_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".urdf" || ext == ".xml";
}

RobotSpec parse_robot_description(const std::string& text, const std::string& file) {
  if (is_urdf_path(file)) return parse_urdf(text, file);
  const Node root = parse_yaml(text, file);
  return is_urdf_overlay(root) ? read_urdf_overlay(root) : read_robot_spec(root);
}

RobotSpec load_robot_description(const std::string& path) {
  return parse_robot_description(read_text_file(path), path);
}

void fail_at_name(const std::string& path, const std::string& message) {
  if (is_urdf_path(path)) fail_at_urdf_robot(read_text_file(path), path, "robot name: " + message);
  const Node root = load_yaml_file(path);
  if (root.is_map() && root.has("name")) root["name"].fail(message);
  if (is_urdf_overlay(root)) root["urdf"].fail("the URDF's robot name: " + message);
  throw SpecError(path, 1, 1, message);
}

}  // namespace underact::description
