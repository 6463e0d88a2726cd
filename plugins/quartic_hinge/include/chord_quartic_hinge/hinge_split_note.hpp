#pragma once
/// \file hinge_split_note.hpp
/// The progress-log note of a plastic-hinge quartic split where a section inside the span is
/// plastic (thesis 3.4.1.1, eq. 3.49–3.50), shared by the 2D and 3D elements.

#include <cstdio>
#include <string>

namespace chord::quartic_hinge {

/// "plastic inside the span (phi = …) at … of the length from end 1 (eq. 3.49-3.50…)":
/// `phi` the interaction value there (eq. 3.50), `fraction` its distance from end 1 over the
/// length, `sampling` how the span was searched, appended to the equations (", 9 abscissas"
/// in 3D; "" in 2D, which searches the polynomial's maximum).
inline std::string plastic_split_note(double phi, double fraction, const char* sampling) {
  char line[200];
  std::snprintf(line, sizeof line,
                "plastic inside the span (phi = %.4f) at %.4g of the length from end 1 (eq. "
                "3.49-3.50%s)",
                phi, fraction, sampling);
  return line;
}

}  // namespace chord::quartic_hinge
