#include <fcntl.h>
#include <sys/uio.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chord/app/output_file.hpp>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace chord {

std::string write_failure(const std::filesystem::path& path, int err) {
  return "cannot write '" + path.string() + "': " + std::strerror(err);
}

OutputFile::OutputFile(const std::filesystem::path& path, Mode mode)
    : OutputFile(path.string(), mode) {}

OutputFile::OutputFile(std::string path, Mode mode) : path_(std::move(path)) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::append ? O_APPEND : O_TRUNC);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) throw OutputError(write_failure(path_, errno));
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(const std::string& bytes) {
  if (fd_ < 0) throw OutputError(write_failure(path_, EBADF));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(write_failure(path_, n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::write(std::initializer_list<std::string_view> parts) {
  if (fd_ < 0) throw OutputError(write_failure(path_, EBADF));
  // A few parts (every caller's) need no allocation.
  constexpr std::size_t kFew = 8;
  std::array<iovec, kFew> few{};
  std::vector<iovec> many(parts.size() > kFew ? parts.size() : 0);
  iovec* const pieces = parts.size() > kFew ? many.data() : few.data();
  std::size_t count = 0;
  for (std::string_view p : parts)
    if (!p.empty()) pieces[count++] = iovec{const_cast<char*>(p.data()), p.size()};
  std::size_t first = 0;
  while (first < count) {
    const ssize_t n = ::writev(fd_, pieces + first, static_cast<int>(count - first));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(write_failure(path_, n < 0 ? errno : ENOSPC));
    // A short write: drop what went, go on from the rest.
    auto done = static_cast<std::size_t>(n);
    while (first < count && done >= pieces[first].iov_len) done -= pieces[first++].iov_len;
    if (first < count) {
      pieces[first].iov_base = static_cast<char*>(pieces[first].iov_base) + done;
      pieces[first].iov_len -= done;
    }
  }
}

void OutputFile::write_at(std::uint64_t offset, std::string_view bytes) {
  if (fd_ < 0) throw OutputError(write_failure(path_, EBADF));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n =
        ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(write_failure(path_, n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::close(bool sync) {
  if (fd_ < 0) return;
  const int fd = std::exchange(fd_, -1);
  const bool synced = !sync || ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a pipe
  const int err = errno;
  if (::close(fd) != 0 && synced) throw OutputError(write_failure(path_, errno));
  if (!synced) throw OutputError(write_failure(path_, err));
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           Durability durability) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  try {
    OutputFile out(tmp, OutputFile::Mode::truncate);
    out.write(text);
    out.close(durability == Durability::synced);
  } catch (const OutputError&) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // no half-written temporary left behind
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw OutputError(write_failure(path, err));
  }
}

void write_derived_file(const std::filesystem::path& path, std::string_view text) {
  OutputFile out(path, OutputFile::Mode::truncate);
  out.write({text});
  out.close(false);
}

}  // namespace chord
