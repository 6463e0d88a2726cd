#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chord/app/crash_guard.hpp>
#include <chord/app/results.hpp>
#include <chord/errors.hpp>
#include <memory>
#include <vector>

namespace chord {

namespace {

/// What the handler writes, made before the run (the handler allocates nothing).
struct CrashTexts {
  std::vector<std::string> elements;  ///< "element 3 (faulty_spring) of plugin 'LIB'", JSON-escaped
  std::string summary, tmp, title;
  char buffer[8192];
};

CrashTexts* texts = nullptr;  // set by the CrashGuard of the running analysis
constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
struct sigaction previous[sizeof kSignals / sizeof kSignals[0]];
// Its pages are touched only when a handler runs: not zeroed (16 page faults at every start,
// about 0.2 ms on a virtual machine; issue 23).
constexpr std::size_t kAlternateStackSize = 1 << 16;
std::unique_ptr<char[]> alternate_stack;

/// Appends `text` at `at` (bounded); async-signal-safe.
void put(char* buffer, std::size_t& at, const char* text) {
  while (*text && at + 1 < sizeof CrashTexts::buffer) buffer[at++] = *text++;
  buffer[at] = '\0';
}

void put_number(char* buffer, std::size_t& at, long n) {
  char digits[24];
  int k = 0;
  if (n < 0) n = 0;
  do {
    digits[k++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n > 0 && k < 23);
  char text[24];
  for (int i = 0; i < k; ++i) text[i] = digits[k - 1 - i];
  text[k] = '\0';
  put(buffer, at, text);
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV, a segmentation fault";
    case SIGBUS:
      return "SIGBUS, a bus error";
    case SIGFPE:
      return "SIGFPE, an arithmetic fault";
    case SIGILL:
      return "SIGILL, an illegal instruction";
    default:
      return "SIGABRT, an abort";
  }
}

extern "C" void on_crash(int signal) {
  CrashTexts* t = texts;
  if (!t) _exit(128 + signal);
  const long e = crash_guard_element;
  char* b = t->buffer;
  std::size_t at = 0;
  put(b, at, "{\n  \"status\": \"failed\",\n  \"message\": \"");
  std::size_t message = at;
  if (e >= 0 && static_cast<std::size_t>(e) < t->elements.size()) {
    put(b, at, t->elements[static_cast<std::size_t>(e)].c_str());
  } else if (e >= 0) {
    put(b, at, "an element made by subdivision (index ");
    put_number(b, at, e);
    put(b, at, ")");
  } else {
    put(b, at, "chord itself (no element was computing: a bug)");
  }
  put(b, at, " crashed (signal ");
  put_number(b, at, signal);
  put(b, at, ", ");
  put(b, at, signal_name(signal));
  put(b, at, "): the run was ended; history.csv keeps every converged step");
  const std::size_t message_end = at;
  put(b, at, "\",\n  \"title\": \"");
  put(b, at, t->title.c_str());
  put(b, at, "\"\n}\n");
  const int fd = ::open(t->tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (::write(fd, b, at) == static_cast<ssize_t>(at))
      ::rename(t->tmp.c_str(), t->summary.c_str());
    ::close(fd);
  }
  const char* prefix = e >= 0 ? "plugin error: " : "error: ";
  std::size_t length = 0;
  while (prefix[length]) ++length;
  [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, prefix, length);
  w = ::write(STDERR_FILENO, b + message, message_end - message);
  w = ::write(STDERR_FILENO, "\n", 1);
  _exit(e >= 0 ? exit_plugin : exit_internal);
}

}  // namespace

CrashGuard::CrashGuard(const Model& model, const Registry& registry,
                       const std::filesystem::path& directory, const std::string& title) {
  auto* t = new CrashTexts;
  for (const ModelElement& e : model.elements()) {
    const RegistryEntry* entry = registry.find(PluginKind::element, e.type);
    std::string text = "element " + std::to_string(e.id) + " (" + e.type + ")";
    if (entry && !entry->library.empty()) text += " of plugin '" + entry->library + "'";
    t->elements.push_back(json_escape(text));
  }
  t->summary = (directory / "summary.json").string();
  t->tmp = (directory / "summary.json.tmp").string();
  t->title = json_escape(title);
  texts = t;
  // Its own stack, so that a stack overflow can be reported too.
  if (!alternate_stack)
    alternate_stack = std::make_unique_for_overwrite<char[]>(kAlternateStackSize);
  stack_t stack{};
  stack.ss_sp = alternate_stack.get();
  stack.ss_size = kAlternateStackSize;
  ::sigaltstack(&stack, nullptr);
  struct sigaction action {};
  action.sa_handler = on_crash;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i)
    ::sigaction(kSignals[i], &action, &previous[i]);
}

CrashGuard::~CrashGuard() {
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i)
    ::sigaction(kSignals[i], &previous[i], nullptr);
  delete texts;
  texts = nullptr;
}

}  // namespace chord
