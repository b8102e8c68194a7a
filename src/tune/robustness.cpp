#include "gaittune/tune/robustness.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/tune/evaluate.hpp"

namespace gaittune::tune {

namespace {

using Clock = std::chrono::steady_clock;

// Terrain strings read back exactly; people read 4 significant digits (io/number_format.hpp).
std::string exact(double v) { return io::shortest(v); }
std::string sig4(double v) { return io::significant(v, 4); }

bool twoSided(const DisturbanceAxis& a) { return a.sides.size() > 1; }

std::string sideName(const DisturbanceAxis& a, int sign) {
  if (a.kind == DisturbanceKind::LateralPush) return sign > 0 ? "+y" : "-y";
  if (a.kind == DisturbanceKind::ForeAftPush) return sign > 0 ? "+x" : "-x";
  return sign > 0 ? "up" : "down";
}

double valueAt(const DisturbanceAxis& a, int sign, double d) { return a.nominal + sign * d; }

// The reported magnitude of a side's limit: |F| for the pushes (both signs), else the value itself.
double reported(const DisturbanceAxis& a, double value) { return twoSided(a) ? std::abs(value) : value; }

bool isSlope(const DisturbanceAxis& a) {
  return a.kind == DisturbanceKind::Uphill || a.kind == DisturbanceKind::Downhill;
}

}  // namespace

const std::vector<DisturbanceAxis>& disturbanceAxes() {
  // Maxima for the reference robot: a 2000 N push for 0.1 s changes a 76 kg robot's velocity by 2.6 m/s (far
  // beyond a trot's recovery); twice and half the mass (the scenario schema's own range); a tenth of the friction
  // (ice); 0.5 rad (29 deg) of slope; +-0.2 m of random ground height every 0.3 m (a third of the leg length).
  static const std::vector<DisturbanceAxis> axes{
      {DisturbanceKind::LateralPush,
       "lateral_push",
       "lateral push (world y) for the push duration after the warm-up",
       "N",
       0,
       2000,
       {1, -1}},
      {DisturbanceKind::ForeAftPush,
       "fore_aft_push",
       "fore-aft push (world x) for the push duration after the warm-up",
       "N",
       0,
       2000,
       {1, -1}},
      {DisturbanceKind::Heavier,
       "heavier",
       "heavier robot (simulated mass scale; the controller keeps the nominal)",
       "mass scale",
       1,
       1,
       {1}},
      {DisturbanceKind::Lighter, "lighter", "lighter robot (simulated mass scale)", "mass scale", 1, 0.5, {-1}},
      {DisturbanceKind::Friction,
       "friction",
       "lower friction (scale of the static and kinetic coefficients)",
       "friction scale",
       1,
       0.9,
       {-1}},
      {DisturbanceKind::Uphill,
       "uphill",
       "uphill slope (ground rising along +x, the direction of travel)",
       "rad",
       0,
       0.5,
       {1}},
      {DisturbanceKind::Downhill, "downhill", "downhill slope (ground falling along +x)", "rad", 0, 0.5, {1}},
      {DisturbanceKind::Rough,
       "rough",
       "rough ground (terrain noise:H:W:1, heights in [-H, H] every W, 0.3 m on the reference robot)",
       "m",
       0,
       0.2,
       {1}},
  };
  return axes;
}

const DisturbanceAxis& disturbanceAxis(DisturbanceKind kind) {
  for (const auto& a : disturbanceAxes())
    if (a.kind == kind) return a;
  throw std::logic_error("disturbanceAxis: unknown kind");
}

DisturbanceKind disturbanceKindFromName(const std::string& name, const std::string& field) {
  std::string names;
  for (const auto& a : disturbanceAxes()) {
    if (name == a.name) return a.kind;
    names += (names.empty() ? "" : ", ") + std::string(a.name);
  }
  throw InputError("", field, "a comma-separated list of " + names + " (got '" + name + "')");
}

int RobustnessKindResult::evaluations() const {
  int n = 0;
  for (const auto& s : sides) n += static_cast<int>(s.probes.size());
  return n;
}

Scenario robustnessNominal(const Problem& problem, int stage) {
  const std::vector<Scenario> scenarios = problem.stageScenarios(stage);
  if (scenarios.empty()) throw InputError(problem.file, "scenarios", "at least one scenario");
  Scenario s = scenarios.front();
  s.name = "robustness";
  s.pushes.clear();
  s.massScale = 1;
  s.frictionScale = 1;
  s.terrain = "flat";
  return s;
}

Scenario robustnessProbeScenario(const Scenario& nominal, DisturbanceKind kind, double value,
                                 const RobustnessOptions& o) {
  Scenario s = nominal;
  s.duration = nominal.warmup + o.duration;
  s.seeds = o.seeds;
  switch (kind) {
    case DisturbanceKind::LateralPush:
    case DisturbanceKind::ForeAftPush:
      if (value != 0) {
        sim::Push p;
        p.time = nominal.warmup;
        p.duration = o.pushDuration;
        p.force_W = kind == DisturbanceKind::LateralPush ? Vec3(0, value, 0) : Vec3(value, 0, 0);
        s.pushes.push_back(p);
      }
      break;
    case DisturbanceKind::Heavier:
    case DisturbanceKind::Lighter:
      s.massScale = value;
      break;
    case DisturbanceKind::Friction:
      s.frictionScale = value;
      break;
    case DisturbanceKind::Uphill:
      s.terrain = value == 0 ? "flat" : "slope:" + exact(value);
      break;
    case DisturbanceKind::Downhill:
      s.terrain = value == 0 ? "flat" : "slope:" + exact(-value);
      break;
    case DisturbanceKind::Rough:
      s.terrain = value == 0 ? "flat" : "noise:" + exact(value) + ":" + exact(o.roughWavelength) + ":1";
      break;
  }
  return s;
}

namespace {

// One probe: every seed of the scenario simulated by the tuner's Evaluator (seeds in parallel, combined in seed
// order).
RobustnessProbe runProbe(const Problem& base, const ControllerParams& params, const Scenario& scenario) {
  Problem p = base;
  p.scenarios = {scenario};
  p.speeds.clear();
  p.envelope.clear();
  p.warmFrom.clear();
  p.scaled = false;  // the probe's terrain is in this robot's metres already (scaledOptions), not the reference's
  const Evaluator ev(p, 0, 1);
  const auto& runs = ev.runs();
  std::vector<RunResult> results(runs.size());
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, runs.size(), 1),
      [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) results[i] = ev.runOne(params, runs[i]);
      },
      tbb::simple_partitioner());
  RobustnessProbe out;
  out.survived = true;
  for (const RunResult& r : results) {
    if (!r.summary.fell) continue;
    out.survived = false;
    ++out.fellSeeds;
    if (!(r.summary.survivedSeconds >= out.fellAt)) {  // NaN start: the first fall
      out.fellAt = r.summary.survivedSeconds;
      out.fallReason = r.summary.fallReason;
    }
  }
  return out;
}

