// The tune layer in-process: objective terms, thread-count independence, an exception inside an evaluation
// stopping NLopt cleanly, a gain schedule warm-starting each speed from its neighbour's best.
#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "gaittune/tune/objective.hpp"
#include "gaittune/tune/param_space.hpp"
#include "gaittune/tune/study_store.hpp"
#include "gaittune/tune/tuner.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

TEST(Objective, SurvivalIsGradedAndCapsKeepEverythingFinite) {
  sim::SimulateSummary s;  // a run that fell at 2.5 s of 10 s before anything was scored: gait scores NaN
  s.fell = true;
  s.survivedSeconds = 2.5;
  s.scoreFrom = 3;
  RunContext c;
  c.duration = 10;
  c.commandedSpeed = 3.6;
  c.tofTarget = 0.62;
  const Terms t = computeTerms(s, c);
  EXPECT_DOUBLE_EQ(t[kSurvival], 0.75);
  EXPECT_EQ(t[kSpeedError], 3.6) << "NaN speed -> the cap max(1, |v_cmd|)";
  EXPECT_EQ(t[kRollPitch], 10);
  EXPECT_EQ(t[kTofHeight], 0.2);
  for (double v : t) EXPECT_TRUE(std::isfinite(v));
  // Surviving longer is strictly better, all else equal: the optimiser has a slope.
  sim::SimulateSummary later = s;
  later.survivedSeconds = 5;
  ObjectiveWeights w;
  EXPECT_LT(weightedSum(computeTerms(later, c), w), weightedSum(t, w));
  // A run that did not fall has no survival term at all.
  sim::SimulateSummary ok = s;
  ok.fell = false;
  ok.survivedSeconds = 10 - 1e-12;
  EXPECT_EQ(computeTerms(ok, c)[kSurvival], 0);
}

TEST(Objective, TermsMatchTheirDefinitions) {
  sim::SimulateSummary s;
  s.survivedSeconds = 10;
  s.scoreFrom = 2;
  s.meanSpeedX = 3.4;
  s.speedErrRms = 0.3;
  s.rmsSpeedY = 0.05;
  s.rmsYawRate = 0.1;
  s.stanceRollErrRmsDeg = 0.3;
  s.stancePitchErrRmsDeg = 0.4;
  s.tofCount = 20;
  s.tofHeightMean = 0.60;
  s.tofHeightMin = 0.58;
  s.tofHeightMax = 0.64;
  s.costOfTransport = 0.8;
  s.frictionConeViolations = 80;
  s.frictionSlipFraction = 0.1;
  s.torqueSaturationFraction = 0.02;
  RunContext c{10, 3.6, 0.62, 1000, 0.7};
  const Terms t = computeTerms(s, c);
  EXPECT_NEAR(t[kSpeedError], 0.2, 1e-12);
  EXPECT_EQ(t[kSpeedRms], 0.3);
  EXPECT_NEAR(t[kRollPitch], std::sqrt((0.09 + 0.16) / 2), 1e-12);
  EXPECT_NEAR(t[kTofHeight], std::hypot(0.02, 0.03), 1e-12);
  EXPECT_NEAR(t[kFrictionCone], 80.0 / 8000.0, 1e-15);  // per scored control step (8 s at 1 kHz)
  EXPECT_EQ(t[kLimitCycle], 0.7);
  ObjectiveWeights w{};
  w = ObjectiveWeights{0, 2, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0};
  EXPECT_NEAR(weightedSum(t, w), 2 * 0.2 + 3 * t[kRollPitch], 1e-12);
}

TEST(Evaluator, ResultDoesNotDependOnTheThreadCount) {
  const Problem p = parseProblem(
      tinyProblemText({{"perturb_seeds: [0, 1]", "perturb_seeds: [0, 1, 2]"}, {"duration_s: 1.5", "duration_s: 1.0"}}),
      "/tmp/tiny.yaml");
  const std::vector<double> x = {1500, 0.12};
  const Evaluation a = Evaluator(p, 0, 1).evaluate(x), b = Evaluator(p, 0, 3).evaluate(x);
  ASSERT_EQ(a.runs.size(), 3u);
  EXPECT_EQ(a.objective, b.objective);
  for (size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(a.runs[r].score, b.runs[r].score);
    EXPECT_EQ(a.runs[r].summary.meanSpeedX, b.runs[r].summary.meanSpeedX);
  }
  // The perturbed runs really differ from the unperturbed one (the average is over distinct runs).
  EXPECT_NE(a.runs[0].summary.meanSpeedX, a.runs[1].summary.meanSpeedX);
  EXPECT_NE(a.runs[1].summary.meanSpeedX, a.runs[2].summary.meanSpeedX);
}

