#pragma once
// Weights of a window's samples in the B-spline that interpolates them in time, for waveform
// degrees of 2 and more (preCICE v3: https://precice.org/couple-your-code-waveform.html). The
// spline of degree p through samples x_0..x_{n-1} at times t_0 < ... < t_{n-1} is unique once its
// knots are fixed; preCICE fixes them by de Boor's averaging of the (normalised) sample times, so
// the same knots give the same interpolant here. Its value at t is linear in the samples,
// x(t) = sum_i w_i(t) x_i, so the weights are computed once per instant and applied to every
// vertex: w(t) solves A^T w = N(t), with A the collocation matrix (A_ik = N_k(t_i)) and N(t) the
// basis functions at t.
#include <span>
#include <vector>

namespace tether::coupling {

class BSplineWeights {
public:
  /// Prepares the spline of `degree` (1 <= degree < times.size()) through samples at `times`.
  void reset(std::span<const double> times, int degree);
  bool fits(std::span<const double> times, int degree) const;
  /// The weight of every sample in the spline's value at t (t clamped to the sample times).
  void weights(double t, std::vector<double>& out) const;

private:
  /// The degree + 1 basis functions that do not vanish at u (normalised time); returns the
  /// index of the first one (Cox-de Boor recursion, Piegl & Tiller, The NURBS Book, A2.1-A2.2).
  int basis(double u, double* values) const;

  int degree_ = 0;
  std::vector<double> times_;
  std::vector<double> knots_;
  std::vector<double> lu_; // LU factors of A^T (row major), with partial pivoting
  std::vector<int> pivot_;
  // Scratch of basis() and weights(), so that a steady run allocates nothing.
  mutable std::vector<double> left_, right_, basis_;
};

} // namespace tether::coupling