// Doubling from d_max / 16 to a fallen probe (or d_max), then bisection of [d_lo, d_hi].
void bisectSide(const Problem& base, const ControllerParams& params, const Scenario& nominal,
                const DisturbanceAxis& axis, const RobustnessOptions& o, RobustnessSide& side) {
  const double dmax = axis.maxDistance;
  auto probe = [&](double d) {
    const double v = valueAt(axis, side.sign, d);
    RobustnessProbe p = runProbe(base, params, robustnessProbeScenario(nominal, axis.kind, v, o));
    p.distance = d;
    p.value = v;
    side.probes.push_back(p);
    return p.survived;
  };
  double lo = 0, hi = NAN;
  for (double d = dmax / 16;; d = std::min(2 * d, dmax)) {
    if (!probe(d)) {
      hi = d;
      break;
    }
    lo = d;
    if (d >= dmax) break;
  }
  if (std::isnan(hi)) {
    side.atMax = true;
  } else {
    // The rest of the doubling grid up to d_max: a larger magnitude that survives shows the side is not monotonic
    // (reported, not bisected).
    for (double d = hi; d < dmax;) {
      d = std::min(2 * d, dmax);
      if (probe(d)) side.survivedBeyond = valueAt(axis, side.sign, d);
    }
    while (hi - lo > o.tolerance * hi && hi - lo > dmax / 1024 &&
           static_cast<int>(side.probes.size()) < o.maxProbesPerSide) {
      const double mid = 0.5 * (lo + hi);
      (probe(mid) ? lo : hi) = mid;
    }
  }
  side.bracketLo = valueAt(axis, side.sign, lo);
  side.bracketHi = std::isnan(hi) ? NAN : valueAt(axis, side.sign, hi);
  side.limit = side.bracketLo;
}

}  // namespace

