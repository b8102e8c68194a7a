// A named joint pose of an SRDF file (the makers' semantic description beside a URDF): `<group_state name="stand"
// group="..."><joint name="LF_KFE" value="-1.4"/>...</group_state>`, read with TinyXML (which urdfdom brings).
// robot init takes its stand pose, and with it each knee's side, from such a pose.
#pragma once

#include <map>
#include <string>

namespace gaittune::sim {

struct SrdfPose {
  std::string name;
  std::map<std::string, double> joints;  // joint name -> value (rad or m)
};

// The group_state called poseName; with poseName empty, the file's only one, else the one whose name contains
// "stand" (any case) when exactly one does. InputError naming the file and what was expected: not XML, no
// <robot>, no such pose (the names it has listed), a joint without a name, a value that is not a finite number, a
// joint twice in the pose.
SrdfPose readSrdfPose(const std::string& path, const std::string& poseName);

}  // namespace gaittune::sim
