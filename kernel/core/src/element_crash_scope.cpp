#include <chord/core/element_crash_scope.hpp>

namespace chord {

thread_local long crash_guard_element = -1;

}  // namespace chord
