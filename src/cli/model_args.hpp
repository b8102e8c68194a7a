// Shared helpers of the verbs that load a model and name contact frames.
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/io/strict_yaml.hpp"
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

struct TrotRanges {
  Eigen::VectorXd lower, upper, stand;  // per joint, rad
};

// Trot joint ranges and the stand pose from the model-side YAML next to the URDF (models/quadruped.yaml).
inline TrotRanges readTrotRanges(const Model& model, const std::string& urdf) {
  const std::string yaml = (urdf.ends_with(".urdf") ? urdf.substr(0, urdf.size() - 5) : urdf) + ".yaml";
  const int nj = model.numJoints();
  TrotRanges r{Eigen::VectorXd::Zero(nj), Eigen::VectorXd::Zero(nj), Eigen::VectorXd::Zero(nj)};
  YAML::Node root;
  try {
    root = io::loadYamlFile(yaml);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(yaml, "", std::string("cannot read the model's YAML (trot_ranges, stand_pose): ") + e.what());
  }
  for (int j = 0; j < nj; ++j) {
    const Body& b = model.bodies[j + 1];
    const YAML::Node range = root["trot_ranges"][b.jointName];
    if (!range || !range.IsSequence() || range.size() != 2)
      throw InputError(yaml, "trot_ranges." + b.jointName, "[lower, upper] in rad");
    r.lower[j] = range[0].as<double>();
    r.upper[j] = range[1].as<double>();
    r.stand[j] = root["stand_pose"][b.jointName] ? root["stand_pose"][b.jointName].as<double>() : 0.0;
  }
  return r;
}

}  // namespace gaittune::cli
