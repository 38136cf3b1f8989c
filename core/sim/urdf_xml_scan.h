#pragma once
// The XML pre-scan of a URDF file (tinyxml2): liburdfdom gives no line numbers, so the elements'
// lines are collected here first, with the structural checks that need them (names, tree, types).

#include <map>
#include <string>
#include <vector>

namespace dojo::sim {

/// Where a link's elements are in the file.
struct UrdfLinkLines {
  int link = 0;
  int inertial = 0;
  int mass = 0;
  /// One line per `<collision>`, in file order.
  std::vector<int> collisions;
  /// The `<mesh>` line of each collision (0 when it is a primitive).
  std::vector<int> meshes;
};

/// Where a joint's elements are in the file.
struct UrdfJointLines {
  int joint = 0;
  int parent = 0;
  int child = 0;
  int axis = 0;
  int limit = 0;
};

/// What the pre-scan found: the element lines by name, the root link and the tree's shape.
struct UrdfXmlScan {
  int robotLine = 0;
  std::map<std::string, UrdfLinkLines> links;
  std::map<std::string, UrdfJointLines> joints;
  /// The one link that is no joint's child.
  std::string root;
};

/// Parses `text` (the contents of `file`) and checks what liburdfdom would refuse without a line or
/// accept wrongly: malformed XML, a root element other than `<robot>`, links or joints without a
/// name or with a duplicate one, unknown joint types, floating and planar joints, `<mimic>`, a
/// joint's parent or child that is no link, a link with two parents, cycles, and not exactly one
/// root. Throws core::InputError with the file, the element's line and the element.
UrdfXmlScan scanUrdfXml(const std::string& text, const std::string& file);

}  // namespace dojo::sim
