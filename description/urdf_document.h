// The XML document of a URDF (docs/spec.md, "URDF"): TinyXML's parse (TinyXML is the parser
// urdfdom is built on) into elements with their lines and columns, an index of the links and
// joints, the <transmission> and <ros2_control> blocks urdfdom does not keep, and the checks that
// make it one tree; and urdfdom's parse of the same text, which reads the values. Every error is
// a SpecError naming the file, the element and its line and column.
#pragma once

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <map>
#include <string>
#include <vector>

namespace underact::description::urdf_import {

/// A `<joint>` element, its type and the links it joins.
struct XmlJoint {
  const TiXmlElement* element = nullptr;
  std::string type, parent, child;
};

/// The parsed document and an index of its links and joints (document order kept).
class Document {
 public:
  /// Parses `xml` (`file` names it in messages), indexes it and checks that it is one tree.
  Document(const std::string& xml, std::string file);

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
  [[noreturn]] void fail(const TiXmlNode* e, const std::string& message) const;
  /// `e`'s first child element `tag`, or `e` itself when it has none (for messages).
  static const TiXmlElement* child_or_self(const TiXmlElement* e, const char* tag) {
    const TiXmlElement* c = e->FirstChildElement(tag);
    return c ? c : e;
  }

 private:
  std::string required_attribute(const TiXmlElement* e, const char* attribute,
                                 const std::string& what) const;
  std::string link_of(const TiXmlElement* e, const std::string& joint, const char* tag) const;
  // A URDF is one tree: every joint joins two links that exist, no link is the child of two
  // joints (a closed chain), exactly one link is no joint's child (the root), and every link
  // hangs from it (one that does not sits on a cycle of joints).
  void check_tree();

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

/// urdfdom's model of the same text (it reads the values); urdfdom's first logged error, or its
/// exception, is a SpecError at `<robot>`.
urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const Document& doc);

}  // namespace underact::description::urdf_import
