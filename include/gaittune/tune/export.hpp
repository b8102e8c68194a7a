// Gain tables from a best.yaml for use elsewhere, grouped by controller part (stance task-space gains and task
// weights, stance settings, hip-torque baseline gains, step-controller gains and nominal values, swing servo
// gains per joint, swing timing, gait-phase thresholds), with units; one row per speed of a gain schedule.
//
// Formats: yaml (a ROS 2 parameter file: <node>: ros__parameters: <group>: <key>: value with the names of the
// gaittune parameter files (step.k_vx), on/off flags as bool, doubles always with a decimal point, arrays per speed
// for a schedule, units and "tuned" in comments; the provenance under gaittune.*), json (every value with its unit),
// csv (one row per speed, columns "part.field (unit)"), cpp (a header with a constexpr struct, kSchemaVersion and the
// provenance).
#pragma once

#include <string>
#include <vector>

#include "gaittune/tune/results.hpp"

namespace gaittune::tune {

// 2: the YAML is keyed by parameter name (step.k_vx, was step_gains.k_vx), with a node name and typed flags.
constexpr int kExportSchemaVersion = 2;

struct ExportEntry {
  std::string part;   // e.g. "stance_task"
  std::string field;  // e.g. "k_roll", or "hip.kp" (per joint)
  std::string param;  // the ControllerParams name, e.g. "stance.k_roll"
  std::string unit;
};
// Every controller parameter once, in table order.
const std::vector<ExportEntry>& exportEntries();

enum class ExportFormat { Yaml, Json, Csv, Cpp };
ExportFormat exportFormat(const std::string& name);  // InputError("", "--format", ...) for an unknown name

// The stage speeds of a best file (the schedule's, or the first scenario's speed without one).
std::vector<double> exportSpeeds(const BestFile& best);
// node: the ROS 2 node name of the yaml format ("" = rosNodeName(best.problemName)); InputError("", "--node", ...)
// if it is not a ROS 2 name.
std::string exportGains(const BestFile& best, ExportFormat format, const std::string& node = "");
// A problem name as a ROS 2 node name: letters, digits and '_' ('-' and '.' become '_'), not starting with a digit.
std::string rosNodeName(const std::string& problemName);

}  // namespace gaittune::tune
