// File input and atomic file output.
#include "core/text_file.hpp"

#include <cerrno>
#include <csignal>
#include <sstream>
#include <stdexcept>
#include <fcntl.h>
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

namespace {

// The temporary name adds ".partial-<pid>" to the file name; with it the name must still fit.
constexpr std::size_t max_output_name = 255 - 20;

// The target of an atomic write is absent or a regular file: the rename would replace a
// symbolic link, a FIFO or a device (as root, /dev/full) with a plain file.
void require_replaceable(const std::string& what, const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);
  if (ec || st.type() == std::filesystem::file_type::not_found || st.type() == std::filesystem::file_type::regular)
    return;
  throw InputError(what + path.string() + ": exists and is not a regular file (a link, a device, a pipe or a folder); "
                   "give a new file name");
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  require_replaceable("", target_);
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

int remove_stale_partial_files(const std::filesystem::path& folder) {
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".partial-");
    if (at == std::string::npos || !entry.is_regular_file(ec)) continue;
    const std::string digits = name.substr(at + 9);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    // ESRCH: no such process. Anything else (alive, or not ours to signal) keeps the file.
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH && std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

void require_writable_output(const std::string& option, const std::filesystem::path& path) {
  std::error_code ec;
  if (path.empty()) throw InputError(option + " = \"\": must name a file");
  if (path.filename().string().size() > max_output_name)
    throw InputError(option + " = " + path.string() + ": the file name is longer than " +
                     std::to_string(max_output_name) + " characters");
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(option + " = " + path.string() + ": folder " + dir.string() +
                     " does not exist");
  // A file made and removed, not access(): root passes access() on folders no file can be
  // made in (/proc, a read-only mount).
  const std::filesystem::path probe = dir / (".vibcon-write-test-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw InputError(option + " = " + path.string() + ": folder " + dir.string() +
                     " is not writable");
  ::close(fd);
  ::unlink(probe.c_str());
  if (std::filesystem::is_directory(path, ec))
    throw InputError(option + " = " + path.string() + ": is a folder, not a file");
  require_replaceable(option + " = ", path);
}

void write_file_atomically(const std::filesystem::path& target, const std::string& content) {
  AtomicFile f(target);
  f.stream() << content;
  f.commit();
}

}  // namespace vibcon
