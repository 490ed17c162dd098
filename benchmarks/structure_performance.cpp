// structure-performance: the FE plate's speed targets (issue 5) — modal analysis of a
// 10,000-node plate (goal <= 10 s) and one transient step of the 240-node AGARD wing model
// (goal <= 1 ms), with the three-level Newmark and generalized-alpha integrators.
#include <chrono>
#include <cstdio>

#include "AgardWingModel.hpp"
#include "dynamics/TimeIntegrator.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/ShellAssembly.hpp"

using namespace tether::structure;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// A clamped square steel plate of (n+1)^2 nodes in triangles (the FV16 geometry).
ShellModel squarePlate(int n) {
  ShellModel model;
  ShellSection section;
  section.membrane = section.bending = ShellMaterial::isotropic(200e9, 0.3, 8000);
  model.sections.push_back(section);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      model.nodes.emplace_back(10.0 * i / n, 10.0 * j / n, 0.0);
      model.nodeIds.push_back(static_cast<int>(model.nodes.size()));
      model.constrained.push_back({i == 0, i == 0, i == 0, i == 0, i == 0, i == 0});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      model.elements.push_back({0, {a, b, c}, {0.05, 0.05, 0.05}, 0, {}, 0.0});
      model.elements.push_back({0, {a, c, d}, {0.05, 0.05, 0.05}, 0, {}, 0.0});
    }
  return model;
}

} // namespace

int main() {
  {
    const ShellModel plate = squarePlate(99); // 100 x 100 = 10,000 nodes
    auto start = Clock::now();
    const SecondOrderSystem system = assembleShell(plate).reducedSystem();
    const double assembly = seconds(start);
    start = Clock::now();
    const ModalResult modes = computeModes(system, 10);
    const double modal = seconds(start);
    std::printf("modal analysis, %zu-node plate (%ld DOFs): assembly %.2f s, 10 modes %.2f s (goal "
                "<= 10 s); "
                "f1 = %.4f Hz\n",
                plate.nodes.size(), static_cast<long>(system.size()), assembly, modal,
                modes.frequencies(0));
  }
  AgardWingParameters wing;
  wing.halfThickness =
      readHalfThicknessTable(TETHER_SOURCE_DIR "/participants/flow/data/airfoils/naca65a004.dat");
  const SecondOrderSystem system = assembleShell(agardWingModel(wing)).reducedSystem();
  for (const char* scheme : {"newmark3", "generalized-alpha"}) {
    auto start = Clock::now();
    auto integrator = makeTimeIntegrator(scheme, system, 0.002);
    const double setup = seconds(start);
    const Vector zero = Vector::Zero(system.size());
    Vector load = Vector::Constant(system.size(), 1e-3);
    integrator->initialize(zero, zero, load);
    const int steps = 2000;
    start = Clock::now();
    for (int step = 0; step < steps; ++step)
      integrator->advance(load);
    std::printf("transient step, AGARD wing 12 x 20 (%ld DOFs), %s: %.3f ms per step (goal <= 1 "
                "ms), set-up %.1f ms\n",
                static_cast<long>(system.size()), scheme, 1e3 * seconds(start) / steps,
                1e3 * setup);
  }
  return 0;
}
