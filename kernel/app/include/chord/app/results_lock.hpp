#pragma once
/// \file results_lock.hpp
/// One chord process per results folder (issue 20, defect 3): `chord run`, `chord resume` and
/// `chord batch` hold an exclusive lock (flock) on FOLDER/.chord.lock for their whole run; the
/// operating system releases it when the process ends, however it ends. A second process on
/// the same folder stops at once (exit 2) instead of interleaving its rows with the first's.

#include <filesystem>

namespace chord {

class ResultsLock {
 public:
  /// Lock `directory` (created first when `create`); throws OutputFolderError when the
  /// folder cannot be created or locked, or another process holds the lock (its pid named).
  explicit ResultsLock(const std::filesystem::path& directory, bool create = true);
  ~ResultsLock();
  ResultsLock(const ResultsLock&) = delete;
  ResultsLock& operator=(const ResultsLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace chord
