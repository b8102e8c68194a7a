// The Python module gaittune (docs/python.md): bindings of the libraries and nothing else. Every number comes from
// the same C++ functions the command line calls: loadRobot, the dynamics algorithms, ControllerParams, the
// simulate loop with summary.json's and trajectory.csv's own keys and columns, and the tuner's Evaluator.
//
// Errors: InputError (bad file, field or value) becomes gaittune.InputError, a ValueError with the same message and
// .file / .field; the other exceptions pybind11's usual mapping. Long calls (simulate, evaluate) release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "code_hash.hpp"
#include "command.hpp"
#include "cycle_scorer.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/command.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/rnea.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/report/report.hpp"
#include "gaittune/sim/run_output.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "gaittune/tune/export.hpp"
#include "gaittune/tune/objective.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/results.hpp"
#include "gaittune/tune/study_rules.hpp"
#include "gaittune/tune/study_store.hpp"
#include "gaittune/tune/tuner.hpp"
#include "model_args.hpp"

namespace py = pybind11;

namespace gaittune::python {
namespace {

using Vector = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A robot as loaded once and then shared (read-only) by every call, with the path its runs name as "model".
struct PyRobot {
  std::shared_ptr<const Robot> robot;
  std::string urdf, yaml;
  const Model& model() const { return robot->model; }
};

bool isYamlPath(const std::string& p) { return p.ends_with(".yaml") || p.ends_with(".yml"); }

// The robot as `gaittune simulate` loads it: a robot YAML naming its URDF, or a URDF with the YAML beside it (or
// config).
PyRobot loadRobot(const std::string& path, const std::string& config) {
  PyRobot r;
  if (isYamlPath(path)) {
    if (!config.empty()) throw InputError("", "config", "either a robot YAML (naming its URDF) or a URDF and config");
    cli::requireYamlFile(path, "path", "a robot YAML (gaittune robot init writes one)");
    r.urdf = io::urdfOfRobotYaml(path);
    r.yaml = path;
  } else {
    cli::requireInputFile(path, "path", "a URDF file or a robot YAML");
    r.urdf = path;
    if (!config.empty()) {
      cli::requireYamlFile(config, "config", "a robot YAML");
      r.yaml = config;
    } else if (io::isFile(io::robotConfigPathFor(path))) {
      cli::requireYamlFile(io::robotConfigPathFor(path), "config", "the robot YAML beside the URDF");
    }
  }
  r.robot = std::make_shared<const Robot>(io::loadRobot(r.urdf, r.yaml));
  return r;
}

// A NumPy vector of length n (any float-convertible 1-D array), else InputError naming the argument.
Eigen::VectorXd vectorArg(const Vector& a, int n, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw InputError("", name,
                     "a vector of " + std::to_string(n) + " numbers (got shape " +
                         (a.ndim() == 1 ? std::to_string(a.shape(0)) : std::to_string(a.ndim()) + "-d") + ")");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = a.at(i);
  return v;
}

py::array_t<double> toNumpy(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  auto m = a.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) m(i) = v[i];
  return a;
}

template <typename M>
py::array_t<double> matrixToNumpy(const M& x) {
  py::array_t<double> a({static_cast<py::ssize_t>(x.rows()), static_cast<py::ssize_t>(x.cols())});
  auto m = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    for (Eigen::Index c = 0; c < x.cols(); ++c) m(r, c) = x(r, c);
  return a;
}

// JSON (nlohmann, ordered or not) to Python objects: objects keep their key order, null becomes None.
template <typename J>
py::object jsonToPython(const J& j) {
  if (j.is_null()) return py::none();
  if (j.is_boolean()) return py::bool_(j.template get<bool>());
  if (j.is_number_unsigned()) return py::int_(j.template get<std::uint64_t>());
  if (j.is_number_integer()) return py::int_(j.template get<std::int64_t>());
  if (j.is_number_float()) return py::float_(j.template get<double>());
  if (j.is_string()) return py::str(j.template get<std::string>());
  if (j.is_array()) {
    py::list l;
    for (const auto& e : j) l.append(jsonToPython(e));
    return l;
  }
  py::dict d;
  for (const auto& [k, v] : j.items()) d[py::str(k)] = jsonToPython(v);
  return d;
}

// The frames named (InputError naming `option` for an unknown one), as `gaittune dynamics --contacts` finds them.
std::vector<int> contactFrames(const Model& model, const std::vector<std::string>& names) {
  return cli::frameIndices(model, names, "contacts");
}

void checkState(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (!q.allFinite()) throw InputError("", "q", "finite numbers");
  if (!v.allFinite()) throw InputError("", "v", "finite numbers");
  const double n = q.segment<4>(3).norm();
  if (std::abs(n - 1) > 1e-6)
    throw InputError("", "q", "a unit base quaternion in q[3:7] (w, x, y, z; its norm is " + std::to_string(n) + ")");
  (void)model;
}

py::dict oscDict(const OperationalSpace& os, const char* jName) {
  py::dict d;
  d["Lambda"] = matrixToNumpy(os.Lambda);
  d[jName] = matrixToNumpy(os.JbarT);
  d["b"] = toNumpy(os.b);
  return d;
}

// The forces of an open-chain call: one world-frame 3-vector per contact (none: all zero).
std::vector<Vec3> contactForces(const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& f,
                                size_t n) {
  std::vector<Vec3> out(n, Vec3::Zero());
  if (!f) return out;
  if (f->ndim() != 2 || f->shape(0) != static_cast<py::ssize_t>(n) || f->shape(1) != 3)
    throw InputError("", "forces",
                     "one row [fx, fy, fz] (N, world frame) per contact: shape (" + std::to_string(n) + ", 3)");
  for (size_t k = 0; k < n; ++k)
    for (int i = 0; i < 3; ++i) out[k][i] = f->at(k, i);
  return out;
}

double groundMassOr(const Model& model, std::optional<double> m) {
  if (!m) return groundMassHeuristic(model);
  if (!(*m > 0) || !std::isfinite(*m)) throw InputError("", "ground_mass", "a mass > 0 kg");
  return *m;
}

// Argument checks of `gaittune simulate` (its checkNumbers rules), so a wrong number is a ValueError, not a run.
void checkRange(const char* name, double v, bool ok, const char* expected) {
  if (!ok || std::isnan(v)) throw InputError("", name, std::string(expected) + " (got " + std::to_string(v) + ")");
}

// A trajectory as trajectory.csv has it: column name (units in it) -> one NumPy array per column.
py::dict trajectoryDict(const sim::Trajectory& t) {
  py::dict traj;
  const size_t nc = t.columns.size();
  for (size_t c = 0; c < nc; ++c) {
    py::array_t<double> col(t.rows());
    auto m = col.mutable_unchecked<1>();
    for (int r = 0; r < t.rows(); ++r) m(r) = t.data[r * nc + c];
    traj[py::str(t.columns[c])] = col;
  }
  return traj;
}

struct SimulateResult {
  nlohmann::ordered_json summary;
  sim::Trajectory trajectory;
};

py::tuple simulate(const PyRobot& robot, const py::object& params, const std::string& controllerName,
                   std::optional<double> speedGiven, std::optional<double> durationGiven,
                   std::optional<std::uint64_t> perturbSeed, const std::string& terrain, double dt, double rate,
                   double drop, bool scale, int solverIterations, bool rigid, int recordEvery,
                   const std::optional<std::string>& commandsFile) {
  // A command schedule (a course) gives the speeds and, unless given, the duration, as `simulate --commands` does.
  std::optional<CommandSchedule> commands;
  if (commandsFile) {
    if (speedGiven) throw InputError("", "speed", "either speed or commands (its steps give the speeds)");
    cli::requireYamlFile(*commandsFile, "commands", "a command schedule (problems/courses/README.md)");
    commands = CommandSchedule::load(*commandsFile);
    if (!controllerTakesParams(controllerName))
      throw InputError("", "commands", "no commands with controller " + controllerName + " (it stands)");
  }
  const double speed =
      commands ? commands->forwardSpeed() : speedGiven.value_or(controllerTakesParams(controllerName) ? 1.5 : 0.0);
  const double duration = durationGiven                                     ? *durationGiven
                          : commands && std::isfinite(commands->duration()) ? commands->duration()
                                                                            : 5.0;
  checkRange("duration", duration, duration > 0 && duration <= 1e6, "a duration in (0, 1e6] s");
  checkRange("dt", dt, dt > 0 && dt <= 0.1, "a time step in (0, 0.1] s");
  checkRange("rate", rate, rate > 0 && rate <= 1e6, "a control rate in (0, 1e6] Hz");
  checkRange("drop", drop, drop >= 0 && drop <= 10, "a height in [0, 10] m");
  checkRange("speed", speed, std::abs(speed) <= 20, "a speed in [-20, 20] m/s");
  checkRange("record_every", recordEvery, recordEvery >= 1, "at least 1 control step");
  if (solverIterations != -1) checkRange("solver_iterations", solverIterations, solverIterations >= 1, "at least 1");

  // params: None (the controller's defaults), a parameter file's path (read as --params reads it) or a
  // ControllerParams.
  std::string paramsFile;
  std::optional<ControllerParams> given;
  if (py::isinstance<py::str>(params)) {
    paramsFile = params.cast<std::string>();
    cli::requireYamlFile(paramsFile, "params",
                         "a controller parameter file (problems/params/README.md) or a best.yaml from gaittune tune");
  } else if (py::isinstance<ControllerParams>(params)) {
    given = params.cast<ControllerParams>();
  } else if (!params.is_none()) {
    throw py::type_error("params: None, a parameter file's path or a gaittune.ControllerParams");
  }
  const std::vector<std::string> known = controllerNames();
  if (std::find(known.begin(), known.end(), controllerName) == known.end()) {
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    throw InputError("", "controller", "one of " + list + " (got '" + controllerName + "')");
  }
  if (!controllerTakesParams(controllerName)) {
    if (speed != 0)
      throw InputError("", "speed", "no speed with controller " + controllerName + " (it stands; a trot walks)");
    if (!paramsFile.empty() || given)
      throw InputError("", "params", "no params with controller " + controllerName + " (it takes none)");
  }
  const std::shared_ptr<const Robot> keep = robot.robot;
  const Model& model = keep->model;
  const RobotConfig& cfg = keep->config;
  sim::SimOptions so;
  so.dt = dt;
  so.terrain = sim::Terrain::parse(terrain);
  if (solverIterations > 0) so.solverIterations = solverIterations;
  if (rigid) so.contactStiffness = 0;

  SimulateResult res;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    const ControllerContext ctx{model, cfg, rate, paramsFile, speed, commands ? &*commands : nullptr};
    std::unique_ptr<Controller> controller;
    if (scale && controllerTakesParams(controllerName)) {
      const RobotScale sc = robotScale(*keep);
      const ControllerParams base = given                ? *given
                                    : paramsFile.empty() ? ControllerParams{}
                                                         : ControllerParams::load(paramsFile, speed);
      controller = makeController(controllerName, ctx, base.scaledTo(sc.mass, sc.length, sc.height));
    } else if (given) {
      controller = makeController(controllerName, ctx, *given);
    } else {
      controller = makeController(controllerName, ctx);
    }
    sim::Simulation simulation(model, cfg, so);
    sim::StartOptions start;
    start.dropHeight = drop;
    if (perturbSeed) start.perturbSeed = *perturbSeed;
    sim::startRun(simulation, *controller, sim::startState(simulation, start));
    sim::SimulateOptions opt;
    opt.duration = duration;
    opt.controlRate = rate;
    opt.commandedSpeed = speed;
    opt.recordEvery = recordEvery;
    // Ctrl-C: every simulated second the signal handlers run (the main thread's); a KeyboardInterrupt stops the run.
    int step = 0;
    opt.onStep = [&step, &interrupted](const sim::Simulation&) {
      if (++step % 1000 != 0) return true;
      py::gil_scoped_acquire acquire;
      interrupted = PyErr_CheckSignals() != 0;
      return !interrupted;
    };
    const sim::SimulateSummary s = sim::simulate(simulation, *controller, opt, &res.trajectory);
    const sim::SimulateRunInfo info{controllerName, robot.urdf, paramsFile, so,
                                    duration,       rate,       speed,      start.perturbSeed};
    res.summary = sim::simulateSummaryJson(info, s);
  }
  if (interrupted) throw py::error_already_set();  // KeyboardInterrupt, raised by the signal handler
  return py::make_tuple(jsonToPython(res.summary), trajectoryDict(res.trajectory));
}