// Racing: given a cutoff, the runs stop at the first prefix 0..k (in run order) whose scores, plus the fall penalty
// if one of them fell, already exceed it. The bound is computed here from the full evaluation's runs.
TEST(Evaluator, RacingStopsAtTheFirstPrefixAboveTheCutoffOnAnyThreadCount) {
  const Problem p = parseProblem(tinyProblemText({{"perturb_seeds: [0, 1]", "perturb_seeds: [0, 1, 2, 3]"},
                                                  {"duration_s: 1.5", "duration_s: 1.0"}}),
                                 "/tmp/tiny.yaml");
  const std::vector<double> x = {1500, 0.12};
  const Evaluation full = Evaluator(p, 0, 1).evaluate(x);
  ASSERT_EQ(full.runs.size(), 4u);
  ASSERT_TRUE(full.feasible);
  const double n = 4, s0 = full.runs[0].score, s1 = full.runs[1].score;
  ASSERT_GT(s1, 0);
  const double cutoff = (s0 + 0.5 * s1) / n;  // runs 0 and 1 prove it, run 0 alone does not
  for (int threads : {1, 3}) {
    const Evaluation e = Evaluator(p, 0, threads).evaluate(x, nullptr, cutoff);
    EXPECT_TRUE(e.cut) << threads << " threads";
    EXPECT_FALSE(e.feasible);
    ASSERT_EQ(e.runs.size(), 2u) << threads << " threads";
    EXPECT_EQ(e.runs[0].score, s0);
    EXPECT_EQ(e.runs[1].score, s1);
    EXPECT_EQ(e.objective, (s0 + s1) / n);
    EXPECT_GT(e.objective, cutoff);
    EXPECT_LE(e.objective, full.objective);
    // A cutoff the full value does not exceed (a tie is kept by the ES) leaves the evaluation whole.
    const Evaluation whole = Evaluator(p, 0, threads).evaluate(x, nullptr, full.objective);
    EXPECT_FALSE(whole.cut);
    EXPECT_EQ(whole.objective, full.objective);
    EXPECT_EQ(whole.runs.size(), 4u);
  }
  // A fall adds the penalty to the bound: every run is pushed over here, so the first one decides.
  const Problem pushed = parseProblem(
      tinyProblemText(
          {{"perturb_seeds: [0, 1]",
            "perturb_seeds: [0, 1, 2]\n    pushes: [{time_s: 0.3, duration_s: 0.3, force_n: [0, 5000, 0]}]"}}),
      "/tmp/tiny.yaml");
  const Evaluation fallen = Evaluator(pushed, 0, 1).evaluate(x);
  ASSERT_TRUE(fallen.runs[0].fell());
  const double f0 = fallen.runs[0].score / 3;
  const Evaluation e = Evaluator(pushed, 0, 2).evaluate(x, nullptr, f0 + 0.5 * pushed.constraints.penalty);
  EXPECT_TRUE(e.cut);
  ASSERT_EQ(e.runs.size(), 1u);
  EXPECT_EQ(e.objective, f0 + pushed.constraints.penalty);
}

// Racing with the cycle score: it opens the fixed order, so a score that breaks max_multiplier decides the call
// before any run, and after runs 0..k the bound counts the cycle term of every later run.
TEST(Evaluator, RacingCountsTheCycleScoreFirstAndInEveryLaterRun) {
  const Problem p = parseProblem(tinyProblemText({{"tof_height: 1", "tof_height: 1\n  limit_cycle: 2"},
                                                  {"perturb_seeds: [0, 1]", "perturb_seeds: [0, 1, 2, 3]"},
                                                  {"duration_s: 1.5", "duration_s: 1.0"},
                                                  {"optimizer:", "constraints:\n  max_multiplier: 1\noptimizer:"}}),
                                 "/tmp/tiny.yaml");
  ASSERT_EQ(p.constraints.maxMultiplier, 1);
  const std::vector<double> x = {1500, 0.12};
  auto hookOf = [](double v) { return CycleScorer([v](const ControllerParams&, const CommandPoint&) { return v; }); };
  for (int threads : {1, 3}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    // 1.5 is no stable cycle: infeasible whatever the runs do; the bound is the cycle terms alone plus the penalty.
    const Evaluation none = Evaluator(p, 0, threads, hookOf(1.5)).evaluate(x, nullptr, 50);
    EXPECT_TRUE(none.cut);
    EXPECT_TRUE(none.runs.empty());
    EXPECT_EQ(none.objective, 2 * 1.5 + p.constraints.penalty);
    // 0.5: stable; the full evaluation's run scores (each with 2 x 0.5) give the bounds after run 0 and run 1.
    const Evaluation full = Evaluator(p, 0, threads, hookOf(0.5)).evaluate(x);
    ASSERT_TRUE(full.feasible);
    ASSERT_EQ(full.runs.size(), 4u);
    const double c = 2 * 0.5, n = 4;
    const double b0 = (full.runs[0].score + 3 * c) / n, b1 = (full.runs[0].score + full.runs[1].score + 2 * c) / n;
    ASSERT_GT(b1, b0);
    const Evaluation e = Evaluator(p, 0, threads, hookOf(0.5)).evaluate(x, nullptr, 0.5 * (b0 + b1));
    EXPECT_TRUE(e.cut);
    ASSERT_EQ(e.runs.size(), 2u);
    EXPECT_EQ(e.runs[0].score, full.runs[0].score) << "stored with the cycle term, as a full evaluation's runs";
    EXPECT_EQ(e.runs[1].score, full.runs[1].score);
    EXPECT_DOUBLE_EQ(e.objective, b1);
    EXPECT_LE(e.objective, full.objective);
  }
}

// The cycle score is shared by the runs at one speed and costs several runs. With threads to spare it is a task of
// its own, started first, and no run's thread waits for it: the runs ask for it after they have all finished (from
// the evaluating thread), instead of the first run to end computing it while the others wait in their threads.
TEST(Evaluator, WithThreadsToSpareTheCycleScoreIsATaskOfItsOwnAndNoRunWaitsForIt) {
  const Problem p = parseProblem(tinyProblemText({{"tof_height: 1", "tof_height: 1\n  limit_cycle: 1"},
                                                  {"perturb_seeds: [0, 1]", "perturb_seeds: [0, 1, 2]"},
                                                  {"duration_s: 1.5", "duration_s: 1.0"}}),
                                 "/tmp/tiny.yaml");
  const std::vector<double> x = {1500, 0.12};
  struct Measured {
    Evaluation e;
    std::vector<bool> fromCaller;  // per ask, in order: made by the thread that called evaluate()
    int computed;
  };
  auto measure = [&](int threads) {
    std::once_flag once;
    std::mutex m;
    std::vector<bool> fromCaller;
    int computed = 0;
    const std::thread::id caller = std::this_thread::get_id();
    // A caching scorer as the CLI's: the first caller computes (here: waits 0.1 s), concurrent callers wait for it.
    CycleScorer hook = [&](const ControllerParams&, const CommandPoint&) {
      {
        std::lock_guard<std::mutex> lock(m);
        fromCaller.push_back(std::this_thread::get_id() == caller);
      }
      std::call_once(once, [&] {
        ++computed;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      });
      return 0.5;
    };
    Evaluation e = Evaluator(p, 0, threads, hook).evaluate(x);
    return Measured{std::move(e), fromCaller, computed};
  };
  const Measured one = measure(1), two = measure(2);
  ASSERT_EQ(two.e.runs.size(), 3u);
  // 2 threads: the score's own task first (on whichever thread of the arena takes it: the caller works in the
  // arena too), then the three runs' asks from the caller after the join.
  ASSERT_EQ(two.fromCaller.size(), 4u) << "2 threads: the score task and the three runs' asks";
  EXPECT_EQ(std::vector<bool>(two.fromCaller.begin() + 1, two.fromCaller.end()), (std::vector<bool>{true, true, true}))
      << "the runs ask after the join, on the calling thread: none waited for the score in its worker";
  EXPECT_EQ(one.fromCaller, (std::vector<bool>{true, true, true})) << "1 thread: the runs' asks, no extra task";
  EXPECT_EQ(one.computed, 1);
  EXPECT_EQ(two.computed, 1) << "computed once, shared by the three runs";
  EXPECT_EQ(one.e.objective, two.e.objective);
  for (size_t r = 0; r < 3; ++r) EXPECT_EQ(two.e.runs[r].terms[kLimitCycle], 0.5);
}

