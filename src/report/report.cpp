#include "gaittune/report/report.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/sim/run_output.hpp"
#include "gaittune/sim/simulation.hpp"
#include "gaittune/tune/results.hpp"
#include "report_assets.hpp"

#ifndef GAITTUNE_THREEJS_DIR
#define GAITTUNE_THREEJS_DIR "/usr/share/javascript/three"
#endif

namespace gaittune::report {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Rounded to `digits` decimals: the JSON then prints short numbers (the writer prints the shortest text that reads
// back the same double, and k / 10^digits reads back from its digits). The report shows what a viewer can see, so
// 0.1 mm and 1e-4 of a quaternion are plenty and keep the file small. NaN -> null.
double rnd(double v, int digits) {
  if (!std::isfinite(v)) return NAN;
  const double s = std::pow(10.0, digits);
  return std::round(v * s) / s;
}

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string readText(const fs::path& p) { return io::readFile(p.string()); }

sim::Trajectory readTrajectory(const std::string& path) {
  io::CsvTable t = io::readCsv(path);
  sim::Trajectory tr;
  tr.columns = t.header;
  tr.data.reserve(t.rows.size() * t.header.size());
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != t.header.size())
      throw InputError(path, "line " + std::to_string(r + 2), std::to_string(t.header.size()) + " numbers");
    tr.data.insert(tr.data.end(), t.rows[r].begin(), t.rows[r].end());
  }
  if (tr.rows() == 0) throw InputError(path, "", "a trajectory with at least one row");
  return tr;
}

int requireColumn(const sim::Trajectory& t, const std::string& name, const std::string& path) {
  const int c = t.column(name);
  if (c < 0) throw InputError(path, name, "a column of the replay's trajectory (written by gaittune replay)");
  return c;
}

// The replay to animate: the one named, else the stage-0 replay tune writes.
fs::path findReplay(const fs::path& dir, const std::string& given, const tune::BestFile& best) {
  if (!given.empty()) {
    if (!fs::exists(fs::path(given) / "trajectory.csv"))
      throw InputError(given, "--replay", "a replay folder with trajectory.csv (gaittune replay writes one)");
    return given;
  }
  const fs::path p = dir / tune::stageDirName(best, 0);
  if (!fs::exists(p / "trajectory.csv"))
    throw InputError(p.string(), "trajectory.csv",
                     "the best's replay that gaittune tune writes (or name one with --replay)");
  return p;
}

// Shapes of the robot in body coordinates: the URDF collisions, a sphere per foot, and a thin cylinder from a body
// to each child (and foot) where the URDF gives the body no shape, as the simulator derives its capsules.
class ShapeList {
 public:
  ShapeList(const Model& model, const RobotConfig& config) : model_(model), config_(config) {}

  json build() {
    for (int i = 0; i < model_.numBodies(); ++i) {
      for (const Collision& c : model_.bodies[i].collisions) addCollision(i, c);
      if (model_.bodies[i].collisions.empty() && i > 0) addLinks(i);
    }
    for (int f : config_.feet) {
      json s{{"b", model_.frames[f].body}, {"type", "sphere"}, {"radius", config_.footRadius}, {"part", "foot"}};
      add(s, Mat3::Identity(), model_.frames[f].position());
    }
    return shapes_;
  }

 private:
  void add(json& s, const Mat3& R_body_shape, const Vec3& p) {
    const Eigen::Quaterniond q(R_body_shape);
    s["p"] = {rnd(p.x(), 5), rnd(p.y(), 5), rnd(p.z(), 5)};
    s["q"] = {rnd(q.x(), 6), rnd(q.y(), 6), rnd(q.z(), 6), rnd(q.w(), 6)};  // three.js order x, y, z, w
    shapes_.push_back(s);
  }

  void addCollision(int body, const Collision& c) {
    json s{{"b", body}, {"part", body == 0 ? "torso" : "link"}};
    switch (c.shape) {
      case Collision::Shape::Box:
        s["type"] = "box";
        s["size"] = {rnd(c.size.x(), 5), rnd(c.size.y(), 5), rnd(c.size.z(), 5)};
        break;
      case Collision::Shape::Sphere:
        s["type"] = "sphere";
        s["radius"] = rnd(c.radius, 5);
        break;
      case Collision::Shape::Cylinder:
      case Collision::Shape::Capsule:
        s["type"] = c.shape == Collision::Shape::Cylinder ? "cylinder" : "capsule";
        s["radius"] = rnd(c.radius, 5);
        s["length"] = rnd(c.length, 5);
        break;
    }
    // X_body is shapeX_body: E = shape <- body, r = the shape's origin in body coordinates.
    add(s, c.X_body.E.transpose(), c.X_body.r);
  }

