// gaittune tune: search controller parameters for a problem file (NLopt), every evaluation committed to the
// study store; --resume continues a killed run. Ctrl-C stops gracefully with everything saved (exit 130).
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "code_hash.hpp"
#include "command.hpp"
#include "gaittune/tune/results.hpp"
#include "gaittune/tune/tuner.hpp"

namespace gaittune::cli {

namespace {

std::atomic<bool> gStop{false};
extern "C" void onSignal(int sig) {
  if (gStop.load()) {  // a second Ctrl-C: leave now (the store is consistent after every commit)
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  gStop.store(true);
}

struct Options {
  std::string problem, out;
  bool resume = false, quiet = false;
  int threads = 0;
};

std::string clock(double s) {
  if (!std::isfinite(s)) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%02ld:%02ld", t / 60, t % 60);
  return b;
}

int run(const Options& o) {
  const tune::Problem problem = tune::loadProblem(o.problem);
  const std::string out = o.out.empty() ? sourceDir() + "/outputs/" + problem.name : o.out;
  std::filesystem::create_directories(out);
  gStop.store(false);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  const bool tty = isatty(STDERR_FILENO);
  tune::TuneOptions to;
  to.studyPath = out + "/study.sqlite";
  to.resume = o.resume;
  to.threads = o.threads;
  to.projectVersion = GAITTUNE_VERSION;
  to.codeHash = GAITTUNE_CODE_HASH;
  to.cancel = &gStop;
  if (!o.quiet)
    to.onProgress = [tty](const tune::Progress& p) {
      char b[256];
      std::snprintf(
          b, sizeof b, "tune%s: %d/%d evals | best %.6g%s | current %.6g | %s elapsed, ~%s left | %s",
          p.stages > 1 ? (" [stage " + std::to_string(p.stage + 1) + "/" + std::to_string(p.stages) + "]").c_str() : "",
          p.calls, p.budget, p.best, p.bestFeasible ? "" : " (infeasible)", p.current, clock(p.elapsed).c_str(),
          clock(p.remaining).c_str(), p.algorithm.c_str());
      if (tty)
        std::fprintf(stderr, "\r%s\033[K", b);
      else
        std::fprintf(stderr, "%s\n", b);
      std::fflush(stderr);
    };
  std::cerr << "tune: " << problem.name << " (" << problem.controller << ", " << problem.params.size()
            << " parameters, " << problem.stageCount() << " stage(s)) -> " << out << (o.resume ? " (resume)" : "")
            << "\n";
  const tune::TuneSummary sum = tune::tune(problem, to);
  if (tty && !o.quiet) std::fprintf(stderr, "\n");
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const tune::BestFile best = tune::makeBest(problem, sum, GAITTUNE_VERSION);
  tune::writeTuneOutputs(problem, sum, best, out);
  std::cout << sum.briefReport() << "\n-> " << out << "/best.yaml, summary.md, convergence.csv\n";
  if (sum.interrupted) {
    std::cerr << "tune: interrupted; everything so far is saved. Continue with: gaittune tune " << o.problem
              << " --resume\n";
    return 130;
  }
  if (!sum.error.empty()) throw std::runtime_error("an evaluation failed: " + sum.error);
  return 0;
}

const Registrar reg("tune", "Tune controller parameters for a problem file (NLopt; crash-safe study store)",
                    [](CLI::App& app) {
                      auto o = std::make_shared<Options>();
                      app.add_option("problem", o->problem, "problem file (problems/*.yaml)")->required();
                      app.add_flag("--resume", o->resume, "continue the study in outputs/<problem>/study.sqlite");
                      app.add_option("--out", o->out, "output folder (default outputs/<problem name>)");
                      app.add_option("--threads", o->threads, "threads for the runs of one evaluation (0: all cores)")
                          ->capture_default_str();
                      app.add_flag("--quiet", o->quiet, "no progress line");
                      return [o]() { return run(*o); };
                    });

}  // namespace

}  // namespace gaittune::cli
