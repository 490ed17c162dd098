// The AGARD 445.6 plate model (make-agard-plate) against the FE frequencies distributed with
// the Yates mode shapes (9.5992, 38.1650, 48.3482, 91.5448 Hz) and against the shapes (MAC), with
// the published material sets unchanged (tutorials/agard-445.6/data/README.md).
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "AgardMaterialFit.hpp"
#include "AgardWingModel.hpp"
#include "bulkdata/BulkDataReader.hpp"
#include "modal/YatesModeTable.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/PlateBulkData.hpp"
#include "plate/ShellAssembly.hpp"
#include "plate/ShellInterpolation.hpp"

namespace tether::structure {
namespace {

const double kReference[4] = {9.5992, 38.1650, 48.3482, 91.5448};
const ShellMaterial kSpain{3.4497e9, 1.03425e9, 0.31, 0.44818e9,
                           418.20}; // rho: the thesis' wing density

AgardWingParameters parameters(int chordwise, int spanwise, const ShellMaterial& material) {
  AgardWingParameters p;
  p.chordwiseNodes = chordwise;
  p.spanwiseNodes = spanwise;
  p.material = material;
  p.halfThickness =
      readHalfThicknessTable(TETHER_SOURCE_DIR "/participants/flow/data/airfoils/naca65a004.dat");
  return p;
}

struct ModelResult {
  Vector frequencies;
  Vector mac; // diagonal MAC against Yates modes 1-4 (out-of-plane dz)
};

ModelResult analyse(const ShellModel& model) {
  const AssembledShell assembled = assembleShell(model);
  const ModalResult modes = computeModes(assembled.reducedSystem(), 4);
  const ModeSet yates =
      readYatesModeTable(TETHER_SOURCE_DIR "/tutorials/agard-445.6/data/yates-modes.dat");
  const Eigen::SparseMatrix<double> at = planarInterpolation(model, yates.points);
  ModelResult result{modes.frequencies, Vector(4)};
  for (int m = 0; m < 4; ++m) {
    const Vector full = assembled.expand(modes.shapes.col(m));
    Vector w(model.nodes.size()), reference(yates.points.size());
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      w(n) = full(6 * n + 2);
    for (std::size_t p = 0; p < yates.points.size(); ++p)
      reference(p) = yates.modes[m].displacement(3 * p + 2);
    result.mac(m) = modalAssurance(at * w, reference);
  }
  return result;
}

void print(const std::string& label, const ModelResult& r) {
  std::printf("%-28s", label.c_str());
  for (int m = 0; m < 4; ++m)
    std::printf(" %7.3f Hz (%+4.1f %%, MAC %.3f)", r.frequencies(m),
                100 * (r.frequencies(m) / kReference[m] - 1), r.mac(m));
  std::printf("\n");
}

// Measured with the published sets: first bending within 1 %, the others 4-6 % stiff — the 3 %
// goal is met for mode 1 only (see participants/structure/README.md). Asserted: the shapes
// (MAC >= 0.9, the goal) and the frequencies no worse than measured, so a regression shows.
TEST(AgardWingModel, PublishedMaterialSetsGiveTheYatesModes) {
  for (auto [nc, ns] : {std::pair{12, 20}, std::pair{24, 40}})
    for (const auto& [name, material] :
         {std::pair{"Romanelli", AgardWingParameters{}.material}, std::pair{"Spain", kSpain}}) {
      const ModelResult r = analyse(agardWingModel(parameters(nc, ns, material)));
      print(std::to_string(nc) + "x" + std::to_string(ns) + " " + name, r);
      EXPECT_NEAR(r.frequencies(0), kReference[0], 0.03 * kReference[0]);
      for (int m = 1; m < 4; ++m)
        EXPECT_NEAR(r.frequencies(m), kReference[m], 0.065 * kReference[m]) << "mode " << m + 1;
      for (int m = 0; m < 4; ++m)
        EXPECT_GE(r.mac(m), 0.9) << "mode " << m + 1;
    }
}

TEST(AgardWingModel, BulkDataFileGivesTheSameModel) {
  // The shipped file (written by make-agard-plate) read back through the NASTRAN reader.
  const ShellModel fromFile = shellModelFromBulkData(
      readBulkData(TETHER_SOURCE_DIR "/tutorials/agard-445.6/data/agard-plate-12x20.bdf"));
  const ShellModel inMemory = agardWingModel(parameters(12, 20, AgardWingParameters{}.material));
  const Vector a = analyse(fromFile).frequencies, b = analyse(inMemory).frequencies;
  for (int m = 0; m < 4; ++m)
    EXPECT_NEAR(a(m), b(m), 1e-9 * b(m)) << "mode " << m + 1;
}

// Model updating with the shear modulus alone (make-agard-plate --material spain
// --fit-parameters G12): the plate's torsion and second-bending modes are the stiff ones, and G12
// is the modulus they follow. Measured: G12 -16.7 %, the four frequencies within 1.3 % of the
// reference (published: 4-6 %), the shapes as close as before or closer.
TEST(AgardWingModel, ShearModulusFitBringsAllFourFrequenciesWithinOneAndAHalfPercent) {
  const AgardWingParameters published = parameters(12, 20, kSpain);
  const MaterialFit fit =
      fitAgardMaterial(published, {kReference[0], kReference[1], kReference[2], kReference[3]},
                       FitParameters::parse("g12"));
  EXPECT_EQ(fit.fitted.e1, published.material.e1);
  EXPECT_EQ(fit.fitted.e2, published.material.e2);
  const double change = fit.fitted.g12 / published.material.g12 - 1;
  std::printf("G12 fit: %+.1f %% in %d iterations\n", 100 * change, fit.iterations);
  EXPECT_LT(change, -0.10);
  EXPECT_GT(change, -0.20);
  AgardWingParameters updated = published;
  updated.material = fit.fitted;
  const ModelResult r = analyse(agardWingModel(updated));
  print("12x20 Spain, G12 fitted", r);
  for (int m = 0; m < 4; ++m) {
    EXPECT_NEAR(r.frequencies(m), fit.frequencies[m], 1e-9 * fit.frequencies[m]);
    EXPECT_NEAR(r.frequencies(m), kReference[m], 0.015 * kReference[m]) << "mode " << m + 1;
    EXPECT_GE(r.mac(m), 0.98) << "mode " << m + 1;
  }
  // The shipped file is this model.
  const Vector shipped = analyse(shellModelFromBulkData(readBulkData(
                                     TETHER_SOURCE_DIR "/tutorials/agard-445.6/data/"
                                                       "agard-plate-12x20-spain-g12.bdf")))
                             .frequencies;
  for (int m = 0; m < 4; ++m)
    EXPECT_NEAR(shipped(m), r.frequencies(m), 1e-6 * r.frequencies(m)) << "mode " << m + 1;
}

// The flutter experiment fixes the wing's mass through its mass ratio: mu = m / (rho V_cone) =
// 33.465 at rho 0.4277 kg/m^3 with V_cone 0.13054 m^3 gives m = 1.868 kg (weakened model 3). Spain
// et al.'s density (418.2 kg/m^3, the thesis') gives the plate that mass; Romanelli's (381.98)
// is about 9 % light, and a lighter wing flutters at a lower density. Measured: 1.850 kg and
// 1.690 kg (the plate's volume 0.7 % below the thesis' 0.0044531 m^3).
TEST(AgardWingModel, SpainDensityGivesTheFlutterModelsMass) {
  const double experimentMass = 33.465 * 0.4277 * 0.13054;
  for (const auto& [name, material, expected] :
       {std::tuple{"Spain", kSpain, experimentMass},
        std::tuple{"Romanelli", AgardWingParameters{}.material, experimentMass * 381.98 / 418.2}}) {
    const AssembledShell assembled = assembleShell(agardWingModel(parameters(12, 20, material)));
    Vector lift = Vector::Zero(assembled.mass.rows()); // unit translation along z of every node
    for (Eigen::Index k = 2; k < lift.size(); k += 6)
      lift(k) = 1.0;
    const double mass = lift.dot(assembled.mass * lift);
    std::printf("%s plate mass %.4f kg (experiment's mass ratio: %.4f kg)\n", name, mass,
                experimentMass);
    EXPECT_NEAR(mass, expected, 0.02 * expected) << name; // measured: -1.0 % both
  }
}

TEST(AgardWingModel, FitParameterListNamesModuli) {
  const FitParameters all = FitParameters::parse("E1,e2,G12");
  EXPECT_TRUE(all.e1 && all.e2 && all.g12);
  const FitParameters shear = FitParameters::parse("G12");
  EXPECT_FALSE(shear.e1 || shear.e2);
  EXPECT_TRUE(shear.g12);
  EXPECT_THROW(FitParameters::parse("G13"), std::invalid_argument);
  EXPECT_THROW(FitParameters::parse(""), std::invalid_argument);
}

} // namespace
} // namespace tether::structure
