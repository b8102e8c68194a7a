// Output files that are never half-written: content goes to a temporary beside the target and is renamed
// into place, so a crash or a bad input never corrupts what a previous run wrote.
#pragma once

#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace gaittune::io {

// Writes content to path atomically (temporary file + rename). Creates parent directories.
void writeFileAtomic(const std::string& path, const std::string& content);
// Reads a whole file; throws InputError(path, "", "cannot read file") when it cannot.
std::string readFile(const std::string& path);
void ensureDirectory(const std::string& dir);
// Whether a path names a regular file (true) or anything else (false), never throwing: std::filesystem's plain
// forms throw on a name too long or a folder that cannot be searched, which escaped the input checks as exit 1.
bool isFile(const std::string& path);
// Whether anything is at path (false when it cannot be told: see whyNotAFile).
bool pathExists(const std::string& path);
// Why path is not a regular file, for an error message: "a folder, not a file", "no such file", or the system's
// reason ("File name too long").
std::string whyNotAFile(const std::string& path);
// The current time as ISO 8601 UTC ("2026-12-14T18:00:00Z"), for provenance records.
std::string utcNow();

// A CSV with a header row (units in the column names, e.g. "time_s", "roll_deg"); rows are doubles printed as the
// shortest text that reads back bit for bit (io/number_format.hpp; "nan", "inf"). Written to path.tmp and renamed on
// close().
class CsvWriter {
 public:
  CsvWriter(std::string path, std::vector<std::string> header);
  ~CsvWriter();  // closes (renames) if not yet closed
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) { row(std::span<const double>(values.begin(), values.size())); }
  void close();
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::string path_, tmp_;
  std::vector<std::string> header_;
  std::ofstream out_;
  bool closed_ = false;
};

// Reads a numeric CSV written by CsvWriter: header and rows.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
CsvTable readCsv(const std::string& path);

}  // namespace gaittune::io
