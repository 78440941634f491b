// The files of one run are rendered in memory first and written only once the run
// has succeeded, each through a temporary name and rename(2), so that a reader of
// the output folder never sees a half-written file and a failed run leaves nothing.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace voidspan::cli {

class OutputSet {
 public:
  void add(std::string name, std::string content);
  const std::vector<std::pair<std::string, std::string>>& files() const { return files_; }
  std::vector<std::string> names() const;
  /// Creates `dir` if needed and writes every file. Throws std::runtime_error.
  void write(const std::filesystem::path& dir) const;

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

/// Writes `path` via "<path>.tmp.<pid>" + rename. Throws std::runtime_error.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace voidspan::cli
