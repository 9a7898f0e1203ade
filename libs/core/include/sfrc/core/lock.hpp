#pragma once
// An exclusive lock on a path for the life of a process's work on it (flock on a lock file
// beside it): a second process that wants the same output refuses at once instead of sharing its
// work folder. The lock file is removed on release; a lock taken on a file that another
// process removed meanwhile is taken again, so two processes never hold "the" lock at once.
// A killed process's lock goes with it (the kernel releases flock locks).
#include <optional>
#include <string>

namespace sfrc {

class FileLock {
 public:
  // The lock on `lock_path`, or nothing when another process holds it.
  static std::optional<FileLock> try_lock(const std::string& lock_path);
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&&) = delete;
  FileLock(const FileLock&) = delete;
  ~FileLock();
  const std::string& path() const { return path_; }

 private:
  FileLock(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

// The lock file of an output: "<dir>/.<name>.lock".
std::string lock_path_of(const std::string& output);

}  // namespace sfrc
