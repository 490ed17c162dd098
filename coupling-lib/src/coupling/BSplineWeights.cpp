#include "coupling/BSplineWeights.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace tether::coupling {

namespace {
double normalised(double t, std::span<const double> times) {
  const double u = (t - times.front()) / (times.back() - times.front());
  return std::clamp(u, 0.0, 1.0);
}
} // namespace

bool BSplineWeights::fits(std::span<const double> times, int degree) const {
  return degree == degree_ && std::equal(times.begin(), times.end(), times_.begin(), times_.end());
}

int BSplineWeights::basis(double u, double* values) const {
  const int p = degree_;
  const int n = static_cast<int>(times_.size());
  // The knot span [knots_[k], knots_[k+1]) that holds u; the last span is closed at u = 1.
  int k = static_cast<int>(std::upper_bound(knots_.begin(), knots_.end(), u) - knots_.begin()) - 1;
  k = std::clamp(k, p, n - 1);
  std::vector<double>& left = left_;
  std::vector<double>& right = right_;
  left.resize(p + 1);
  right.resize(p + 1);
  values[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots_[k + 1 - j];
    right[j] = knots_[k + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double term = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * term;
      saved = left[j - r] * term;
    }
    values[j] = saved;
  }
  return k - p;
}

void BSplineWeights::reset(std::span<const double> times, int degree) {
  const int n = static_cast<int>(times.size());
  if (degree < 1 || degree >= n)
    throw Error("internal: a B-spline of degree " + std::to_string(degree) + " through " +
                std::to_string(n) + " samples");
  degree_ = degree;
  times_.assign(times.begin(), times.end());
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i)
    u[i] = normalised(times[i], times);
  // Clamped knots: p + 1 zeros, averages of p consecutive interior times, p + 1 ones.
  const int p = degree;
  knots_.assign(n + p + 1, 0.0);
  for (int j = 1; j < n - p; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i)
      sum += u[i];
    knots_[j + p] = sum / p;
  }
  std::fill(knots_.end() - (p + 1), knots_.end(), 1.0);

  // A^T: column i holds the basis functions at u_i (the end rows of A are exact unit rows, as
  // the spline is clamped).
  lu_.assign(static_cast<std::size_t>(n) * n, 0.0);
  std::vector<double> row(p + 1);
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      lu_[static_cast<std::size_t>(i) * n + i] = 1.0;
      continue;
    }
    const int first = basis(u[i], row.data());
    for (int j = 0; j <= p; ++j)
      lu_[static_cast<std::size_t>(first + j) * n + i] = row[j];
  }
  // LU with partial pivoting; n is the number of samples in one window (a few to some hundreds).
  pivot_.resize(n);
  for (int c = 0; c < n; ++c) {
    int best = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(lu_[r * n + c]) > std::abs(lu_[best * n + c]))
        best = r;
    pivot_[c] = best;
    if (best != c)
      for (int j = 0; j < n; ++j)
        std::swap(lu_[c * n + j], lu_[best * n + j]);
    const double diagonal = lu_[c * n + c];
    if (diagonal == 0.0)
      throw Error("internal: singular B-spline collocation matrix");
    for (int r = c + 1; r < n; ++r) {
      const double factor = lu_[r * n + c] / diagonal;
      lu_[r * n + c] = factor;
      for (int j = c + 1; j < n; ++j)
        lu_[r * n + j] -= factor * lu_[c * n + j];
    }
  }
}

void BSplineWeights::weights(double t, std::vector<double>& out) const {
  const int n = static_cast<int>(times_.size());
  out.assign(n, 0.0);
  basis_.resize(degree_ + 1);
  const int first = basis(normalised(t, times_), basis_.data());
  for (int j = 0; j <= degree_; ++j)
    out[first + j] = basis_[j];
  for (int c = 0; c < n; ++c) // forward substitution, with the row swaps of the factorisation
    std::swap(out[c], out[pivot_[c]]);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < r; ++c)
      out[r] -= lu_[r * n + c] * out[c];
  for (int r = n - 1; r >= 0; --r) {
    for (int c = r + 1; c < n; ++c)
      out[r] -= lu_[r * n + c] * out[c];
    out[r] /= lu_[r * n + r];
  }
}

} // namespace tether::coupling
