#include "gaittune/cycle/quick_scorer.hpp"

#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/io/number_format.hpp"

namespace gaittune::cycle {

struct QuickCycleScorer::Cache {
  std::mutex mutex;
  std::map<std::string, std::shared_future<double>> values;
  std::deque<std::string> order;  // oldest first
  std::size_t capacity = 64;
};

QuickCycleScorer::QuickCycleScorer(RobotPtr robot, StanceMode mode, std::size_t capacity)
    : robot_(std::move(robot)), mode_(mode), cache_(std::make_shared<Cache>()) {
  cache_->capacity = std::max<std::size_t>(1, capacity);
}

double QuickCycleScorer::uncached(const Robot& robot, StanceMode mode, const ControllerParams& params,
                                  const CommandPoint& command) {
  CycleAnalysisOptions co;
  co.quick = true;
  co.quickMultipliersWhenNotConverging = false;  // the score does not use them
  co.trot.settleTime = 8;
  co.trot.lateralSpeed = command.vy;
  co.trot.yawRate = command.wz;
  const CycleAnalysis a = analyseTrotCycle(robot.model, robot.config, params, mode, command.vx, co);
  return a.cycle ? a.cycleScore : NAN;
}

double QuickCycleScorer::operator()(const ControllerParams& params, const CommandPoint& command) const {
  const std::string key = io::shortest(command.vx) + "," + io::shortest(command.vy) + "," + io::shortest(command.wz) +
                          "|" + params.toYaml();
  std::promise<double> mine;
  std::shared_future<double> result;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    auto it = cache_->values.find(key);
    if (it == cache_->values.end()) {
      result = mine.get_future().share();
      cache_->values.emplace(key, result);
      cache_->order.push_back(key);
      // An evicted entry still being computed is safe: its askers hold their own copies of the future.
      while (cache_->order.size() > cache_->capacity) {
        cache_->values.erase(cache_->order.front());
        cache_->order.pop_front();
      }
      compute = true;
    } else {
      result = it->second;
    }
  }
  if (compute) {
    try {
      mine.set_value(uncached(*robot_, mode_, params, command));
    } catch (...) {
      mine.set_exception(std::current_exception());
    }
  }
  return result.get();  // rethrows the computing asker's exception
}

std::size_t QuickCycleScorer::cached() const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->values.size();
}

}  // namespace gaittune::cycle
