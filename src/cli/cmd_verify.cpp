// gaittune verify: the paper's Sec. 6.1 accuracy study. (a) Fig. 7: errors of the closed-chain recursive
// algorithm against the closed form over ground masses 1e-4..1e8 x total mass at a mid-stance trot state;
// (b) for random trot stances, whether the minimum of the inertia and bias errors lies in Eq. 59's range.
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
#include "gaittune/io/state_file.hpp"
#include "gaittune/model/urdf.hpp"
#include "model_args.hpp"

namespace gaittune::cli {
namespace {

struct Options {
  std::string model, out = "outputs/verify", contacts = "lf_foot,rh_foot";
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

// A mid-stance trot state: the stance pair (contacts) under the hips with knees compressed, the swing pair
// tucked, running forward at 3.6 m/s with the stance feet pinned.
RobotState midStance(const Model& model, DynamicsWorkspace& ws, const TrotRanges& r, const std::vector<int>& contacts) {
  RobotState s = RobotState::neutral(model);
  s.q.tail(model.numJoints()) = r.stand;
  for (int j = 0; j < model.numJoints(); ++j) {
    const Body& b = model.bodies[j + 1];
    bool stance = false;
    for (const int f : contacts)
      for (int k = model.frames[f].body; k > 0; k = model.bodies[k].parent) stance |= (k == j + 1);
    if (!stance && b.jointName.ends_with("knee")) s.q[7 + j] = std::min(r.upper[j], r.stand[j] + 0.6);
    if (!stance && b.jointName.ends_with("_hip")) s.q[7 + j] = std::max(r.lower[j], r.stand[j] - 0.3);
    if (!stance) s.nu[6 + j] = b.jointName.ends_with("_hip") ? -4.0 : 2.0;
  }
  s.q[2] = 0.56;
  s.setBaseOrientation(Quat(Eigen::AngleAxisd(0.02, Vec3::UnitY()) * Eigen::AngleAxisd(0.01, Vec3::UnitX())));
  s.nu.head<6>() << 0.05, -0.1, 0.02, 3.6, 0.05, -0.2;
  pinContacts(model, ws, s, contacts);
  return s;
}

int run(const Options& o) {
  requireInputFile(o.model, "--model", "a URDF file");
  requireOutputFolder(o.out, "--out");
  const Model model = loadUrdf(o.model);
  const TrotRanges ranges = readTrotRanges(model, o.model);
  const std::vector<int> contacts = frameIndices(model, splitList(o.contacts), "--contacts");
  if (o.points < 25) throw InputError("", "--points", "at least 25 ground masses");
  io::ensureDirectory(o.out);
  DynamicsWorkspace ws(model);
  ClosedFormWorkspace cf(model, static_cast<int>(contacts.size()));
  OperationalSpace ref(model.nv), rec(model.nv);
  const double mTotal = model.totalMass();
  const double mHeur = groundMassHeuristic(model);
  const double eqLo = mHeur / 10, eqHi = mHeur * 10;

  // (a) Fig. 7 sweep
  const RobotState mid = midStance(model, ws, ranges, contacts);
  io::writeFileAtomic(o.out + "/mid_stance_state.json", io::stateToJson(model, mid) + "\n");
  oscClosedClosedForm(model, cf, mid.q, mid.nu, contacts, ref);
  const std::string csv = o.out + "/fig7_ground_mass_sweep.csv";
  nlohmann::json sweep = nlohmann::json::array();
  {
    io::CsvWriter w(csv, {"ground_mass_kg", "normalized_ground_mass", "lambda_abs_err", "lambda_rel_err",
                          "jtildeT_abs_err", "jtildeT_rel_err", "b_abs_err", "b_rel_err"});
    for (int k = 0; k < o.points; ++k) {
      const double norm = std::pow(10.0, -4.0 + 12.0 * k / (o.points - 1));
      oscClosedRecursive(model, ws, mid.q, mid.nu, contacts, norm * mTotal, rec);
      const Errors e = compare(rec, ref);
      w.row({norm * mTotal, norm, e.lambdaAbs, e.lambdaRel, e.jAbs, e.jRel, e.bAbs, e.bRel});
      sweep.push_back(
          {{"normalized_ground_mass", norm}, {"lambda_rel", e.lambdaRel}, {"jtildeT_rel", e.jRel}, {"b_rel", e.bRel}});
    }
  }
  oscClosedRecursive(model, ws, mid.q, mid.nu, contacts, mHeur, rec);
  const Errors atHeur = compare(rec, ref);
  io::PlotPanel abs{"Fig. 7: closed-chain recursive vs closed form (absolute)",
                    "ground mass / total mass",
                    "error",
                    true,
                    true,
                    {},
                    {mHeur / mTotal},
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
  io::renderPlot(o.out + "/fig7_ground_mass_sweep.png", {abs, relp}, 900, 800);

  // (b) random trot stances: where do the inertia and bias errors reach their minimum?
  std::mt19937 rng(o.seed);
  const int decades = 12, n = decades * o.perDecade + 1;
  int within = 0, withinLambda = 0, withinB = 0, below = 0;
  std::vector<double> argminLambda, argminB;
  const std::string csvB = o.out + "/eq59_random_stances.csv";
  {
    io::CsvWriter w(csvB, {"config", "argmin_lambda_kg", "argmin_b_kg", "min_lambda_rel_err", "min_b_rel_err",
                           "leg_conditioning", "within_eq59"});
    for (int c = 0; c < o.configs; ++c) {
      const RobotState s = sampleTrotStance(model, ws, contacts, ranges.lower, ranges.upper, rng);
      oscClosedClosedForm(model, cf, s.q, s.nu, contacts, ref);
      double bestL = 1e300, bestB = 1e300, mL = 0, mB = 0;
      for (int k = 0; k < n; ++k) {
        const double M = mTotal * std::pow(10.0, -4.0 + static_cast<double>(k) / o.perDecade);
        oscClosedRecursive(model, ws, s.q, s.nu, contacts, M, rec);
        const Errors e = compare(rec, ref);
        if (e.lambdaRel < bestL) bestL = e.lambdaRel, mL = M;
        if (e.bRel < bestB) bestB = e.bRel, mB = M;
      }
      const bool inL = mL >= eqLo && mL <= eqHi, inB = mB >= eqLo && mB <= eqHi;
      within += inL && inB;
      withinLambda += inL;
      withinB += inB;
      below += (mL < eqLo) || (mB < eqLo);
      w.row({double(c), mL, mB, bestL, bestB, stanceLegConditioning(model, ws, s, contacts), double(inL && inB)});
    }
  }
  nlohmann::json out = {{"model", o.model},
                        {"contacts", o.contacts},
                        {"total_mass_kg", mTotal},
                        {"ground_mass_heuristic_kg", mHeur},
                        {"eq59_range_kg", {eqLo, eqHi}},
                        {"at_heuristic",
                         {{"lambda_rel_err", atHeur.lambdaRel},
                          {"jtildeT_rel_err", atHeur.jRel},
                          {"b_rel_err", atHeur.bRel},
                          {"lambda_abs_err", atHeur.lambdaAbs},
                          {"jtildeT_abs_err", atHeur.jAbs},
                          {"b_abs_err", atHeur.bAbs}}},
                        {"configs", o.configs},
                        {"within_eq59", within},
                        {"within_eq59_lambda", withinLambda},
                        {"within_eq59_b", withinB},
                        {"below_eq59", below},
                        {"grid_points_per_decade", o.perDecade},
                        {"files",
                         {o.out + "/fig7_ground_mass_sweep.csv", o.out + "/fig7_ground_mass_sweep.png", csvB,
                          o.out + "/mid_stance_state.json"}}};
  io::writeFileAtomic(o.out + "/verify.json", out.dump(2) + "\n");
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << std::setprecision(3) << "Sec. 6.1 on " << o.model << " (contacts " << o.contacts << ")\n"
            << "  Eq. 58 ground mass " << mHeur << " kg (" << mHeur / mTotal << " x total mass)\n"
            << "  at Eq. 58, mid-stance: relative error Lambda~ " << atHeur.lambdaRel << ", J~^T " << atHeur.jRel
            << ", b~ " << atHeur.bRel << "\n"
            << "  " << o.configs << " random trot stances: minimum of both errors inside Eq. 59 for " << within
            << " (Lambda~ " << withinLambda << ", b~ " << withinB << ", below the range " << below << ")\n"
            << "  wrote " << o.out << "/{fig7_ground_mass_sweep.csv,.png, eq59_random_stances.csv, verify.json}\n";
  return 0;
}

const Registrar reg("verify", "Reproduce the paper's Sec. 6.1 accuracy study (Fig. 7, Eq. 59)", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->model = defaultModelPath();
  app.add_option("--model", o->model, "URDF model (its .yaml beside it gives trot_ranges)")->capture_default_str();
  app.add_option("--contacts", o->contacts, "stance contact frames")->capture_default_str();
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
