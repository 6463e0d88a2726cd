#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chord/app/output_file.hpp>
#include <chord/app/results_lock.hpp>
#include <cstring>
#include <string>

namespace chord {

ResultsLock::ResultsLock(const std::filesystem::path& directory, bool create) {
  std::error_code ec;
  if (create) {
    std::filesystem::create_directories(directory, ec);
    if (ec)
      throw OutputFolderError("cannot create the results folder '" + directory.string() +
                              "': " + ec.message());
  }
  const std::filesystem::path path = directory / ".chord.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputFolderError("cannot lock the results folder '" + directory.string() +
                            "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string();
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    if (err == EWOULDBLOCK)
      throw OutputFolderError("the results folder '" + directory.string() +
                              "' is in use by another chord process" +
                              (pid.empty() ? std::string() : " (pid " + pid + ")") +
                              ": wait for it to end, or give another folder");
    throw OutputFolderError("cannot lock the results folder '" + directory.string() +
                            "': " + std::strerror(err));
  }
  // Who holds it, for the message of a second process (best effort: the lock is the flock).
  // Written over the last holder's pid, then cut to its length: the file keeps its block (a
  // truncation to 0 freed it, and on a file system mounted with online discard each freed
  // block is a discard request the process waits for: about 0.1 ms here; issue 23).
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::pwrite(fd_, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size())) {
    [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(me.size()));
  }
}

ResultsLock::~ResultsLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace chord
