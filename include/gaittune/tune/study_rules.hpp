// The rules of a study's search, in one place for the command line and the library: which seed, budget,
// independent searches and start spread a new or a resumed study runs, and the numbers they are read from.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>

#include "gaittune/tune/problem.hpp"

namespace gaittune::tune {

// What a caller sets of a problem's search in place of the problem file's optimizer block. `source` names them in
// errors: "command line" (the fields are then --budget, --seed, --starts, --start-spread) or "problem" (the fields
// are optimizer.max_evaluations, optimizer.seed, ...).
struct SearchOverrides {
  std::optional<int> budget, starts;
  std::optional<std::uint64_t> seed;
  std::optional<double> startSpread;
  bool commandLine = true;
  // Every value of a problem's own optimizer, as the library's tune() checks a resumed study against its problem.
  static SearchOverrides of(const OptimizerSpec& optimizer);
};

// The ranges of the four numbers (one home for what --budget etc. and the study keys accept).
constexpr long long kMaxBudget = 1000000, kMaxStarts = 1000, kMaxSeed = 1LL << 62;
constexpr double kMinStartSpread = 1e-3, kMaxStartSpread = 1.0;

// The search a study runs. New study (studyKeys null): the problem's optimizer with the overrides. Resumed study
// (studyKeys: StudyStore::check's table): the study's own seed, independent searches and start spread, whatever the
// problem says (an override that differs is refused: another seed, other searches or other first points are another
// study), and the study's budget unless an override gives one (it may grow). Either way at least one evaluation per
// search. InputError(store or problem file, the field, what was expected) otherwise; a study key that is not a
// number as tune writes it names the damaged store.
OptimizerSpec studySearch(const OptimizerSpec& problem, const SearchOverrides& given,
                          const std::map<std::string, std::string>* studyKeys, const std::string& store,
                          const std::string& problemFile);

// The whole text as a number in [lo, hi] (a whole number for an integral T); none otherwise. NaN is never in range.
template <class T>
std::optional<T> parseNumber(const std::string& text, T lo, T hi) {
  size_t used = 0;
  T v{};
  try {
    if constexpr (std::is_integral_v<T>)
      v = static_cast<T>(std::stoll(text, &used));
    else
      v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !(v >= lo && v <= hi)) return std::nullopt;
  return v;
}

}  // namespace gaittune::tune
