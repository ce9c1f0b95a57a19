// An exclusive lock on a run's folder for as long as this process runs in it (flock on
// <folder>/run.lock): a second process aiming at the same folder is told so instead of writing
// the same files at once. The kernel releases it when the holder dies, so a killed run leaves
// no stale lock behind.
#pragma once
#include <filesystem>

namespace vibcon {

inline constexpr const char* folder_lock_file = "run.lock";

class FolderLock {
 public:
  // Creates the folder if needed and tries the lock without waiting; std::runtime_error when
  // the lock file cannot be opened.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace vibcon
