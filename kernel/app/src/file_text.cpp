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
  // Its size now, and one byte more: a read that fills it means the file grew (read on).
  const auto size =
      ::fstat(fd, &st) == 0 && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
  text.resize(size + 1);
  std::size_t done = 0;
  bool ok = true;
  while (true) {
    if (done == text.size()) text.resize(2 * text.size() + 4096);
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) ok = false;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (!ok) return std::nullopt;
  text.resize(done);
  return text;
}

}  // namespace chord
