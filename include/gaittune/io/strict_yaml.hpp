// Strict reading of a YAML input file: the checks yaml-cpp does not make, made before anything reads a field.
// - The text is UTF-8 (yaml-cpp passes stray bytes, e.g. Latin-1, through into names and values).
// - No key appears twice in one map (yaml-cpp keeps both and a lookup silently sees the first).
// - Aliases stay small: the document expanded (every alias replaced by what its anchor names) has at most
//   kMaxYamlNodes nodes. A "billion laughs" file is a few hundred bytes that expand to 10^9 nodes for anything that
//   walks the tree (the emitter, a copy); real gaittune files have a few thousand.
// - One document (a second "---" document would be ignored by every reader).
// Every failure is an InputError(file, field, what was expected) with the field's path (e.g. "optimizer.seed") or
// the line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace gaittune::io {

inline constexpr long long kMaxYamlNodes = 100000;

// Checks text as above; throws InputError(file, ...) on the first problem.
void checkYamlText(const std::string& text, const std::string& file);
// checkYamlText, then YAML::Load; a syntax error is an InputError naming the line and column.
YAML::Node loadYaml(const std::string& text, const std::string& file);
// readFile (InputError for a missing, unreadable or directory path), then loadYaml.
YAML::Node loadYamlFile(const std::string& path);

}  // namespace gaittune::io