// A problem loaded once; each evaluate builds the tuner's own Evaluator for the stage (with the cycle scorer the
// command line hands it) and runs it with the GIL released.
struct PyProblem {
  std::shared_ptr<const tune::Problem> problem;
};

std::vector<double> pointArg(const tune::Problem& p, const py::object& x) {
  const size_t n = p.params.size();
  std::vector<double> values(n);
  if (py::isinstance<py::dict>(x)) {
    const py::dict d = x.cast<py::dict>();
    for (const auto& [k, v] : d) {
      const std::string name = py::str(k);
      bool known = false;
      for (const auto& tp : p.params) known = known || tp.name == name;
      if (!known) throw InputError(p.file, name, "a parameter the problem tunes");
    }
    for (size_t i = 0; i < n; ++i) {
      if (!d.contains(p.params[i].name))
        throw InputError(p.file, p.params[i].name, "a value for every tuned parameter");
      values[i] = d[py::str(p.params[i].name)].cast<double>();
    }
  } else {
    const Eigen::VectorXd v = vectorArg(x.cast<Vector>(), static_cast<int>(n), "x");
    for (size_t i = 0; i < n; ++i) values[i] = v[i];
  }
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      throw InputError(p.file, p.params[i].name, "a finite number (got " + std::to_string(values[i]) + ")");
  return values;
}

