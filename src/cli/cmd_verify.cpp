// gaittune verify: the paper's Sec. 6.1 accuracy study. (a) Fig. 7: errors of the closed-chain recursive
// algorithm against the closed form over ground masses 1e-4..1e8 x total mass at a mid-stance trot state;
// (b) for random trot stances, whether the minimum of the inertia and bias errors lies in Eq. 59's range.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>

#include "command.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/io/state_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/model/urdf.hpp"
#include "model_args.hpp"

namespace gaittune::cli {
namespace {

struct Options {
  std::string model, out = "outputs/verify", contacts;  // contacts "": the robot's pair-0 feet
  int points = 49, configs = 500, perDecade = 8;
  unsigned seed = 1;
  bool json = false;
};

struct Errors {
  double lambdaAbs, lambdaRel, jAbs, jRel, bAbs, bRel;
};

Errors compare(const OperationalSpace& rec, const OperationalSpace& ref) {
  auto abs = [](const auto& a, const auto& b) { return (a - b).norm(); };
  return {abs(rec.Lambda, ref.Lambda), abs(rec.Lambda, ref.Lambda) / ref.Lambda.norm(),
          abs(rec.JbarT, ref.JbarT),   abs(rec.JbarT, ref.JbarT) / ref.JbarT.norm(),
          abs(rec.b, ref.b),           abs(rec.b, ref.b) / ref.b.norm()};
}

// The joint (0 .. nj - 1) lies on the path from a contact frame to the root: a stance leg's.
bool onContactPath(const Model& model, const std::vector<int>& contacts, int j) {
  for (const int f : contacts)
    for (int k = model.frames[f].body; k > 0; k = model.bodies[k].parent)
      if (k == j + 1) return true;
  return false;
}

// The built-in robot's torso at mid-stance, 4 cm below its stand height (m): the other robots' is scaled by their
// stand heights (robotScale).
constexpr double kReferenceMidStanceHeight = 0.56;

// A mid-stance trot state: the stance pair (contacts) in the stand pose, the swing legs tucked (knee flexed 0.6 rad
// more, thigh 0.3 rad forward, within the trot ranges) and moving, running forward at 3.6 m/s with the stance feet
// pinned. The joints' roles and signs are the robot description's, so any quadruped's legs tuck the same way.
RobotState midStance(const Model& model, const RobotConfig& config, DynamicsWorkspace& ws, const TrotRanges& r,
                     const std::vector<int>& contacts) {
  RobotState s = RobotState::neutral(model);
  s.q.tail(model.numJoints()) = r.stand;
  auto within = [&](int j, double q) { return std::max(r.lower[j], std::min(r.upper[j], q)); };
  for (const LegDescription& leg : config.legs) {
    const int a = leg.joint[0], h = leg.joint[1], k = leg.joint[2];
    if (!onContactPath(model, contacts, k)) s.q[7 + k] = within(k, r.stand[k] + leg.sign[2] * 0.6);
    if (!onContactPath(model, contacts, h)) s.q[7 + h] = within(h, r.stand[h] - leg.sign[1] * 0.3);
    // canonical rates: the thigh swinging forward, ab/ad toward +y, the knee flexing
    for (const auto& [j, rate] : {std::pair{a, 2.0 * leg.sign[0]}, {h, -4.0 * leg.sign[1]}, {k, 2.0 * leg.sign[2]}})
      if (!onContactPath(model, contacts, j)) s.nu[6 + j] = rate;
  }
  s.q[2] = kReferenceMidStanceHeight * robotScale(model, config).height;
  s.setBaseOrientation(Quat(Eigen::AngleAxisd(0.02, Vec3::UnitY()) * Eigen::AngleAxisd(0.01, Vec3::UnitX())));
  s.nu.head<6>() << 0.05, -0.1, 0.02, 3.6, 0.05, -0.2;
  pinContacts(model, ws, s, contacts);
  return s;
}

// The stance contacts: the frames named, else the feet of the trot's pair 0 (lf, rh) of the robot description.
std::string contactNames(const Model& model, const RobotConfig& config, const std::string& given) {
  if (!given.empty()) return given;
  return model.frames[config.feet[kPairZeroCorners[0]]].name + "," +
         model.frames[config.feet[kPairZeroCorners[1]]].name;
}

// What both studies share: the model and its stance contacts, the workspaces, the ground masses of Eq. 58 and 59.
struct Study {
  Study(const Model& m, const std::vector<int>& c)
      : model(m), contacts(c), ws(m), cf(m, static_cast<int>(c.size())), ref(m.nv), rec(m.nv) {}
  const Model& model;
  const std::vector<int>& contacts;
  DynamicsWorkspace ws;
  ClosedFormWorkspace cf;
  OperationalSpace ref, rec;
  const double mTotal = model.totalMass();
  const double mHeur = groundMassHeuristic(model);
  const double eqLo = mHeur / 10, eqHi = mHeur * 10;
};

// (a) Fig. 7: the recursive algorithm's errors against the closed form at the mid-stance state over ground masses
// 1e-4..1e8 x the total mass (written to csv); returns the errors at Eq. 58's mass.
Errors fig7Sweep(Study& st, const RobotState& mid, int points, const std::string& csv) {
  oscClosedClosedForm(st.model, st.cf, mid.q, mid.nu, st.contacts, st.ref);
  io::CsvWriter w(csv, {"ground_mass_kg", "normalized_ground_mass", "lambda_abs_err", "lambda_rel_err",
                        "jtildeT_abs_err", "jtildeT_rel_err", "b_abs_err", "b_rel_err"});
  for (int k = 0; k < points; ++k) {
    const double norm = std::pow(10.0, -4.0 + 12.0 * k / (points - 1));
    oscClosedRecursive(st.model, st.ws, mid.q, mid.nu, st.contacts, norm * st.mTotal, st.rec);
    const Errors e = compare(st.rec, st.ref);
    w.row({norm * st.mTotal, norm, e.lambdaAbs, e.lambdaRel, e.jAbs, e.jRel, e.bAbs, e.bRel});
  }
  oscClosedRecursive(st.model, st.ws, mid.q, mid.nu, st.contacts, st.mHeur, st.rec);
  return compare(st.rec, st.ref);
}

void plotFig7(const std::string& csv, const std::string& png, double heuristicOverTotal) {
  io::PlotPanel abs{"Fig. 7: closed-chain recursive vs closed form (absolute)",
                    "ground mass / total mass",
                    "error",
                    true,
                    true,
                    {},
                    {heuristicOverTotal},
                    {"Eq. 58"},
                    "",
                    "",
                    ""};
  io::PlotPanel relp = abs;
  relp.title = "relative";
  relp.ylabel = "relative error";
  for (auto [col, title] :
       {std::pair{"lambda", "Lambda~ (Frobenius)"}, {"jtildeT", "J~^T (Frobenius)"}, {"b", "b~ (2-norm)"}}) {
    abs.series.push_back({csv, "normalized_ground_mass", std::string(col) + "_abs_err", title, "linespoints", ""});
    relp.series.push_back({csv, "normalized_ground_mass", std::string(col) + "_rel_err", title, "linespoints", ""});
  }
  io::renderPlot(png, {abs, relp}, 900, 800);
}

struct Eq59Counts {
  int within = 0, withinLambda = 0, withinB = 0, below = 0;
};

// (b) random trot stances: where do the inertia and bias errors reach their minimum (written to csv)?
Eq59Counts eq59Stances(Study& st, const Options& o, const TrotRanges& ranges, const std::string& csv) {
  std::mt19937 rng(o.seed);
  const int decades = 12, n = decades * o.perDecade + 1;
  Eq59Counts c;
  io::CsvWriter w(csv, {"config", "argmin_lambda_kg", "argmin_b_kg", "min_lambda_rel_err", "min_b_rel_err",
                        "leg_conditioning", "within_eq59"});
  for (int i = 0; i < o.configs; ++i) {
    const RobotState s = sampleTrotStance(st.model, st.ws, st.contacts, ranges.lower, ranges.upper, rng);
    oscClosedClosedForm(st.model, st.cf, s.q, s.nu, st.contacts, st.ref);
    double bestL = 1e300, bestB = 1e300, mL = 0, mB = 0;
    for (int k = 0; k < n; ++k) {
      const double M = st.mTotal * std::pow(10.0, -4.0 + static_cast<double>(k) / o.perDecade);
      oscClosedRecursive(st.model, st.ws, s.q, s.nu, st.contacts, M, st.rec);
      const Errors e = compare(st.rec, st.ref);
      if (e.lambdaRel < bestL) bestL = e.lambdaRel, mL = M;
      if (e.bRel < bestB) bestB = e.bRel, mB = M;
    }
    const bool inL = mL >= st.eqLo && mL <= st.eqHi, inB = mB >= st.eqLo && mB <= st.eqHi;
    c.within += inL && inB;
    c.withinLambda += inL;
    c.withinB += inB;
    c.below += (mL < st.eqLo) || (mB < st.eqLo);
    w.row(
        {double(i), mL, mB, bestL, bestB, stanceLegConditioning(st.model, st.ws, s, st.contacts), double(inL && inB)});
  }
  return c;
}

nlohmann::json verifyJson(const Options& o, const std::string& contacts, const Study& st, const Errors& atHeur,
                          const Eq59Counts& c, const std::string& csvB) {
  return {{"model", o.model},
          {"contacts", contacts},
          {"total_mass_kg", st.mTotal},
          {"ground_mass_heuristic_kg", st.mHeur},
          {"eq59_range_kg", {st.eqLo, st.eqHi}},
          {"at_heuristic",
           {{"lambda_rel_err", atHeur.lambdaRel},
            {"jtildeT_rel_err", atHeur.jRel},
            {"b_rel_err", atHeur.bRel},
            {"lambda_abs_err", atHeur.lambdaAbs},
            {"jtildeT_abs_err", atHeur.jAbs},
            {"b_abs_err", atHeur.bAbs}}},
          {"configs", o.configs},
          {"within_eq59", c.within},
          {"within_eq59_lambda", c.withinLambda},
          {"within_eq59_b", c.withinB},
          {"below_eq59", c.below},
          {"grid_points_per_decade", o.perDecade},
          {"files",
           {o.out + "/fig7_ground_mass_sweep.csv", o.out + "/fig7_ground_mass_sweep.png", csvB,
            o.out + "/mid_stance_state.json"}}};
}

int run(const Options& o) {
  requireInputFile(o.model, "--model", "a URDF file");
  requireOutputFolder(o.out, "--out");
  Model model = loadUrdf(o.model);
  const TrotRanges ranges = readTrotRanges(model, o.model);
  const RobotConfig config = io::loadRobotConfig(io::robotConfigPathFor(o.model), model);
  if (config.legs.size() != 4)
    throw InputError(config.sourceFile, "feet", "a quadruped's four legs for a trot stance (" + config.legsError + ")");
  const std::string contactList = contactNames(model, config, o.contacts);
  const std::vector<int> contacts = frameIndices(model, splitList(contactList), "--contacts");
  if (o.points < 25) throw InputError("", "--points", "at least 25 ground masses");
  io::ensureDirectory(o.out);
  Study st(model, contacts);

  const RobotState mid = midStance(model, config, st.ws, ranges, contacts);
  io::writeFileAtomic(o.out + "/mid_stance_state.json", io::stateToJson(model, mid) + "\n");
  const std::string csv = o.out + "/fig7_ground_mass_sweep.csv", csvB = o.out + "/eq59_random_stances.csv";
  const Errors atHeur = fig7Sweep(st, mid, o.points, csv);
  plotFig7(csv, o.out + "/fig7_ground_mass_sweep.png", st.mHeur / st.mTotal);
  const Eq59Counts c = eq59Stances(st, o, ranges, csvB);
  const nlohmann::json out = verifyJson(o, contactList, st, atHeur, c, csvB);
  io::writeFileAtomic(o.out + "/verify.json", out.dump(2) + "\n");
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << std::setprecision(3) << "Sec. 6.1 on " << o.model << " (contacts " << contactList << ")\n"
            << "  Eq. 58 ground mass " << st.mHeur << " kg (" << st.mHeur / st.mTotal << " x total mass)\n"
            << "  at Eq. 58, mid-stance: relative error Lambda~ " << atHeur.lambdaRel << ", J~^T " << atHeur.jRel
            << ", b~ " << atHeur.bRel << "\n"
            << "  " << o.configs << " random trot stances: minimum of both errors inside Eq. 59 for " << c.within
            << " (Lambda~ " << c.withinLambda << ", b~ " << c.withinB << ", below the range " << c.below << ")\n"
            << "  wrote " << o.out << "/{fig7_ground_mass_sweep.csv,.png, eq59_random_stances.csv, verify.json}\n";
  return 0;
}

const Registrar reg("verify", "Reproduce the paper's Sec. 6.1 accuracy study (Fig. 7, Eq. 59)", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->model = defaultModelPath();
  app.add_option("--model", o->model, "URDF model (its .yaml beside it gives the legs, stand pose and trot_ranges)")
      ->capture_default_str();
  app.add_option("--contacts", o->contacts,
                 "stance contact frames (default: the feet of the trot's pair 0, lf and rh, of the robot YAML)");
  app.add_option("--out", o->out, "output folder (relative: to the current directory)")->capture_default_str();
  app.add_option("--points", o->points, "ground masses in the Fig. 7 sweep (>= 25)")->capture_default_str();
  app.add_option("--configs", o->configs, "random trot stances for Eq. 59")->capture_default_str();
  app.add_option("--per-decade", o->perDecade, "ground-mass grid points per decade for Eq. 59")->capture_default_str();
  app.add_option("--seed", o->seed, "random seed")->capture_default_str();
  app.add_flag("--json", o->json, "print one JSON object");
  return [o, &app]() {
    const Options& v = *o;
    checkNumbers(app, {{"--points", double(v.points), v.points >= 25, "at least 25 ground masses"},
                       {"--configs", double(v.configs), v.configs >= 1, "at least 1 stance"},
                       {"--per-decade", double(v.perDecade), v.perDecade >= 1, "at least 1 point per decade"}});
    return run(v);
  };
});

}  // namespace
}  // namespace gaittune::cli
