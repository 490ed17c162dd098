#pragma once
// Model updating of the AGARD plate (the step Spain et al. took, done here only on request):
// scales some of E1, E2 and G12 of the material — density fixed — so that the first four natural
// frequencies best match target values in the least-squares sense on their logarithms.
#include <array>
#include <string>

#include "AgardWingModel.hpp"

namespace tether::structure {

// Which moduli the fit may change (the others keep their published values).
struct FitParameters {
  bool e1 = true, e2 = true, g12 = true;
  // "E1,E2,G12", "G12", ... (case-insensitive); throws std::invalid_argument on anything else.
  static FitParameters parse(const std::string& list);
  int count() const { return int(e1) + int(e2) + int(g12); }
};

struct MaterialFit {
  ShellMaterial published; // the set the fit started from
  ShellMaterial fitted;
  std::array<double, 4> frequencies{}; // Hz, with the fitted set
  int iterations = 0;
};

// Gauss-Newton on log(f_i / target_i) over log-scale factors of the chosen moduli, Jacobian by
// finite differences; stops when the step is below 1e-6 or after 20 iterations.
MaterialFit fitAgardMaterial(const AgardWingParameters& model,
                             const std::array<double, 4>& targetHz,
                             const FitParameters& which = {});

} // namespace tether::structure