py::dict termsDict(const tune::Terms& t) {
  py::dict d;
  for (int k = 0; k < tune::kTermCount; ++k) d[tune::termName(k)] = t[k];
  return d;
}

py::dict evaluationDict(const tune::Evaluator& ev, const tune::Evaluation& e) {
  py::dict d;
  d["objective"] = e.objective;
  d["score"] = e.score;
  d["feasible"] = e.feasible;
  d["terms"] = termsDict(e.terms);
  d["values"] = toNumpy(Eigen::Map<const Eigen::VectorXd>(e.values.data(), static_cast<Eigen::Index>(e.values.size())));
  d["wall_s"] = e.wallSeconds;
  py::list runs;
  for (const tune::RunResult& r : e.runs) {
    py::dict rd;
    rd["scenario"] = ev.scenarios()[r.spec.scenario].name;
    rd["perturb_seed"] = r.spec.seed;
    rd["score"] = r.score;
    rd["terms"] = termsDict(r.terms);
    rd["summary"] = jsonToPython(r.summaryJson);
    runs.append(rd);
  }
  d["runs"] = runs;
  return d;
}

// One run of an evaluation (scenario x seed, index into the stage's runs) recorded: what replay records.
py::tuple runOne(const PyProblem& pp, const py::object& x, int run, int stage) {
  const tune::Problem& p = *pp.problem;
  if (stage < 0 || stage >= p.stageCount())
    throw InputError(p.file, "stage", "a stage in [0, " + std::to_string(p.stageCount() - 1) + "]");
  const std::vector<double> values = pointArg(p, x);
  const std::shared_ptr<const tune::Problem> keep = pp.problem;
  sim::Trajectory traj;
  std::unique_ptr<tune::Evaluator> ev;
  tune::RunResult r;
  {
    py::gil_scoped_release release;
    ev = std::make_unique<tune::Evaluator>(*keep, stage, 1, cli::cycleScorerFor(*keep));
    if (run < 0 || run >= static_cast<int>(ev->runs().size()))
      throw InputError(p.file, "run", "a run in [0, " + std::to_string(ev->runs().size() - 1) + "] (scenario x seed)");
    r = ev->runOne(keep->paramsAt(values), ev->runs()[run], &traj);
  }
  py::dict d;
  d["scenario"] = ev->scenarios()[r.spec.scenario].name;
  d["perturb_seed"] = r.spec.seed;
  d["score"] = r.score;
  d["terms"] = termsDict(r.terms);
  d["summary"] = jsonToPython(r.summaryJson);
  return py::make_tuple(d, trajectoryDict(traj));
}

py::dict evaluate(const PyProblem& pp, const py::object& x, int stage, int threads) {
  const tune::Problem& p = *pp.problem;
  if (stage < 0 || stage >= p.stageCount())
    throw InputError(p.file, "stage", "a stage in [0, " + std::to_string(p.stageCount() - 1) + "]");
  if (threads < 0 || threads > 1024) throw InputError("", "threads", cli::kThreadsExpected);
  const std::vector<double> values = pointArg(p, x);
  const std::shared_ptr<const tune::Problem> keep = pp.problem;
  std::unique_ptr<tune::Evaluator> ev;
  tune::Evaluation e;
  {
    py::gil_scoped_release release;
    ev = std::make_unique<tune::Evaluator>(*keep, stage, threads, cli::cycleScorerFor(*keep));
    e = ev->evaluate(values);
  }
  return evaluationDict(*ev, e);
}

// A study store as `gaittune study` opens it: a tune's output folder or its study.sqlite, read-only.
struct PyStudy {
  std::string path;
  std::map<std::string, std::string> meta;
};

PyStudy openStudy(const std::string& study) {
  std::error_code ec;
  const std::string store =
      std::filesystem::is_directory(study, ec) ? (std::filesystem::path(study) / "study.sqlite").string() : study;
  cli::requireInputFile(store, "study", "a tune output folder with its study.sqlite (gaittune tune writes one)");
  PyStudy s{store, tune::StudyStore::readMeta(store)};
  if (s.meta.empty()) throw InputError(store, "study", "a study store written by gaittune tune");
  return s;
}

py::list studyTop(const PyStudy& s, int top) {
  if (top < 0) throw InputError("", "n", "0 (all) or a number of evaluations (got " + std::to_string(top) + ")");
  std::vector<tune::StudyRow> rows;
  {
    py::gil_scoped_release release;
    rows = tune::topEvaluations(s.path, top);
  }
  py::list out;
  for (size_t k = 0; k < rows.size(); ++k)
    out.append(jsonToPython(tune::studyRowJson(rows[k], static_cast<int>(k) + 1)));
  return out;
}