  // A body without shapes is still seen: a rod to each child joint and foot, as the simulator's capsules.
  void addLinks(int i) {
    for (int c = i + 1; c < model_.numBodies(); ++c)
      if (model_.bodies[c].parent == i) addCylinder(i, Vec3::Zero(), model_.bodies[c].Xtree.r, 0.02);
    for (int f : config_.feet)
      if (model_.frames[f].body == i) addCylinder(i, Vec3::Zero(), model_.frames[f].position(), 0.02);
  }

  void addCylinder(int body, const Vec3& a, const Vec3& b, double radius) {
    const Vec3 d = b - a;
    if (d.norm() < 1e-6) return;
    json s{{"b", body}, {"type", "cylinder"}, {"radius", radius}, {"length", rnd(d.norm(), 5)}, {"part", "link"}};
    // the cylinder's axis is its frame's z
    add(s, Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix(), 0.5 * (a + b));
  }

  const Model& model_;
  const RobotConfig& config_;
  json shapes_ = json::array();
};

// The ground under the part of the world the robot crossed: flat or a slope as a plane; steps as one height per
// cell (boxes); noise as heights at the lattice points (a triangulated surface, as the simulator builds it).
json terrainJson(const sim::Terrain& terrain, double xMin, double xMax, double yMin, double yMax) {
  json j{{"spec", terrain.describe()}};
  using K = sim::Terrain::Kind;
  xMin -= 2, xMax += 2, yMin -= 1.5, yMax += 1.5;
  j["x"] = {rnd(xMin, 3), rnd(xMax, 3)};
  j["y"] = {rnd(yMin, 3), rnd(yMax, 3)};
  if (terrain.kind == K::Flat) {
    j["kind"] = "flat";
    return j;
  }
  if (terrain.kind == K::Slope) {
    j["kind"] = "slope";
    j["slope"] = terrain.slope;
    return j;
  }
  j["kind"] = terrain.kind == K::Steps ? "steps" : "noise";
  double d = terrain.cellSize;
  // at most about 60 000 heights (a few hundred kB): a coarser grid beyond that
  while ((xMax - xMin) / d * (yMax - yMin) / d > 6e4) d *= 2;
  const bool centres = terrain.kind == K::Steps;
  const long i0 = static_cast<long>(std::floor(xMin / d)), i1 = static_cast<long>(std::ceil(xMax / d));
  const long j0 = static_cast<long>(std::floor(yMin / d)), j1 = static_cast<long>(std::ceil(yMax / d));
  json h = json::array();
  for (long jj = j0; jj <= j1; ++jj)
    for (long ii = i0; ii <= i1; ++ii) {
      const double off = centres ? 0.5 : 0.0;
      h.push_back(rnd(terrain.heightAt((ii + off) * d, (jj + off) * d), 4));
    }
  j["cell"] = d;
  j["i0"] = i0, j["j0"] = j0;
  j["nx"] = i1 - i0 + 1, j["ny"] = j1 - j0 + 1;
  j["h"] = h;
  return j;
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string replaceOnce(std::string s, const std::string& token, const std::string& with) {
  const auto p = s.find(token);
  if (p == std::string::npos) throw std::logic_error("report template lacks " + token);
  return s.replace(p, token.size(), with);
}

// Text for inside a <script> element: "</script" would end it early (the HTML parser does not know JavaScript);
// "<\/" means "</" inside a JavaScript string or a JSON string, and "</" cannot occur outside them.
std::string scriptSafe(std::string s) {
  for (size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

std::string readThree(const fs::path& dir, const std::string& rel) {
  const fs::path p = dir / rel;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw MissingThreeJs(
        "cannot write the browser report: three.js is missing (" + p.string() +
        " not found); install Debian's libjs-three (apt-get install libjs-three), or point "
        "GAITTUNE_THREEJS_DIR at a folder with three.min.js and examples/js/controls/OrbitControls.js");
  return io::readFile(p.string());
}

// The folder is a tuning folder and the options make sense, before anything is read.
void checkOptions(const ReportOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec))
    throw InputError(o.dir, "dir", "a folder written by gaittune tune (outputs/<problem>/; this is not a folder)");
  if (!fs::exists(fs::path(o.dir) / "best.yaml", ec))
    throw InputError(o.dir, "best.yaml", "a folder written by gaittune tune (it has no best.yaml)");
  if (!(o.fps > 0 && o.fps <= 240)) throw InputError("", "--fps", "a sample rate in (0, 240] per second");
}

// The replay's summary.json ({} when it has none): the run's scenario, stage and scores.
json readSummary(const fs::path& replay) {
  json summary = json::object();
  if (fs::exists(replay / "summary.json")) summary = json::parse(readText(replay / "summary.json"), nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    throw InputError((replay / "summary.json").string(), "", "a JSON object written by gaittune replay");
  return summary;
}

// The stage the replay ran: replay writes it into its summary; tune's replays are named by it.
int replayStage(const tune::BestFile& best, const fs::path& replay, const json& summary) {
  int stage = 0;
  for (size_t st = 0; st < best.stages.size(); ++st)
    if (replay.filename() == tune::stageDirName(best, static_cast<int>(st))) stage = static_cast<int>(st);
  if (summary.contains("stage") && summary["stage"].is_number_integer()) stage = summary["stage"];
  if (stage < 0 || stage >= static_cast<int>(best.stages.size())) stage = 0;
  return stage;
}

// What was tuned, and the replay.
json metaJson(const tune::BestFile& best, const fs::path& dir, const fs::path& replay, int stage, const json& summary) {
  std::error_code ec;
  json m;
  m["problem"] = best.problemName;
  m["controller"] = best.controller;
  m["algorithm"] = best.algorithm;
  m["created_utc"] = best.created;
  m["project_version"] = best.projectVersion;
  m["generated_utc"] = io::utcNow();
  m["folder"] = fs::absolute(dir).lexically_normal().filename().string();
  m["replay"] = fs::relative(fs::absolute(replay), fs::absolute(dir), ec).string();
  m["stage"] = stage;
  m["stages"] = best.stages.size();
  m["stage_speed_m_s"] = num(best.stages[stage].speed);
  m["objective"] = num(best.stages[stage].objective);
  m["feasible"] = best.stages[stage].feasible;
  json s;
  for (const char* k : {"scenario", "perturb_seed", "duration_s", "commanded_speed_m_s", "fell", "fall_reason",
                        "survived_s", "steps", "mean_speed_x", "stance_roll_err_rms_deg", "stance_pitch_err_rms_deg",
                        "touchdown_spread_mean_ms", "tof_height_mean_m", "reproduced", "run_score"})
    if (summary.contains(k)) s[k] = summary[k];
  m["run"] = s;
  return m;
}

json robotJson(const Model& model, const RobotConfig& config) {
  json r;
  r["name"] = model.name;
  json names = json::array();
  for (const Body& b : model.bodies) names.push_back(b.name);
  r["bodies"] = names;
  json feet = json::array();
  for (int f : config.feet) feet.push_back(model.frames[f].name);
  r["feet"] = feet;
  r["foot_radius"] = config.footRadius;
  r["mass_kg"] = rnd(model.totalMass(), 3);
  r["shapes"] = ShapeList(model, config).build();
  return r;
}

// Where the animation reads each quantity: the pose columns are required; forces, contacts and speeds are drawn
// when the trajectory has them (the feet's columns are named by footLabel, whatever the URDF calls the frames).
struct AnimColumns {
  int t = -1, pos = -1, quat = -1, cmd = -1, vx = -1;
  std::vector<int> joint, grf, contact;
};

AnimColumns animColumns(const sim::Trajectory& traj, const Model& model, const RobotConfig& config,
                        const std::string& trajPath) {
  AnimColumns c;
  c.t = requireColumn(traj, "time_s", trajPath);
  c.pos = requireColumn(traj, "base_x_m", trajPath);
  c.quat = requireColumn(traj, "quat_w", trajPath);
  if (traj.column("base_y_m") != c.pos + 1 || traj.column("base_z_m") != c.pos + 2 ||
      traj.column("quat_x") != c.quat + 1 || traj.column("quat_y") != c.quat + 2 || traj.column("quat_z") != c.quat + 3)
    throw InputError(trajPath, "header", "base_x_m, base_y_m, base_z_m and quat_w, quat_x, quat_y, quat_z in order");
  c.joint.assign(model.numBodies(), -1);
  for (int i = 1; i < model.numBodies(); ++i)
    c.joint[i] = requireColumn(traj, "q_" + model.bodies[i].jointName + "_rad", trajPath);
  for (int k = 0; k < static_cast<int>(config.feet.size()); ++k) {
    const std::string f = footLabel(model, config, k);
    c.grf.push_back(traj.column(f + "_grf_x_n"));
    c.contact.push_back(traj.column(f + "_contact"));
  }
  c.cmd = traj.column("speed_cmd_m_s");
  c.vx = traj.column("world_vx_m_s");
  return c;
}

// The ground the robot crossed: the base's path, the terrain is drawn around it.
struct Extent {
  double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
};

// The trajectory row nearest every 1/fps, as world poses of the bodies and feet (forward kinematics of the stored
// joint angles) with the feet's forces and contacts and the speeds.
class Animation {
 public:
  Animation(const sim::Trajectory& traj, const AnimColumns& c, const Model& model, const RobotConfig& config,
            const std::string& trajPath)
      : traj_(traj), c_(c), model_(model), config_(config), path_(trajPath), ws_(model) {}

  json sample(double fps, double cmdDefault, Extent& ext) {
    const double t0 = traj_.at(0, c_.t), t1 = traj_.at(traj_.rows() - 1, c_.t);
    const int n = std::max(1, static_cast<int>(std::floor((t1 - t0) * fps)) + 1);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.nq);
    int row = 0;
    for (int k = 0; k < n; ++k) {
      const double tk = t0 + k / fps;
      while (row + 1 < traj_.rows() && std::abs(traj_.at(row + 1, c_.t) - tk) <= std::abs(traj_.at(row, c_.t) - tk))
        ++row;
      pose(row, q);
      forwardKinematics(model_, ws_, q);
      push(row, cmdDefault);
      ext.xMin = std::min(ext.xMin, q[0]), ext.xMax = std::max(ext.xMax, q[0]);
      ext.yMin = std::min(ext.yMin, q[1]), ext.yMax = std::max(ext.yMax, q[1]);
    }
    return {{"fps", fps},          {"n", n},      {"t", t_},  {"pose", poses_}, {"foot", foot_}, {"grf", grf_},
            {"contact", contact_}, {"cmd", cmd_}, {"vx", vx_}};
  }

 private:
  // q of a trajectory row: base position, its (normalised) quaternion, the joint angles.
  void pose(int row, Eigen::VectorXd& q) const {
    for (int c = 0; c < 3; ++c) q[c] = traj_.at(row, c_.pos + c);
    Eigen::Vector4d quat(traj_.at(row, c_.quat), traj_.at(row, c_.quat + 1), traj_.at(row, c_.quat + 2),
                         traj_.at(row, c_.quat + 3));
    if (!(quat.norm() > 0.5)) throw InputError(path_, "quat_w", "a unit quaternion (row " + std::to_string(row) + ")");
    q.segment<4>(3) = quat.normalized();
    for (int i = 1; i < model_.numBodies(); ++i) q[model_.bodies[i].qIndex] = traj_.at(row, c_.joint[i]);
  }

  // One sample's numbers, from the kinematics just computed and the row.
  void push(int row, double cmdDefault) {
    t_.push_back(rnd(traj_.at(row, c_.t), 4));
    for (int i = 0; i < model_.numBodies(); ++i) {
      const Vec3 p = ws_.X0[i].translation();
      Eigen::Quaterniond qi(ws_.X0[i].rotation());
      qi.normalize();
      for (double v : {p.x(), p.y(), p.z()}) poses_.push_back(rnd(v, 4));
      for (double v : {qi.x(), qi.y(), qi.z(), qi.w()}) poses_.push_back(rnd(v, 4));
    }
    for (size_t f = 0; f < config_.feet.size(); ++f) {
      const Vec3 p = framePositionWorld(model_, ws_, config_.feet[f]);
      for (double v : {p.x(), p.y(), p.z()}) foot_.push_back(rnd(v, 4));
      for (int a = 0; a < 3; ++a) grf_.push_back(c_.grf[f] >= 0 ? rnd(traj_.at(row, c_.grf[f] + a), 1) : 0.0);
      contact_.push_back(c_.contact[f] >= 0 && traj_.at(row, c_.contact[f]) > 0.5 ? 1 : 0);
    }
    cmd_.push_back(rnd(c_.cmd >= 0 ? traj_.at(row, c_.cmd) : cmdDefault, 3));
    vx_.push_back(c_.vx >= 0 ? num(rnd(traj_.at(row, c_.vx), 3)) : json(nullptr));
  }

  const sim::Trajectory& traj_;
  const AnimColumns& c_;
  const Model& model_;
  const RobotConfig& config_;
  const std::string& path_;
  DynamicsWorkspace ws_;
  json t_ = json::array(), poses_ = json::array(), foot_ = json::array(), grf_ = json::array(),
       contact_ = json::array(), cmd_ = json::array(), vx_ = json::array();
};

// The terrain of the recorded run's scenario (the stage's first when the summary names none).
sim::Terrain replayTerrain(const tune::Problem& problem, int stage, const json& summary) {
  sim::Terrain terrain;
  const std::string scenario = summary.value("scenario", std::string());
  const auto scs = problem.stageScenarios(stage < problem.stageCount() ? stage : 0);
  for (const auto& sc : scs)
    if (sc.name == scenario || scenario.empty()) {
      terrain = sim::Terrain::parse(sc.terrain);
      break;
    }
  return terrain;
}

// Fig. 9: roll/pitch with their stance set-points over the window of fig9.png, at the control rate.
void addFig9(const sim::Trajectory& traj, int cT, json& figs, std::vector<std::string>& notes) {
  const int cR = traj.column("roll_deg"), cP = traj.column("pitch_deg"), cRd = traj.column("roll_des_rad"),
            cPd = traj.column("pitch_des_rad"), cTorso = traj.column("torso_control");
  const sim::TimeWindow w9 = sim::fig9Window(traj);
  if (!(w9.valid && cR >= 0 && cP >= 0)) {
    notes.push_back("no Fig. 9 panel: the trajectory has no roll/pitch columns");
    return;
  }
  json t = json::array(), r = json::array(), rd = json::array(), p = json::array(), pd = json::array();
  for (int i = 0; i < traj.rows(); ++i) {
    const double ti = traj.at(i, cT);
    if (ti < w9.t0 || ti > w9.t1) continue;
    const bool on = cTorso >= 0 && traj.at(i, cTorso) > 0.5;  // set-points only in stance, as fig9.png
    t.push_back(rnd(ti, 4));
    r.push_back(rnd(traj.at(i, cR), 3));
    p.push_back(rnd(traj.at(i, cP), 3));
    rd.push_back(on && cRd >= 0 ? num(rnd(traj.at(i, cRd) * 180 / M_PI, 3)) : json(nullptr));
    pd.push_back(on && cPd >= 0 ? num(rnd(traj.at(i, cPd) * 180 / M_PI, 3)) : json(nullptr));
  }
  figs["fig9"] = {{"t", t}, {"roll", r}, {"roll_des", rd}, {"pitch", p}, {"pitch_des", pd}};
}

// Fig. 11: the GRFs of pair 0's feet (LF+RH) over the window of fig11.png; none on a robot without those legs.
void addFig11(const sim::Trajectory& traj, int cT, const Model& model, const RobotConfig& config, json& figs,
              std::vector<std::string>& notes) {
  int cLf = -1, cRh = -1;
  if (config.legs.size() == 4) {
    cLf = traj.column(footLabel(model, config, kPairZeroCorners[0]) + "_grf_x_n");
    cRh = traj.column(footLabel(model, config, kPairZeroCorners[1]) + "_grf_x_n");
  }
  const sim::TimeWindow w11 = sim::fig11Window(traj);
  if (!(w11.valid && cLf >= 0 && cRh >= 0)) {
    notes.push_back("no Fig. 11 panel: the replay has no complete stance of LF+RH");
    return;
  }
  json t = json::array(), lf = json::array(), rh = json::array();
  for (int i = 0; i < traj.rows(); ++i) {
    const double ti = traj.at(i, cT);
    if (ti < w11.t0 - 0.01 || ti > w11.t1 + 0.01) continue;
    t.push_back(rnd(ti, 4));
    for (int a = 0; a < 3; ++a) {
      lf.push_back(rnd(traj.at(i, cLf + a), 2));
      rh.push_back(rnd(traj.at(i, cRh + a), 2));
    }
  }
  figs["fig11"] = {{"t", t}, {"lf", lf}, {"rh", rh}, {"t0", w11.t0}, {"t1", w11.t1}};
}

// The tuning's convergence, from convergence.csv when the folder has one.
void addConvergence(const fs::path& dir, json& data, std::vector<std::string>& notes) {
  const fs::path conv = dir / "convergence.csv";
  if (!fs::exists(conv)) {
    notes.push_back("no convergence plot: the folder has no convergence.csv");
    return;
  }
  const io::CsvTable c = io::readCsv(conv.string());
  const int ce = c.column("evaluation"), cs = c.column("stage"), co = c.column("objective"),
            cb = c.column("best_so_far"), cf = c.column("feasible");
  if (ce < 0 || co < 0 || cb < 0) throw InputError(conv.string(), "header", "evaluation, objective, best_so_far");
  json e = json::array(), ob = json::array(), bs = json::array(), fe = json::array(), st = json::array();
  for (const auto& row : c.rows) {
    e.push_back(row.at(ce));
    ob.push_back(num(row.at(co)));
    bs.push_back(num(row.at(cb)));
    fe.push_back(cf >= 0 ? static_cast<int>(row.at(cf)) : 1);
    st.push_back(cs >= 0 ? static_cast<int>(row.at(cs)) : 0);
  }
  data["convergence"] = {{"evaluation", e}, {"objective", ob}, {"best", bs}, {"feasible", fe}, {"stage", st}};
}

// Every stage's tuned parameters against their bounds and initial values.
json paramsJson(const tune::Problem& problem, const tune::BestFile& best) {
  json params = json::array();
  const std::vector<double> initial = problem.initialValues();
  for (size_t s = 0; s < best.stages.size(); ++s) {
    const tune::BestStage& bs = best.stages[s];
    for (size_t i = 0; i < problem.params.size(); ++i) {
      const tune::TunedParam& tp = problem.params[i];
      const auto it = std::find(bs.names.begin(), bs.names.end(), tp.name);
      if (it == bs.names.end()) continue;
      params.push_back({{"stage", s},
                        {"speed", num(bs.speed)},
                        {"name", tp.name},
                        {"unit", ControllerParams::spec(tp.name).unit},
                        {"lo", tp.lo},
                        {"hi", tp.hi},
                        {"log", tp.scale == tune::Scale::Log},
                        {"initial", i < initial.size() ? num(initial[i]) : json(nullptr)},
                        {"best", bs.values[it - bs.names.begin()]}});
    }
  }
  return params;
}

// The limit-cycle panel from cycle/cycle.json. What the panel reads is checked: a file edited by hand or written by
// another tool is named with the key, not reported as a type error of the JSON library (exit 1).
json cycleJson(const fs::path& cyc) {
  const json c = json::parse(readText(cyc), nullptr, false);
  if (c.is_discarded() || !c.is_object()) throw InputError(cyc.string(), "", "a JSON object written by gaittune cycle");
  auto bad = [&](const std::string& key, const std::string& expected) {
    return InputError(cyc.string(), key, expected + ", as gaittune cycle writes it");
  };
  auto flag = [&](const char* key) {
    if (!c.contains(key)) return false;
    if (!c[key].is_boolean()) throw bad(key, "true or false");
    return c[key].get<bool>();
  };
  auto numberOrNull = [&](const json& v, const std::string& key) {
    if (!v.is_null() && !v.is_number()) throw bad(key, "a number or null");
    return v;
  };
  auto member = [&](const char* key) { return c.contains(key) ? numberOrNull(c[key], key) : json(nullptr); };
  if (c.contains("verdict") && !c["verdict"].is_string()) throw bad("verdict", "a text");
  const json mus = c.contains("multipliers") ? c["multipliers"] : json::array();
  if (!mus.is_array()) throw bad("multipliers", "a list of {re, im}");
  json m = json::array();
  for (size_t k = 0; k < mus.size(); ++k) {
    const std::string key = "multipliers[" + std::to_string(k) + "]";
    if (!mus[k].is_object()) throw bad(key, "an object {re, im}");
    const json re = numberOrNull(mus[k].value("re", json(nullptr)), key + ".re"),
               im = numberOrNull(mus[k].value("im", json(nullptr)), key + ".im");
    m.push_back({re.is_null() ? json(nullptr) : json(rnd(re.get<double>(), 6)),
                 im.is_null() ? json(nullptr) : json(rnd(im.get<double>(), 6))});
  }
  return {{"cycle", flag("cycle")},
          {"stable", flag("stable")},
          {"verdict", c.value("verdict", std::string())},
          {"speed_m_s", member("speed_m_s")},
          {"max", member("max_multiplier_magnitude")},
          {"multipliers", m}};
}

// The page: the template with three.js, the report's script and its data inlined.
std::string reportHtml(const std::string& title, const std::string& threeJs, const std::string& orbitJs,
                       const json& data) {
  std::string html = kReportTemplate;
  html = replaceOnce(html, "@@TITLE@@", htmlEscape(title));
  html = replaceOnce(html, "@@THREE_JS@@", scriptSafe(threeJs));
  html = replaceOnce(html, "@@ORBIT_CONTROLS_JS@@", scriptSafe(orbitJs));
  html = replaceOnce(html, "@@REPORT_JS@@", scriptSafe(kReportJs));
  html = replaceOnce(html, "@@REPORT_DATA@@", scriptSafe(data.dump()));
  return html;
}

}  // namespace

