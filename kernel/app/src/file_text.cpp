/// \file file_text.cpp
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chord/app/file_text.hpp>

namespace chord {

std::optional<std::string> file_text(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  std::string text;
  // Its size now, and one byte more: a read that fills that means the file grew (read on);
  // one that does not is at the end (a regular file reads short only there).
  const auto size =
      ::fstat(fd, &st) == 0 && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
  text.resize(size + 1);
  std::size_t done = 0;
  bool ok = true;
  while (true) {
    if (done == text.size()) text.resize(2 * text.size() + 4096);
    const std::size_t wanted = text.size() - done;
    const ssize_t n = ::read(fd, text.data() + done, wanted);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) ok = false;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
    if (static_cast<std::size_t>(n) < wanted && S_ISREG(st.st_mode)) break;
  }
  ::close(fd);
  if (!ok) return std::nullopt;
  text.resize(done);
  return text;
}

}  // namespace chord