// `gaittune export`: the gain tables of a best.yaml; an infeasible best only with force (the command's exit 3).
std::string exportGains(const std::string& best, const std::string& format, const std::string& node, bool force) {
  const tune::ExportFormat f = tune::exportFormat(format);
  cli::requireInputFile(best, "best", "a best.yaml written by gaittune tune");
  if (!node.empty() && f != tune::ExportFormat::Yaml)
    throw InputError("", "node", "only with format yaml (the ROS 2 parameter file)");
  const tune::BestFile b = tune::loadBest(best);
  for (const auto& st : b.stages)
    if (!st.feasible && !force)
      throw std::runtime_error(best +
                               ": the best is INFEASIBLE (a run fell, or it is not the cycle its problem asks "
                               "for): not exported; force=True exports it, marked feasible: false");
  return tune::exportGains(b, f, node);
}

// `gaittune cycle` on a robot and a parameter set: the limit-cycle analysis (quick: the tuning's cycle score), as a
// dict of its cycle.json; out: also writes cycle.json and the plots there.
py::object cycleAnalysis(const PyRobot& robot, const py::object& params, double speed, const std::string& controller,
                         bool quick, std::optional<double> settle, double stepFraction, double perturbation, int pairs,
                         int iterations, int threads, const std::string& out, bool plots) {
  checkRange("speed", speed, std::abs(speed) <= 20, "a speed in [-20, 20] m/s");
  if (settle) checkRange("settle", *settle, *settle > 0 && *settle <= 1e4, "a settling time in (0, 1e4] s");
  checkRange("step_fraction", stepFraction, stepFraction > 0 && stepFraction <= 1, "a fraction in (0, 1]");
  checkRange("perturbation", perturbation, perturbation > 0 && perturbation <= 1, "a scaled size in (0, 1]");
  checkRange("pairs", pairs, pairs >= 0, "a number of pairs >= 0");
  checkRange("iterations", iterations, iterations >= 1, "at least 1 iteration");
  if (threads < 0 || threads > 1024) throw InputError("", "threads", cli::kThreadsExpected);
  ControllerParams p;
  if (py::isinstance<py::str>(params)) {
    const std::string path = params.cast<std::string>();
    cli::requireYamlFile(path, "params", "a controller parameter file (problems/params/README.md) or a best.yaml");
    p = ControllerParams::load(path, speed);
  } else if (py::isinstance<ControllerParams>(params)) {
    p = params.cast<ControllerParams>();
  } else {
    throw py::type_error("params: a parameter file's path or a gaittune.ControllerParams");
  }
  const StanceMode mode = TrotController::modeFromName(controller);
  if (!out.empty()) cli::requireOutputFolder(out, "out");
  cycle::CycleAnalysisOptions co;
  co.quick = quick;
  co.trot.settleTime = settle ? *settle : quick ? 8 : 10;  // as `gaittune cycle --settle`
  co.stepFraction = stepFraction;
  co.perturbation = perturbation;
  co.jacobianPairs = pairs;
  co.fixedPoint.maxIterations = iterations;
  nlohmann::ordered_json j;
  {
    py::gil_scoped_release release;
    std::optional<tbb::global_control> threadLimit;
    if (threads > 0) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, threads);
    const std::shared_ptr<const Robot> keep = robot.robot;
    const cycle::CycleAnalysis a = cycle::analyseTrotCycle(keep->model, keep->config, p, mode, speed, co);
    if (!out.empty()) cycle::writeCycleOutputs(a, out, plots);
    j = a.toJson();
  }
  return jsonToPython(j);
}

py::dict reportDict(const report::ReportResult& r) {
  py::dict d;
  d["path"] = r.path;
  d["bytes"] = r.bytes;
  d["frames"] = r.frames;
  d["duration_s"] = r.duration;
  d["notes"] = r.notes;
  return d;
}

// `gaittune report DIR`: report.html of a tuning folder (the replay in 3D and the tuning's plots).
py::dict writeReport(const std::string& dir, const std::string& replayDir, const std::string& out, double fps) {
  checkRange("fps", fps, fps > 0 && fps <= 240, "a sample rate in (0, 240] per second");
  if (!out.empty()) cli::requireOutputFile(out, "out");
  report::ReportOptions ro;
  ro.dir = dir;
  ro.replayDir = replayDir;
  ro.out = out;
  ro.fps = fps;
  report::ReportResult r;
  {
    py::gil_scoped_release release;
    r = report::writeReport(ro);
  }
  return reportDict(r);
}

// What tune and replay do at their end (cli::writeReportOrWarn): the report, or a RuntimeWarning saying why not
// (three.js not installed, ...); the run's own outputs are complete without it. None when there is none.
py::object reportOrWarn(const std::string& dir, const std::string& replayDir) {
  try {
    report::ReportOptions ro;
    ro.dir = dir;
    ro.replayDir = replayDir;
    return reportDict(report::writeReport(ro));
  } catch (const std::exception& e) {
    if (PyErr_WarnEx(PyExc_RuntimeWarning, (std::string("no report.html: ") + e.what()).c_str(), 1) != 0)
      throw py::error_already_set();  // warnings turned into errors
    return py::none();
  }
}