// A steady turn or sideways trot is its own cycle: runs at one forward speed with different held steering commands
// ask the scorer for their own command (a course's runs for its forward speed only), and each run carries its score.
TEST(Evaluator, EachHeldSteeringCommandIsItsOwnCycleGroup) {
  const std::string turn =
      "  - {name: turn, speed_m_s: 1.0, yaw_rate_rad_s: 0.3, duration_s: 1.0, warmup_s: 0.5}\n"
      "  - {name: side, speed_m_s: 1.0, lateral_speed_m_s: -0.2, duration_s: 1.0, warmup_s: 0.5}\n"
      "objective:";
  const Problem p = parseProblem(tinyProblemText({{"tof_height: 1", "tof_height: 1\n  limit_cycle: 1"},
                                                  {"duration_s: 1.5", "duration_s: 1.0"},
                                                  {"objective:", turn}}),
                                 "/tmp/tiny.yaml");
  ASSERT_EQ(p.scenarios.size(), 3u);
  std::mutex m;
  std::vector<CommandPoint> asked;
  CycleScorer hook = [&](const ControllerParams&, const CommandPoint& c) {
    std::lock_guard<std::mutex> lock(m);
    asked.push_back(c);
    return 0.25 + c.wz - c.vy;  // a score per command
  };
  const Evaluator ev(p, 0, 1, hook);
  ASSERT_EQ(ev.cycleGroups().size(), 3u) << "straight, turning and sideways at 1 m/s: three cycles";
  const Evaluation e = ev.evaluate({1500, 0.12});
  ASSERT_EQ(e.runs.size(), 4u);
  for (const RunResult& r : e.runs) {
    const Scenario& sc = ev.scenarios()[r.spec.scenario];
    EXPECT_DOUBLE_EQ(r.terms[kLimitCycle], 0.25 + sc.yawRate - sc.lateralSpeed) << sc.name;
  }
  auto has = [&](CommandPoint c) { return std::find(asked.begin(), asked.end(), c) != asked.end(); };
  EXPECT_TRUE(has({1.0, 0, 0}));
  EXPECT_TRUE(has({1.0, 0, 0.3}));
  EXPECT_TRUE(has({1.0, -0.2, 0}));
}

TEST(Evaluator, PushActsFromItsTimeOnAndMovesTheRobotSideways) {
  const std::string push = "    pushes:\n      - {time_s: 0.6, duration_s: 0.1, force_n: [0, 400, 0]}\n";
  const Problem calm = parseProblem(tinyProblemText(), "/tmp/tiny.yaml");
  const Problem pushed = parseProblem(
      tinyProblemText({{"    perturb_seeds: [0, 1]\n", "    perturb_seeds: [0, 1]\n" + push}}), "/tmp/tiny.yaml");
  ASSERT_EQ(pushed.scenarios[0].pushes.size(), 1u);
  const ControllerParams params = calm.paramsAt(calm.initialValues());
  sim::Trajectory a, b;
  Evaluator(calm, 0, 1).runOne(params, {0, 0}, &a);
  Evaluator(pushed, 0, 1).runOne(params, {0, 0}, &b);
  const int t = a.column("time_s"), vy = a.column("world_vy_m_s");
  ASSERT_EQ(a.rows(), b.rows());
  double before = 0, after = 0, towardPlusY = 0;
  int n = 0;
  for (int r = 0; r < a.rows(); ++r) {
    const double d = b.at(r, vy) - a.at(r, vy);
    if (a.at(r, t) <= 0.6 + 1e-9) {
      before = std::max(before, std::abs(d));
    } else {
      after = std::max(after, std::abs(d));
      if (a.at(r, t) <= 0.8) towardPlusY += d, ++n;
    }
  }
  EXPECT_EQ(before, 0) << "identical until the push starts";
  EXPECT_GT(after, 0.05) << "the push changes the motion";
  EXPECT_GT(towardPlusY / n, 0.02) << "in the direction of the force (+y)";
}

TEST(Tuner, ExceptionInsideAnEvaluationStopsCleanlyWithItsMessage) {
  // The cycle scorer throws on the third evaluation.
  const Problem p = parseProblem(tinyProblemText({{"tof_height: 1", "tof_height: 1\n  limit_cycle: 1"},
                                                  {"duration_s: 1.5", "duration_s: 0.6"},
                                                  {"warmup_s: 0.5", "warmup_s: 0.2"}}),
                                 "/tmp/tiny.yaml");
  const std::string d = freshDir("error");
  std::atomic<int> calls{0};
  TuneOptions o;
  o.studyPath = d + "/study.sqlite";
  o.threads = 1;
  o.cycle = [&](const ControllerParams&, const CommandPoint&) {
    if (++calls > 4) throw std::runtime_error("multiplier exploded");
    return 0.5;
  };
  const TuneSummary s = tune(p, o);
  EXPECT_EQ(s.error, "multiplier exploded");
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.simulated, 2) << "two evaluations of two runs each finished";
  EXPECT_TRUE(s.stages[0].hasBest) << "the best so far is kept";
  EXPECT_EQ(StudyStore(o.studyPath, {}).count(), 2);
  // Without a scorer the term is refused up front, naming the field.
  try {
    Evaluator ev(p, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "objective.limit_cycle");
  }
}

