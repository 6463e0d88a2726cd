#include <algorithm>
#include <array>
#include <chord/app/plot_thinning.hpp>
#include <cmath>

namespace chord {

CurveThinner::CurveThinner(long rows, long points)
    : per_bucket_(std::max(1L, (4 * std::max(rows, 1L) + points - 1) / std::max(points, 4L))) {
  // Buckets of one row keep every point: then the points themselves are kept (16 bytes a
  // row, not a bucket of 96: a picture of a short run costs no page of memory more).
  if (per_bucket_ == 1)
    all_.reserve(static_cast<std::size_t>(std::max(rows, 1L)));
  else
    buckets_.resize(static_cast<std::size_t>(std::max(rows, 1L) / per_bucket_ + 1));
}

void CurveThinner::add(long row, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y) || row < 0) return;
  if (per_bucket_ == 1) {
    all_.emplace_back(x, y);
    return;
  }
  const Kept k{row, x, y};
  if (first_.row < 0) first_ = k;
  last_ = k;
  const auto b = static_cast<std::size_t>(row / per_bucket_);
  if (b >= buckets_.size()) buckets_.resize(b + 1);
  Bucket& bucket = buckets_[b];
  if (bucket.min_x.row < 0 || x < bucket.min_x.x) bucket.min_x = k;
  if (bucket.max_x.row < 0 || x > bucket.max_x.x) bucket.max_x = k;
  if (bucket.min_y.row < 0 || y < bucket.min_y.y) bucket.min_y = k;
  if (bucket.max_y.row < 0 || y > bucket.max_y.y) bucket.max_y = k;
}

std::vector<std::pair<double, double>> CurveThinner::points() const {
  if (per_bucket_ == 1) return all_;
  // Buckets hold consecutive rows in order: sorting the (at most 4) kept points of each one
  // sorts them all; first_ comes before and last_ after every bucket.
  std::vector<std::pair<double, double>> out;
  out.reserve(4 * buckets_.size() + 2);
  long previous = -1;
  const auto keep = [&](const Kept& k) {
    if (k.row < 0 || k.row == previous) return;
    out.emplace_back(k.x, k.y);
    previous = k.row;
  };
  keep(first_);
  for (const Bucket& b : buckets_) {
    std::array<Kept, 4> kept{b.min_x, b.max_x, b.min_y, b.max_y};
    std::sort(kept.begin(), kept.end(), [](const Kept& p, const Kept& q) { return p.row < q.row; });
    for (const Kept& k : kept)
      if (k.row > previous) keep(k);
  }
  if (last_.row > previous) keep(last_);
  return out;
}

}  // namespace chord
