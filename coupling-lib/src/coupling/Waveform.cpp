#include "coupling/Waveform.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <atomic>

namespace tether::coupling {

std::uint64_t Waveform::freshId() {
  static std::atomic<std::uint64_t> next{1}; // participants may run in threads of one process
  return next.fetch_add(1, std::memory_order_relaxed);
}

void Waveform::resize(int valueCount) {
  valueCount_ = valueCount;
  times_.assign(1, 0.0);
  samples_.clear();
  spare_.clear();
  samples_.emplace_back(valueCount, 0.0);
  ids_.assign(1, freshId());
}

void Waveform::keepStartOnly() {
  times_.resize(1);
  ids_.resize(1);
  while (samples_.size() > 1) {
    spare_.push_back(std::move(samples_.back()));
    samples_.pop_back();
  }
}

void Waveform::setConstant(std::span<const double> values) {
  keepStartOnly();
  samples_.front().assign(values.begin(), values.end());
  ids_.front() = freshId();
}

std::span<double> Waveform::appendSlot(double s) {
  // Two samples closer than this are the same instant (round-off in summed step sizes).
  constexpr double sameInstant = 1e-12;
  if (s <= times_.back() + sameInstant && times_.size() > 1)
    return last();
  times_.push_back(s);
  ids_.push_back(freshId());
  if (spare_.empty()) {
    samples_.emplace_back(valueCount_);
  } else {
    samples_.push_back(std::move(spare_.back()));
    spare_.pop_back();
    samples_.back().resize(valueCount_);
  }
  return last();
}

void Waveform::append(double s, std::span<const double> values) {
  if (values.size() != static_cast<std::size_t>(valueCount_))
    throw Error("internal: waveform sample of the wrong size");
  const std::span<double> slot = appendSlot(s);
  std::copy(values.begin(), values.end(), slot.begin());
}

void Waveform::moveToNextWindow() {
  if (times_.size() > 1) {
    std::swap(samples_.front(), samples_.back());
    std::swap(ids_.front(), ids_.back());
  }
  keepStartOnly();
}

namespace {
// The two samples bracketing s and the weight of the right one.
struct Bracket {
  int left, right;
  double weight;
};
Bracket bracket(const std::vector<double>& times, double s) {
  const int n = static_cast<int>(times.size());
  if (n == 1 || s <= times.front())
    return {0, 0, 0.0};
  if (s >= times.back())
    return {n - 1, n - 1, 0.0};
  const int right =
      static_cast<int>(std::upper_bound(times.begin(), times.end(), s) - times.begin());
  const int left = right - 1;
  return {left, right, (s - times[left]) / (times[right] - times[left])};
}
} // namespace

void Waveform::sample(double s, std::span<double> out) const {
  const Bracket b = bracket(times_, s);
  auto left = values(b.left);
  if (b.weight == 0.0) { // at a sample (a window end, most reads): a plain copy
    std::copy(left.begin(), left.end(), out.begin());
    return;
  }
  auto right = values(b.right);
  for (int i = 0; i < valueCount_; ++i)
    out[i] = (1.0 - b.weight) * left[i] + b.weight * right[i];
}

void Waveform::sample(double s, std::span<const int> ids, int components,
                      std::span<double> out) const {
  const Bracket b = bracket(times_, s);
  const double* left = values(b.left).data();
  const double* right = values(b.right).data();
  std::size_t k = 0;
  if (b.weight == 0.0) { // at a sample: a gather without arithmetic
    for (int id : ids)
      for (int c = 0; c < components; ++c, ++k)
        out[k] = left[static_cast<std::size_t>(id) * components + c];
    return;
  }
  for (int id : ids)
    for (int c = 0; c < components; ++c, ++k) {
      const std::size_t i = static_cast<std::size_t>(id) * components + c;
      out[k] = (1.0 - b.weight) * left[i] + b.weight * right[i];
    }
}

} // namespace tether::coupling