TEST(Tuner, GainScheduleWarmStartsEachSpeedFromTheNeighbour) {
  const Problem p = parseProblem(tinyProblemText({{"name: tiny", "name: tiny-schedule\nspeeds: [0.5, 1.0]"},
                                                  {"    speed_m_s: 1.0\n", ""},
                                                  {"duration_s: 1.5", "duration_s: 0.8"},
                                                  {"warmup_s: 0.5", "warmup_s: 0.2"},
                                                  {"max_evaluations: 6", "max_evaluations: 4"}}),
                                 "/tmp/tiny.yaml");
  ASSERT_EQ(p.stageCount(), 2);
  const std::string d = freshDir("schedule");
  TuneOptions o;
  o.studyPath = d + "/study.sqlite";
  const TuneSummary s = tune(p, o);
  ASSERT_EQ(s.stages.size(), 2u) << s.briefReport();
  EXPECT_EQ(s.stages[0].speed, 0.5);
  EXPECT_EQ(s.stages[1].speed, 1.0);
  EXPECT_EQ(s.stages[0].initialValues, p.initialValues());
  EXPECT_EQ(s.stages[1].initialValues, s.stages[0].best.values) << "warm start from the 0.5 m/s best";
  EXPECT_EQ(s.stages[1].initial.values, s.stages[0].best.values);
  // The second stage really simulated its own speed.
  EXPECT_EQ(s.stages[1].best.runs[0].context.commandedSpeed, 1.0);
}

// An envelope's stage evaluates, at its own command, the best of each feasible neighbour and the problem's start, and
// starts from the better one; an infeasible neighbour is no candidate. The scorer: every straight trot at 1 m/s is a
// cycle, none at 1.2 m/s; every turning one is, the problem's start (the parameters the first call saw) better.
TEST(Tuner, AnEnvelopeStageStartsFromTheBetterOfItsFeasibleNeighboursAndTheStart) {
  const Problem p = parseProblem(
      tinyProblemText({{"name: tiny",
                        "name: tiny-envelope\nenvelope: {vx_m_s: [1.0, 1.2], wz_rad_s: [0, 0.2], straight_budget: 2}"},
                       {"    speed_m_s: 1.0\n", ""},
                       {"tof_height: 1", "tof_height: 1\n  limit_cycle: 100\nconstraints:\n  max_multiplier: 1"},
                       {"duration_s: 1.5", "duration_s: 0.6"},
                       {"warmup_s: 0.5", "warmup_s: 0.2"},
                       {"max_evaluations: 6", "max_evaluations: 4"}}),
      "/tmp/tiny.yaml");
  ASSERT_EQ(p.stageCount(), 4);
  TuneOptions o;
  o.studyPath = freshDir("envelope_start") + "/study.sqlite";
  o.threads = 1;
  std::mutex m;
  std::optional<double> startKvx;
  o.cycle = [&](const ControllerParams& c, const CommandPoint& cmd) {
    std::lock_guard<std::mutex> lock(m);
    if (!startKvx) startKvx = c.kVx;
    if (cmd.wz == 0) return cmd.vx == 1.0 ? 0.5 : 5.0;
    return c.kVx == *startKvx ? 0.1 : 0.9;
  };
  const TuneSummary s = tune(p, o);
  ASSERT_EQ(s.stages.size(), 4u) << s.briefReport();
  // Tuning order: (1, 0, 0), (1.2, 0, 0), (1, 0, 0.2), (1.2, 0, 0.2); each stage spends its budget, the straight
  // ones twice the turning ones' (straight_budget).
  for (const StageResult& st : s.stages) EXPECT_EQ(st.calls, st.stage < 2 ? 8 : 4) << st.stage;
  const std::vector<double> start = p.initialValues(), straight1 = s.stages[0].best.values;
  ASSERT_TRUE(s.stages[0].best.feasible);
  ASSERT_NE(straight1, start) << "the search moved, so the candidates differ";
  ASSERT_FALSE(s.stages[1].best.feasible);
  // 1.2 m/s straight: the feasible 1 m/s best, then the start, each evaluated at 1.2 m/s.
  EXPECT_EQ(s.stages[1].log[0].values, straight1);
  EXPECT_EQ(s.stages[1].log[1].values, start);
  EXPECT_EQ(s.stages[1].initial.objective, std::min(s.stages[1].log[0].objective, s.stages[1].log[1].objective));
  // The 1 m/s turn: both candidates feasible, the start the better, so the search starts there.
  EXPECT_EQ(s.stages[2].log[0].values, straight1);
  EXPECT_EQ(s.stages[2].log[1].values, start);
  EXPECT_LT(s.stages[2].log[1].objective, s.stages[2].log[0].objective);
  EXPECT_EQ(s.stages[2].initialValues, start);
  // The 1.2 m/s turn: its straight point is infeasible, so its candidates are the 1 m/s turn's best and the start.
  ASSERT_TRUE(s.stages[2].best.feasible);
  EXPECT_EQ(s.stages[3].log[0].values, s.stages[2].best.values);
  if (s.stages[2].best.values != start) {
    EXPECT_EQ(s.stages[3].log[1].values, start);
  }
}