// `gaittune tune PROBLEM --out OUT [--resume] [--budget ...]`: the same checks and study rules (one tune per study,
// a study never replaced silently, a resumed search the one that was started), the library's tune() with the build's
// code hash, then best.yaml and the other outputs and (report) report.html. Ctrl-C stops
// after the current evaluation with everything saved and raises KeyboardInterrupt once the outputs are written.
py::dict tuneStudy(const std::string& problemPath, const std::string& out, bool resume, std::optional<int> budget,
                   std::optional<long long> seed, std::optional<int> starts, std::optional<double> startSpread,
                   int threads, bool withReport) {
  if (threads < 0 || threads > 1024) throw InputError("", "threads", cli::kThreadsExpected);
  tune::SearchOverrides given;
  if (budget) {
    if (*budget < 1 || *budget > tune::kMaxBudget)
      throw InputError("", "budget", "a number of evaluations per stage in [1, 1000000]");
    given.budget = *budget;
  }
  if (seed) {
    if (*seed < 0 || *seed > tune::kMaxSeed) throw InputError("", "seed", "a seed in [0, 2^62]");
    given.seed = static_cast<std::uint64_t>(*seed);
  }
  if (starts) {
    if (*starts < 1 || *starts > tune::kMaxStarts)
      throw InputError("", "starts", "a number of independent searches in [1, 1000]");
    given.starts = *starts;
  }
  if (startSpread) {
    if (!(*startSpread >= tune::kMinStartSpread && *startSpread <= tune::kMaxStartSpread))
      throw InputError("", "start_spread", "a half-width around the start in the unit box, in [0.001, 1]");
    given.startSpread = *startSpread;
  }
  cli::requireInputFile(problemPath, "problem", "a problem file (problems/README.md)");
  tune::Problem problem = tune::loadProblem(problemPath);
  if (out.empty()) throw InputError("", "out", "an output folder");
  cli::requireOutputFolder(out, "out");
  const std::string store = out + "/study.sqlite";
  tune::StudyLock::refuseIfInUse(store);
  if (resume && !std::filesystem::exists(store))
    throw InputError(store, "resume", "an existing study store to continue (none there: check out, or resume=False)");
  if (!resume && std::filesystem::exists(store))
    throw InputError(store, "resume",
                     "no study here for a new run: resume=True continues it, or another out for a new study");
  std::optional<std::map<std::string, std::string>> keys;
  if (resume) keys = tune::StudyStore::check(store);
  problem.optimizer = tune::studySearch(problem.optimizer, given, keys ? &*keys : nullptr, store, problem.file);

  std::atomic<bool> stop{false};
  tune::TuneOptions to;
  to.studyPath = store;
  to.resume = resume;
  to.threads = threads;
  to.cycle = cli::cycleScorerFor(problem);
  to.projectVersion = GAITTUNE_VERSION;
  to.codeHash = GAITTUNE_CODE_HASH;
  to.cancel = &stop;
  // Between evaluations: Ctrl-C (Python's signal handler ran) stops the search after saving.
  to.onProgress = [&stop](const tune::Progress&) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      stop.store(true);
    }
  };
  tune::TuneSummary sum;
  tune::BestFile best;
  {
    py::gil_scoped_release release;
    const tune::StudyLock lock(store);
    std::optional<tbb::global_control> threadLimit;
    if (threads > 0) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, threads);
    sum = tune::tune(problem, to);
    if (!sum.storeError.empty())
      throw std::runtime_error("cannot commit evaluation " + std::to_string(sum.simulated + sum.cached + 1) + ": " +
                               sum.storeError + " (every evaluation before it is committed to " + store + ")");
    best = tune::makeBest(problem, sum, GAITTUNE_VERSION);
    tune::writeTuneOutputs(problem, sum, best, out, to.cycle);
  }
  const py::object reportInfo = withReport && !best.stages.empty() ? reportOrWarn(out, "") : py::none();
  if (sum.interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (!sum.error.empty()) throw std::runtime_error("an evaluation failed: " + sum.error);
  py::dict d;
  d["out"] = out;
  d["best"] = out + "/best.yaml";
  d["report"] = sum.briefReport();
  d["simulated"] = sum.simulated;
  d["cached"] = sum.cached;
  py::list stages;
  for (const auto& st : sum.stages) {
    py::dict sd;
    sd["stage"] = st.stage;
    sd["speed_m_s"] = st.speed;
    sd["calls"] = st.calls;
    sd["has_best"] = st.hasBest;
    if (st.hasBest) {
      sd["objective"] = st.best.objective;
      sd["feasible"] = st.best.feasible;
      sd["values"] = toNumpy(
          Eigen::Map<const Eigen::VectorXd>(st.best.values.data(), static_cast<Eigen::Index>(st.best.values.size())));
      sd["terms"] = termsDict(st.best.terms);
    }
    stages.append(sd);
  }
  d["stages"] = stages;
  d["report_html"] = reportInfo;
  return d;
}

// `gaittune replay BEST`: every run of a stage re-simulated (the objective must reproduce bit for bit unless
// overridden), one recorded into out (trajectory.csv, summary.json, plots) and (report) the tuning folder's
// report.html animating it.
py::dict replay(const std::string& bestPath, const std::string& out, std::optional<int> stage,
                std::optional<double> duration, std::optional<double> speed, std::optional<long long> perturbSeed,
                int run, int threads, bool plots, bool withReport) {
  if (threads < 0 || threads > 1024) throw InputError("", "threads", cli::kThreadsExpected);
  if (duration) checkRange("duration", *duration, *duration > 0 && *duration <= 1e6, "a duration in (0, 1e6] s");
  if (speed) checkRange("speed", *speed, std::abs(*speed) <= 20, "a speed in [-20, 20] m/s");
  if (perturbSeed && *perturbSeed < 0) throw InputError("", "perturb_seed", "a seed >= 0");
  if (stage && *stage < 0) throw InputError("", "stage", "a stage index >= 0");
  if (run < 0) throw InputError("", "run", "a run index >= 0");
  cli::requireInputFile(bestPath, "best", "a best.yaml written by gaittune tune");
  if (out.empty()) throw InputError("", "out", "an output folder");
  cli::requireOutputFolder(out, "out");
  const tune::BestFile best = tune::loadBest(bestPath);
  const tune::Problem problem = tune::parseProblem(best.problemText, best.problemFile);
  tune::ReplayOptions ro;
  ro.stage = stage ? *stage : -1;
  if (duration) ro.overrides.duration = *duration;
  if (speed) ro.overrides.speed = *speed;
  if (perturbSeed) ro.overrides.seed = *perturbSeed;
  ro.run = run;
  ro.threads = threads;
  ro.plots = plots;
  ro.outDir = out;
  ro.cycle = cli::cycleScorerFor(problem);
  tune::ReplayResult r;
  {
    py::gil_scoped_release release;
    r = tune::replayBest(best, problem, bestPath, ro);
  }
  py::dict d;
  d["stage"] = r.stage;
  d["checked"] = r.checked;
  d["reproduced"] = r.reproduced;
  d["stored_objective"] = r.storedObjective;
  d["objective"] = r.objective;
  d["mismatches"] = r.mismatches;
  d["report"] = r.report;
  py::dict rec;
  rec["scenario"] = r.recorded.spec.scenario;
  rec["perturb_seed"] = r.recorded.spec.seed;
  rec["score"] = r.recorded.score;
  rec["terms"] = termsDict(r.recorded.terms);
  rec["summary"] = jsonToPython(r.recorded.summaryJson);
  d["recorded"] = rec;
  if (withReport) {
    const std::filesystem::path folder = std::filesystem::path(bestPath).parent_path();
    d["report_html"] = reportOrWarn(folder.empty() ? "." : folder.string(), out);
  } else {
    d["report_html"] = py::none();
  }
  return d;
}

}  // namespace
}  // namespace gaittune::python

