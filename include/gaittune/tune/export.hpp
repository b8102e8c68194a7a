// Gain tables from a best.yaml for use elsewhere, grouped by controller part (stance task-space gains and task
// weights, stance settings, hip-torque baseline gains, step-controller gains and nominal values, swing servo
// gains per joint, swing timing, gait-phase thresholds), with units; one row per speed of a gain schedule.
//
// Formats: yaml (ROS-parameter friendly: <node>: ros__parameters: <part>: <field>: value, arrays per speed for a
// schedule, units in comments), json (every value with its unit), csv (one row per speed, columns
// "part.field (unit)"), cpp (a header with a constexpr struct, kSchemaVersion and the provenance).
#pragma once

#include <string>
#include <vector>

#include "gaittune/tune/results.hpp"

namespace gaittune::tune {

constexpr int kExportSchemaVersion = 1;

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
std::string exportGains(const BestFile& best, ExportFormat format);

}  // namespace gaittune::tune
