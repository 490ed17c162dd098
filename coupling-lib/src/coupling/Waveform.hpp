#pragma once
// Samples of one data field over the current time window, at normalised window times
// s in [0, 1] (s = (t - windowStart) / windowSize), interpolated in between as preCICE v3 does
// for the data's waveform degree: 0 takes the sample at or after s, 1 interpolates linearly,
// 2 and more through a B-spline of that degree (BSplineWeights); with fewer samples than the
// degree needs, the highest degree they allow. Each sample owns its buffer, so starting the next
// window swaps buffers instead of copying, and a receive can write straight into a new sample;
// dropped buffers are kept for reuse, so a steady run allocates nothing.
#include "coupling/BSplineWeights.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace tether::coupling {

class Waveform {
public:
  explicit Waveform(int valueCount = 0) { resize(valueCount); }

  void resize(int valueCount);
  /// The interpolation degree (preCICE's waveform-degree, 0 or more); 1 unless set.
  void setDegree(int degree) { degree_ = degree; }
  int valueCount() const { return valueCount_; }
  int sampleCount() const { return static_cast<int>(times_.size()); }
  double time(int sample) const { return times_[sample]; }
  /// Writable values of a sample: they are taken to change (the sample gets a new id()).
  std::span<double> values(int sample) {
    ids_[sample] = freshId();
    return samples_[sample];
  }
  std::span<const double> values(int sample) const { return samples_[sample]; }
  /// Identifies a sample's content: a new id whenever it may have been written, the same one
  /// when only moved (moveToNextWindow takes the last sample's id to the start), so a mapping can
  /// tell a start sample it has already mapped as the previous window's end.
  std::uint64_t id(int sample) const { return ids_[sample]; }
  std::span<double> last() { return values(sampleCount() - 1); }
  std::span<const double> last() const { return values(sampleCount() - 1); }

  /// Keeps only the sample at s = 0 (the window start).
  void keepStartOnly();
  /// Makes the waveform the constant `values` (one sample at s = 0).
  void setConstant(std::span<const double> values);
  /// Appends a sample; s must exceed the last sample's time (a repeated s overwrites it).
  void append(double s, std::span<const double> values);
  /// Where append(s, ...) would store its values, for the caller to fill.
  std::span<double> appendSlot(double s);
  /// Starts the next window: the last sample becomes the start sample.
  void moveToNextWindow();

  /// The interpolated values at s (constant beyond the last sample).
  void sample(double s, std::span<double> out) const;
  /// Same, only for the vertices `ids` (each `components` values) — readData's gather.
  void sample(double s, std::span<const int> ids, int components, std::span<double> out) const;

private:
  static std::uint64_t freshId();
  /// The degree the samples allow: at most one less than their number.
  int usedDegree() const { return std::min(degree_, sampleCount() - 1); }
  /// The samples and weights whose sum is the value at s (in terms_).
  struct Term {
    int sample;
    double weight;
  };
  const std::vector<Term>& stencil(double s) const;

  int valueCount_ = 0;
  int degree_ = 1;
  mutable BSplineWeights spline_; // refitted when the sample times change
  mutable std::vector<double> splineWeights_;
  mutable std::vector<Term> terms_;
  std::vector<std::uint64_t> ids_; // per sample
  std::vector<double> times_;
  std::vector<std::vector<double>> samples_;
  std::vector<std::vector<double>> spare_; // buffers of dropped samples, for reuse
};

} // namespace tether::coupling
