// File input and atomic file output.
#include "core/text_file.hpp"

#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "core/input_error.hpp"

namespace vibcon {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot read the file (missing or not a regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  temp_ = target_;
  temp_ += ".partial-" + std::to_string(::getpid());
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + temp_.string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + temp_.string());
  out_.close();
  std::filesystem::rename(temp_, target_);
  committed_ = true;
}

void require_writable_output(const std::string& option, const std::filesystem::path& path) {
  std::error_code ec;
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(option + " = " + path.string() + ": folder " + dir.string() +
                     " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(option + " = " + path.string() + ": folder " + dir.string() +
                     " is not writable");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(option + " = " + path.string() + ": is a folder, not a file");
}

void write_file_atomically(const std::filesystem::path& target, const std::string& content) {
  AtomicFile f(target);
  f.stream() << content;
  f.commit();
}

}  // namespace vibcon
