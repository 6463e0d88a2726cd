#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chord/app/progress.hpp>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace chord {
namespace {

constexpr double kBarInterval = 0.1;   // s between bar redraws
constexpr double kLineInterval = 5.0;  // s between plain lines
constexpr int kBarWidth = 20;

/// 0:07, 12:34, 1:02:03
std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  std::ostringstream os;
  if (s >= 3600)
    os << s / 3600 << ':' << std::setw(2) << std::setfill('0') << (s / 60) % 60;
  else
    os << s / 60;
  os << ':' << std::setw(2) << std::setfill('0') << s % 60;
  return os.str();
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::ostream& out, Mode mode)
    : out_(out), mode_(mode), start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  winsize size{};
  if (mode_ == Mode::bar && ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0) columns_ = size.ws_col;
}

ProgressDisplay::Mode ProgressDisplay::mode_for_stdout(bool quiet) {
  if (quiet) return Mode::off;
  return ::isatty(STDOUT_FILENO) ? Mode::bar : Mode::lines;
}

std::string ProgressDisplay::describe(const ProgressState& s, double elapsed, bool with_bar) const {
  const bool known = s.fraction >= 0.0;
  const double f = std::clamp(s.fraction, 0.0, 1.0);
  std::ostringstream os;
  const char* sep = with_bar ? "  " : ", ";
  if (with_bar) {
    std::string bar(static_cast<std::size_t>(kBarWidth), '.');
    if (known) {
      bar.replace(0, static_cast<std::size_t>(std::lround(f * kBarWidth)),
                  static_cast<std::size_t>(std::lround(f * kBarWidth)), '#');
    } else {  // a run of unknown length: a block that moves with the steps
      for (long k = 0; k < 3; ++k) bar[static_cast<std::size_t>((s.steps + k) % kBarWidth)] = '#';
    }
    os << '[' << bar << "] ";
  } else {
    os << "progress: ";
  }
  // What matters most first: a narrow terminal cuts the end of the line.
  if (known) os << std::setw(3) << std::lround(100.0 * f) << '%' << sep;
  os << clock(elapsed) << " elapsed";
  if (known && f > 0.0 && f < 1.0) os << sep << clock(elapsed * (1.0 - f) / f) << " left";
  os << sep << "step " << s.steps << sep;
  if (s.has_load_factor)
    os << "load factor " << std::setprecision(5) << s.load_factor;
  else
    os << "time " << std::setprecision(5) << s.time;
  os << sep << "iterations " << s.iterations << sep << "reductions " << s.step_reductions << sep
     << "new elements " << s.elements_created;
  return os.str();
}

void ProgressDisplay::draw() {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  last_draw_ = now;
  pending_ = false;
  if (mode_ == Mode::bar) {
    std::string text = describe(state_, elapsed, true);
    // A bar longer than the terminal would wrap, and '\r' would then not reach its start.
    if (columns_ > 1 && text.size() >= columns_) text.resize(columns_ - 1);
    out_ << '\r' << text << "\033[K" << std::flush;
    visible_ = true;
  } else if (mode_ == Mode::lines) {
    out_ << describe(state_, elapsed, false) << '\n' << std::flush;
  }
}

void ProgressDisplay::update(const ProgressState& state) {
  if (mode_ == Mode::off) return;
  state_ = state;
  const bool first = !any_;
  any_ = true;
  pending_ = true;
  const double since =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_draw_).count();
  if (first || since >= (mode_ == Mode::bar ? kBarInterval : kLineInterval)) draw();
}

void ProgressDisplay::interrupt() {
  if (mode_ == Mode::bar && visible_) {
    out_ << "\r\033[K" << std::flush;
    visible_ = false;
  }
}

void ProgressDisplay::resume() {
  if (mode_ == Mode::bar && any_ && !visible_) draw();
}

void ProgressDisplay::finish(bool completed) {
  if (mode_ == Mode::off || !any_) return;
  if (completed) {
    state_.fraction = 1.0;
    pending_ = true;
  }
  if (mode_ == Mode::bar) {
    draw();
    out_ << '\n' << std::flush;
    visible_ = false;
  } else if (pending_) {
    draw();
  }
  any_ = false;
}

}  // namespace chord