// optimizer.algorithm ES_ONE_PLUS_ONE runs through the same callback as NLopt's: it moves from the start, stays
// within its budget, and a study stopped part-way and resumed with the full budget follows the same path to the
// same best as an uninterrupted one (the stored calls return their stored values, the ES's draws are seeded).
TEST(Tuner, OnePlusOneEsResumedFollowsTheUninterruptedPath) {
  auto problem = [](int budget) {
    Problem p = parseProblem(tinyProblemText({{"algorithm: LN_SBPLX", "algorithm: ES_ONE_PLUS_ONE"},
                                              {"duration_s: 1.5", "duration_s: 0.6"},
                                              {"warmup_s: 0.5", "warmup_s: 0.2"}}),
                             "/tmp/tiny.yaml");
    p.optimizer.maxEvaluations = budget;  // as `tune --budget` (the problem's hash does not include it)
    return p;
  };
  TuneOptions o;
  o.threads = 1;
  o.studyPath = freshDir("es_whole") + "/study.sqlite";
  const TuneSummary whole = tune(problem(8), o);
  ASSERT_EQ(whole.stages.size(), 1u);
  const StageResult& w = whole.stages[0];
  EXPECT_EQ(w.calls, 8);
  ASSERT_EQ(w.algorithmResults.size(), 1u);
  EXPECT_EQ(w.algorithmResults[0].rfind("ES_ONE_PLUS_ONE: MAXEVAL_REACHED", 0), 0u) << w.algorithmResults[0];
  int moved = 0;
  for (const CallRecord& c : w.log) moved += c.values != w.log[0].values;
  EXPECT_GE(moved, 6) << "the ES probes new points (the first call after the start is the initial point itself)";
  o.studyPath = freshDir("es_part") + "/study.sqlite";
  const TuneSummary part = tune(problem(4), o);
  EXPECT_EQ(part.stages[0].calls, 4);
  o.resume = true;
  const TuneSummary resumed = tune(problem(8), o);
  ASSERT_EQ(resumed.stages.size(), 1u);
  const StageResult& r = resumed.stages[0];
  EXPECT_EQ(resumed.cached, 4);
  EXPECT_EQ(resumed.simulated, 4);
  ASSERT_EQ(r.log.size(), w.log.size());
  for (size_t i = 0; i < r.log.size(); ++i) {
    EXPECT_EQ(r.log[i].values, w.log[i].values) << "call " << i + 1;
    EXPECT_EQ(r.log[i].objective, w.log[i].objective) << "call " << i + 1;
  }
  EXPECT_EQ(r.best.values, w.best.values);
}

// The tiny problem searched by the (1+1)-ES: three short runs per call, so racing has runs to cut.
Problem esProblem(int budget, bool race) {
  Problem p = parseProblem(tinyProblemText({{"algorithm: LN_SBPLX", "algorithm: ES_ONE_PLUS_ONE"},
                                            {"perturb_seeds: [0, 1]", "perturb_seeds: [0, 1, 2]"},
                                            {"duration_s: 1.5", "duration_s: 0.8"},
                                            {"warmup_s: 0.5", "warmup_s: 0.2"}}),
                           "/tmp/tiny.yaml");
  p.optimizer.maxEvaluations = budget;
  p.optimizer.race = race;
  return p;
}

// Racing in the tuner: the ES's path and best with racing are those without; the cut calls are stored as cut with
// their bound, so a resumed raced search follows the uninterrupted one call for call.
TEST(Tuner, RacedEsFollowsTheFullPathAndResumesThroughItsCutCalls) {
  const auto problem = esProblem;
  TuneOptions o;
  o.threads = 2;
  o.studyPath = freshDir("race_full") + "/study.sqlite";
  const StageResult full = tune(problem(14, false), o).stages.at(0);
  o.studyPath = freshDir("race_raced") + "/study.sqlite";
  const StageResult raced = tune(problem(14, true), o).stages.at(0);
  ASSERT_EQ(raced.log.size(), full.log.size());
  EXPECT_EQ(full.cut, 0);
  EXPECT_GT(raced.cut, 0) << "no call was raced: the test shows nothing";
  int cut = 0;
  for (size_t i = 0; i < full.log.size(); ++i) {
    const CallRecord &a = full.log[i], &b = raced.log[i];
    EXPECT_EQ(b.values, a.values) << "call " << i + 1;
    EXPECT_EQ(b.bestSoFar, a.bestSoFar) << "call " << i + 1;
    if (b.cut) {
      ++cut;
      EXPECT_LE(b.objective, a.objective) << "call " << i + 1 << ": a lower bound";
      EXPECT_GT(b.objective, i > 0 ? raced.log[i - 1].bestSoFar : 0) << "call " << i + 1 << ": above the cutoff";
    } else {
      EXPECT_EQ(b.objective, a.objective) << "call " << i + 1;
    }
  }
  EXPECT_EQ(cut, raced.cut);
  EXPECT_EQ(raced.best.values, full.best.values);
  EXPECT_EQ(raced.best.objective, full.best.objective);
  // Resumed on one thread from a raced study of half the budget: the same calls, the cut ones from the store.
  o.studyPath = freshDir("race_part") + "/study.sqlite";
  o.threads = 1;
  tune(problem(7, true), o);
  o.resume = true;
  const TuneSummary resumed = tune(problem(14, true), o);
  const StageResult& r = resumed.stages.at(0);
  EXPECT_EQ(resumed.cached, 7);
  ASSERT_EQ(r.log.size(), raced.log.size());
  for (size_t i = 0; i < r.log.size(); ++i) {
    EXPECT_EQ(r.log[i].values, raced.log[i].values) << "call " << i + 1;
    EXPECT_EQ(r.log[i].objective, raced.log[i].objective) << "call " << i + 1;
    EXPECT_EQ(r.log[i].cut, raced.log[i].cut) << "call " << i + 1;
  }
  EXPECT_EQ(r.cut, raced.cut);
}

