#include "gaittune/io/state_file.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"

namespace gaittune::io {

using nlohmann::json;

namespace {

template <int N>
Eigen::Matrix<double, N, 1> vectorField(const json& j, const std::string& src, const std::string& field) {
  if (!j.contains(field))
    throw InputError(src, field, "missing (expected an array of " + std::to_string(N) + " numbers)");
  const json& a = j.at(field);
  if (!a.is_array() || a.size() != N)
    throw InputError(src, field, "expected an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    if (!a[i].is_number()) throw InputError(src, field + "[" + std::to_string(i) + "]", "expected a number");
    v[i] = a[i].get<double>();
    if (!std::isfinite(v[i])) throw InputError(src, field + "[" + std::to_string(i) + "]", "expected a finite number");
  }
  return v;
}

void jointField(const json& j, const std::string& src, const std::string& field, const Model& model,
                Eigen::Ref<Eigen::VectorXd> out) {
  if (!j.contains(field) || !j.at(field).is_object())
    throw InputError(src, field, "missing (expected an object keyed by joint name)");
  const json& o = j.at(field);
  for (auto it = o.begin(); it != o.end(); ++it) {
    int body = -1;
    for (int i = 1; i < model.numBodies(); ++i)
      if (model.bodies[i].jointName == it.key()) body = i;
    if (body < 0)
      throw InputError(src, field + "." + it.key(), "unknown joint (not a moving joint of " + model.sourceFile + ")");
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      throw InputError(src, field + "." + it.key(), "expected a finite number");
    out[body - 1] = it.value().get<double>();
  }
  for (int i = 1; i < model.numBodies(); ++i)
    if (!o.contains(model.bodies[i].jointName))
      throw InputError(src, field + "." + model.bodies[i].jointName, "missing (every moving joint needs a value)");
}

}  // namespace

StateFile parseStateJson(const std::string& text, const std::string& src, const Model& model) {
  // nlohmann keeps the last of a repeated key silently: the parse callback refuses a key seen twice in one object,
  // and remembers where the parser is (a number overflow, 1e400, carries no position of its own).
  struct Level {
    std::set<std::string> keys;
    std::string key;
  };
  std::vector<Level> levels;
  auto path = [&]() {
    std::string p;
    for (const Level& l : levels)
      if (!l.key.empty()) p += (p.empty() ? "" : ".") + l.key;
    return p;
  };
  const json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) {
    if (ev == json::parse_event_t::object_start || ev == json::parse_event_t::array_start) {
      levels.emplace_back();
    } else if (ev == json::parse_event_t::object_end || ev == json::parse_event_t::array_end) {
      if (!levels.empty()) levels.pop_back();
    } else if (ev == json::parse_event_t::key && !levels.empty()) {
      const std::string k = parsed.get<std::string>();
      levels.back().key = k;
      if (!levels.back().keys.insert(k).second)
        throw InputError(src, path(), "each key once in an object (it repeats)");
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, cb);
  } catch (const json::parse_error& e) {
    const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const long long line = 1 + std::count(text.begin(), text.begin() + static_cast<long long>(at), '\n');
    const size_t nl = at > 0 ? text.rfind('\n', at - 1) : std::string::npos;
    const long long column = nl == std::string::npos ? static_cast<long long>(at) + 1 : static_cast<long long>(at - nl);
    throw InputError(src, "line " + std::to_string(line) + ", column " + std::to_string(column),
                     std::string("valid JSON (") + e.what() + ")");
  } catch (const json::exception& e) {
    throw InputError(src, path().empty() ? "(top level)" : path(),
                     std::string("a finite number within double range (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(src, "(top level)", "a JSON object");
  static const char* known[] = {"base_position",   "base_orientation_wxyz", "base_velocity_body",
                                "joint_positions", "joint_velocities",      "contact_forces_world"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok |= it.key() == k;
    if (!ok) throw InputError(src, it.key(), "unknown field");
  }
  StateFile out;
  out.state = RobotState::neutral(model);
  out.state.q.head<3>() = vectorField<3>(j, src, "base_position");
  Eigen::Vector4d qw = vectorField<4>(j, src, "base_orientation_wxyz");
  if (std::abs(qw.norm() - 1.0) > 1e-3)
    throw InputError(src, "base_orientation_wxyz",
                     "expected a unit quaternion (norm " + std::to_string(qw.norm()) + ")");
  out.state.q.segment<4>(3) = qw.normalized();
  out.state.nu.head<6>() = vectorField<6>(j, src, "base_velocity_body");
  jointField(j, src, "joint_positions", model, out.state.q.tail(model.nq - 7));
  jointField(j, src, "joint_velocities", model, out.state.nu.tail(model.nv - 6));
  if (j.contains("contact_forces_world")) {
    const json& o = j.at("contact_forces_world");
    if (!o.is_object()) throw InputError(src, "contact_forces_world", "expected an object keyed by frame name");
    for (auto it = o.begin(); it != o.end(); ++it) {
      bool found = false;
      for (const auto& f : model.frames) found |= f.name == it.key();
      if (!found) throw InputError(src, "contact_forces_world." + it.key(), "unknown frame");
      out.contactForcesWorld[it.key()] = vectorField<3>(o, src + ": contact_forces_world", it.key());
    }
  }
  return out;
}

StateFile readStateFile(const std::string& path, const Model& model) {
  return parseStateJson(readFile(path), path, model);
}

std::string stateToJson(const Model& model, const RobotState& s) {
  json j;
  j["base_position"] = {s.q[0], s.q[1], s.q[2]};
  j["base_orientation_wxyz"] = {s.q[3], s.q[4], s.q[5], s.q[6]};
  j["base_velocity_body"] = json::array();
  for (int i = 0; i < 6; ++i) j["base_velocity_body"].push_back(s.nu[i]);
  for (int i = 1; i < model.numBodies(); ++i) {
    j["joint_positions"][model.bodies[i].jointName] = s.q[model.bodies[i].qIndex];
    j["joint_velocities"][model.bodies[i].jointName] = s.nu[model.bodies[i].vIndex];
  }
  return j.dump(2);
}

}  // namespace gaittune::io
