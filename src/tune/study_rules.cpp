#include "gaittune/tune/study_rules.hpp"

#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"

namespace gaittune::tune {

namespace {

const char* kBudgetWhat = "a number of evaluations per stage in [1, 1000000]";
const char* kSeedWhat = "a seed in [0, 2^62]";
const char* kStartsWhat = "a number of independent searches in [1, 1000]";
const char* kSpreadWhat = "a half-width around the start in the unit box, in [0.001, 1]";

// A number the study recorded under `key`, read as strictly as the option that sets it; none in a store from before
// the key was recorded.
template <class T>
std::optional<T> studyNumber(const std::map<std::string, std::string>& keys, const std::string& store,
                             const std::string& key, T lo, T hi, const char* what) {
  const auto it = keys.find(key);
  if (it == keys.end() || it->second.empty()) return std::nullopt;
  const std::optional<T> v = parseNumber(it->second, lo, hi);
  if (!v)
    throw InputError(
        store, "study key " + key,
        std::string(what) + ", as gaittune tune records it (got '" + it->second + "'): the store is damaged");
  return v;
}

std::string field(const SearchOverrides& g, const char* option, const char* key) {
  return g.commandLine ? option : std::string("optimizer.") + key;
}

}  // namespace

SearchOverrides SearchOverrides::of(const OptimizerSpec& o) {
  SearchOverrides s;
  s.budget = o.maxEvaluations;
  s.starts = o.starts;
  s.seed = o.seed;
  s.startSpread = o.startSpread;
  s.commandLine = false;
  return s;
}

OptimizerSpec studySearch(const OptimizerSpec& problem, const SearchOverrides& given,
                          const std::map<std::string, std::string>* studyKeys, const std::string& store,
                          const std::string& problemFile) {
  OptimizerSpec o = problem;
  if (studyKeys) {
    const auto& keys = *studyKeys;
    if (const auto was = studyNumber<long long>(keys, store, "seed", 0, kMaxSeed, kSeedWhat)) {
      if (given.seed && *given.seed != static_cast<std::uint64_t>(*was))
        throw InputError(store, field(given, "--seed", "seed"),
                         "the study's own seed " + std::to_string(*was) +
                             " on --resume (another seed is another search: --fresh starts one)");
      o.seed = static_cast<std::uint64_t>(*was);
    }
    if (const auto was = studyNumber<long long>(keys, store, "starts", 1, kMaxStarts, kStartsWhat)) {
      if (given.starts && *given.starts != *was)
        throw InputError(
            store, field(given, "--starts", "starts"),
            "the study's own " + std::to_string(*was) +
                " independent searches on --resume (other searches are another study: --fresh starts one)");
      o.starts = static_cast<int>(*was);
    }
    if (const auto was = studyNumber(keys, store, "start_spread", kMinStartSpread, kMaxStartSpread, kSpreadWhat)) {
      if (given.startSpread && *given.startSpread != *was)
        throw InputError(store, field(given, "--start-spread", "start_spread"),
                         "the study's own start spread " + io::shortest(*was) +
                             " on --resume (other first points are another study: --fresh starts one)");
      o.startSpread = *was;
    }
    if (const auto was = studyNumber<long long>(keys, store, "max_evaluations", 1, kMaxBudget, kBudgetWhat))
      o.maxEvaluations = static_cast<int>(*was);
  } else {
    if (given.seed) o.seed = *given.seed;
    if (given.starts) o.starts = *given.starts;
    if (given.startSpread) o.startSpread = *given.startSpread;
  }
  if (given.budget) o.maxEvaluations = *given.budget;
  if (o.starts > o.maxEvaluations)
    throw InputError(given.budget && given.commandLine ? "" : problemFile,
                     given.budget ? field(given, "--budget", "max_evaluations") : field(given, "--starts", "starts"),
                     "at least as many evaluations per stage (" + std::to_string(o.maxEvaluations) +
                         ") as independent searches (" + std::to_string(o.starts) + "): each search needs one");
  return o;
}

}  // namespace gaittune::tune
