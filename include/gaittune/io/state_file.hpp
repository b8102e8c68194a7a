// The JSON state file of `gaittune dynamics`: a RobotState in the project convention plus measured contact forces.
//
//   base_position [x,y,z]          world, m
//   base_orientation_wxyz [w,x,y,z] world <- base (normalised if within 1e-3 of unit length)
//   base_velocity_body [wx,wy,wz,vx,vy,vz]  base coordinates, rad/s and m/s
//   joint_positions {name: rad}     every moving joint of the model
//   joint_velocities {name: rad/s}  every moving joint of the model
//   contact_forces_world {frame: [fx,fy,fz]}  optional, N, force of the ground on the robot
#pragma once

#include <map>
#include <string>

#include "gaittune/model/model.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune::io {

struct StateFile {
  RobotState state;
  std::map<std::string, Vec3> contactForcesWorld;
};

// Throws InputError naming the file and the field for anything malformed, unknown or non-finite.
StateFile readStateFile(const std::string& path, const Model& model);
StateFile parseStateJson(const std::string& text, const std::string& sourceName, const Model& model);
std::string stateToJson(const Model& model, const RobotState& state);

}  // namespace gaittune::io