// The ES's look-ahead on threads (TuneOptions::esLookahead): the calls of the reject path are evaluated ahead, one
// per thread, and the study is call for call the one of the search without it; a stop in the middle stores only
// the calls made (none of the look-ahead's), and resuming it reaches the same end.
TEST(Tuner, EsLookAheadOnThreadsStoresTheStudyOfTheSearchWithoutIt) {
  auto problem = [](int budget) { return esProblem(budget, true); };
  TuneOptions o;
  o.threads = 2;
  o.esLookahead = false;
  o.studyPath = freshDir("ahead_off") + "/study.sqlite";
  const StageResult off = tune(problem(24), o).stages.at(0);
  o.esLookahead = true;
  o.studyPath = freshDir("ahead_on") + "/study.sqlite";
  const StageResult on = tune(problem(24), o).stages.at(0);
  ASSERT_EQ(on.log.size(), off.log.size());
  int accepted = 0;
  for (size_t i = 0; i < off.log.size(); ++i) {
    const CallRecord &a = off.log[i], &b = on.log[i];
    EXPECT_EQ(b.values, a.values) << "call " << i + 1;
    EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(double)), 0) << "call " << i + 1;
    EXPECT_EQ(b.cut, a.cut) << "call " << i + 1;
    accepted += i > 1 && a.bestSoFar < off.log[i - 1].bestSoFar;
  }
  EXPECT_GT(accepted, 0) << "no call was accepted: the look-ahead was never discarded";
  EXPECT_GT(off.cut, 0) << "no call was raced";
  EXPECT_EQ(on.best.values, off.best.values);
  // Stopped after 9 calls (the look-ahead's calls then running are stopped, not stored), then resumed.
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.onProgress = [&](const Progress& p) {
    if (p.calls >= 9) cancel.store(true);
  };
  o.studyPath = freshDir("ahead_stop") + "/study.sqlite";
  const TuneSummary stopped = tune(problem(24), o);
  EXPECT_TRUE(stopped.interrupted);
  {
    SQLite::Database db(o.studyPath, SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT count(*) FROM evaluations").getInt(), stopped.simulated)
        << "only the calls made are stored";
  }
  cancel.store(false);
  o.onProgress = nullptr;
  o.resume = true;
  const StageResult resumed = tune(problem(24), o).stages.at(0);
  ASSERT_EQ(resumed.log.size(), off.log.size());
  for (size_t i = 0; i < off.log.size(); ++i) {
    EXPECT_EQ(resumed.log[i].values, off.log[i].values) << "call " << i + 1;
    EXPECT_EQ(resumed.log[i].objective, off.log[i].objective) << "call " << i + 1;
  }
}

// Independent searches (optimizer.starts): the budget split evenly (the first ones take the remainder); the first
// search is the search without starts on its share; the others start from their own points within start_spread of
// the start; the stage's best is the best of all their calls. On 2 threads they run at once and give, call for call,
// what they give one after the other on one (NLopt's random generator is per thread: GN_CRS2_LM draws its points).
TEST(Tuner, StartsAreIndependentSearchesThatRunAtOnceAndGiveWhatTheyGiveOneAfterTheOther) {
  auto problem = [](int budget, int starts) {
    Problem p = parseProblem(tinyProblemText({{"algorithm: LN_SBPLX", "algorithm: [GN_CRS2_LM, ES_ONE_PLUS_ONE]"},
                                              {"duration_s: 1.5", "duration_s: 0.8"},
                                              {"warmup_s: 0.5", "warmup_s: 0.2"}}),
                             "/tmp/tiny.yaml");
    p.optimizer.maxEvaluations = budget;
    p.optimizer.starts = starts;
    p.optimizer.startSpread = 0.3;
    return p;
  };
  TuneOptions o;
  o.threads = 1;
  o.studyPath = freshDir("starts_one") + "/study.sqlite";
  const TuneSummary oneSum = tune(problem(16, 3), o);
  const StageResult& one = oneSum.stages.at(0);
  o.threads = 2;
  o.studyPath = freshDir("starts_two") + "/study.sqlite";
  const std::string twoStore = o.studyPath;
  const TuneSummary twoSum = tune(problem(16, 3), o);
  const StageResult& two = twoSum.stages.at(0);
  o.studyPath = freshDir("starts_alone") + "/study.sqlite";
  const StageResult alone = tune(problem(6, 1), o).stages.at(0);

  ASSERT_EQ(one.log.size(), 16u);
  ASSERT_EQ(two.log.size(), one.log.size());
  for (size_t i = 0; i < one.log.size(); ++i) {
    const CallRecord &a = one.log[i], &b = two.log[i];
    EXPECT_EQ(b.start, a.start) << "call " << i + 1;
    EXPECT_EQ(b.algorithm, a.algorithm) << "call " << i + 1;
    EXPECT_EQ(b.values, a.values) << "call " << i + 1;
    EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(double)), 0) << "call " << i + 1;
    EXPECT_EQ(b.bestSoFar, a.bestSoFar) << "call " << i + 1;
  }
  EXPECT_EQ(two.best.values, one.best.values);
  EXPECT_EQ(two.bestCall, one.bestCall);
  // 3 searches on 2 threads: whichever thread first finds no search left to start gives its thread to the one
  // still running (which then evaluates on both); the other, last to end, has no one to give to.
  EXPECT_EQ(twoSum.threadHandOvers, 1);
  EXPECT_EQ(oneSum.threadHandOvers, 0);

  // Calls per search 6, 5, 5, in start order; search 1 is the search without starts on its 6 calls.
  std::map<int, std::vector<const CallRecord*>> byStart;
  for (const CallRecord& c : one.log) byStart[c.start].push_back(&c);
  ASSERT_EQ(byStart.size(), 3u);
  EXPECT_EQ(byStart[0].size(), 6u);
  EXPECT_EQ(byStart[1].size(), 5u);
  EXPECT_EQ(byStart[2].size(), 5u);
  EXPECT_EQ(one.log[6].start, 1) << "the searches' calls one after the other";
  ASSERT_EQ(alone.log.size(), 6u);
  for (size_t i = 0; i < alone.log.size(); ++i) {
    EXPECT_EQ(byStart[0][i]->values, alone.log[i].values) << "call " << i + 1;
    EXPECT_EQ(byStart[0][i]->objective, alone.log[i].objective) << "call " << i + 1;
    EXPECT_EQ(byStart[0][i]->algorithm, "start 1: " + alone.log[i].algorithm) << "call " << i + 1;
  }
  // Each other search begins at its own point, within start_spread of the start in the unit box.
  const Problem p = problem(16, 3);
  const ParamSpace space(p.params);
  const std::vector<double> u0 = space.toUnit(p.initialValues());
  for (int k : {1, 2}) {
    EXPECT_EQ(byStart[k][0]->algorithm, "start " + std::to_string(k + 1) + ": initial");
    const std::vector<double> u = space.toUnit(byStart[k][0]->values);
    EXPECT_NE(u, u0);
    for (size_t i = 0; i < u.size(); ++i) EXPECT_LE(std::abs(u[i] - u0[i]), 0.3 + 1e-12) << "start " << k + 1;
  }
  EXPECT_NE(byStart[1][0]->values, byStart[2][0]->values);
  // The stage's best is the best call of any search (feasible first, then the lowest objective), and the last
  // best-so-far is its objective.
  const CallRecord* bestCall = &one.log[0];
  for (const CallRecord& c : one.log)
    if (c.feasible != bestCall->feasible ? c.feasible : c.objective < bestCall->objective) bestCall = &c;
  EXPECT_EQ(one.best.objective, bestCall->objective);
  EXPECT_EQ(one.log.at(one.bestCall - 1).objective, one.best.objective);
  EXPECT_EQ(one.log.back().bestSoFar, one.best.objective);
  EXPECT_EQ(one.calls, 16);
  // The searches share the store: every simulated call of either thread is in it once.
  SQLite::Database db(twoStore, SQLite::OPEN_READONLY);
  EXPECT_EQ(db.execAndGet("SELECT count(*) FROM evaluations").getInt(), twoSum.simulated);
  EXPECT_EQ(twoSum.simulated + twoSum.cached, 16);
}

