// The browser report (gaittune report, and the one tune writes at its end), on the tiny problem's folder with a
// quick cycle analysis: the file is self-contained and its animation agrees with the replay's trajectory; in
// headless Chromium (Debian's chromium) the page runs without console errors, draws the robot where the camera
// looks, animates it, and draws every plot; without three.js, report fails naming the package and tune only warns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "gaittune/io/files.hpp"
#include "tune/tune_test_support.hpp"

namespace gaittune::tune::testing {
namespace {

using json = nlohmann::json;

// One tuned folder per test process (ctest runs each test in its own): tiny tune (~4 s), quick cycle (~3 s),
// then `gaittune report` so the cycle panel is in, and a 4 s replay with its own report (~2 s).
struct Folder {
  std::string dir, out, tuneLog, replayLog;
  bool tunedReport = false;  // the tune itself wrote report.html
};
const Folder& folder() {
  static const Folder f = [] {
    Folder r;
    r.dir = freshDir("report");
    r.out = r.dir + "/out";
    writeText(r.dir + "/tiny.yaml", tinyProblemText());
    EXPECT_EQ(run(kBin + " tune " + r.dir + "/tiny.yaml --out " + r.out + " --quiet > " + r.dir + "/tune.log 2>&1"), 0);
    r.tuneLog = readText(r.dir + "/tune.log");
    r.tunedReport = std::filesystem::exists(r.out + "/report.html");
    // 0 or 3 (a stable cycle or not): cycle.json is written either way.
    const int cycle = run(kBin + " cycle " + r.out + "/best.yaml --quick > " + r.dir + "/cycle.log 2>&1");
    EXPECT_TRUE(cycle == 0 || cycle == 3) << readText(r.dir + "/cycle.log");
    EXPECT_EQ(run(kBin + " report " + r.out + " > " + r.dir + "/report.log 2>&1"), 0)
        << readText(r.dir + "/report.log");
    // A longer replay (4 s, about 10 steps) to watch: replay writes its report into its own folder.
    EXPECT_EQ(run(kBin + " replay " + r.out + "/best.yaml --duration 4 --out " + r.out + "/replay4 > " + r.dir +
                  "/replay.log 2>&1"),
              0)
        << readText(r.dir + "/replay.log");
    r.replayLog = readText(r.dir + "/replay.log");
    return r;
  }();
  return f;
}

std::string between(const std::string& s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  if (p == std::string::npos) return "";
  const auto q = s.find(b, p + a.size());
  return q == std::string::npos ? "" : s.substr(p + a.size(), q - p - a.size());
}

json reportData(const std::string& html) {
  return json::parse(between(html, "<script type=\"application/json\" id=\"report-data\">", "</script>"));
}

// The script elements of a page, each checked to hold no "</" before its own end tag (docs/report.md: "</" is
// written "<\/" in everything inlined).
size_t scriptElementsWithoutEndTagInside(const std::string& html) {
  size_t n = 0;
  for (size_t p = 0; (p = html.find("<script", p)) != std::string::npos; ++n) {
    const size_t open = html.find('>', p), close = html.find("</script>", p);
    EXPECT_NE(close, std::string::npos);
    if (close == std::string::npos) break;
    EXPECT_EQ(html.substr(open, close - open).find("</"), std::string::npos) << "script element " << n;
    p = close;
  }
  return n;
}

TEST(Report, TuneWritesItAndItIsSelfContained) {
  const Folder& f = folder();
  EXPECT_TRUE(f.tunedReport) << "tune writes report.html at its end\n" << f.tuneLog;
  EXPECT_NE(f.tuneLog.find("report: " + f.out + "/report.html"), std::string::npos) << f.tuneLog;
  const std::string html = readText(f.out + "/report.html");
  // Nothing fetched at view time: no script or style from elsewhere, no link elements, no imports.
  EXPECT_FALSE(std::regex_search(html, std::regex("<script[^>]*\\ssrc\\s*=", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex("<link[\\s>]", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex("<iframe|<img[^>]*\\ssrc\\s*=\\s*\"http", std::regex::icase)));
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos) << "Debian's three.js r111 inlined";
  EXPECT_NE(html.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_FALSE(std::regex_search(html, std::regex("@@[A-Z_]+@@"))) << "every slot of the template filled";
  // Nothing ends a script element early (Report.TextThatWouldEndAScriptElementIsEscaped provokes it).
  const size_t scripts = scriptElementsWithoutEndTagInside(html);
  EXPECT_GE(scripts, 3u) << "three.js, OrbitControls, the data and report.js inlined";
  // Small: three.js (0.85 MB) and a few hundred kB of data at most for a 1.5 s replay.
  EXPECT_LT(html.size(), 1'500'000u);
}

// A text that would end the data's script element: the replay folder's path relative to the study goes into the
// page, and a folder "x<" holding "script" makes it "x</script". The page keeps it as data: every script element
// still ends at its own end tag, and the path reads back from the JSON.
TEST(Report, TextThatWouldEndAScriptElementIsEscaped) {
  const Folder& f = folder();
  namespace fs = std::filesystem;
  const std::string evil = f.out + "/x<";
  fs::create_directories(evil);
  fs::copy(f.out + "/replay4", evil + "/script", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string page = f.dir + "/escaped.html";
  ASSERT_EQ(run(kBin + " report " + f.out + " --replay '" + evil + "/script' --out " + page + " > " + f.dir +
                "/escaped.log 2>&1"),
            0)
      << readText(f.dir + "/escaped.log");
  const std::string html = readText(page);
  EXPECT_NE(html.find("x<\\/script"), std::string::npos) << "written <\\/ in the inlined JSON";
  EXPECT_GE(scriptElementsWithoutEndTagInside(html), 3u);
  EXPECT_EQ(reportData(html)["meta"]["replay"], "x</script");
}

TEST(Report, AnimationAgreesWithTheReplayTrajectory) {
  const Folder& f = folder();
  EXPECT_NE(f.replayLog.find("report: " + f.out + "/replay4/report.html"), std::string::npos) << f.replayLog;
  const json d = reportData(readText(f.out + "/replay4/report.html"));
  const io::CsvTable tr = io::readCsv(f.out + "/replay4/trajectory.csv");
  const int cT = tr.column("time_s"), cX = tr.column("base_x_m");
  ASSERT_GE(cT, 0);
  ASSERT_GE(cX, 0);
  const json& a = d["anim"];
  const double fps = a["fps"], tEnd = tr.rows.back()[cT];
  const int n = a["n"], nb = static_cast<int>(d["robot"]["bodies"].size()),
            nf = static_cast<int>(d["robot"]["feet"].size());
  EXPECT_EQ(n, static_cast<int>(std::floor(tEnd * fps)) + 1) << "one sample per 1/fps of the replay";
  EXPECT_NEAR(tEnd, 4, 0.01) << "the replay's duration";
  EXPECT_EQ(nb, 13) << "torso and 4 x (hip, thigh, shank) of models/quadruped.urdf";
  ASSERT_EQ(nf, 4);
  ASSERT_EQ(a["pose"].size(), static_cast<size_t>(n * nb * 7));
  ASSERT_EQ(a["foot"].size(), static_cast<size_t>(n * nf * 3));
  // The URDF's 17 collision shapes and a sphere per foot.
  EXPECT_EQ(d["robot"]["shapes"].size(), 17u + 4u);
  const double r = d["robot"]["foot_radius"];
  int inContact = 0;
  for (int k = 0; k < n; ++k) {
    // the torso's pose is the trajectory's base pose at the nearest row (1 kHz rows: within half a millisecond)
    const double t = a["t"][k];
    EXPECT_NEAR(t, k / fps, 6e-4);
    size_t row = 0;
    while (row + 1 < tr.rows.size() && std::abs(tr.rows[row + 1][cT] - t) < std::abs(tr.rows[row][cT] - t)) ++row;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a["pose"][k * nb * 7 + c].get<double>(), tr.rows[row][cX + c], 1e-4);
    // A foot in contact rests on the flat ground: its sphere's centre one radius up (forward kinematics of the
    // stored joint angles agree with the simulator's contacts; soft contact sinks by about a millimetre).
    for (int ft = 0; ft < nf; ++ft)
      if (a["contact"][k * nf + ft].get<int>() == 1) {
        ++inContact;
        EXPECT_NEAR(a["foot"][3 * (k * nf + ft) + 2].get<double>(), r, 5e-3) << "frame " << k << " foot " << ft;
      }
  }
  EXPECT_GT(inContact, n) << "the trot has feet on the ground most of the time";
  // docs/report.md: numbers rounded to what can be seen, 0.1 mm, 1e-4 of a quaternion, 0.1 N (short JSON).
  auto onGrid = [](const json& values, double step) {
    for (const json& v : values)
      if (const double k = v.get<double>() / step; std::abs(k - std::round(k)) > 1e-6) return v.get<double>();
    return 0.0;
  };
  EXPECT_EQ(onGrid(a["pose"], 1e-4), 0) << "positions to 0.1 mm, quaternions to 1e-4";
  EXPECT_EQ(onGrid(a["foot"], 1e-4), 0) << "foot positions to 0.1 mm";
  EXPECT_EQ(onGrid(a["grf"], 0.1), 0) << "forces to 0.1 N";
  // Not every value is on a coarser grid: the rounding is to these steps, not coarser.
  EXPECT_NE(onGrid(a["pose"], 1e-3), 0);
  EXPECT_NE(onGrid(a["grf"], 1.0), 0);
  // Plots' data: every evaluation, both tuned parameters, the cycle's multipliers.
  EXPECT_EQ(d["convergence"]["evaluation"].size(), io::readCsv(f.out + "/convergence.csv").rows.size());
  EXPECT_EQ(d["params"].size(), 2u);
  const json cyc = json::parse(readText(f.out + "/cycle/cycle.json"));
  EXPECT_EQ(d["cycle"]["multipliers"].size(), cyc["multipliers"].size());
  EXPECT_GT(d["cycle"]["multipliers"].size(), 0u);
}

// The second quadruped (models/quadruped_b.urdf, 30 kg by its design table in models/README.md) calls its feet
// LF_FOOT ...; its trajectory names them by leg role (lf_foot ...), as every robot's. Its report finds the forces
// and contacts by the robot description: the animation's forces are the trajectory's, they carry the robot's
// weight, its feet touch down, and the Fig. 11 panel shows the LF+RH forces; the replay's own plots have Fig. 11.
TEST(Report, TheSecondQuadrupedsForcesAndFig11AreFoundByLegRole) {
  const std::string d = freshDir("report_b");
  writeText(d + "/tiny_b.yaml", tinyProblemText({{"model: " + kSrc + "/models/quadruped.urdf",
                                                  "robot: " + kSrc + "/models/quadruped_b.yaml\nscaling: robot"},
                                                 {"speed_m_s: 1.0", "speed_m_s: 0.9"}}));
  ASSERT_EQ(run(kBin + " tune " + d + "/tiny_b.yaml --out " + d + "/out --quiet > " + d + "/tune.log 2>&1"), 0)
      << readText(d + "/tune.log");
  const std::string replay = d + "/out/replay4";
  ASSERT_EQ(run(kBin + " replay " + d + "/out/best.yaml --duration 4 --out " + replay + " > " + d + "/replay.log 2>&1"),
            0)
      << readText(d + "/replay.log");
  const json data = reportData(readText(replay + "/report.html"));
  ASSERT_EQ(data["robot"]["feet"], json({"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}));
  const io::CsvTable tr = io::readCsv(replay + "/trajectory.csv");
  ASSERT_LT(tr.column("LF_FOOT_grf_x_n"), 0) << "the columns are named by leg role";
  const int cT = tr.column("time_s");
  std::vector<int> cGrf;
  for (const char* f : {"lf_foot", "rf_foot", "lh_foot", "rh_foot"})
    cGrf.push_back(tr.column(std::string(f) + "_grf_x_n"));
  ASSERT_GE(cT, 0);
  for (int c : cGrf) ASSERT_GE(c, 0);
  const json& a = data["anim"];
  const int n = a["n"];
  ASSERT_EQ(a["grf"].size(), static_cast<size_t>(n * 4 * 3));
  double fzSum = 0;
  int inContact = 0;
  for (int k = 0; k < n; ++k) {
    const double t = a["t"][k];
    size_t row = 0;
    while (row + 1 < tr.rows.size() && std::abs(tr.rows[row + 1][cT] - t) < std::abs(tr.rows[row][cT] - t)) ++row;
    for (int f = 0; f < 4; ++f) {
      for (int ax = 0; ax < 3; ++ax)
        EXPECT_NEAR(a["grf"][3 * (4 * k + f) + ax].get<double>(), tr.rows[row][cGrf[f] + ax], 0.05 + 1e-9)
            << "frame " << k << " foot " << f << " axis " << ax;
      fzSum += a["grf"][3 * (4 * k + f) + 2].get<double>();
      inContact += a["contact"][4 * k + f].get<int>();
    }
  }
  // Over 4 s of trot the mean vertical force is the weight (the sampled stances: within 15 %).
  EXPECT_NEAR(fzSum / n, 30 * 9.81, 0.15 * 30 * 9.81);
  EXPECT_GT(inContact, n) << "the trot has feet on the ground most of the time";
  ASSERT_TRUE(data["figs"].contains("fig11")) << data["figs"].dump().substr(0, 200);
  const json& f11 = data["figs"]["fig11"];
  ASSERT_GT(f11["t"].size(), 50u) << "a stance at the control rate";
  double peakZ = 0;
  for (size_t i = 0; i < f11["t"].size(); ++i) peakZ = std::max(peakZ, f11["lf"][3 * i + 2].get<double>());
  EXPECT_GT(peakZ, 0.5 * 30 * 9.81) << "a trot's stance foot carries about its half of the weight and more";
  EXPECT_TRUE(std::filesystem::exists(replay + "/fig11.png"));
  const io::CsvTable gait = io::readCsv(replay + "/gait.csv");
  EXPECT_GE(gait.column("lf_grf_z_n"), 0);
  EXPECT_GE(gait.column("rh_grf_z_n"), 0);
}

// ---- headless Chromium

std::string chromium() {
  if (const char* c = std::getenv("GAITTUNE_CHROMIUM")) return c;
  return "chromium";
}

struct PageRun {
  json status;
  std::string consoleLines;  // the page's console messages (chromium's stderr, CONSOLE lines)
  std::string png;
};

// Loads the report (the URL's query: report.js's options) for `budgetMs` of virtual time with the page's pixel
// read-back on; returns the status element, console lines and the screenshot's path.
PageRun loadPage(const std::string& html, const std::string& query, int budgetMs, const std::string& tag) {
  const std::string d = freshDir("chromium_" + tag);
  PageRun r;
  r.png = d + "/shot.png";
  const std::string url = "file://" + std::filesystem::absolute(html).string() + "?probe=1&" + query;
  // Its own profile folder: two tests may run at once (ctest -j). Software WebGL (SwiftShader) opted in.
  const std::string cmd = "timeout 90 " + chromium() +
                          " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --no-first-run "
                          "--user-data-dir=" +
                          d + "/profile --window-size=1280,800 --virtual-time-budget=" + std::to_string(budgetMs) +
                          " --enable-logging=stderr --v=0 --screenshot=" + r.png + " --dump-dom '" + url + "' > " + d +
                          "/dom.html 2> " + d + "/stderr.txt";
  EXPECT_EQ(run(cmd), 0) << cmd << "\n" << readText(d + "/stderr.txt");
  std::string text = between(readText(d + "/dom.html"), "<pre id=\"status\">", "</pre>");
  for (const auto& [e, c] :
       {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
    for (size_t p; (p = text.find(e)) != std::string::npos;) text.replace(p, e.size(), c);
  r.status = json::parse(text, nullptr, false);
  std::istringstream err(readText(d + "/stderr.txt"));
  for (std::string line; std::getline(err, line);)
    // Chromium's own notes about software WebGL ("GPU stall due to ReadPixels") come as console lines from the
    // browser, bracketed "[.WebGL-..."; anything else is the page's (or three.js's) own output.
    if (line.find(":CONSOLE") != std::string::npos && line.find("\"[.WebGL-") == std::string::npos)
      r.consoleLines += line + "\n";
  return r;
}

// Robot-coloured pixels in the grid cells [c0, c1) x [r0, r1) of the page's read-back.
long cells(const json& px, int c0, int c1, int r0, int r1) {
  const int cols = px["cols"];
  long s = 0;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) s += px["grid"][r * cols + c].get<long>();
  return s;
}

TEST(ReportBrowser, HeadlessChromiumDrawsTheRobotAnimatesItAndDrawsThePlots) {
  ASSERT_EQ(run("command -v " + chromium() + " > /dev/null"), 0)
      << "Debian's chromium is needed for this test: bash scripts/setup.sh --with-browser (or set GAITTUNE_CHROMIUM)";
  const Folder& f = folder();
  const std::string html = f.out + "/replay4/report.html";
  // Two moments, paused (the page draws the replay at t), and a second of play from t = 0.5 s.
  const PageRun at1 = loadPage(html, "t=1&paused=1", 1000, "t1"), at2 = loadPage(html, "t=2&paused=1", 1000, "t2");
  const PageRun play = loadPage(html, "t=0.5&rate=0.5&loop=0", 3000, "play");
  for (const PageRun* p : {&at1, &at2, &play}) {
    ASSERT_TRUE(p->status.is_object()) << "the page wrote its status";
    EXPECT_TRUE(p->status["ready"].get<bool>());
    EXPECT_TRUE(p->status["errors"].empty()) << p->status["errors"].dump(1);
    EXPECT_TRUE(p->status["warnings"].empty()) << p->status["warnings"].dump(1);
    EXPECT_EQ(p->consoleLines, "") << "no console output from the page";
    EXPECT_GE(p->status["frames"].get<int>(), 1);
    // Every plot drew its points: convergence (each evaluation a point and a best-so-far step), the parameters
    // (initial and best of each), the cycle's multipliers, Fig. 9's two panels over the last 2.5 steps.
    const json& pl = p->status["plots"];
    const json d = reportData(readText(html));
    const int evals = static_cast<int>(d["convergence"]["evaluation"].size());
    EXPECT_EQ(pl.value("convergence", -1), 2 * evals) << pl.dump();
    EXPECT_EQ(pl.value("params", -1), 4) << pl.dump();
    EXPECT_EQ(pl.value("cycle", -1), static_cast<int>(d["cycle"]["multipliers"].size())) << pl.dump();
    // (the desired roll and pitch exist in stance only: a gap elsewhere)
    const json& f9 = d["figs"]["fig9"];
    auto drawn = [](const json& v) {
      return static_cast<int>(std::count_if(v.begin(), v.end(), [](const json& x) { return x.is_number(); }));
    };
    EXPECT_EQ(pl.value("fig9_roll", -1), drawn(f9["roll"]) + drawn(f9["roll_des"])) << pl.dump();
    EXPECT_EQ(pl.value("fig9_pitch", -1), drawn(f9["pitch"]) + drawn(f9["pitch_des"])) << pl.dump();
    EXPECT_GT(drawn(f9["roll_des"]), 0);
    EXPECT_EQ(pl.value("speed", -1), 2 * d["anim"]["n"].get<int>()) << pl.dump();
    // The robot is drawn where the camera looks (the torso, at the view's centre): most of its orange pixels in
    // the middle half of the view, hardly any at the edges.
    const json& px = p->status["pixels"];
    ASSERT_TRUE(px.is_object());
    EXPECT_NEAR(px["torso_screen"][0].get<double>(), 0.5, 0.05);
    EXPECT_NEAR(px["torso_screen"][1].get<double>(), 0.5, 0.05);
    const long total = px["robot"];
    EXPECT_GT(total, 2000) << "robot-coloured pixels (every 2nd row and column)";
    EXPECT_GT(cells(px, 4, 12, 3, 9), 0.6 * total) << px.dump();
    EXPECT_LT(cells(px, 0, 16, 0, 1) + cells(px, 0, 16, 11, 12), 0.05 * total) << px.dump();
    EXPECT_TRUE(std::filesystem::file_size(p->png) > 20000) << "a screenshot of the page";
  }
  // The two moments differ where the legs are (the grid's rows below the torso, which the camera keeps centred).
  EXPECT_EQ(at1.status["time"].get<double>(), 1.0);
  EXPECT_EQ(at2.status["time"].get<double>(), 2.0);
  auto legDiff = [](const json& a, const json& b) {
    long diff = 0, legs = 0;
    for (int r = 6; r < 12; ++r)
      for (int c = 0; c < 16; ++c) {
        diff += std::abs(a["grid"][r * 16 + c].get<long>() - b["grid"][r * 16 + c].get<long>());
        legs += a["grid"][r * 16 + c].get<long>();
      }
    return std::pair<long, long>{diff, legs};
  };
  const auto [diff, legs] = legDiff(at1.status["pixels"], at2.status["pixels"]);
  EXPECT_GT(legs, 300) << "leg pixels below the torso";
  EXPECT_GT(diff, 0.1 * legs) << "leg pixels per cell differ between t = 1 s and t = 2 s\n"
                              << at1.status["pixels"].dump() << "\n"
                              << at2.status["pixels"].dump();
  // Playing, the animation advances by itself: later than where it started, and the legs moved on the screen.
  const json& first = play.status["first_pixels"];
  ASSERT_TRUE(first.is_object());
  EXPECT_EQ(first["time"].get<double>(), 0.5);
  EXPECT_GT(play.status["frames"].get<int>(), 2);
  EXPECT_GT(play.status["time"].get<double>(), 0.55);
  EXPECT_LE(play.status["time"].get<double>(), 4.0) << "stops at the end (loop=0)";
  EXPECT_GT(legDiff(first, play.status["pixels"]).first, 0) << first.dump() << "\n" << play.status["pixels"].dump();
}

// The cycle panel reads cycle.json strictly: a file that is JSON but not what `gaittune cycle` writes (edited by
// hand, from another tool) is named with its key (exit 2) and no report is written; before, a multiplier of "abc"
// ended in the JSON library's type error (exit 1). A multiplier of null (what a NaN becomes) is drawn as nothing.
TEST(Report, ACycleFileThatIsNotWhatCycleWritesIsNamedWithItsKey) {
  const Folder& f = folder();
  const std::string d = freshDir("report_bad_cycle");
  std::filesystem::copy(f.out, d + "/out", std::filesystem::copy_options::recursive);
  const json good = json::parse(readText(f.out + "/cycle/cycle.json"));
  ASSERT_GT(good["multipliers"].size(), 0u);
  const struct {
    const char* key;
    json value;
    const char* message;
  } cases[] = {
      {"stable", "yes", "cycle/cycle.json: stable: true or false, as gaittune cycle writes it"},
      {"verdict", 3, "cycle/cycle.json: verdict: a text"},
      {"max_multiplier_magnitude", "big", "cycle/cycle.json: max_multiplier_magnitude: a number or null"},
      {"multipliers", "none", "cycle/cycle.json: multipliers: a list of {re, im}"},
      {"multipliers", json::array({json::object({{"re", "abc"}, {"im", 0}})}),
       "cycle/cycle.json: multipliers[0].re: a number or null"},
      {"multipliers", json::array({1.5}), "cycle/cycle.json: multipliers[0]: an object {re, im}"},
  };
  for (const auto& c : cases) {
    json bad = good;
    bad[c.key] = c.value;
    writeText(d + "/out/cycle/cycle.json", bad.dump());
    EXPECT_EQ(run(kBin + " report " + d + "/out --out " + d + "/r.html > " + d + "/log 2>&1"), 2) << c.key;
    EXPECT_NE(readText(d + "/log").find(d + "/out/" + c.message), std::string::npos) << readText(d + "/log");
    EXPECT_FALSE(std::filesystem::exists(d + "/r.html")) << c.key;
  }
  json nan = good;
  nan["multipliers"][0]["re"] = nullptr;
  writeText(d + "/out/cycle/cycle.json", nan.dump());
  ASSERT_EQ(run(kBin + " report " + d + "/out --out " + d + "/r.html > " + d + "/log 2>&1"), 0) << readText(d + "/log");
  const json data = reportData(readText(d + "/r.html"));
  ASSERT_EQ(data["cycle"]["multipliers"].size(), good["multipliers"].size());
  EXPECT_TRUE(data["cycle"]["multipliers"][0][0].is_null());
  EXPECT_TRUE(data["cycle"]["multipliers"][0][1].is_number());
}

TEST(Report, WithoutThreeJsReportFailsNamingThePackageAndTuneWarns) {
  const std::string d = freshDir("nothree");
  writeText(d + "/tiny.yaml", tinyProblemText());
  const std::string env = "GAITTUNE_THREEJS_DIR=" + d + "/no-three ";
  ASSERT_EQ(run(env + kBin + " tune " + d + "/tiny.yaml --out " + d + "/out --quiet > " + d + "/log 2>&1"), 0)
      << "tune carries on without the report\n"
      << readText(d + "/log");
  const std::string log = readText(d + "/log");
  EXPECT_NE(log.find("warning: no report.html"), std::string::npos) << log;
  EXPECT_NE(log.find("libjs-three"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(d + "/out/report.html"));
  EXPECT_TRUE(std::filesystem::exists(d + "/out/best.yaml"));
  EXPECT_EQ(run(env + kBin + " report " + d + "/out > " + d + "/rlog 2>&1"), 1) << "a runtime failure, not bad input";
  const std::string rlog = readText(d + "/rlog");
  EXPECT_NE(rlog.find("apt-get install libjs-three"), std::string::npos) << rlog;
  EXPECT_FALSE(std::filesystem::exists(d + "/out/report.html"));
  // Bad input is exit 2: a folder without best.yaml.
  EXPECT_EQ(run(kBin + " report " + d + " > " + d + "/blog 2>&1"), 2) << readText(d + "/blog");
  EXPECT_NE(readText(d + "/blog").find("best.yaml"), std::string::npos);
}

}  // namespace
}  // namespace gaittune::tune::testing
