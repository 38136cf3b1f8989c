// The URDF pre-scan.
//
// 1. tinyxml2 parses the text once, keeping line numbers; a syntax error is reported at its line.
// 2. Every <link> and <joint> directly under <robot> is indexed by name with the lines of the
//    elements later checks point at (inertial, mass, collisions and meshes; parent, child, axis,
//    limit), so errors found after liburdfdom has parsed the file still name a line.
// 3. The tree is checked here, where the lines are: joint types, parent and child links that
//    exist, one parent per link, no cycle (walking up from every link), exactly one root.
#include "core/sim/urdf_xml_scan.h"

#include <set>

#include <tinyxml2.h>

#include "core/base/input_error.h"

namespace dojo::sim {

using core::InputError;

namespace {

// An attribute's text, or "" when it is missing.
std::string attribute(const tinyxml2::XMLElement& element, const char* name) {
  const char* value = element.Attribute(name);
  return value ? value : "";
}

// The lines of one <link>'s elements.
UrdfLinkLines linkLines(const tinyxml2::XMLElement& link) {
  UrdfLinkLines lines;
  lines.link = link.GetLineNum();
  if (const auto* inertial = link.FirstChildElement("inertial")) {
    lines.inertial = inertial->GetLineNum();
    if (const auto* mass = inertial->FirstChildElement("mass")) lines.mass = mass->GetLineNum();
  }
  for (const auto* c = link.FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
    lines.collisions.push_back(c->GetLineNum());
    const auto* geometry = c->FirstChildElement("geometry");
    const auto* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
    lines.meshes.push_back(mesh ? mesh->GetLineNum() : 0);
  }
  return lines;
}

// The line of a child element, or the parent's own line when it is missing.
int lineOf(const tinyxml2::XMLElement& parent, const char* child) {
  const auto* element = parent.FirstChildElement(child);
  return element ? element->GetLineNum() : parent.GetLineNum();
}

}  // namespace

UrdfXmlScan scanUrdfXml(const std::string& text, const std::string& file) {
  // Parse, with the line of any syntax error.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError({.file = file, .line = doc.ErrorLineNum(), .key = "xml"},
                     std::string("malformed XML: ") + doc.ErrorName());
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw InputError({.file = file, .line = robot ? robot->GetLineNum() : 1, .key = "robot"},
                     "the root element must be <robot>");
  UrdfXmlScan scan;
  scan.robotLine = robot->GetLineNum();

  // Links by name.
  for (const auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const std::string name = attribute(*link, "name");
    if (name.empty())
      throw InputError({.file = file, .line = link->GetLineNum(), .key = "link"}, "a link needs a name");
    if (scan.links.count(name))
      throw InputError({.file = file, .line = link->GetLineNum(), .key = "link[" + name + "]"}, "duplicate link name");
    scan.links[name] = linkLines(*link);
  }
  if (scan.links.empty())
    throw InputError({.file = file, .line = scan.robotLine, .key = "robot"}, "the robot has no <link>");

  // Joints: name, supported type, links that exist, one parent per child.
  static const std::set<std::string> kBuilt = {"revolute", "continuous", "prismatic", "fixed"};
  std::map<std::string, std::string> parentOf;  // child link → parent link
  for (const auto* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    const std::string name = attribute(*joint, "name");
    const int line = joint->GetLineNum();
    if (name.empty()) throw InputError({.file = file, .line = line, .key = "joint"}, "a joint needs a name");
    const std::string key = "joint[" + name + "]";
    if (scan.joints.count(name)) throw InputError({.file = file, .line = line, .key = key}, "duplicate joint name");
    const std::string type = attribute(*joint, "type");
    if (type == "floating" || type == "planar")
      throw InputError({.file = file, .line = line, .key = key + ".type"},
                       "'" + type + "' joints are not supported (revolute, continuous, prismatic, fixed)");
    if (!kBuilt.count(type))
      throw InputError({.file = file, .line = line, .key = key + ".type"},
                       "unknown joint type '" + type + "' (revolute, continuous, prismatic, fixed)");
    if (const auto* mimic = joint->FirstChildElement("mimic"))
      throw InputError({.file = file, .line = mimic->GetLineNum(), .key = key + ".mimic"},
                       "mimic joints are not supported");
    UrdfJointLines lines{.joint = line,
                         .parent = lineOf(*joint, "parent"),
                         .child = lineOf(*joint, "child"),
                         .axis = lineOf(*joint, "axis"),
                         .limit = lineOf(*joint, "limit")};
    const auto* parentElement = joint->FirstChildElement("parent");
    const auto* childElement = joint->FirstChildElement("child");
    const std::string parent = parentElement ? attribute(*parentElement, "link") : "";
    const std::string child = childElement ? attribute(*childElement, "link") : "";
    if (parent.empty())
      throw InputError({.file = file, .line = lines.parent, .key = key + ".parent"}, "missing parent link");
    if (child.empty())
      throw InputError({.file = file, .line = lines.child, .key = key + ".child"}, "missing child link");
    if (!scan.links.count(parent))
      throw InputError({.file = file, .line = lines.parent, .key = key + ".parent"},
                       "link '" + parent + "' is not defined");
    if (!scan.links.count(child))
      throw InputError({.file = file, .line = lines.child, .key = key + ".child"},
                       "link '" + child + "' is not defined");
    if (parent == child)
      throw InputError({.file = file, .line = lines.child, .key = key + ".child"}, "a link cannot be its own parent");
    if (parentOf.count(child))
      throw InputError({.file = file, .line = lines.child, .key = key + ".child"},
                       "link '" + child + "' already has the parent '" + parentOf[child] +
                           "' (a closed loop; URDF describes trees)");
    parentOf[child] = parent;
    scan.joints[name] = lines;
  }

  // Cycles: walking up from any link must end at a link without a parent.
  for (const auto& [name, lines] : scan.links) {
    std::set<std::string> seen{name};
    for (auto up = parentOf.find(name); up != parentOf.end(); up = parentOf.find(up->second))
      if (!seen.insert(up->second).second)
        throw InputError({.file = file, .line = lines.link, .key = "link[" + name + "]"},
                         "the joints form a cycle through link '" + up->second + "'");
  }

  // Exactly one root.
  std::vector<std::string> roots;
  for (const auto& [name, lines] : scan.links)
    if (!parentOf.count(name)) roots.push_back(name);
  if (roots.size() != 1) {
    std::string names;
    for (const auto& r : roots) names += (names.empty() ? "" : ", ") + r;
    throw InputError({.file = file, .line = scan.links[roots[1]].link, .key = "link[" + roots[1] + "]"},
                     "the robot has several root links (" + names + "); join them with joints");
  }
  scan.root = roots.front();
  return scan;
}

}  // namespace dojo::sim
