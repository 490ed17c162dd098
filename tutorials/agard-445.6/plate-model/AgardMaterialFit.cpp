#include "AgardMaterialFit.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "plate/ModalAnalysis.hpp"
#include "plate/ShellAssembly.hpp"

namespace tether::structure {
namespace {

// The moduli a fit changes, in a fixed order: 0 = E1, 1 = E2, 2 = G12.
std::vector<int> chosenModuli(const FitParameters& which) {
  std::vector<int> moduli;
  if (which.e1)
    moduli.push_back(0);
  if (which.e2)
    moduli.push_back(1);
  if (which.g12)
    moduli.push_back(2);
  return moduli;
}

ShellMaterial scaled(const ShellMaterial& base, const std::vector<int>& moduli,
                     const Eigen::VectorXd& logScale) {
  ShellMaterial m = base;
  double* value[3] = {&m.e1, &m.e2, &m.g12};
  for (std::size_t k = 0; k < moduli.size(); ++k)
    *value[moduli[k]] *= std::exp(logScale(Eigen::Index(k)));
  return m;
}

Eigen::Vector4d logFrequencies(AgardWingParameters p, const ShellMaterial& material) {
  p.material = material;
  const Vector f = computeModes(assembleShell(agardWingModel(p)).reducedSystem(), 4).frequencies;
  return f.head<4>().array().log();
}

} // namespace

FitParameters FitParameters::parse(const std::string& list) {
  FitParameters which{false, false, false};
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::transform(item.begin(), item.end(), item.begin(),
                   [](unsigned char c) { return char(std::toupper(c)); });
    if (item == "E1")
      which.e1 = true;
    else if (item == "E2")
      which.e2 = true;
    else if (item == "G12")
      which.g12 = true;
    else
      throw std::invalid_argument("unknown modulus '" + item +
                                  "' in the fit's parameter list (E1, E2, G12, comma-separated)");
  }
  if (which.count() == 0)
    throw std::invalid_argument("the fit's parameter list '" + list +
                                "' names no modulus (E1, E2, G12, comma-separated)");
  return which;
}

MaterialFit fitAgardMaterial(const AgardWingParameters& model,
                             const std::array<double, 4>& targetHz, const FitParameters& which) {
  const std::vector<int> moduli = chosenModuli(which);
  const Eigen::Index n = Eigen::Index(moduli.size());
  const Eigen::Vector4d target = Eigen::Map<const Eigen::Vector4d>(targetHz.data()).array().log();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  MaterialFit fit;
  fit.published = model.material;
  for (fit.iterations = 1; fit.iterations <= 20; ++fit.iterations) {
    const Eigen::Vector4d residual =
        logFrequencies(model, scaled(model.material, moduli, x)) - target;
    Eigen::MatrixXd jacobian(4, n);
    const double h = 1e-4;
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::VectorXd xh = x;
      xh(k) += h;
      jacobian.col(k) =
          (logFrequencies(model, scaled(model.material, moduli, xh)) - target - residual) / h;
    }
    const Eigen::VectorXd step = jacobian.colPivHouseholderQr().solve(-residual);
    x += step;
    if (step.norm() < 1e-6)
      break;
  }
  fit.fitted = scaled(model.material, moduli, x);
  const Eigen::Vector4d f = logFrequencies(model, fit.fitted).array().exp();
  for (int m = 0; m < 4; ++m)
    fit.frequencies[m] = f(m);
  return fit;
}

} // namespace tether::structure