namespace {
// The axis and the options for this robot (RobustnessOptions: the reference robot's figures, scaled).
DisturbanceAxis scaledAxis(const DisturbanceAxis& a, const RobotScale& sc) {
  DisturbanceAxis s = a;
  if (a.kind == DisturbanceKind::LateralPush || a.kind == DisturbanceKind::ForeAftPush) s.maxDistance *= sc.mass;
  if (a.kind == DisturbanceKind::Rough) s.maxDistance *= sc.length;
  return s;
}
RobustnessOptions scaledOptions(RobustnessOptions o, const RobotScale& sc) {
  o.pushDuration *= std::sqrt(sc.length);
  o.roughWavelength *= sc.length;
  return o;
}
}  // namespace

RobustnessSummary analyseRobustness(const Problem& problem, const ControllerParams& params, const Scenario& nominal,
                                    const RobustnessOptions& given,
                                    const std::function<void(const RobustnessKindResult&)>& progress) {
  const RobotScale scale = thresholdScale(problem.robot->model, problem.robot->config);
  const RobustnessOptions o = scaledOptions(given, scale);
  if (!(o.duration > 0 && std::isfinite(o.duration)))
    throw InputError("", "--duration", "a duration after the warm-up > 0 s");
  if (!(o.tolerance > 0 && o.tolerance < 1)) throw InputError("", "--tolerance", "a relative tolerance in (0, 1)");
  if (!(o.pushDuration > 0 && std::isfinite(o.pushDuration))) throw InputError("", "push duration", "a duration > 0 s");
  if (o.seeds.empty()) throw InputError("", "--seeds", "at least one seed");
  const auto wall0 = Clock::now();

  // The cycle score and the objective play no part: only whether a run falls.
  Problem base = problem;
  base.weights.limitCycle = 0;
  base.constraints.maxMultiplier = 0;

  RobustnessSummary sum;
  sum.speed = nominal.speed;
  sum.warmup = nominal.warmup;
  sum.duration = o.duration;
  sum.tolerance = o.tolerance;
  sum.pushDuration = o.pushDuration;
  sum.seeds = o.seeds;
  sum.controller = problem.controller;
  sum.simulatedMass = problem.robot->model.totalMass();
  sum.frictionStatic = problem.simOptions.frictionStatic;
  sum.frictionKinetic = problem.simOptions.frictionKinetic;
  sum.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  std::vector<DisturbanceKind> kinds = o.kinds;
  if (kinds.empty())
    for (const auto& a : disturbanceAxes()) kinds.push_back(a.kind);
  for (DisturbanceKind k : kinds) {
    RobustnessKindResult r{scaledAxis(disturbanceAxis(k), scale), {}, 0, 0};
    for (int sign : r.axis.sides) {
      RobustnessSide side;
      side.sign = sign;
      r.sides.push_back(side);
    }
    sum.kinds.push_back(std::move(r));
  }

  tbb::task_arena arena(sum.threads);
  arena.execute([&] {
    // The nominal (d = 0 of every axis) first: if it falls there is nothing to bracket.
    sum.nominal = runProbe(base, params, robustnessProbeScenario(nominal, DisturbanceKind::LateralPush, 0, o));
    sum.runs = static_cast<int>(o.seeds.size());
    sum.nominalFell = !sum.nominal.survived;
    if (sum.nominalFell) return;

    struct Job {
      int kind, side;
    };
    std::vector<Job> jobs;
    std::vector<std::atomic<int>> left(sum.kinds.size());
    for (size_t k = 0; k < sum.kinds.size(); ++k) {
      left[k] = static_cast<int>(sum.kinds[k].sides.size());
      for (size_t s = 0; s < sum.kinds[k].sides.size(); ++s) jobs.push_back({int(k), int(s)});
    }
    std::mutex progressMutex;
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, jobs.size(), 1),
        [&](const tbb::blocked_range<size_t>& range) {
          for (size_t j = range.begin(); j != range.end(); ++j) {
            const auto t0 = Clock::now();
            RobustnessKindResult& kr = sum.kinds[jobs[j].kind];
            RobustnessSide& side = kr.sides[jobs[j].side];
            bisectSide(base, params, nominal, kr.axis, o, side);
            side.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
            // The last side of this kind to finish (the others' results are published by their decrement).
            if (left[jobs[j].kind].fetch_sub(1, std::memory_order_acq_rel) != 1) continue;
            // The reported side: the smaller survived distance (the first on a tie).
            auto dist = [&](const RobustnessSide& s) { return std::abs(s.limit - kr.axis.nominal); };
            for (size_t s = 1; s < kr.sides.size(); ++s)
              if (dist(kr.sides[s]) < dist(kr.sides[kr.worst])) kr.worst = static_cast<int>(s);
            for (const auto& s : kr.sides) kr.wallSeconds += s.wallSeconds;
            if (progress) {
              std::lock_guard<std::mutex> lock(progressMutex);
              progress(kr);
            }
          }
        },
        tbb::simple_partitioner());
  });
  for (const auto& k : sum.kinds) sum.runs += k.evaluations() * static_cast<int>(o.seeds.size());
  sum.wallSeconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return sum;
}

