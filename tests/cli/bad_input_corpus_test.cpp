// The bad-input corpus: one file (tests/cli/bad_input/<kind>/) or one argument per case, for every verb. Each case
// runs the built binary and must exit 2 with a message naming the file and the field (and what was expected), before
// any simulation, leaving every file of a pre-populated output folder (a tuned study: best.yaml, study.sqlite,
// summary, replay/, plus a robot YAML, a problem and an exported gain file) and of the corpus itself byte-for-byte
// unchanged, with no new file or folder anywhere in them.
//
// Cases: truncated and non-UTF-8 files, YAML alias bombs (and an XML entity bomb), duplicate keys, huge numbers
// (1e400), NaN/Inf as text, negative durations, unknown enum values, unknown keys, paths that are folders, outputs
// under a regular file. Kinds: problem (tune), best (replay, cycle, export, robustness), report (a tuned folder),
// study (study), commands (simulate --commands), params (simulate --params, cycle --params, robustness --params), robot (simulate --robot, robot
// check, problem init), urdf (simulate --model, robot init, verify, dynamics), srdf (robot init --srdf), state
// (dynamics), and command-line values.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "tune/tune_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using gaittune::testing::CliResult;
using gaittune::testing::freshTempDir;
using gaittune::testing::snapshot;
using gaittune::tune::testing::readText;
using gaittune::tune::testing::writeText;

const std::string kCorpus = std::string(GAITTUNE_SOURCE_DIR) + "/tests/cli/bad_input";

struct Case {
  const char* id;
  const char* args;           // {C} corpus folder, {O} the pre-populated output folder, {S} the source tree
  const char* file;           // must appear in the message (placeholders as in args)
  const char* field;          // must appear in the message
  const char* expected = "";  // if not empty: must appear too (what was expected)
};

