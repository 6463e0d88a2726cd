#pragma once
/// \file input_digests.hpp
/// What a run read, as digests (issue 20, defect 6): the run file, the ground-motion and
/// curve files, the plugin libraries whose names it uses. A checkpoint keeps them and `chord
/// resume` refuses to continue when any of them changed; `chord batch` keeps them beside its
/// results table and refuses to mix finished runs of other inputs with new ones.

#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace chord {

struct InputDigest {
  std::string path;    ///< absolute
  std::string digest;  ///< bytes and 64-bit FNV-1a of the contents; "missing" when unreadable

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.path, self.digest);
  }
};

/// "<bytes>:<16 hex digits>" of the file's contents, "missing" when it cannot be read.
std::string file_digest(const std::filesystem::path& path);

/// The files a run of `root` (read from `file`) reads: the run file, every `file:` of
/// analysis.curves (relative to the run file), and every plugin library that registered a
/// name in `registry`; each with its digest now, in a fixed order.
std::vector<InputDigest> run_inputs(const Value& root, const std::string& file,
                                    const Registry& registry);
/// The same files, without their digests.
std::vector<std::filesystem::path> run_input_paths(const Value& root, const std::string& file,
                                                   const Registry& registry);

/// Digests of `paths` now (absolute, sorted, without repeats).
std::vector<InputDigest> digests_of(std::vector<std::filesystem::path> paths);

/// The first input whose digest differs now, as "'PATH' changed" or "'PATH' is missing";
/// empty when every one is as recorded.
std::string changed_input(const std::vector<InputDigest>& recorded);

/// One line per input ("digest<TAB>path"), and back (an empty list on a malformed text).
std::string digests_text(const std::vector<InputDigest>& inputs);
std::vector<InputDigest> parse_digests(const std::string& text);

}  // namespace chord