using namespace gaittune;
using namespace gaittune::python;

PYBIND11_MODULE(gaittune, m) {
  m.attr("__version__") = GAITTUNE_VERSION;
  m.doc() = "gaittune: robots, dynamics, controller parameters, simulation and tuning problems (docs/python.md)";
  // pybind11 before 2.12 looks NumPy's C API up in a function-local static on first use; NumPy's import inside it
  // can let another thread take the GIL, which then waits on the static's guard while holding the GIL: two Python
  // threads returning their first trajectories deadlock (fixed in pybind11 2.12). Look it up now, at import.
  py::array_t<double>(0);

  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(inputError.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("field") = e.field();
      PyErr_SetObject(inputError.ptr(), err.ptr());
    } catch (const tune::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  py::class_<PyRobot>(m, "Robot", "A robot: its URDF tree with collision shapes and its robot YAML")
      .def_static("load", &loadRobot, py::arg("path"), py::arg("config") = "",
                  "A robot YAML naming its URDF, or a URDF with the robot YAML beside it (or config), as the command "
                  "line loads them")
      .def_property_readonly(
          "mass", [](const PyRobot& r) { return r.model().totalMass(); }, "total mass (kg)")
      .def_property_readonly(
          "nq", [](const PyRobot& r) { return r.model().nq; },
          "configuration size: base position, quaternion w x y z (world <- base), joints")
      .def_property_readonly(
          "nv", [](const PyRobot& r) { return r.model().nv; },
          "velocity size: base omega, base v (base coordinates), joint rates")
      .def_property_readonly("joint_names",
                             [](const PyRobot& r) {
                               std::vector<std::string> names;
                               for (size_t b = 1; b < r.model().bodies.size(); ++b)
                                 names.push_back(r.model().bodies[b].jointName);
                               return names;
                             })
      .def_property_readonly("dof_names", [](const PyRobot& r) { return r.model().dofNames(); })
      .def_property_readonly("frame_names",
                             [](const PyRobot& r) {
                               std::vector<std::string> names;
                               for (const auto& f : r.model().frames) names.push_back(f.name);
                               return names;
                             })
      .def_property_readonly(
          "feet",
          [](const PyRobot& r) {
            std::vector<std::string> names;
            for (int f : r.robot->config.feet) names.push_back(r.model().frames[f].name);
            return names;
          },
          "the foot frames (lf, rf, lh, rh on a quadruped)")
      .def_property_readonly(
          "stand_pose", [](const PyRobot& r) { return toNumpy(r.robot->config.standPose); },
          "joint positions of the standing posture (rad, body order)")
      .def_property_readonly("urdf", [](const PyRobot& r) { return r.urdf; })
      .def("__repr__", [](const PyRobot& r) {
        return "<gaittune.Robot " + r.urdf + ": " + std::to_string(r.model().totalMass()) + " kg, nv " +
               std::to_string(r.model().nv) + ">";
      });

  // dynamics: one workspace per call (the algorithms allocate nothing once it is built)
  m.def(
      "aba",
      [](const PyRobot& r, const Vector& q, const Vector& v, const Vector& tau) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v"),
                              tv = vectorArg(tau, model.nv, "tau");
        checkState(model, qv, vv);
        DynamicsWorkspace ws(model);
        Eigen::VectorXd a(model.nv);
        aba(model, ws, qv, vv, tv, a);
        return toNumpy(a);
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("tau"),
      "Forward dynamics (articulated-body algorithm): the acceleration nudot (nv) for joint-space forces tau (nv; "
      "the base's six entries act on the base)");
  m.def(
      "crba",
      [](const PyRobot& r, const Vector& q) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q");
        checkState(model, qv, Eigen::VectorXd::Zero(model.nv));
        DynamicsWorkspace ws(model);
        crba(model, ws, qv);
        return matrixToNumpy(ws.H);
      },
      py::arg("robot"), py::arg("q"), "The joint-space mass matrix H (nv x nv, composite-rigid-body algorithm)");
  m.def(
      "rnea",
      [](const PyRobot& r, const Vector& q, const Vector& v, const Vector& a) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v"),
                              av = vectorArg(a, model.nv, "a");
        checkState(model, qv, vv);
        DynamicsWorkspace ws(model);
        Eigen::VectorXd tau(model.nv);
        rnea(model, ws, qv, vv, av, tau);
        return toNumpy(tau);
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("a"),
      "Inverse dynamics (recursive Newton-Euler, gravity included): tau = H a + h");

  const char* openDoc =
      "Open chain (paper Table 1 / Eqs. 10-15, 27): dict Lambda (6x6), JbarT (6 x nv), b (6) of the torso given the "
      "measured contact forces (one world-frame row per contact, N; None: zero)";
  const char* closedDoc =
      "Closed chain, contacts pinned (paper Tables 1+2 / Eqs. 17-26): dict Lambda (6x6), JtildeT (6 x nv), b (6); "
      "the contact points must be at rest (max_contact_speed)";
  using Forces = std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>;
  m.def(
      "osc_open_recursive",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts,
         const Forces& forces) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v");
        checkState(model, qv, vv);
        const std::vector<int> frames = contactFrames(model, contacts);
        const std::vector<Vec3> f = contactForces(forces, frames.size());
        DynamicsWorkspace ws(model);
        OperationalSpace out(model.nv);
        oscOpenRecursive(model, ws, qv, vv, ContactSet{frames, f}, out);
        return oscDict(out, "JbarT");
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts") = std::vector<std::string>{},
      py::arg("forces") = py::none(), openDoc);
  m.def(
      "osc_open_closed_form",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts,
         const Forces& forces) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v");
        checkState(model, qv, vv);
        const std::vector<int> frames = contactFrames(model, contacts);
        const std::vector<Vec3> f = contactForces(forces, frames.size());
        ClosedFormWorkspace cf(model, static_cast<int>(frames.size()));
        OperationalSpace out(model.nv);
        oscOpenClosedForm(model, cf, qv, vv, ContactSet{frames, f}, out);
        return oscDict(out, "JbarT");
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts") = std::vector<std::string>{},
      py::arg("forces") = py::none(), openDoc);
  m.def(
      "osc_closed_recursive",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts,
         std::optional<double> groundMass) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v");
        checkState(model, qv, vv);
        const std::vector<int> frames = contactFrames(model, contacts);
        const double M = groundMassOr(model, groundMass);
        DynamicsWorkspace ws(model);
        OperationalSpace out(model.nv);
        oscClosedRecursive(model, ws, qv, vv, std::span<const int>(frames), M, out);
        return oscDict(out, "JtildeT");
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts"), py::arg("ground_mass") = py::none(),
      closedDoc);
  m.def(
      "osc_closed_closed_form",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts) {
        const Model& model = r.model();
        const Eigen::VectorXd qv = vectorArg(q, model.nq, "q"), vv = vectorArg(v, model.nv, "v");
        checkState(model, qv, vv);
        const std::vector<int> frames = contactFrames(model, contacts);
        ClosedFormWorkspace cf(model, static_cast<int>(frames.size()));
        OperationalSpace out(model.nv);
        oscClosedClosedForm(model, cf, qv, vv, std::span<const int>(frames), out);
        return oscDict(out, "JtildeT");
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts"), closedDoc);
  m.def(
      "pin_contacts",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts) {
        const Model& model = r.model();
        RobotState s{vectorArg(q, model.nq, "q"), vectorArg(v, model.nv, "v")};
        checkState(model, s.q, s.nu);
        const std::vector<int> frames = contactFrames(model, contacts);
        DynamicsWorkspace ws(model);
        pinContacts(model, ws, s, frames);
        return toNumpy(s.nu);
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts"),
      "v with the stance legs' joint rates set so that every contact point is at rest (least squares)");
  m.def(
      "max_contact_speed",
      [](const PyRobot& r, const Vector& q, const Vector& v, const std::vector<std::string>& contacts) {
        const Model& model = r.model();
        const RobotState s{vectorArg(q, model.nq, "q"), vectorArg(v, model.nv, "v")};
        checkState(model, s.q, s.nu);
        const std::vector<int> frames = contactFrames(model, contacts);
        DynamicsWorkspace ws(model);
        return maxContactSpeed(model, ws, s, frames);
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("contacts"),
      "largest world-frame speed of a contact point (m/s)");
  m.def(
      "ground_mass_heuristic", [](const PyRobot& r) { return groundMassHeuristic(r.model()); },
      "Eq. 58: the lightest moving body's mass / sqrt(machine epsilon) (kg), the closed chain's default");

  py::class_<ControllerParams>(m, "ControllerParams",
                               "Every gain and threshold of the trot controllers by name (problems/params/README.md)")
      .def(py::init<>(), "the defaults")
      .def_static(
          "load",
          [](const std::string& path, std::optional<double> speed) {
            cli::requireYamlFile(path, "path",
                                 "a controller parameter file (problems/params/README.md) or a best.yaml");
            return ControllerParams::load(path, speed ? *speed : NAN);
          },
          py::arg("path"), py::arg("speed") = py::none(),
          "defaults overlaid with a parameter file's values, or a best.yaml's stage (nearest to speed)")
      .def(
          "save", [](const ControllerParams& p, const std::string& path) { io::writeFileAtomic(path, p.toYaml()); },
          py::arg("path"), "every parameter, grouped (a parameter file; load reads it back exactly)")
      .def("to_yaml", &ControllerParams::toYaml)
      .def("get", &ControllerParams::get, py::arg("name"), "a parameter's value (a switch as 1 or 0)")
      .def(
          "set", [](ControllerParams& p, const std::string& name, double value) { p.set(name, value); },
          py::arg("name"), py::arg("value"), "InputError (a ValueError) when unknown or outside its bounds")
      .def_static("names", &ControllerParams::names)
      .def_static(
          "bounds",
          [](const std::string& name) {
            const auto& s = ControllerParams::spec(name);
            return py::make_tuple(s.lo, s.hi);
          },
          py::arg("name"))
      .def_static(
          "unit", [](const std::string& name) { return std::string(ControllerParams::spec(name).unit); },
          py::arg("name"))
      .def_static(
          "description", [](const std::string& name) { return std::string(ControllerParams::spec(name).what); },
          py::arg("name"))
      .def("scaled_to", &ControllerParams::scaledTo, py::arg("mass_ratio"), py::arg("length_ratio"),
           py::arg("height_ratio"))
      .def("to_dict",
           [](const ControllerParams& p) {
             py::dict d;
             for (const auto& s : ControllerParams::specs()) d[s.name] = p.value(s);
             return d;
           })
      .def("__eq__",
           [](const ControllerParams& a, const ControllerParams& b) {
             for (const auto& s : ControllerParams::specs())
               if (a.value(s) != b.value(s)) return false;
             return true;
           })
      .def("__repr__", [](const ControllerParams&) { return std::string("<gaittune.ControllerParams>"); });

  m.def("controller_names", &controllerNames);
  m.def("simulate", &simulate, py::arg("robot"), py::arg("params") = py::none(), py::arg("controller") = "osc-closed",
        py::arg("speed") = py::none(), py::arg("duration") = py::none(), py::arg("perturb_seed") = py::none(),
        py::arg("terrain") = "flat", py::arg("dt") = 1e-3, py::arg("rate") = 1000.0, py::arg("drop") = 0.0,
        py::arg("scale") = false, py::arg("solver_iterations") = -1, py::arg("rigid") = false,
        py::arg("record_every") = 1, py::arg("commands") = py::none(),
        "Runs a controller in the Bullet simulation as `gaittune simulate` does: (summary, trajectory), summary the "
        "dict of its summary.json, trajectory a dict column -> numpy array of its trajectory.csv (units in the "
        "names). params: None, a parameter file's path or a ControllerParams. speed: m/s (default 1.5); duration: s "
        "(default 5, or the course's). commands: a command schedule's path (problems/courses/*.yaml) instead of a "
        "speed; the summary then holds the tracking figures. The GIL is released while it runs.");

  py::class_<PyProblem>(m, "Problem", "A tuning problem (problems/*.yaml, problems/README.md)")
      .def_static(
          "load",
          [](const std::string& path) {
            cli::requireYamlFile(path, "problem", "a problem file (problems/*.yaml)");
            return PyProblem{std::make_shared<const tune::Problem>(tune::loadProblem(path))};
          },
          py::arg("path"))
      .def_property_readonly("name", [](const PyProblem& p) { return p.problem->name; })
      .def_property_readonly("file", [](const PyProblem& p) { return p.problem->file; })
      .def_property_readonly("controller", [](const PyProblem& p) { return p.problem->controller; })
      .def_property_readonly("stage_count", [](const PyProblem& p) { return p.problem->stageCount(); })
      .def_property_readonly("speeds", [](const PyProblem& p) { return p.problem->speeds; })
      .def_property_readonly("notes", [](const PyProblem& p) { return p.problem->notes; })
      .def_property_readonly("param_names",
                             [](const PyProblem& p) {
                               std::vector<std::string> n;
                               for (const auto& tp : p.problem->params) n.push_back(tp.name);
                               return n;
                             })
      .def_property_readonly(
          "initial",
          [](const PyProblem& p) {
            const std::vector<double> x = p.problem->initialValues();
            return toNumpy(Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()));
          },
          "the tuned parameters' start (physical units, param_names order)")
      .def_property_readonly("bounds",
                             [](const PyProblem& p) {
                               Eigen::VectorXd lo(p.problem->params.size()), hi(p.problem->params.size());
                               for (size_t i = 0; i < p.problem->params.size(); ++i) {
                                 lo[i] = p.problem->params[i].lo;
                                 hi[i] = p.problem->params[i].hi;
                               }
                               return py::make_tuple(toNumpy(lo), toNumpy(hi));
                             })
      .def_property_readonly("robot",
                             [](const PyProblem& p) {
                               return PyRobot{p.problem->robot, p.problem->model, p.problem->robotConfig};
                             })
      .def(
          "params_at",
          [](const PyProblem& p, const py::object& x) { return p.problem->paramsAt(pointArg(*p.problem, x)); },
          py::arg("x"), "the full ControllerParams at the tuned values x")
      .def("run", &runOne, py::arg("x"), py::arg("run") = 0, py::arg("stage") = 0,
           "One run of the evaluation at x recorded: (result, trajectory), result as one of evaluate()'s runs, "
           "trajectory as simulate()'s")
      .def("evaluate", &evaluate, py::arg("x"), py::arg("stage") = 0, py::arg("threads") = 0,
           "The objective at x (numpy vector in param_names order, or dict name -> value) exactly as `gaittune tune` "
           "computes it (its Evaluator): dict objective, score, feasible, terms, values, runs (scenario, "
           "perturb_seed, score, terms, summary). threads 0: all cores. The GIL is released while it runs.");

  py::class_<PyStudy>(m, "Study", "A tuning study store (study.sqlite), read-only")
      .def_static("open", &openStudy, py::arg("path"), "a tune's output folder or its study.sqlite")
      .def_property_readonly("path", [](const PyStudy& s) { return s.path; })
      .def_property_readonly(
          "meta", [](const PyStudy& s) { return s.meta; }, "the study table (problem, code, seed, ...)")
      .def_property_readonly("problem_name",
                             [](const PyStudy& s) {
                               const auto it = s.meta.find("problem_name");
                               return it == s.meta.end() ? std::string() : it->second;
                             })
      .def("__len__", [](const PyStudy& s) { return tune::topEvaluations(s.path, 0).size(); })
      .def("top", &studyTop, py::arg("n") = 10,
           "the best n evaluations (0: all), feasible first, by objective: dicts with the keys of `gaittune study "
           "--json` (rank, evaluation, stage, speed_m_s, objective, score, feasible, cut, params, terms)");

  m.def("export_gains", &exportGains, py::arg("best"), py::arg("format") = "yaml", py::arg("node") = "",
        py::arg("force") = false,
        "The text `gaittune export` writes for a best.yaml: yaml (ROS 2 parameters), json, csv or cpp");

  m.def("cycle", &cycleAnalysis, py::arg("robot"), py::arg("params"), py::arg("speed"),
        py::arg("controller") = "osc-closed", py::arg("quick") = false, py::arg("settle") = py::none(),
        py::arg("step_fraction") = 1e-3, py::arg("perturbation") = 1e-6, py::arg("pairs") = 0,
        py::arg("iterations") = 15, py::arg("threads") = 0, py::arg("out") = "", py::arg("plots") = true,
        "The trot's limit cycle as `gaittune cycle --params` analyses it (quick: the tuning's quick analysis and "
        "cycle score): the dict of its cycle.json (stable, max_multiplier_magnitude, ...); out: a folder to write "
        "cycle.json and the plots into. The GIL is released while it runs.");

  m.def("tune", &tuneStudy, py::arg("problem"), py::arg("out"), py::arg("resume") = false,
        py::arg("budget") = py::none(), py::arg("seed") = py::none(), py::arg("starts") = py::none(),
        py::arg("start_spread") = py::none(), py::arg("threads") = 0, py::arg("report") = true,
        "`gaittune tune PROBLEM --out OUT`: the search, every evaluation committed to OUT/study.sqlite, then "
        "best.yaml, convergence.csv, summary.md, the best's replay and (report) report.html. The "
        "same study as the command line's, resumable by either. Returns dict out, best, report, simulated, cached, "
        "stages (objective, feasible, values, terms of each stage's best). The GIL is released while it runs.");

  m.def("replay", &replay, py::arg("best"), py::arg("out"), py::arg("stage") = py::none(),
        py::arg("duration") = py::none(), py::arg("speed") = py::none(), py::arg("perturb_seed") = py::none(),
        py::arg("run") = 0, py::arg("threads") = 0, py::arg("plots") = true, py::arg("report") = true,
        "`gaittune replay BEST --out OUT`: the stage re-simulated (without overrides the objective must reproduce "
        "bit for bit: checked, reproduced, mismatches), one run recorded into OUT (trajectory.csv, summary.json, "
        "plots) and (report) the tuning folder's report.html animating it. The GIL is released while it runs.");

  m.def("report", &writeReport, py::arg("dir"), py::arg("replay") = "", py::arg("out") = "", py::arg("fps") = 30.0,
        "`gaittune report DIR`: report.html of a tuning folder, the replayed trot in 3D and the tuning's plots "
        "(three.js inlined: Debian libjs-three). Returns dict path, bytes, frames, duration_s, notes.");
}
