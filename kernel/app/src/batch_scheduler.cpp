// The batch work queue: which run may start now (dynamic load balancing is the callers':
// they ask for a run whenever a worker is free).
#include <algorithm>
#include <chord/app/batch.hpp>
#include <cstdlib>

namespace chord {

BatchScheduler::BatchScheduler(const BatchPlan& plan, std::vector<std::optional<RunRecord>> earlier)
    : plan_(plan), earlier_(std::move(earlier)), records_(plan.runs.size()) {
  earlier_.resize(plan.runs.size());
  if (plan.stop.active) {
    units_ = plan.chains;
  } else {
    for (std::size_t i = 0; i < plan.runs.size(); ++i) units_.push_back({static_cast<int>(i)});
  }
  position_.assign(units_.size(), 0);
  busy_.assign(units_.size(), false);
  for (std::size_t u = 0; u < units_.size(); ++u) settle(u);
}

bool BatchScheduler::collapsed(const RunRecord& r) const {
  const StopRule& s = plan_.stop;
  if (!s.active) return false;
  if (std::find(s.on_status.begin(), s.on_status.end(), r.status) != s.on_status.end()) return true;
  if (s.output < 0 || static_cast<std::size_t>(s.output) >= r.outputs.size()) return false;
  const std::string& text = r.outputs[static_cast<std::size_t>(s.output)];
  return !text.empty() && std::strtod(text.c_str(), nullptr) > s.above;
}

// Take what an earlier batch finished, and skip a ladder's levels above a collapse.
void BatchScheduler::settle(std::size_t u) {
  std::vector<int>& unit = units_[u];
  while (!busy_[u] && position_[u] < unit.size()) {
    const int run = unit[position_[u]];
    const std::size_t prev = position_[u];
    if (prev > 0 && collapsed(*records_[static_cast<std::size_t>(unit[prev - 1])])) {
      for (std::size_t k = prev; k < unit.size(); ++k) {
        RunRecord skip;
        skip.status = "skipped";
        const std::vector<std::string>& at =
            plan_.runs[static_cast<std::size_t>(unit[prev - 1])].columns;
        skip.message = "the ladder stopped: collapse at intensity " + at[at.size() - 2];
        skip.outputs.assign(plan_.outputs.size(), "");
        records_[static_cast<std::size_t>(unit[k])] = std::move(skip);
        ++skipped_;
      }
      position_[u] = unit.size();
      return;
    }
    if (!earlier_[static_cast<std::size_t>(run)]) return;
    records_[static_cast<std::size_t>(run)] = std::move(*earlier_[static_cast<std::size_t>(run)]);
    ++reused_;
    ++position_[u];
  }
}

std::optional<int> BatchScheduler::next() {
  for (std::size_t u = 0; u < units_.size(); ++u) {
    if (busy_[u] || position_[u] >= units_[u].size()) continue;
    busy_[u] = true;
    return units_[u][position_[u]];
  }
  return std::nullopt;
}

void BatchScheduler::done(int run, RunRecord record) {
  for (std::size_t u = 0; u < units_.size(); ++u) {
    if (!busy_[u] || units_[u][position_[u]] != run) continue;
    records_[static_cast<std::size_t>(run)] = std::move(record);
    ++executed_;
    busy_[u] = false;
    ++position_[u];
    settle(u);
    return;
  }
}

bool BatchScheduler::finished() const {
  for (std::size_t u = 0; u < units_.size(); ++u)
    if (busy_[u] || position_[u] < units_[u].size()) return false;
  return true;
}

}  // namespace chord