// ------------------------------------------------------------------------------------------------ reports

namespace {

// A column of the table that puts the limit in other terms.
std::string equivalent(const RobustnessSummary& s, const DisturbanceAxis& a, double v) {
  std::ostringstream o;
  switch (a.kind) {
    case DisturbanceKind::LateralPush:
    case DisturbanceKind::ForeAftPush:
      o << "Δv = " << sig4(v * s.pushDuration / s.simulatedMass) << " m/s";
      break;
    case DisturbanceKind::Heavier:
    case DisturbanceKind::Lighter:
      o << sig4(v * s.simulatedMass) << " kg";
      break;
    case DisturbanceKind::Friction:
      o << "μs " << sig4(v * s.frictionStatic) << ", μk " << sig4(v * s.frictionKinetic);
      break;
    case DisturbanceKind::Uphill:
    case DisturbanceKind::Downhill:
      o << sig4(v * 180 / M_PI) << " deg";
      break;
    case DisturbanceKind::Rough:
      o << "±" << sig4(v) << " m";
      break;
  }
  return o.str();
}

std::string limitText(const RobustnessKindResult& k) {
  const DisturbanceAxis& a = k.axis;
  const double v = reported(a, k.limit());
  if (k.atMax()) return "≥ " + sig4(v);
  if (std::abs(v - a.nominal) == 0) return "< " + sig4(reported(a, k.sides[k.worst].bracketHi)) + " (none survived)";
  return sig4(v);
}

}  // namespace

std::string RobustnessSummary::briefReport() const {
  std::ostringstream o;
  if (nominalFell) {
    o << "the nominal trot falls (" << nominal.fallReason << " at " << sig4(nominal.fellAt) << " s, "
      << nominal.fellSeeds << " of " << seeds.size() << " seeds): no limits";
    return o.str();
  }
  for (const auto& k : kinds) {
    o << k.axis.name << ": " << limitText(k) << " " << k.axis.unit << " ("
      << equivalent(*this, k.axis, reported(k.axis, k.limit())) << ")";
    if (k.sides.size() > 1) o << ", side " << sideName(k.axis, k.sides[k.worst].sign);
    o << ", " << k.evaluations() << " probes\n";
  }
  o << runs << " runs, " << sig4(wallSeconds) << " s on " << threads << " threads";
  return o.str();
}

