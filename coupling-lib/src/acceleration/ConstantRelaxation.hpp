#pragma once
// Constant under-relaxation x_{k+1} = x_k + omega r_k = x_k + omega (x~_k - x_k)
// (Uekermann 2016, PhD thesis, eq. 2.10).
#include "acceleration/Acceleration.hpp"

namespace tether::acceleration {

class ConstantRelaxation final : public Acceleration {
public:
  ConstantRelaxation(double omega, int size);

  void performAcceleration(std::span<double> values, std::span<const double> previous,
                           int iteration) override;
  void iterationsConverged(std::span<const double>, std::span<const double>) override {}

private:
  double omega_;
  int size_;
};

} // namespace tether::acceleration
