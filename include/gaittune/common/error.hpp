// Errors that reach the user: which file, which field, what was expected (exit code 2 for bad input).
#pragma once

#include <stdexcept>
#include <string>

namespace gaittune {

// Bad input: a file, a field in it and what was expected. The command line maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, const std::string& what)
      : std::runtime_error(compose(file, field, what)), file_(std::move(file)), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string compose(const std::string& file, const std::string& field, const std::string& what) {
    std::string s = file.empty() ? std::string("input") : file;
    if (!field.empty()) s += ": " + field;
    return s + ": " + what;
  }
  std::string file_, field_;
};

}  // namespace gaittune
