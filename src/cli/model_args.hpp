// Shared helpers of the verbs that load a model and name contact frames.
#pragma once

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/model/model.hpp"

namespace gaittune::cli {

inline std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Frame indices for comma-separated names; an unknown name is an InputError naming the option.
inline std::vector<int> frameIndices(const Model& model, const std::vector<std::string>& names,
                                     const std::string& option) {
  std::vector<int> out;
  for (const auto& n : names) {
    int idx = -1;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
      if (model.frames[f].name == n) idx = f;
    if (idx < 0) throw InputError(model.sourceFile, option + " '" + n + "'", "no such frame (link) in the model");
    out.push_back(idx);
  }
  return out;
}

template <typename M>
nlohmann::json matrixJson(const M& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

template <typename V>
nlohmann::json vectorJson(const V& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace gaittune::cli
