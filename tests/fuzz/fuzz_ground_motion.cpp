// Fuzz target: the ground-motion readers (PEER AT2 and two-column records, kernel/src/curve.cpp).
// Bad input must end in an InputError (exit 2); anything else is a finding.

#include <chord/app/record_files.hpp>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool at2 : {true, false}) {
    std::istringstream in(text);
    try {
      const chord::Curve curve = at2 ? chord::read_peer_at2(in, "fuzz.AT2", 9.81)
                                     : chord::read_two_column(in, "fuzz.txt", 1.0);
      static_cast<void>(curve.value(1.0));
    } catch (const chord::InputError&) {
    }
  }
  return 0;
}
