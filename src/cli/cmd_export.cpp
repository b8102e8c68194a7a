// gaittune export: the gain tables of a tuned best.yaml as YAML (ROS parameters), JSON, CSV or a C++ header.
#include <cmath>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/tune/export.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string best, format = "yaml", out, node;
  bool force = false;
};

int run(const Options& o) {
  const tune::ExportFormat f = tune::exportFormat(o.format);
  requireInputFile(o.best, "best", "a best.yaml written by gaittune tune");
  if (!o.out.empty() && o.out != "-") requireOutputFile(o.out, "-o");
  if (!o.node.empty() && f != tune::ExportFormat::Yaml)
    throw InputError("", "--node", "only with --format yaml (the ROS 2 parameter file)");
  const tune::BestFile best = tune::loadBest(o.best);
  // Gains of a trot that falls, or that is not the cycle its problem asks for, are not exported by accident.
  for (const auto& s : best.stages)
    if (!s.feasible && !o.force) {
      std::cerr << "gaittune: " << o.best << ": the best is INFEASIBLE"
                << (std::isfinite(s.speed) ? " at " + io::significant(s.speed) + " m/s" : std::string())
                << " (a run fell, or it is not the cycle its problem asks for): not exported; --force exports it, "
                   "marked feasible: false\n";
      return 3;
    }
  const std::string text = tune::exportGains(best, f, o.node);
  if (o.out.empty() || o.out == "-")
    std::cout << text;
  else
    io::writeFileAtomic(o.out, text);
  return 0;
}

const Registrar reg("export", "Write the gain tables of a best.yaml (yaml, json, csv, cpp)", [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("best", o->best, "outputs/<problem>/best.yaml")->required();
  app.add_option("--format", o->format, "yaml, json, csv or cpp")->capture_default_str();
  app.add_option("-o,--output", o->out, "output file (default: standard output)");
  app.add_option("--node", o->node, "ROS 2 node name of the yaml format (default: the problem name, as a ROS name)");
  app.add_flag("--force", o->force, "export an infeasible best too (its files say feasible: false)");
  return [o]() { return run(*o); };
});

}  // namespace

}  // namespace gaittune::cli
