// Fuzz target: a run file read and built as `chord check` does (yaml_reader, build_model,
// read_run_settings) with the built-in plugins loaded. Bad input must end in an InputError
// (exit 2); any other exception escapes and is a finding (docs/robustness.md, "Fuzzing").

#include <chord/app/model_builder.hpp>
#include <chord/app/plugin_loader.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/app/yaml_reader.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

namespace {

struct BuiltIns {
  chord::PluginLibraries libraries;  // outlives the registry
  chord::Registry registry;
  BuiltIns() { libraries.load_folder(chord::PluginLibraries::builtin_folder(), registry); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static BuiltIns built_ins;
  // A name in configs/dynamic, so that the seeds' ground-motion files resolve.
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const chord::Value root = chord::read_yaml_text(text, CHORD_FUZZ_RUN_FILE_NAME);
    const chord::Model model = chord::build_model(root, built_ins.registry);
    chord::read_run_settings(root, model, built_ins.registry);
  } catch (const chord::InputError&) {
  }
  return 0;
}
