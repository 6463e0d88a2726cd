#pragma once
/// \file file_text.hpp
/// A whole file read into memory in one go (open, its size, one read): the plugin index at
/// start-up, the run file a checkpoint compares, a checkpoint, a batch's records, and what the
/// plots and the run report read back from a results folder (history.csv, a .vtu,
/// progress.log). A stream would allocate its own buffer and read it in pieces, each piece a
/// system call.

#include <filesystem>
#include <optional>
#include <string>

namespace chord {

/// The bytes of `path`; nullopt when it cannot be opened or read.
std::optional<std::string> file_text(const std::filesystem::path& path);

}  // namespace chord
