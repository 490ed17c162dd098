#include "coupling/Waveform.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>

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

const std::vector<Waveform::Term>& Waveform::stencil(double s) const {
  // Two instants closer than this are the same (preCICE compares times to 1e-14 as well).
  constexpr double sameInstant = 1e-14;
  terms_.clear();
  const int n = sampleCount();
  const int degree = usedDegree();
  if (degree == 0) { // the sample at or after s
    int i = 0;
    while (i < n - 1 && times_[i] < s - sameInstant)
      ++i;
    terms_.push_back({i, 1.0});
    return terms_;
  }
  if (s <= times_.front() || s >= times_.back()) {
    terms_.push_back({s <= times_.front() ? 0 : n - 1, 1.0});
    return terms_;
  }
  const int right =
      static_cast<int>(std::upper_bound(times_.begin(), times_.end(), s) - times_.begin());
  const int left = right - 1;
  if (std::abs(s - times_[left]) <= sameInstant) { // at a sample (most reads): its values
    terms_.push_back({left, 1.0});
    return terms_;
  }
  if (degree == 1) {
    const double weight = (s - times_[left]) / (times_[right] - times_[left]);
    terms_.push_back({left, 1.0 - weight});
    terms_.push_back({right, weight});
    return terms_;
  }
  if (!spline_.fits(times_, degree))
    spline_.reset(times_, degree);
  spline_.weights(s, splineWeights_);
  for (int i = 0; i < n; ++i)
    if (splineWeights_[i] != 0.0)
      terms_.push_back({i, splineWeights_[i]});
  return terms_;
}

void Waveform::sample(double s, std::span<double> out) const {
  const std::vector<Term>& terms = stencil(s);
  auto first = values(terms.front().sample);
  if (terms.size() == 1) { // at a sample: a plain copy
    std::copy(first.begin(), first.end(), out.begin());
    return;
  }
  for (int i = 0; i < valueCount_; ++i)
    out[i] = terms.front().weight * first[i];
  for (std::size_t t = 1; t < terms.size(); ++t) {
    const double* x = values(terms[t].sample).data();
    const double weight = terms[t].weight;
    for (int i = 0; i < valueCount_; ++i)
      out[i] += weight * x[i];
  }
}

void Waveform::sample(double s, std::span<const int> ids, int components,
                      std::span<double> out) const {
  const std::vector<Term>& terms = stencil(s);
  const double* first = values(terms.front().sample).data();
  std::size_t k = 0;
  if (terms.size() == 1) { // at a sample: a gather without arithmetic
    for (int id : ids)
      for (int c = 0; c < components; ++c, ++k)
        out[k] = first[static_cast<std::size_t>(id) * components + c];
    return;
  }
  for (int id : ids)
    for (int c = 0; c < components; ++c, ++k) {
      const std::size_t i = static_cast<std::size_t>(id) * components + c;
      double value = 0.0;
      for (const Term& t : terms)
        value += t.weight * values(t.sample)[i];
      out[k] = value;
    }
}

} // namespace tether::coupling
