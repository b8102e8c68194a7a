#include "gaittune/sim/srdf.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "gaittune/common/error.hpp"

namespace gaittune::sim {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string attribute(const TiXmlElement& e, const char* name) {
  const char* v = e.Attribute(name);
  return v ? v : "";
}

}  // namespace

SrdfPose readSrdfPose(const std::string& path, const std::string& poseName) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "a readable SRDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(path, "line " + std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()),
                     std::string("valid XML (") + doc.ErrorDesc() + ")");
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(path, "robot", "an SRDF: a <robot> element holding <group_state> poses");
  std::vector<const TiXmlElement*> states;
  for (const TiXmlElement* g = robot->FirstChildElement("group_state"); g; g = g->NextSiblingElement("group_state"))
    states.push_back(g);
  std::string names;
  for (const auto* g : states) names += (names.empty() ? "" : ", ") + attribute(*g, "name");
  const TiXmlElement* chosen = nullptr;
  if (!poseName.empty()) {
    for (const auto* g : states)
      if (attribute(*g, "name") == poseName) chosen = g;
  } else if (states.size() == 1) {
    chosen = states[0];
  } else {
    int standing = 0;
    for (const auto* g : states)
      if (lower(attribute(*g, "name")).find("stand") != std::string::npos) chosen = g, ++standing;
    if (standing != 1) chosen = nullptr;
  }
  if (!chosen)
    throw InputError(path, "--pose",
                     (poseName.empty() ? std::string("a pose named with --pose") : "a pose named '" + poseName + "'") +
                         " among its group_states (" + (names.empty() ? "it has none" : names) + ")");
  SrdfPose pose;
  pose.name = attribute(*chosen, "name");
  for (const TiXmlElement* j = chosen->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = attribute(*j, "name"), value = attribute(*j, "value");
    const std::string field = "group_state " + pose.name + ", joint " + (name.empty() ? "(no name)" : name);
    if (name.empty()) throw InputError(path, field, "a joint name (name=\"...\")");
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError(path, field, "a finite number as its value (got '" + value + "')");
    if (!pose.joints.emplace(name, v).second) throw InputError(path, field, "each joint once in the pose");
  }
  if (pose.joints.empty()) throw InputError(path, "group_state " + pose.name, "joint values (it has none)");
  return pose;
}

}  // namespace gaittune::sim
