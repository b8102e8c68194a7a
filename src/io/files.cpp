#include "gaittune/io/files.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"

namespace gaittune::io {

namespace fs = std::filesystem;

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool pathExists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string whyNotAFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "no such file";
  if (ec) return ec.message();
  if (st.type() == fs::file_type::directory) return "a folder, not a file";
  if (st.type() == fs::file_type::regular) return "a file";
  return "not a regular file";
}

void ensureDirectory(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir + ": " + ec.message());
}

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  ensureDirectory(fs::path(path).parent_path().string());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + tmp);
  }
  fs::rename(tmp, path);
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "a file (this is a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read file (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> header)
    : path_(std::move(path)), tmp_(path_ + ".tmp"), header_(std::move(header)) {
  ensureDirectory(fs::path(path_).parent_path().string());
  out_.open(tmp_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_);
  for (size_t i = 0; i < header_.size(); ++i) out_ << (i ? "," : "") << header_[i];
  out_ << '\n';
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (...) {
  }
}

void CsvWriter::row(std::span<const double> values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out_ << ',';
    out_ << shortest(values[i]);
  }
  out_ << '\n';
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  out_.close();
  fs::rename(tmp_, path_);
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable readCsv(const std::string& path) {
  std::istringstream in(readFile(path));
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "header", "a CSV header row");
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) t.header.push_back(cell);
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      // strtod, not std::stod: stod refuses subnormals (ERANGE on underflow), which CsvWriter writes exactly.
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      while (end && (*end == ' ' || *end == '\r' || *end == '\t')) ++end;
      const bool overflow = errno == ERANGE && std::isinf(v);
      if (end == cell.c_str() || *end != 0 || overflow)
        throw InputError(path, "line " + std::to_string(lineNo), "numbers, got '" + cell + "'");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace gaittune::io