std::string RobustnessSummary::markdown() const {
  std::ostringstream o;
  o << "# Robustness of the trot\n\n";
  o << controller << " at " << sig4(speed) << " m/s; each probe runs " << sig4(warmup) << " s of warm-up + "
    << sig4(duration) << " s (pushes for " << sig4(pushDuration) << " s at the end of the warm-up, the other "
    << "disturbances throughout); survived = no fall on seed";
  o << (seeds.size() > 1 ? "s" : "");
  for (size_t i = 0; i < seeds.size(); ++i) o << (i ? ", " : " ") << seeds[i];
  o << " (0 = the unperturbed start). Relative bisection tolerance " << sig4(tolerance) << "; robot mass "
    << sig4(simulatedMass) << " kg.\n\n";
  if (nominalFell) {
    o << "**The nominal trot falls** (" << nominal.fallReason << " at " << sig4(nominal.fellAt) << " s): no limits.\n";
    return o.str();
  }
  o << "| kind | limit | unit | in other terms | bracket (survived → fell) | probes | sides | larger survived |\n";
  o << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& k : kinds) {
    const RobustnessSide& s = k.sides[k.worst];
    o << "| " << k.axis.name << " | " << limitText(k) << " | " << k.axis.unit << " | "
      << equivalent(*this, k.axis, reported(k.axis, k.limit())) << " | " << sig4(reported(k.axis, s.bracketLo)) << " → "
      << (s.atMax ? std::string("(max survived)") : sig4(reported(k.axis, s.bracketHi))) << " | " << k.evaluations()
      << " | ";
    if (k.sides.size() > 1) {
      for (size_t i = 0; i < k.sides.size(); ++i)
        o << (i ? "; " : "") << sideName(k.axis, k.sides[i].sign) << " " << (k.sides[i].atMax ? "≥ " : "")
          << sig4(std::abs(k.sides[i].limit));
    } else {
      o << "–";
    }
    o << " | ";
    std::string beyond;  // non-monotonic: a probe of the doubling grid above the fallen end survived
    for (const auto& side : k.sides)
      if (std::isfinite(side.survivedBeyond))
        beyond += (beyond.empty() ? "" : "; ") + (k.sides.size() > 1 ? sideName(k.axis, side.sign) + " " : "") +
                  sig4(reported(k.axis, side.survivedBeyond));
    o << (beyond.empty() ? "–" : beyond) << " |\n";
  }
  o << "\nEach limit is one boundary found by bisection on " << (seeds.size() > 1 ? "these seeds" : "one seed")
    << ": survival need not be monotonic in the magnitude (a disturbance moves the steps' timing and placement, and a "
       "trot that is no stable cycle is chaotic), so a larger disturbance may "
       "survive (\"larger survived\": probes of the doubling grid above the fallen end that survived) and a smaller "
       "one between the probes may fall. "
    << runs << " simulations, " << sig4(wallSeconds) << " s wall on " << threads << " threads.\n";
  return o.str();
}