// Independent searches stopped in the middle while they run at once (Ctrl-C), then resumed: every call made is
// stored, and the resumed searches end on the uninterrupted ones' calls and best.
TEST(Tuner, StartsStoppedWhileRunningAtOnceResumeToTheUninterruptedStudy) {
  auto problem = [] {
    Problem p = esProblem(14, true);
    p.optimizer.starts = 2;
    return p;
  };
  TuneOptions o;
  o.threads = 2;
  o.studyPath = freshDir("starts_whole") + "/study.sqlite";
  const StageResult whole = tune(problem(), o).stages.at(0);
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.onProgress = [&](const Progress& p) {
    if (p.calls >= 6) cancel.store(true);
  };
  o.studyPath = freshDir("starts_stopped") + "/study.sqlite";
  const TuneSummary stopped = tune(problem(), o);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_LT(stopped.calls, 14);
  {
    SQLite::Database db(o.studyPath, SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT count(*) FROM evaluations").getInt(), stopped.simulated);
  }
  cancel.store(false);
  o.onProgress = nullptr;
  o.resume = true;
  const StageResult resumed = tune(problem(), o).stages.at(0);
  ASSERT_EQ(resumed.log.size(), whole.log.size());
  for (size_t i = 0; i < whole.log.size(); ++i) {
    EXPECT_EQ(resumed.log[i].start, whole.log[i].start) << "call " << i + 1;
    EXPECT_EQ(resumed.log[i].values, whole.log[i].values) << "call " << i + 1;
    EXPECT_EQ(resumed.log[i].objective, whole.log[i].objective) << "call " << i + 1;
  }
  EXPECT_EQ(resumed.best.values, whole.best.values);
}

// A store without a code hash (a gaittune before 1.0 wrote those) is refused as one made by other code.
TEST(StudyStore, AStoreWithoutACodeHashIsRefused) {
  const std::string path = freshDir("old_store") + "/study.sqlite";
  { StudyStore s(path, {{"problem_hash", "p1"}}); }
  try {
    StudyStore now(path, {{"problem_hash", "p1"}, {"code_hash", "c1"}});
    ADD_FAILURE() << "accepted a store without a code hash";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "code_hash");
    EXPECT_NE(std::string(e.what()).find("before 1.0"), std::string::npos) << e.what();
  }
}

TEST(StudyStore, RefusesAStudyOfAnotherProblemOrOtherCode) {
  const std::string path = freshDir("guard") + "/study.sqlite";
  { StudyStore s(path, {{"problem_hash", "p1"}, {"code_hash", "c1"}}); }
  { StudyStore same(path, {{"problem_hash", "p1"}, {"code_hash", "c1"}}); }  // the same study opens again
  for (const auto& [field, meta] : std::vector<std::pair<std::string, std::map<std::string, std::string>>>{
           {"code_hash", {{"problem_hash", "p1"}, {"code_hash", "c2"}}},
           {"problem_hash", {{"problem_hash", "p2"}, {"code_hash", "c1"}}}}) {
    try {
      StudyStore other(path, meta);
      ADD_FAILURE() << "accepted a study with another " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(e.file(), path);
    }
  }
}

