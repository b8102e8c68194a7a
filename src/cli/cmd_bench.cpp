// gaittune bench: medians of the operational-space algorithms and their references on the quadruped, measured
// in one run (the machine is shared: compare ratios, not absolute times), and the paper's Fig. 8 family.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/model/synthetic.hpp"
#include "gaittune/model/urdf.hpp"
#include "model_args.hpp"

namespace gaittune::cli {
namespace {

struct Options {
  std::string model, out = "outputs/bench", contacts = "lf_foot,rh_foot";
  double seconds = 0.25;  // per measured function
  bool json = false, family = true;
};

// Median time per call in ns over batches of calls, each batch ~1/40 of the budget.
double medianNs(const std::function<void()>& f, double seconds) {
  using clock = std::chrono::steady_clock;
  for (int i = 0; i < 100; ++i) f();
  int batch = 1;
  for (;;) {
    const auto t0 = clock::now();
    for (int i = 0; i < batch; ++i) f();
    const double dt = std::chrono::duration<double>(clock::now() - t0).count();
    if (dt > seconds / 40 || batch > (1 << 24)) break;
    batch *= 2;
  }
  std::vector<double> samples;
  const auto start = clock::now();
  while (samples.size() < 15 || std::chrono::duration<double>(clock::now() - start).count() < seconds) {
    const auto t0 = clock::now();
    for (int i = 0; i < batch; ++i) f();
    samples.push_back(std::chrono::duration<double, std::nano>(clock::now() - t0).count() / batch);
    if (samples.size() > 400) break;
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

// Multiply-add counts of our implementations (an estimate from their operation counts, not a measurement):
// the recursive algorithm is O(n d), the closed form O(n^3 + m^3). Tables 1-2 in frame 1 (osc_recursive.cpp), per
// moving body: 45 for the kinematics, 105 for its inertia and bias in frame 1, 145 for the inward pass, 12 per
// coupling column of its subtree; 250 per contact (its point mass, and the shift of its leg to the torso's origin)
// and 125 for the base and the outputs.
double recursiveFlops(const Model& m, int contacts) {
  double f = 125 + 250.0 * contacts;
  for (int i = 1; i < m.numBodies(); ++i) f += 295 + 12.0 * (m.bodies[i].subtreeSize - 1);
  return f;
}
double closedFormFlops(const Model& m, int contacts) {
  const double n = m.nv, k = 3.0 * contacts, nb = m.numBodies();
  double depthSum = 0;
  for (const auto& b : m.bodies) depthSum += b.depth;
  return 400 * nb + 40 * depthSum + n * n * n / 3 + 12 * n * n + 2 * n * n * k + 2 * k * k * n + k * k * k / 3 +
         24 * k * n + 12 * k * k + 160 * n + 36 * depthSum + 30 * contacts * m.maxDepth() + 600;
}

struct Timings {
  double recOpen, recClosed, cfOpen, cfClosed, directOpen, directClosed, aba, crba;
};

Timings timeAll(const Model& model, const std::vector<int>& contacts, const RobotState& s, double seconds,
                bool withDirect) {
  DynamicsWorkspace ws(model);
  ClosedFormWorkspace cf(model, static_cast<int>(contacts.size()));
  OperationalSpace os(model.nv);
  std::vector<Vec3> forces(contacts.size(), Vec3(10, -5, 300));
  const ContactSet cs{contacts, forces};
  const double M = groundMassHeuristic(model);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(model.nv, 1.0), nudot(model.nv);
  Timings t{};
  t.recOpen = medianNs([&] { oscOpenRecursive(model, ws, s.q, s.nu, cs, os); }, seconds);
  t.recClosed = medianNs([&] { oscClosedRecursive(model, ws, s.q, s.nu, contacts, M, os); }, seconds);
  t.cfOpen = medianNs([&] { oscOpenClosedForm(model, cf, s.q, s.nu, cs, os); }, seconds);
  t.cfClosed = medianNs([&] { oscClosedClosedForm(model, cf, s.q, s.nu, contacts, os); }, seconds);
  if (withDirect) {
    t.directOpen = medianNs([&] { oscOpenDirect(model, ws, s.q, s.nu, cs, os); }, seconds);
    t.directClosed = medianNs([&] { oscClosedDirect(model, ws, s.q, s.nu, contacts, os); }, seconds);
  }
  t.aba = medianNs([&] { aba(model, ws, s.q, s.nu, tau, nudot); }, seconds);
  t.crba = medianNs([&] { crba(model, ws, s.q); }, seconds);
  return t;
}

RobotState syntheticStance(const Model& m, const std::vector<int>& contacts) {
  std::mt19937 rng(7);
  DynamicsWorkspace ws(m);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(m.numJoints(), 0.2),
                  hi = Eigen::VectorXd::Constant(m.numJoints(), 0.6);
  for (int j = 0; j < m.numJoints(); ++j)
    if (m.bodies[j + 1].axis.x() > 0.5) lo[j] = -0.1, hi[j] = 0.1;
  return sampleTrotStance(m, ws, contacts, lo, hi, rng);
}

nlohmann::json timingsJson(const Options& o, const Model& model, size_t contacts, const Timings& t) {
  return {{"unit", "ns (median per call)"},
          {"model", o.model},
          {"n", model.nv},
          {"bodies", model.numBodies()},
          {"depth", model.maxDepth()},
          {"contacts", contacts},
          {"recursive_open", t.recOpen},
          {"recursive_closed", t.recClosed},
          {"closed_form_open", t.cfOpen},
          {"closed_form_closed", t.cfClosed},
          {"direct_open", t.directOpen},
          {"direct_closed", t.directClosed},
          {"aba", t.aba},
          {"crba", t.crba},
          {"ratio_closed_form_over_recursive_closed", t.cfClosed / t.recClosed},
          {"ratio_direct_over_recursive_closed", t.directClosed / t.recClosed},
          {"ratio_closed_form_over_recursive_open", t.cfOpen / t.recOpen},
          {"ratio_recursive_closed_over_aba", t.recClosed / t.aba}};
}

// One synthetic model of the Fig. 8 family (`legs` legs of `perLeg` links, the first nContacts feet in contact),
// timed: a row of the CSV and an entry of the JSON.
void fig8Point(int family, int legs, int perLeg, int nContacts, double seconds, io::CsvWriter& w, nlohmann::json& fam) {
  const Model m = syntheticLeggedModel(legs, perLeg);
  std::vector<int> cts;
  for (int l = 0; l < nContacts; ++l) cts.push_back(m.frameIndex("leg" + std::to_string(l) + "_foot"));
  const RobotState st = syntheticStance(m, cts);
  const Timings tt = timeAll(m, cts, st, seconds / 4, false);
  const double rf = recursiveFlops(m, nContacts), cff = closedFormFlops(m, nContacts);
  w.row({double(family), double(m.numBodies() - 1), double(m.nv), double(m.maxDepth()), double(nContacts), tt.recClosed,
         tt.cfClosed, rf, cff});
  fam.push_back({{"family", family == 0 ? "links_in_legs" : "legs_in_contact"},
                 {"links", m.numBodies() - 1},
                 {"n", m.nv},
                 {"depth", m.maxDepth()},
                 {"contacts", nContacts},
                 {"recursive_closed_ns", tt.recClosed},
                 {"closed_form_closed_ns", tt.cfClosed},
                 {"recursive_flops", rf},
                 {"closed_form_flops", cff}});
}

void plotFig8(const std::string& csvIn, const std::string& csvLegs, const std::string& png) {
  std::vector<io::PlotPanel> panels;
  for (auto [file, name] : {std::pair{csvIn, "links added within the legs"}, {csvLegs, "legs added in contact"}}) {
    io::PlotPanel time{std::string("time, ") + name, "links", "median ns", false, true, {}, {}, {}, "", "", ""};
    time.series = {{file, "links", "recursive_closed_ns", "recursive closed chain (Tables 1+2)", "linespoints", ""},
                   {file, "links", "closed_form_closed_ns", "closed form (Eqs. 20-26)", "linespoints", ""}};
    io::PlotPanel flops{
        std::string("FLOPs (estimated), ") + name, "links", "FLOPs", false, true, {}, {}, {}, "", "", ""};
    flops.series = {{file, "links", "recursive_flops", "recursive O(nd)", "linespoints", ""},
                    {file, "links", "closed_form_flops", "closed form O(n^3+m^3)", "linespoints", ""}};
    panels.push_back(time);
    panels.push_back(flops);
  }
  io::renderPlot(png, panels, 1000, 700, 2);
}

// Fig. 8: from a quadruped with 4 bodies per leg, 4 links per point, added within the legs (n and d grow) or as
// another leg in contact (n and m grow). Writes the CSVs and the plot; returns the points.
nlohmann::json fig8Family(const Options& o) {
  const std::string csv = o.out + "/fig8_scaling.csv";
  nlohmann::json fam = nlohmann::json::array();
  {
    io::CsvWriter w(csv, {"family", "links", "n", "depth", "contacts", "recursive_closed_ns", "closed_form_closed_ns",
                          "recursive_flops", "closed_form_flops"});
    for (int perLeg = 4; perLeg <= 10; ++perLeg) fig8Point(0, 4, perLeg, 2, o.seconds, w, fam);
    for (int legs = 4; legs <= 10; ++legs) fig8Point(1, legs, 4, 2 + (legs - 4), o.seconds, w, fam);
  }
  const std::string csvIn = o.out + "/fig8_links_in_legs.csv", csvLegs = o.out + "/fig8_legs_in_contact.csv";
  {
    const io::CsvTable tab = io::readCsv(csv);
    io::CsvWriter a(csvIn, tab.header), b(csvLegs, tab.header);
    for (const auto& r : tab.rows) (r[0] == 0 ? a : b).row(r);
  }
  plotFig8(csvIn, csvLegs, o.out + "/fig8_scaling.png");
  return fam;
}

void printTimings(const Options& o, const Model& model, size_t contacts, const Timings& t) {
  std::cout << std::fixed << std::setprecision(0) << "quadruped (n = " << model.nv << ", " << contacts
            << " contacts), median ns per call, measured in one run:\n"
            << "  recursive open (Table 1)       " << t.recOpen << "\n"
            << "  recursive closed (Tables 1+2)  " << t.recClosed << "\n"
            << "  closed form open (fast)        " << t.cfOpen << "\n"
            << "  closed form closed (fast)      " << t.cfClosed << "\n"
            << "  direct open (paper-style)      " << t.directOpen << "\n"
            << "  direct closed (paper-style)    " << t.directClosed << "\n"
            << "  ABA                            " << t.aba << "\n"
            << "  CRBA                           " << t.crba << "\n"
            << std::setprecision(2) << "  closed form / recursive (closed chain): " << t.cfClosed / t.recClosed
            << "x, direct / recursive: " << t.directClosed / t.recClosed
            << "x, recursive closed / ABA: " << t.recClosed / t.aba << "\n"
            << "  wrote " << o.out << "/{bench.json, fig8_scaling.csv, fig8_scaling.png}\n";
}

int run(const Options& o) {
  requireInputFile(o.model, "--model", "a URDF file");
  requireOutputFolder(o.out, "--out");
  const Model model = loadUrdf(o.model);
  const TrotRanges ranges = readTrotRanges(model, o.model);
  const std::vector<int> contacts = frameIndices(model, splitList(o.contacts), "--contacts");
  DynamicsWorkspace ws(model);
  std::mt19937 rng(3);
  const RobotState s = sampleTrotStance(model, ws, contacts, ranges.lower, ranges.upper, rng);
  const Timings t = timeAll(model, contacts, s, o.seconds, true);
  nlohmann::json out = timingsJson(o, model, contacts.size(), t);
  io::ensureDirectory(o.out);
  if (o.family) out["fig8"] = fig8Family(o);
  io::writeFileAtomic(o.out + "/bench.json", out.dump(2) + "\n");
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  printTimings(o, model, contacts.size(), t);
  return 0;
}

const Registrar reg("bench", "Time the operational-space algorithms (paper Sec. 6.1, Fig. 8)", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->model = defaultModelPath();
  app.add_option("--model", o->model, "URDF model")->capture_default_str();
  app.add_option("--contacts", o->contacts, "stance contact frames")->capture_default_str();
  app.add_option("--out", o->out, "output folder (relative: to the current directory)")->capture_default_str();
  app.add_option("--seconds", o->seconds, "measuring time per function")->capture_default_str();
  app.add_flag("!--no-family", o->family, "skip the Fig. 8 family");
  app.add_flag("--json", o->json, "print one JSON object");
  return [o, &app]() {
    checkNumbers(app, {{"--seconds", o->seconds, o->seconds > 0 && o->seconds <= 3600, "a time in (0, 3600] s"}});
    return run(*o);
  };
});

}  // namespace
}  // namespace gaittune::cli
