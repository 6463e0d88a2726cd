#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chord/app/checkpoint.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/output_file.hpp>
#include <chord/version.hpp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace chord {
namespace {

constexpr char kMagic[8] = {'C', 'H', 'O', 'R', 'D', 'C', 'K', 'P'};
constexpr std::uint32_t kFormat = 7;  // 2: the increment loop's layout, the ABI tag as text;
                                      // 3: the input digests; 4: member-load scales;
                                      // 5: the phases cut short; 6: the refinement
                                      // journal's critical modes (limit-load goal); 7: the
                                      // ParaView series' thinning state

/// FNV-1a, 64 bits: catches a truncated or damaged file.
std::uint64_t checksum(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

void write_all(int fd, const std::string& bytes, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(write_failure(path, n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& directory) {
  return directory / "checkpoint.bin";
}

void write_checkpoint(const std::filesystem::path& directory, const Checkpoint& checkpoint) {
  StateWriter content;
  content(kFormat, std::string(CHORD_ABI_TAG), checkpoint.header, checkpoint.results,
          checkpoint.body);
  std::string bytes(kMagic, sizeof kMagic);
  bytes += content.data();
  StateWriter tail;
  tail(checksum(bytes));
  bytes += tail.data();

  const std::filesystem::path path = checkpoint_path(directory);
  const std::filesystem::path tmp = directory / "checkpoint.bin.tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(write_failure(tmp, errno));
  try {
    write_all(fd, bytes, tmp);
    if (::fsync(fd) != 0) throw OutputError(write_failure(tmp, errno));
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic on POSIX file systems
  if (ec) throw OutputError("cannot rename '" + tmp.string() + "': " + ec.message());
  const int dir = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {  // the rename itself to disk
    ::fsync(dir);
    ::close(dir);
  }
}

void discard_checkpoint(const std::filesystem::path& directory) {
  for (const std::filesystem::path& file :
       {checkpoint_path(directory), directory / "checkpoint.bin.tmp"}) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
    if (ec)
      throw OutputFolderError("cannot remove the earlier run's checkpoint '" + file.string() +
                              "': " + ec.message());
  }
}

Checkpoint read_checkpoint(const std::filesystem::path& directory) {
  const std::filesystem::path path = checkpoint_path(directory);
  const std::optional<std::string> read = file_text(path);
  if (!read)
    throw CheckpointError("no checkpoint in '" + directory.string() +
                          "' (the run was started without --checkpoint-every, or it finished)");
  const std::string& bytes = *read;
  const std::string what = "checkpoint '" + path.string() + "'";
  if (bytes.size() < sizeof kMagic + 8 ||
      bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw CheckpointError(what + ": not a chord checkpoint");
  const std::string signed_part = bytes.substr(0, bytes.size() - 8);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != checksum(signed_part)) throw CheckpointError(what + ": damaged (checksum)");
  const std::string content = signed_part.substr(sizeof kMagic);
  StateReader reader(content, what);
  std::uint32_t format = 0;
  std::string abi;
  reader(format);
  if (format != kFormat)
    reader.fail("format " + std::to_string(format) + ", this chord reads " +
                std::to_string(kFormat));
  reader(abi);
  if (abi != CHORD_ABI_TAG)
    reader.fail("written by a chord build of another ABI (" + abi + "; this one: " + CHORD_ABI_TAG +
                ")");
  Checkpoint checkpoint;
  reader(checkpoint.header, checkpoint.results, checkpoint.body);
  reader.expect_end();
  return checkpoint;
}

void Checkpoints::write(long step, ResultsCheckpoint results, std::string body) {
  Checkpoint checkpoint;
  checkpoint.results = std::move(results);
  checkpoint.header = header_;
  checkpoint.header.step = step;
  checkpoint.body = std::move(body);
  write_checkpoint(directory_, checkpoint);
}

void Checkpoints::remove() const {
  if (!enabled() && !resume_) return;
  std::error_code ec;
  std::filesystem::remove(checkpoint_path(directory_), ec);
}

}  // namespace chord