// A damaged store (a value edited by hand or by another tool) is refused with the row and the column, by the tuner's
// open and by the read-only check alike, and left as it was. Before, an objective of 'abc' was read as 0, the best
// a resumed search could find.
TEST(StudyStore, ADamagedStoreIsRefusedNamingTheRowAndColumnAndLeftAsItWas) {
  const std::string dir = freshDir("damaged");
  const std::string good = dir + "/good.sqlite";
  RunResult run;
  run.summaryJson = {{"fell", false}};
  Evaluation e;
  e.unit = {0.25, 0.5};
  e.values = {1.0, 2.0};
  e.objective = 3;
  e.runs = {run};
  Scenario sc;
  sc.name = "walk";
  {
    StudyStore s(good, {{"problem_hash", "p1"}});
    ASSERT_GT(s.add(0, NAN, e, {"a", "b"}, {sc}), 0);
  }
  const struct {
    const char* sql;
    const char* field;
    const char* expected;
  } cases[] = {
      {"UPDATE evaluations SET objective = 'abc'", "evaluations row 1, column objective", "a number"},
      {"UPDATE evaluations SET stage = 0.5", "evaluations row 1, column stage", "a whole number"},
      {"UPDATE evaluations SET x_key = 'zz'", "evaluations row 1, column x_key", "16 hex digits per parameter"},
      {"UPDATE evaluations SET x_key = '7ff0000000000000'", "evaluations row 1, column x_key", "a finite number"},
      {"UPDATE evaluations SET params = '[1,'", "evaluations row 1, column params", "a JSON object"},
      {"UPDATE evaluations SET params = '{\"a\":\"x\",\"b\":2}'", "evaluations row 1, column params",
       "a JSON object of numbers"},
      {"UPDATE evaluations SET params = '{\"a\":1}'", "evaluations row 1, column params", "one value per parameter"},
      {"UPDATE evaluations SET terms = '{bad'", "evaluations row 1, column terms", "a JSON object"},
      {"UPDATE runs SET summary = 'nope'", "runs row (evaluation 1, run 0), column summary", "a JSON object"},
      {"UPDATE runs SET seed = 's'", "runs row (evaluation 1, run 0), column seed", "a whole number"},
  };
  for (const auto& c : cases) {
    const std::string path = dir + "/bad.sqlite";
    std::filesystem::remove(path);
    std::filesystem::copy_file(good, path);
    { SQLite::Database(path, SQLite::OPEN_READWRITE).exec(c.sql); }
    const std::string bytes = readText(path);
    for (int open = 0; open < 2; ++open) {
      try {
        if (open == 0)
          StudyStore::check(path);
        else
          StudyStore s(path, {{"problem_hash", "p1"}});
        ADD_FAILURE() << c.sql << ": accepted";
      } catch (const InputError& x) {
        EXPECT_EQ(x.file(), path);
        EXPECT_EQ(x.field(), c.field) << x.what();
        EXPECT_NE(std::string(x.what()).find(c.expected), std::string::npos) << x.what();
        EXPECT_NE(std::string(x.what()).find("the store is damaged"), std::string::npos) << x.what();
      }
      EXPECT_EQ(readText(path), bytes) << c.sql << ": changed";
    }
  }
  // `gaittune study` lists what it reads as strictly.
  {
    const std::string path = dir + "/bad.sqlite";
    std::filesystem::remove(path);
    std::filesystem::copy_file(good, path);
    { SQLite::Database(path, SQLite::OPEN_READWRITE).exec("UPDATE evaluations SET objective = 'abc'"); }
    try {
      topEvaluations(path, 0);
      ADD_FAILURE() << "listed an objective of 'abc'";
    } catch (const InputError& x) {
      EXPECT_EQ(x.field(), "evaluations row 1, column objective") << x.what();
    }
  }
  // Not a database at all, or one cut short: bad input too (exit 2), not an internal error.
  for (const std::string& text : {std::string("hello\n"), readText(good).substr(0, 3000)}) {
    const std::string path = dir + "/bad.sqlite";
    std::filesystem::remove(path);
    writeText(path, text);
    EXPECT_THROW(StudyStore::check(path), InputError);
    EXPECT_THROW(StudyStore(path, {{"problem_hash", "p1"}}), InputError);
  }
  EXPECT_NO_THROW(StudyStore::check(good));
  EXPECT_EQ(StudyStore(good, {{"problem_hash", "p1"}}).find(0, {0.25, 0.5})->objective, 3);
}

// Another connection holding the store's write lock (a reader such as `gaittune study` or sqlite3's shell upgrading,
// or the WAL recovery after a crash) makes the tune wait for it, not fail with "database is locked".
TEST(StudyStore, WaitsForAnotherConnectionsLockInsteadOfFailing) {
  const std::string path = freshDir("busy") + "/study.sqlite";
  StudyStore s(path, {{"problem_hash", "p1"}});
  SQLite::Database other(path, SQLite::OPEN_READWRITE);
  other.exec("BEGIN EXCLUSIVE");
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    other.exec("COMMIT");
  });
  Evaluation e;
  e.unit = {0.5};
  e.values = {1.0};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    EXPECT_GT(s.add(0, NAN, e, {"x"}, {}), 0);
  } catch (const std::exception& x) {
    ADD_FAILURE() << "the store did not wait for the lock: " << x.what();
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  release.join();
  EXPECT_GT(waited, 0.2);  // the lock was real: the add waited for most of the 300 ms
  EXPECT_EQ(StudyStore(path, {}).count(), 1);
}

// A stored cut that no longer decides its call is re-run in full: remove() takes the cut out of the store (rows of
// runs and metrics included) so the full evaluation can take its point, and a reopened store finds the full one.
TEST(StudyStore, ACutEvaluationIsReplacedByTheFullOneAtItsPoint) {
  const std::string path = freshDir("replace_cut") + "/study.sqlite";
  RunResult run;
  run.summaryJson = {{"fell", false}};
  Evaluation cut;
  cut.unit = {0.25};
  cut.values = {1.0};
  cut.cut = true;
  cut.objective = 7;
  cut.runs = {run};
  Scenario sc;
  sc.name = "walk";
  {
    StudyStore s(path, {{"problem_hash", "p1"}});
    ASSERT_GT(s.add(0, NAN, cut, {"x"}, {sc}), 0);
    ASSERT_TRUE(s.find(0, {0.25})->cut);
    s.remove(0, {0.25});
    EXPECT_FALSE(s.find(0, {0.25}).has_value());
    Evaluation full = cut;
    full.cut = false;
    full.objective = 9;
    full.runs = {run, run};
    EXPECT_GT(s.add(0, NAN, full, {"x"}, {sc}), 0);
    s.remove(0, {0.75});  // no evaluation there: nothing happens
  }
  StudyStore again(path, {{"problem_hash", "p1"}});
  EXPECT_EQ(again.count(), 1);
  const auto e = again.find(0, {0.25});
  ASSERT_TRUE(e.has_value());
  EXPECT_FALSE(e->cut);
  EXPECT_EQ(e->objective, 9);
  EXPECT_EQ(e->runs.size(), 2u);
  SQLite::Database db(path, SQLite::OPEN_READONLY);
  EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM runs").getInt(), 2) << "the cut's run rows went with it";
  EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM metrics WHERE name = 'cut' AND value = 1").getInt(), 0);
}

}  // namespace
}  // namespace gaittune::tune