// clang-format off
const Case kCases[] = {
    // ---- tune: problem files
    {"problem truncated", "tune {C}/problem/truncated.yaml --out {O}", "problem/truncated.yaml", "line 1", "valid YAML"},
    {"problem truncated flow", "tune {C}/problem/truncated_flow.yaml --out {O}", "problem/truncated_flow.yaml", "line", "valid YAML"},
    {"problem non-UTF-8", "tune {C}/problem/non_utf8.yaml --out {O}", "problem/non_utf8.yaml", "line 2, column", "UTF-8"},
    {"problem alias bomb", "tune {C}/problem/alias_bomb.yaml --out {O}", "problem/alias_bomb.yaml", "line", "alias"},
    {"problem duplicate key", "tune {C}/problem/duplicate_key.yaml --out {O}", "problem/duplicate_key.yaml", "optimizer.max_evaluations", "each key once"},
    {"problem duplicate top key", "tune {C}/problem/duplicate_top_key.yaml --out {O}", "problem/duplicate_top_key.yaml", "controller", "each key once"},
    {"problem 1e400 duration", "tune {C}/problem/huge_duration.yaml --out {O}", "problem/huge_duration.yaml", "scenarios[0].duration_s", "a number in"},
    {"problem envelope and speeds", "tune {C}/problem/envelope_with_speeds.yaml --out {O}", "problem/envelope_with_speeds.yaml", "envelope", "not both"},
    {"problem envelope not rising", "tune {C}/problem/envelope_not_rising.yaml --out {O}", "problem/envelope_not_rising.yaml", "envelope.vy_m_s[1]", "rising values"},
    {"problem envelope steered scenario", "tune {C}/problem/envelope_scenario_steered.yaml --out {O}", "problem/envelope_scenario_steered.yaml", "scenarios[0].yaw_rate_rad_s", "the envelope's stages set it"},
    {"problem 1e400 evaluations", "tune {C}/problem/huge_evaluations.yaml --out {O}", "problem/huge_evaluations.yaml", "optimizer.max_evaluations", "a whole number"},
    {"problem .nan speed", "tune {C}/problem/nan_speed.yaml --out {O}", "problem/nan_speed.yaml", "scenarios[0].speed_m_s", "a number in"},
    {"problem .inf step", "tune {C}/problem/inf_step.yaml --out {O}", "problem/inf_step.yaml", "optimizer.initial_step", "a number in"},
    {"problem nan bound", "tune {C}/problem/nan_plain_bound.yaml --out {O}", "problem/nan_plain_bound.yaml", "parameters[0].bounds[0]", "a number in"},
    {"problem -.inf weight", "tune {C}/problem/neg_inf_weight.yaml --out {O}", "problem/neg_inf_weight.yaml", "objective.survival", "a number in"},
    {"problem negative duration", "tune {C}/problem/negative_duration.yaml --out {O}", "problem/negative_duration.yaml", "scenarios[0].duration_s", "a number in"},
    {"problem negative warmup", "tune {C}/problem/negative_warmup.yaml --out {O}", "problem/negative_warmup.yaml", "scenarios[0].warmup_s", "a number in"},
    {"problem unknown controller", "tune {C}/problem/unknown_controller.yaml --out {O}", "problem/unknown_controller.yaml", "controller", "osc-turbo"},
    {"problem unknown algorithm", "tune {C}/problem/unknown_algorithm.yaml --out {O}", "problem/unknown_algorithm.yaml", "optimizer.algorithm", "LN_MAGIC"},
    {"problem unknown terrain", "tune {C}/problem/unknown_terrain.yaml --out {O}", "problem/unknown_terrain.yaml", "scenarios[0].terrain", "lava"},
    {"problem unknown scale", "tune {C}/problem/unknown_scale.yaml --out {O}", "problem/unknown_scale.yaml", "parameters[0].scale", "cubic"},
    {"problem unknown key", "tune {C}/problem/unknown_key.yaml --out {O}", "problem/unknown_key.yaml", "optimizer.sede", "a known key"},
    {"problem model is a folder", "tune {C}/problem/model_is_directory.yaml --out {O}", "problem/model_is_directory.yaml", "model", "URDF"},
    {"problem base_params is a folder", "tune {C}/problem/base_params_is_directory.yaml --out {O}", "problem/base_params_is_directory.yaml", "base_params", "parameter file"},
    {"problem base_params name too long", "tune {C}/problem/base_params_name_too_long.yaml --out {O}", "problem/base_params_name_too_long.yaml", "base_params", "File name too long"},
    {"problem empty", "tune {C}/problem/empty.yaml --out {O}", "problem/empty.yaml", "(top level)", "a map"},
    {"problem top-level list", "tune {C}/problem/top_level_list.yaml --out {O}", "problem/top_level_list.yaml", "(top level)", "a map"},
    {"problem two documents", "tune {C}/problem/two_documents.yaml --out {O}", "problem/two_documents.yaml", "line", "one YAML document"},
    {"problem bad base_params", "tune {C}/problem/bad_base_params.yaml --out {O}", "params/nan_value.yaml", "gait.stance_time", "a value in"},
    {"tune problem is a folder", "tune {C}/problem --out {O}", "bad_input/problem", "problem", "directory"},
    {"tune --out under a file", "tune {S}/problems/tiny.yaml --out {O}/best.yaml/study", "best.yaml/study", "--out", "is a file"},
    {"tune --out is a file", "tune {S}/problems/tiny.yaml --out {O}/summary.md", "summary.md", "--out", "existing file"},
    {"tune --budget 0", "tune {S}/problems/tiny.yaml --out {O} --budget 0", "input", "--budget", "[1, 1000000]"},
    {"tune --budget text", "tune {S}/problems/tiny.yaml --out {O} --budget lots", "input", "--budget", "lots"},
    {"tune --budget 1e400", "tune {S}/problems/tiny.yaml --out {O} --budget 1e400", "input", "--budget", "1e400"},
    {"tune --seed negative", "tune {S}/problems/tiny.yaml --out {O} --seed -1", "input", "--seed", "-1"},
    {"tune --seed 2.5", "tune {S}/problems/tiny.yaml --out {O} --seed 2.5", "input", "--seed", "2.5"},
    {"tune --resume --seed of another search", "tune {O}/problem.yaml --out {O} --resume --seed 999", "{O}/study.sqlite", "--seed", "the study's own seed"},

    // ---- study: a tune output folder or its study.sqlite
    {"study --top 0", "study {O} --top 0", "input", "--top", "at least 1"},
    {"study --json and --csv", "study {O} --json --csv", "input", "--csv", "not both"},
    {"study folder without a store", "study {C}/params", "bad_input/params/study.sqlite", "study", "study.sqlite"},
    {"study not a store", "study {O}/best.yaml", "best.yaml", "study", "a study store"},

    // ---- replay, cycle, export: best.yaml
    {"best truncated", "replay {C}/best/truncated.yaml --out {O}/replay", "best/truncated.yaml", "line", "valid YAML"},
    {"best non-UTF-8", "replay {C}/best/non_utf8.yaml --out {O}/replay", "best/non_utf8.yaml", "line 3, column", "UTF-8"},
    {"best alias bomb", "cycle {C}/best/alias_bomb.yaml --out {O}/cycle", "best/alias_bomb.yaml", "line", "alias"},
    {"best duplicate key", "replay {C}/best/duplicate_key.yaml --out {O}/replay", "best/duplicate_key.yaml", "stages[0].objective", "each key once"},
    {"best 1e400 objective", "replay {C}/best/huge_objective.yaml --out {O}/replay", "best/huge_objective.yaml", "stages[0].objective", "a number"},
    {"best .nan score", "cycle {C}/best/nan_score.yaml --out {O}/cycle", "best/nan_score.yaml", "stages[0].score", "a finite number"},
    {"best .inf tuned value", "export {C}/best/inf_tuned.yaml -o {O}/gains.yaml", "best/inf_tuned.yaml", "stages[0].tuned.stance.k_roll", "a finite number"},
    {"best nan param", "export {C}/best/nan_param.yaml --format json -o {O}/gains.yaml", "best/nan_param.yaml", "stance.k_roll", "a number"},
    {"best negative calls", "replay {C}/best/negative_calls.yaml --out {O}/replay", "best/negative_calls.yaml", "stages[0].calls", "at least 0"},
    {"best unknown controller", "replay {C}/best/unknown_controller.yaml --out {O}/replay", "best/unknown_controller.yaml", "controller", "osc-turbo"},
    {"best unknown param", "export {C}/best/unknown_param.yaml -o {O}/gains.yaml", "best/unknown_param.yaml", "stance.k_wobble", "a known parameter"},
    {"best schema", "cycle {C}/best/schema_2.yaml --out {O}/cycle", "best/schema_2.yaml", "schema", "1 (got 2)"},
    {"best missing stages", "export {C}/best/no_stages.yaml", "best/no_stages.yaml", "stages", "present"},
    {"best bad embedded problem", "replay {C}/best/bad_problem_text.yaml --out {O}/replay", "best/bad_problem_text.yaml", "problem_text", "each key once"},
    {"robustness best duplicate key", "robustness {C}/best/duplicate_key.yaml --out {O}/robustness", "best/duplicate_key.yaml", "stages[0].objective", "each key once"},
    {"robustness --params alias bomb", "robustness --params {C}/params/alias_bomb.yaml --speed 1 --out {O}/robustness", "params/alias_bomb.yaml", "line", "alias"},
    {"robustness --out under a file", "robustness {O}/best.yaml --out {O}/best.yaml/robustness", "best.yaml/robustness", "--out", "is a file"},
    {"replay best is a folder", "replay {C}/best --out {O}/replay", "bad_input/best", "best", "directory"},
    {"replay --out under a file", "replay {O}/best.yaml --out {O}/best.yaml/replay", "best.yaml/replay", "--out", "is a file"},
    {"cycle --out under a file", "cycle {O}/best.yaml --out {O}/summary.md/cycle", "summary.md/cycle", "--out", "is a file"},
    {"export -o under a file", "export {O}/best.yaml -o {O}/best.yaml/gains.yaml", "best.yaml/gains.yaml", "-o", "is a file"},
    {"export -o is a folder", "export {O}/best.yaml -o {O}/best_replay", "best_replay", "-o", "folder"},
    {"export unknown format", "export {O}/best.yaml --format xml -o {O}/gains.yaml", "input", "--format", "xml"},
    {"export --node not a ROS name", "export {O}/best.yaml --node 9lives -o {O}/gains2.yaml", "input", "--node", "9lives"},
    {"export --node with json", "export {O}/best.yaml --format json --node n -o {O}/gains2.json", "input", "--node", "--format yaml"},

    // ---- report: a tuned folder
    {"report folder without best.yaml", "report {C}/best", "bad_input/best", "best.yaml", "a folder written by gaittune tune"},
    {"report not a folder", "report {C}/best/truncated.yaml", "best/truncated.yaml", "dir", "a folder written by gaittune tune"},
    {"report best truncated", "report {C}/report", "report/best.yaml", "line", "valid YAML"},
    {"report --fps 0", "report {O} --fps 0", "input", "--fps", "a sample rate"},
    {"report --fps nan", "report {O} --fps nan", "input", "--fps", "a sample rate"},
    {"report --replay missing", "report {O} --replay {O}/no_such_replay", "no_such_replay", "--replay", "trajectory.csv"},
    {"report --out under a file", "report {O} --out {O}/best.yaml/report.html", "best.yaml/report.html", "--out", "is a file"},
    {"report --out is a folder", "report {O} --out {O}/best_replay", "best_replay", "--out", "folder"},

    // ---- simulate --params (and cycle --params): controller parameter files
    // ---- simulate --commands: command schedules (courses)
    {"commands truncated", "simulate --commands {C}/commands/truncated.yaml --out {O}/sim", "commands/truncated.yaml", "line 2", "key"},
    {"commands .nan speed", "simulate --commands {C}/commands/nan_speed.yaml --out {O}/sim", "commands/nan_speed.yaml", "commands[0].vx", "a value in"},
    {"commands 1e400 speed", "simulate --commands {C}/commands/huge_speed.yaml --out {O}/sim", "commands/huge_speed.yaml", "commands[0].vx", "a number in"},
    {"commands times not rising", "simulate --commands {C}/commands/time_not_rising.yaml --out {O}/sim", "commands/time_not_rising.yaml", "commands[1].t", "a time after"},
    {"commands first time not 0", "simulate --commands {C}/commands/first_not_zero.yaml --out {O}/sim", "commands/first_not_zero.yaml", "commands[0].t", "0 (the first step"},
    {"commands rate and heading", "simulate --commands {C}/commands/rate_and_heading.yaml --out {O}/sim", "commands/rate_and_heading.yaml", "commands[0]", "not both"},
    {"commands unknown key", "simulate --commands {C}/commands/unknown_key.yaml --out {O}/sim", "commands/unknown_key.yaml", "commands[0].yaw", "one of t, vx"},
    {"commands yaw rate out of range", "simulate --commands {C}/commands/yaw_rate_out_of_range.yaml --out {O}/sim", "commands/yaw_rate_out_of_range.yaml", "commands[0].wz", "[-10, 10]"},
    {"commands duration before last", "simulate --commands {C}/commands/duration_before_last.yaml --out {O}/sim", "commands/duration_before_last.yaml", "duration_s", "past the last step"},
    {"commands empty list", "simulate --commands {C}/commands/empty_list.yaml --out {O}/sim", "commands/empty_list.yaml", "commands", "at least one step"},
    {"commands missing vx", "simulate --commands {C}/commands/missing_vx.yaml --out {O}/sim", "commands/missing_vx.yaml", "commands[0].vx", "a forward speed"},
    {"commands is a folder", "simulate --commands {C}/commands --out {O}/sim", "commands", "--commands", "a command schedule"},
    {"commands beside --speed", "simulate --commands {S}/problems/courses/turn-90.yaml --speed 2 --out {O}/sim", "input", "--speed", "either --speed or --commands"},
    {"cycle command not three numbers", "cycle --params {S}/problems/params/hand.yaml --command 1,2 --out {O}/cycle", "input", "--command", "three numbers"},
    {"cycle command out of range", "cycle --params {S}/problems/params/hand.yaml --command 1,9,0 --out {O}/cycle", "input", "--command", "|vy| <= 5"},
    {"params truncated", "simulate --controller osc-closed --params {C}/params/truncated.yaml --out {O}/sim", "params/truncated.yaml", "line", "valid YAML"},
    {"params non-UTF-8", "simulate --controller osc-closed --params {C}/params/non_utf8.yaml --out {O}/sim", "params/non_utf8.yaml", "line 5, column", "UTF-8"},
    {"params alias bomb", "simulate --controller osc-closed --params {C}/params/alias_bomb.yaml --out {O}/sim", "params/alias_bomb.yaml", "line", "alias"},
    {"params duplicate key", "simulate --controller osc-closed --params {C}/params/duplicate_key.yaml --out {O}/sim", "params/duplicate_key.yaml", "step.k_vx", "each key once"},
    {"params duplicate group", "simulate --controller osc-closed --params {C}/params/duplicate_group.yaml --out {O}/sim", "params/duplicate_group.yaml", "step", "each key once"},
    {"params 1e400", "simulate --controller osc-closed --params {C}/params/huge_value.yaml --out {O}/sim", "params/huge_value.yaml", "step.k_height", "a number"},
    {"params .nan", "simulate --controller osc-closed --params {C}/params/nan_value.yaml --out {O}/sim", "params/nan_value.yaml", "gait.stance_time", "a value in"},
    {"params .inf", "simulate --controller osc-closed --params {C}/params/inf_value.yaml --out {O}/sim", "params/inf_value.yaml", "step.thrust_max", "a value in"},
    {"params nan", "cycle --params {C}/params/nan_plain.yaml --speed 1 --out {O}/cycle", "params/nan_plain.yaml", "step.neutral_gain", "a number"},
    {"params negative time", "simulate --controller osc-closed --params {C}/params/negative_time.yaml --out {O}/sim", "params/negative_time.yaml", "gait.stance_time", "a value in"},
    {"params unknown group", "simulate --controller osc-closed --params {C}/params/unknown_group.yaml --out {O}/sim", "params/unknown_group.yaml", "turbo", "a parameter group"},
    {"params is a folder", "simulate --controller osc-closed --params {C}/params --out {O}/sim", "bad_input/params", "--params", "directory"},
    {"simulate unknown controller", "simulate --controller turbo --out {O}/sim", "input", "--controller", "turbo"},
    {"simulate stand with a speed", "simulate --controller stand --speed 2.5 --out {O}/sim", "input", "--speed", "it stands"},
    {"simulate stand with params", "simulate --controller stand --params {S}/problems/params/hand.yaml --out {O}/sim", "input", "--params", "takes none"},
    {"simulate --params unknown controller", "simulate --controller turbo --params {S}/problems/params/hand.yaml --out {O}/sim", "input", "--controller", "turbo"},
    {"simulate unknown terrain", "simulate --controller stand --terrain lava:1 --out {O}/sim", "input", "--terrain", "lava:1"},
    {"simulate terrain nan", "simulate --controller stand --terrain slope:nan --out {O}/sim", "input", "--terrain", "nan"},
    {"simulate terrain 1e400", "simulate --controller stand --terrain slope:1e400 --out {O}/sim", "input", "--terrain", "1e400"},
    {"simulate terrain negative height", "simulate --controller stand --terrain steps:-0.1 --out {O}/sim", "input", "--terrain", "a height"},
    {"simulate --out under a file", "simulate --controller stand --out {O}/best.yaml/sim", "best.yaml/sim", "--out", "is a file"},

    // ---- robot YAML: simulate --robot, robot check, problem init --robot
    {"robot truncated", "simulate --robot {C}/robot/truncated.yaml --out {O}/sim", "robot/truncated.yaml", "line", "valid YAML"},
    {"robot non-UTF-8", "robot check {C}/robot/non_utf8.yaml", "robot/non_utf8.yaml", "column", "UTF-8"},
    {"robot alias bomb", "simulate --robot {C}/robot/alias_bomb.yaml --out {O}/sim", "robot/alias_bomb.yaml", "line", "alias"},
    {"robot duplicate key", "robot check {C}/robot/duplicate_key.yaml", "robot/duplicate_key.yaml", "foot_radius_m", "each key once"},
    {"robot duplicate joint", "simulate --robot {C}/robot/duplicate_joint.yaml --out {O}/sim", "robot/duplicate_joint.yaml", "stand_pose.lf_hip", "each key once"},
    {"robot 1e400 height", "simulate --robot {C}/robot/huge_height.yaml --out {O}/sim", "robot/huge_height.yaml", "stand_height", "a finite number"},
    {"robot .nan radius", "robot check {C}/robot/nan_radius.yaml", "robot/nan_radius.yaml", "foot_radius_m", "a finite number"},
    {"robot .inf pose", "simulate --robot {C}/robot/inf_pose.yaml --out {O}/sim", "robot/inf_pose.yaml", "stand_pose.lf_knee", "a finite number"},
    {"robot nan pose", "problem init --robot {C}/robot/nan_plain_pose.yaml --speed 1 -o {O}/problem.yaml --force", "robot/nan_plain_pose.yaml", "stand_pose.rh_knee", "a finite number"},
    {"robot negative radius", "simulate --robot {C}/robot/negative_radius.yaml --out {O}/sim", "robot/negative_radius.yaml", "foot_radius_m", "a radius in"},
    {"robot unknown knee_actuation", "robot check {C}/robot/unknown_knee_actuation.yaml", "robot/unknown_knee_actuation.yaml", "knee_actuation", "hydraulic"},
    {"robot unknown field", "problem init --robot {C}/robot/unknown_field.yaml --speed 1 -o {O}/problem.yaml --force", "robot/unknown_field.yaml", "foot_radius", "a known field"},
    {"robot urdf is a folder", "simulate --robot {C}/robot/urdf_is_directory.yaml --out {O}/sim", "robot/urdf_is_directory.yaml", "urdf", "an existing URDF"},
    {"robot urdf missing", "robot check {C}/robot/urdf_missing.yaml", "robot/urdf_missing.yaml", "urdf", "an existing URDF"},
    {"robot unknown foot", "simulate --robot {C}/robot/unknown_foot.yaml --out {O}/sim", "robot/unknown_foot.yaml", "feet", "tail_foot"},
    {"robot names a bad URDF", "robot check {C}/robot/bad_urdf.yaml", "urdf/nan_mass.urdf", "mass", ""},
    {"robot is a folder", "simulate --robot {C}/robot --out {O}/sim", "bad_input/robot", "--robot", "directory"},
    {"robot foot centre not a foot", "robot check {C}/robot/foot_centre_not_a_foot.yaml", "robot/foot_centre_not_a_foot.yaml", "foot_centres_m.lf_shank_link", "one of the feet"},
    {"robot foot centre .nan", "simulate --robot {C}/robot/foot_centre_nan.yaml --out {O}/sim", "robot/foot_centre_nan.yaml", "foot_centres_m.rh_foot", "a finite number"},
    {"robot foot centre two numbers", "problem init --robot {C}/robot/foot_centre_two_numbers.yaml --speed 1 -o {O}/problem.yaml --force", "robot/foot_centre_two_numbers.yaml", "foot_centres_m.lh_foot", "[x, y, z]"},
    {"problem init unknown controller", "problem init --robot {S}/models/quadruped.yaml --speed 1 --controller turbo -o {O}/problem.yaml --force", "input", "--controller", "turbo"},
    {"problem init 1e400 speed", "problem init --robot {S}/models/quadruped.yaml --speed 1e400 -o {O}/problem.yaml --force", "--speed", "--speed", ""},
    {"problem init -o under a file", "problem init --robot {S}/models/quadruped.yaml --speed 1 -o {O}/best.yaml/p.yaml", "best.yaml/p.yaml", "-o", "is a file"},

    // ---- URDF: robot init, simulate --model, verify, dynamics
    {"urdf truncated", "robot init {C}/urdf/truncated.urdf -o {O}/robot.yaml --force", "urdf/truncated.urdf", "line", ""},
    {"urdf non-UTF-8", "robot init {C}/urdf/non_utf8.urdf -o {O}/robot.yaml --force", "urdf/non_utf8.urdf", "line 9, column 21", "UTF-8"},
    {"urdf nan mass", "robot init {C}/urdf/nan_mass.urdf -o {O}/robot.yaml --force", "urdf/nan_mass.urdf", "mass", ""},
    {"urdf 1e400 mass", "simulate --model {C}/urdf/huge_mass.urdf --out {O}/sim", "urdf/huge_mass.urdf", "mass", ""},
    {"urdf negative mass", "robot init {C}/urdf/negative_mass.urdf -o {O}/robot.yaml --force", "urdf/negative_mass.urdf", "mass", ""},
    {"urdf inf limit", "robot init {C}/urdf/inf_limit.urdf -o {O}/robot.yaml --force", "urdf/inf_limit.urdf", "lf_abad", "limit"},
    {"urdf unknown joint type", "robot init {C}/urdf/unknown_joint_type.urdf -o {O}/robot.yaml --force", "urdf/unknown_joint_type.urdf", "lf_abad", "telescopic"},
    {"urdf duplicate link", "verify --model {C}/urdf/duplicate_link.urdf --out {O}/verify", "urdf/duplicate_link.urdf", "torso", ""},
    {"urdf entity bomb", "dynamics --model {C}/urdf/entity_bomb.urdf --state {C}/state/valid.json", "urdf/entity_bomb.urdf", "robot", "a valid URDF"},
    {"urdf is a folder", "robot init {C}/urdf -o {O}/robot.yaml --force", "bad_input/urdf", "urdf", "directory"},
    {"robot init -o under a file", "robot init {S}/models/quadruped.urdf -o {O}/best.yaml/robot.yaml", "best.yaml/robot.yaml", "-o", "is a file"},
    {"robot init unknown knee", "robot init {S}/models/quadruped.urdf --knee hydraulic -o {O}/robot.yaml --force", "input", "--knee", "hydraulic"},
    {"robot init bad knee side", "robot init {S}/models/quadruped.urdf --knees lf:up -o {O}/robot.yaml --force", "input", "--knees", "back or forward"},
    {"robot init knee side against limits", "robot init {S}/models/quadruped.urdf --knees rh:forward -o {O}/robot.yaml --force", "models/quadruped.urdf", "rh_knee", "other side only"},
    {"robot init --pose without --srdf", "robot init {S}/models/test/symmetric_knees.urdf --pose stand -o {O}/robot.yaml --force", "input", "--pose", "--srdf"},
    {"robot init srdf is a folder", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf -o {O}/robot.yaml --force", "bad_input/srdf", "--srdf", "directory"},

    // ---- SRDF: robot init --srdf
    {"srdf truncated", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/truncated.srdf -o {O}/robot.yaml --force", "srdf/truncated.srdf", "line", "valid XML"},
    {"srdf no robot", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/no_robot.srdf -o {O}/robot.yaml --force", "srdf/no_robot.srdf", "robot", "<robot>"},
    {"srdf nan value", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/nan_value.srdf -o {O}/robot.yaml --force", "srdf/nan_value.srdf", "FL_calf_joint", "a finite number"},
    {"srdf unknown joint", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/unknown_joint.srdf -o {O}/robot.yaml --force", "srdf/unknown_joint.srdf", "RR_knee_joint", "a moving joint"},
    {"srdf no stand pose", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/no_stand_pose.srdf -o {O}/robot.yaml --force", "srdf/no_stand_pose.srdf", "--pose", "lie, upright"},
    {"srdf unknown pose", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/no_stand_pose.srdf --pose stand -o {O}/robot.yaml --force", "srdf/no_stand_pose.srdf", "--pose", "'stand'"},
    {"srdf duplicate joint", "robot init {S}/models/test/symmetric_knees.urdf --srdf {C}/srdf/duplicate_joint.srdf -o {O}/robot.yaml --force", "srdf/duplicate_joint.srdf", "FL_thigh_joint", "each joint once"},
    {"verify --out under a file", "verify --out {O}/best.yaml/verify", "best.yaml/verify", "--out", "is a file"},
    {"verify model is a folder", "verify --model {C}/urdf --out {O}/verify", "bad_input/urdf", "--model", "directory"},
    {"bench --out under a file", "bench --out {O}/best.yaml/bench", "best.yaml/bench", "--out", "is a file"},

    // ---- dynamics: state JSON
    {"state truncated", "dynamics --state {C}/state/truncated.json", "state/truncated.json", "line", "valid JSON"},
    {"state non-UTF-8", "dynamics --state {C}/state/non_utf8.json", "state/non_utf8.json", "line", "valid JSON"},
    {"state duplicate key", "dynamics --state {C}/state/duplicate_key.json", "state/duplicate_key.json", "base_position", "each key once"},
    {"state duplicate joint", "dynamics --state {C}/state/duplicate_joint.json", "state/duplicate_joint.json", "joint_positions.rh_knee", "each key once"},
    {"state 1e400", "dynamics --state {C}/state/huge_number.json", "state/huge_number.json", "joint_positions.lf_hip", "finite number"},
    {"state NaN literal", "dynamics --state {C}/state/nan_text.json", "state/nan_text.json", "line", "valid JSON"},
    {"state inf as string", "dynamics --state {C}/state/inf_string.json", "state/inf_string.json", "joint_positions.lf_knee", "finite number"},
    {"state 1e300 quaternion", "dynamics --state {C}/state/not_unit_quaternion.json", "state/not_unit_quaternion.json", "base_orientation_wxyz", "unit quaternion"},
    {"state unknown field", "dynamics --state {C}/state/unknown_field.json", "state/unknown_field.json", "base_pose", "unknown field"},
    {"state deep nesting", "dynamics --state {C}/state/deep_nesting.json", "state/deep_nesting.json", "(top level)", "a JSON object"},
    {"state is a folder", "dynamics --state {C}/state", "bad_input/state", "--state", "directory"},
    {"dynamics model nan mass", "dynamics --model {C}/urdf/nan_mass.urdf --state {C}/state/valid.json", "urdf/nan_mass.urdf", "mass", ""},
};
// clang-format on

std::string expand(std::string s, const std::string& out) {
  auto sub = [&](const std::string& key, const std::string& value) {
    for (size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  };
  sub("{C}", kCorpus);
  sub("{O}", out);
  sub("{S}", GAITTUNE_SOURCE_DIR);
  return s;
}

// Runs the binary (GAITTUNE_CORPUS_BINARY overrides it, to measure another build against the corpus) with a bound:
// a hang (an alias bomb expanding) fails the case, not the suite.
CliResult runBounded(const std::string& args) {
  const char* other = std::getenv("GAITTUNE_CORPUS_BINARY");
  const std::string cmd =
      "timeout -k 5 60 " + std::string(other ? other : GAITTUNE_BINARY) + " " + args + " 2>&1 </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class BadInputCorpus : public ::testing::Test {
 protected:
  // The output folder every case could write into: a tuned tiny study (2 evaluations), a robot YAML, a problem and
  // an exported gain table, made once.
  static void SetUpTestSuite() {
    dir_ = new std::string(freshTempDir("bad_input"));
    out_ = new std::string(*dir_ + "/out");
    writeText(*dir_ + "/tiny.yaml",
              gaittune::tune::testing::tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"}}));
    const auto t = gaittune::testing::runCli("tune " + *dir_ + "/tiny.yaml --out " + *out_ + " --quiet --threads 1");
    ASSERT_EQ(t.code, 0) << t.out;
    ASSERT_TRUE(fs::exists(*out_ + "/best.yaml") && fs::exists(*out_ + "/study.sqlite"));
    fs::copy_file(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.yaml", *out_ + "/robot.yaml");
    fs::copy_file(*dir_ + "/tiny.yaml", *out_ + "/problem.yaml");
    const auto e = gaittune::testing::runCli("export " + *out_ + "/best.yaml -o " + *out_ + "/gains.yaml");
    ASSERT_EQ(e.code, 0) << e.out;
  }
  static void TearDownTestSuite() {
    delete out_;
    delete dir_;
  }
  static std::string* dir_;
  static std::string* out_;
};
std::string* BadInputCorpus::dir_ = nullptr;
std::string* BadInputCorpus::out_ = nullptr;

TEST_F(BadInputCorpus, EveryCaseExitsTwoNamingFileAndFieldAndChangesNothing) {
  const std::string out = *out_;
  ASSERT_GT(std::size(kCases), 100u) << "README.md promises a corpus of over 100 cases";
  const auto outBefore = snapshot(out);
  const auto corpusBefore = snapshot(kCorpus);
  ASSERT_TRUE(outBefore.count(out + "/best_replay")) << "the tuned study has no replay folder";
  int failed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.id);
    const std::string args = expand(c.args, out);
    const auto start = std::chrono::steady_clock::now();
    const CliResult r = runBounded(args);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bool ok = true;
    auto check = [&](bool cond, const std::string& what) {
      if (!cond) {
        ADD_FAILURE() << c.id << ": " << what << "\n  gaittune " << args << "\n  exit " << r.code << ": " << r.out;
        ok = false;
      }
    };
    check(r.code == 2, "exit code 2");
    check(r.out.find(expand(c.file, out)) != std::string::npos, std::string("the file named (") + c.file + ")");
    check(r.out.find(c.field) != std::string::npos, std::string("the field named (") + c.field + ")");
    if (*c.expected) check(r.out.find(c.expected) != std::string::npos, std::string("expected: ") + c.expected);
    // Bad input is refused before any simulation: no case may take long.
    check(seconds < 10, "refused quickly (took " + std::to_string(seconds) + " s)");
    const auto outAfter = snapshot(out);
    check(outAfter == outBefore, "every file of the output folder unchanged, nothing new");
    if (outAfter != outBefore) {
      for (const auto& [k, v] : outAfter)
        if (!outBefore.count(k) || outBefore.at(k) != v) ADD_FAILURE() << c.id << ": changed or new: " << k;
      for (const auto& [k, v] : outBefore)
        if (!outAfter.count(k)) ADD_FAILURE() << c.id << ": removed: " << k;
    }
    check(snapshot(kCorpus) == corpusBefore, "the corpus unchanged");
    failed += ok ? 0 : 1;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bad-input corpus: %zu cases, %d failed, %.1f s\n", std::size(kCases), failed, total);
}

// Every file of the corpus is used by a case (a file no case runs would be dead weight that looks like coverage).
TEST(BadInputCorpusFiles, EveryFileIsACase) {
  std::string all;
  for (const Case& c : kCases) all += std::string(c.args) + "\n";
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), kCorpus).string();
    if (rel == "README.md") continue;
    // report reads a folder: its best.yaml is run by a case naming the folder
    const std::string folder = "{C}/" + fs::path(rel).parent_path().string();
    const bool asFolder = e.path().filename() == "best.yaml" &&
                          (all.find(folder + "\n") != std::string::npos || all.find(folder + " ") != std::string::npos);
    EXPECT_TRUE(all.find("{C}/" + rel) != std::string::npos || asFolder)
        << rel << " is in the corpus but no case runs it";
  }
}

}  // namespace
