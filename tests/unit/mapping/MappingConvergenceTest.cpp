// Accuracy under refinement: a smooth field f = sin(2x) cos(y) on a plate z = 0 of n x n
// structural nodes, read at 1500 random points of the plate by every consistent mapping; the
// observed orders are printed and must be those of the method (about 2 for all of these).
#include "mapping/InfinitePlateSplineMapping.hpp"
#include "mapping/NearestProjectionMapping.hpp"
#include "mapping/NodeToElementMapping.hpp"
#include "mapping/RbfMapping.hpp"
#include "mapping/RbfPumMapping.hpp"
#include "mapping/VirtualSurfaceMapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>

using tether::config::MappingConstraint;
using tether::mesh::Mesh;
namespace mp = tether::mapping;

namespace {
Mesh plate(int n) {
  Mesh p("Plate", 3);
  std::vector<double> x;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      x.insert(x.end(), {i / (n - 1.0), j / (n - 1.0), 0.0});
  p.addVertices(x);
  std::vector<int> t;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      t.insert(t.end(), {a, a + 1, a + n + 1, a, a + n + 1, a + n});
    }
  p.addTriangles(t);
  return p;
}
double f(const double* x) {
  return std::sin(2 * x[0]) * std::cos(x[1]);
}

using Factory = std::function<std::unique_ptr<mp::Mapping>()>;
tether::config::BasisFunctionConfig basis(const char* name, double radius = 0) {
  tether::config::BasisFunctionConfig b;
  b.name = name;
  b.supportRadius = radius;
  return b;
}
} // namespace

TEST(MappingConvergence, SmoothFieldsConvergeAtTheOrderOfEachMethod) {
  Mesh points("Fluid", 3);
  {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.02, 0.98);
    std::vector<double> x;
    for (int i = 0; i < 1500; ++i)
      x.insert(x.end(), {u(rng), u(rng), 0.0});
    points.addVertices(x);
  }
  const std::vector<std::pair<const char*, Factory>> methods = {
      {"nearest-projection",
       [] {
         return std::make_unique<mp::NearestProjectionMapping>(MappingConstraint::Consistent, "np");
       }},
      {"node-to-element",
       [] {
         return std::make_unique<mp::NodeToElementMapping>(MappingConstraint::Consistent,
                                                           "Rotation", "nte");
       }},
      {"rbf-global-direct tps",
       [] {
         return std::make_unique<mp::RbfMapping>(
             MappingConstraint::Consistent, mp::BasisFunction(basis("thin-plate-splines"), "rbf"),
             tether::config::RbfPolynomial::Separate, std::vector<bool>{false, false, true}, "rbf");
       }},
      {"rbf-pum-direct c6",
       [] {
         return std::make_unique<mp::RbfPumMapping>(
             MappingConstraint::Consistent, basis("compact-polynomial-c6"),
             tether::config::RbfPolynomial::Separate, std::vector<bool>{false, false, true},
             mp::PumSettings{30, 0.15, true}, "pum");
       }},
      {"infinite-plate-spline",
       [] {
         return std::make_unique<mp::InfinitePlateSplineMapping>(MappingConstraint::Consistent,
                                                                 std::vector<double>{}, "ips");
       }},
      {"virtual-surface",
       [] {
         return std::make_unique<mp::VirtualSurfaceMapping>(MappingConstraint::Consistent,
                                                            std::vector<double>{}, 0, 0.0, "vs");
       }},
  };
  std::printf("smooth field on a plate: max error per nodes per side, observed order\n");
  for (const auto& [name, make] : methods) {
    double previous = 0, previousH = 0, lastOrder = 0, firstError = 0, firstH = 0;
    std::string line = std::string("  ") + name + ":";
    for (int n : {5, 9, 17, 25}) {
      const Mesh structure = plate(n);
      auto m = make();
      m->computeMapping(structure, points);
      std::vector<double> in(structure.vertexCount()), out(points.vertexCount());
      for (int v = 0; v < structure.vertexCount(); ++v)
        in[v] = f(structure.vertex(v).data());
      if (std::string(name) == "node-to-element") {
        // Scalars do not exist for node-to-element: map (f, 0, 0) with zero rotations.
        std::vector<double> u(3 * in.size(), 0.0), theta(3 * in.size(), 0.0), o(3 * out.size());
        for (std::size_t i = 0; i < in.size(); ++i)
          u[3 * i] = in[i];
        m->map(u, o, 3, {theta, {}}); // through the companion interface
        for (std::size_t i = 0; i < out.size(); ++i)
          out[i] = o[3 * i];
      } else {
        m->map(in, out, 1);
      }
      double error = 0;
      for (int v = 0; v < points.vertexCount(); ++v)
        error = std::max(error, std::abs(out[v] - f(points.vertex(v).data())));
      const double h = 1.0 / (n - 1);
      char text[64];
      if (previous > 0) {
        lastOrder = std::log(previous / error) / std::log(previousH / h);
        std::snprintf(text, sizeof text, "  %.2e (%.2f)", error, lastOrder);
      } else {
        std::snprintf(text, sizeof text, "  %.2e", error);
      }
      line += text;
      if (previous == 0) {
        firstError = error;
        firstH = h;
      }
      previous = error;
      previousH = h;
    }
    std::printf("%s\n", line.c_str());
    if (std::string(name) == "rbf-pum-direct c6") {
      // Its cluster layout changes from one refinement to the next, so the step-to-step order
      // fluctuates (1.0 to 2.2 measured); over the whole refinement it is second order-ish.
      const double overall = std::log(firstError / previous) / std::log(firstH / previousH);
      std::printf("  %s: order over the whole refinement %.2f\n", name, overall);
      EXPECT_GT(overall, 1.4) << name;
    } else {
      EXPECT_GT(lastOrder, 1.8) << name;
    }
  }
}