std::string threeJsDir() {
  if (const char* env = std::getenv("GAITTUNE_THREEJS_DIR"); env && *env) return env;
  return GAITTUNE_THREEJS_DIR;
}

ReportResult writeReport(const ReportOptions& o) {
  ReportResult res;
  const fs::path dir = o.dir, bestPath = dir / "best.yaml";
  checkOptions(o);
  // Read three.js first: a missing package fails before any work.
  const fs::path three = o.threeDir.empty() ? threeJsDir() : o.threeDir;
  const std::string threeJs = readThree(three, "three.min.js");
  const std::string orbitJs = readThree(three, "examples/js/controls/OrbitControls.js");

  const tune::BestFile best = tune::loadBest(bestPath.string());
  if (best.stages.empty()) throw InputError(bestPath.string(), "stages", "at least one tuned stage");
  const tune::Problem problem = tune::parseProblem(best.problemText, best.problemFile);
  const fs::path replay = findReplay(dir, o.replayDir, best);
  const json summary = readSummary(replay);
  const int stage = replayStage(best, replay, summary);
  json data;
  data["meta"] = metaJson(best, dir, replay, stage, summary);

  const Model& model = problem.robot->model;
  const RobotConfig& config = problem.robot->config;
  const std::string trajPath = (replay / "trajectory.csv").string();
  const sim::Trajectory traj = readTrajectory(trajPath);
  data["robot"] = robotJson(model, config);
  const AnimColumns columns = animColumns(traj, model, config, trajPath);
  Extent ext;
  data["anim"] =
      Animation(traj, columns, model, config, trajPath).sample(o.fps, summary.value("commanded_speed_m_s", 0.0), ext);
  res.frames = data["anim"]["n"];
  res.duration = traj.at(traj.rows() - 1, columns.t) - traj.at(0, columns.t);
  data["terrain"] = terrainJson(replayTerrain(problem, stage, summary), ext.xMin, ext.xMax, ext.yMin, ext.yMax);

  json figs;
  addFig9(traj, columns.t, figs, res.notes);
  addFig11(traj, columns.t, model, config, figs, res.notes);
  data["figs"] = figs;
  addConvergence(dir, data, res.notes);
  data["params"] = paramsJson(problem, best);
  if (const fs::path cyc = dir / "cycle" / "cycle.json"; fs::exists(cyc))
    data["cycle"] = cycleJson(cyc);
  else
    res.notes.push_back("no limit-cycle panel: run gaittune cycle " + bestPath.string() +
                        " (writes cycle/cycle.json), then gaittune report again");

  const std::string html = reportHtml("gaittune report: " + best.problemName, threeJs, orbitJs, data);
  res.path = !o.out.empty() ? o.out : ((o.replayDir.empty() ? dir : replay) / "report.html").string();
  io::writeFileAtomic(res.path, html);
  res.bytes = html.size();
  return res;
}

}  // namespace gaittune::report