nlohmann::ordered_json RobustnessSummary::toJson() const {
  using J = nlohmann::ordered_json;
  auto num = [](double v) { return std::isfinite(v) ? J(v) : J(nullptr); };
  auto probeJson = [&](const RobustnessProbe& p) {
    J j;
    j["distance"] = p.distance;
    j["value"] = p.value;
    j["survived"] = p.survived;
    j["fell_seeds"] = p.fellSeeds;
    j["fell_at_s"] = num(p.fellAt);
    j["fall_reason"] = p.fallReason;
    return j;
  };
  J j;
  j["schema"] = 1;
  j["controller"] = controller;
  j["speed_m_s"] = speed;
  j["warmup_s"] = warmup;
  j["duration_after_warmup_s"] = duration;
  j["push_duration_s"] = pushDuration;
  j["tolerance"] = tolerance;
  j["seeds"] = seeds;
  j["mass_kg"] = simulatedMass;
  j["friction_static"] = frictionStatic;
  j["friction_kinetic"] = frictionKinetic;
  j["nominal"] = probeJson(nominal);
  j["nominal_fell"] = nominalFell;
  J ks = J::array();
  for (const auto& k : kinds) {
    const DisturbanceAxis& a = k.axis;
    const RobustnessSide& w = k.sides[k.worst];
    J kj;
    kj["kind"] = a.name;
    kj["description"] = a.description;
    kj["unit"] = a.unit;
    kj["nominal"] = a.nominal;
    kj["max"] = reported(a, valueAt(a, a.sides[0], a.maxDistance));
    kj["limit"] = reported(a, k.limit());
    if (isSlope(a)) kj["limit_deg"] = reported(a, k.limit()) * 180 / M_PI;
    kj["survived_max"] = k.atMax();
    kj["bracket"] = J::array({reported(a, w.bracketLo), num(w.atMax ? NAN : reported(a, w.bracketHi))});
    kj["evaluations"] = k.evaluations();
    kj["runs"] = k.evaluations() * static_cast<int>(seeds.size());
    kj["wall_s"] = k.wallSeconds;
    if (k.sides.size() > 1) kj["worst_side"] = sideName(a, w.sign);
    J sj = J::array();
    for (const auto& s : k.sides) {
      J x;
      x["side"] = sideName(a, s.sign);
      x["limit"] = s.limit;
      x["bracket"] = J::array({s.bracketLo, num(s.bracketHi)});
      x["survived_max"] = s.atMax;
      x["survived_beyond"] = num(s.survivedBeyond);
      J ps = J::array();
      for (const auto& p : s.probes) ps.push_back(probeJson(p));
      x["probes"] = ps;
      sj.push_back(x);
    }
    kj["sides"] = sj;
    ks.push_back(kj);
  }
  j["kinds"] = ks;
  j["runs"] = runs;
  j["threads"] = threads;
  j["wall_s"] = wallSeconds;
  return j;
}

void writeRobustnessOutputs(const RobustnessSummary& s, const std::string& outDir, bool plots) {
  io::ensureDirectory(outDir);
  io::writeFileAtomic(outDir + "/robustness.json", s.toJson().dump(2) + "\n");
  io::writeFileAtomic(outDir + "/robustness.md", s.markdown());
  if (s.nominalFell) return;
  std::vector<io::PlotPanel> panels;
  for (const auto& k : s.kinds) {
    const DisturbanceAxis& a = k.axis;
    // One row per probe: the magnitude, and the side's row (+1 / -1, 0 for one-sided axes) under survived or fell.
    const std::string csv = outDir + "/probes_" + a.name + ".csv";
    {
      io::CsvWriter w(csv, {"value", "distance", "side", "survived_row", "fell_row", "order"});
      double order = 0;
      for (const auto& side : k.sides) {
        const double row = k.sides.size() > 1 ? side.sign : 0;
        w.row({reported(a, a.nominal), 0.0, row, row, NAN, order});  // the nominal
        for (const auto& p : side.probes)
          w.row({reported(a, p.value), p.distance, row, p.survived ? row : NAN, p.survived ? NAN : row, ++order});
      }
      w.close();
    }
    io::PlotPanel p;
    std::string title = a.name;  // gnuplot's enhanced text would subscript after an underscore
    std::replace(title.begin(), title.end(), '_', ' ');
    p.title = title + ": " + limitText(k) + " " + a.unit;
    p.xlabel = std::string(a.unit) + (k.sides.size() > 1 ? " (magnitude)" : "");
    p.ylabel = k.sides.size() > 1 ? "side (+1 / -1)" : "";
    p.yrange = "[-2:2]";
    p.raw = k.sides.size() > 1 ? "set ytics ('+' 1, '-' -1)" : "set ytics ('' 0)";
    p.series.push_back({csv, "value", "survived_row", "survived", "points", "pt 7 ps 1.2 lc rgb '#2a9d3a'"});
    p.series.push_back({csv, "value", "fell_row", "fell", "points", "pt 2 ps 1.6 lw 2 lc rgb '#cc0000'"});
    for (const auto& side : k.sides) {
      p.verticalLines.push_back(reported(a, side.limit));
      p.verticalLabels.push_back((side.atMax ? "≥ " : "") + sig4(reported(a, side.limit)));
    }
    panels.push_back(p);
  }
  if (plots) io::renderPlot(outDir + "/robustness.png", panels, 1000, 0, 2);
}

}  // namespace gaittune::tune
