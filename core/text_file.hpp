// Reading input files whole, and writing output files atomically: an output file appears
// complete or not at all, so a failed run never leaves a partial result behind.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace vibcon {

// Whole file as text; InputError naming the path when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes to a temporary file beside the target and renames it over the target on commit().
// Destroyed without commit(), it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& temporary_path() const { return temp_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Removes the temporary files (".partial-<pid>") that processes no longer running left in
// `folder` (a run killed while it wrote); a live process's are kept. Returns how many went.
int remove_stale_partial_files(const std::filesystem::path& folder);

// Checks, before any work is done, that `path` can be created: its folder exists and is
// writable. InputError naming the option otherwise.
void require_writable_output(const std::string& option, const std::filesystem::path& path);

// Convenience: the whole content in one atomic write.
void write_file_atomically(const std::filesystem::path& target, const std::string& content);

}  // namespace vibcon
