#include <chord/linear_solver.hpp>
#include <sstream>

namespace chord {

namespace {

std::string singular_pivot_message(int node, int freedom, double pivot) {
  std::ostringstream out;
  out.precision(6);
  out << "zero pivot " << pivot << " at node " << node << ", freedom " << freedom
      << ": the structure is a mechanism or the tangent stiffness is singular";
  return out.str();
}

}  // namespace

// In the SDK, where it is declared: a solver plugin throws it too (libchord_solvers.so), and
// the kernel's core may be linked into the executable (start-up, issue 23).
SingularPivot::SingularPivot(int node, int freedom, double pivot)
    : std::runtime_error(singular_pivot_message(node, freedom, pivot)),
      node_(node),
      freedom_(freedom) {}

}  // namespace chord
