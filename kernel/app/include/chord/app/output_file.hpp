#pragma once
/// \file output_file.hpp
/// Result files written with every write checked (issue 20, defect 1): a full disk, a file
/// size limit or a folder that vanished ends the run with the file and the operating system's
/// reason, never a truncated file under status "completed".

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace chord {

/// Exit code of a run whose results could not be written (disk full, file too large, folder
/// removed during the run); an unusable output folder given at the start is bad input (2).
constexpr int exit_output_failed = 5;

/// A result file could not be written: "cannot write 'PATH': OS reason".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The output folder given by the user (run file or --out) cannot be created or written in
/// at the start of a run: bad input (exit 2), with the path and the reason.
class OutputFolderError : public OutputError {
 public:
  using OutputError::OutputError;
};

/// "cannot write 'PATH': strerror(err)"
std::string write_failure(const std::filesystem::path& path, int err);

/// An output file written through a file descriptor: every write() checked, each call
/// written through to the kernel at once (no user-space buffer), so that what a killed run
/// leaves is every complete line it wrote.
class OutputFile {
 public:
  enum class Mode { truncate, append };
  OutputFile() = default;
  /// Throws OutputError when the file cannot be opened.
  OutputFile(const std::filesystem::path& path, Mode mode);
  /// The same for a path given as text (no std::filesystem::path made: a series of files).
  OutputFile(std::string path, Mode mode);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  /// All of `bytes`, or OutputError naming the file and the reason.
  void write(const std::string& bytes);
  /// The parts one after the other, in one system call when it can.
  void write(std::initializer_list<std::string_view> parts);
  /// All of `bytes` at byte `offset` of the file (one pwrite when it can; the file position
  /// does not move), or OutputError naming the file and the reason.
  void write_at(std::uint64_t offset, std::string_view bytes);
  /// Flush to the disk (fsync; not when `sync` is false) and close; OutputError when that
  /// fails.
  void close(bool sync = true);

 private:
  std::string path_;
  int fd_ = -1;
};

/// Whether a file is flushed to the disk before it replaces the old one: the results are
/// (summary.json, checkpoints); what can be drawn again from them is not (plots, report.md:
/// an fsync costs about 0.2 ms of CPU here, more than writing such a file).
enum class Durability { synced, unsynced };

/// Write `text` to `path` atomically: a temporary file beside it, every write checked,
/// then renamed over `path` (OutputError naming the file on any failure).
void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           Durability durability = Durability::synced);

/// Write `text` over `path` in place, unsynced (OutputError naming the file on any failure):
/// for what is drawn again from the results (plots, report.md), where a temporary and its
/// rename (about 20 µs here, as much as writing the file) buy nothing — an interrupted
/// write leaves a partial picture that `chord plot` draws again.
void write_derived_file(const std::filesystem::path& path, std::string_view text);

}  // namespace chord
