// make-agard-plate: writes the NASTRAN bulk data of the AGARD 445.6 weakened-wing plate model
// (plate/AgardWingModel.hpp) and prints its first natural frequencies against the reference.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "AgardMaterialFit.hpp"
#include "AgardWingModel.hpp"
#include "bulkdata/BulkDataWriter.hpp"
#include "plate/ModalAnalysis.hpp"
#include "plate/PlateBulkData.hpp"
#include "plate/ShellAssembly.hpp"

#ifndef TETHER_AIRFOIL_DIR
#define TETHER_AIRFOIL_DIR "participants/flow/data/airfoils"
#endif

namespace {

const char* kUsage =
    "usage: make-agard-plate [options] OUTPUT.bdf\n"
    "  --chordwise N     nodes along the chord (default 12, the thesis' model)\n"
    "  --spanwise N      nodes along the span (default 20)\n"
    "  --quads           CQUAD4 cells instead of two CTRIA3 per cell\n"
    "  --material NAME   romanelli (default: rho 381.98, E1 3.151e9, E2 0.4162e9, G12 0.4392e9, nu "
    "0.31)\n"
    "                    or spain (E1 3.4497e9, E2 1.03425e9, G12 0.44818e9, nu 0.31, rho 418.2 = "
    "the\n"
    "                    thesis' wing density; its printed 40.33 is a misprint)\n"
    "  --clamp FROM TO   clamp the root only from x/c = FROM to TO (default 0 1)\n"
    "  --airfoil PATH    NACA 65A004 half-thickness table (default: the copy in the source tree)\n"
    "  --fit             model updating: scale E1, E2, G12 of the material (density fixed) so that "
    "the\n"
    "                    first four frequencies best fit 9.5992, 38.1650, 48.3482, 91.5448 Hz; "
    "prints\n"
    "                    the fitted against the published constants and writes the fitted model\n"
    "  --fit-parameters LIST  the moduli the fit may change (implies --fit; default E1,E2,G12),\n"
    "                    e.g. G12: the shear modulus alone, the one the torsion modes follow\n";

int fail(const std::string& message) {
  std::cerr << "make-agard-plate: " << message << "\n" << kUsage;
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  using namespace tether::structure;
  AgardWingParameters p;
  std::string airfoil = std::string(TETHER_AIRFOIL_DIR) + "/naca65a004.dat", output,
              materialName = "romanelli";
  bool fit = false;
  FitParameters fitParameters;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    try {
      if (arg == "--chordwise")
        p.chordwiseNodes = std::stoi(next());
      else if (arg == "--spanwise")
        p.spanwiseNodes = std::stoi(next());
      else if (arg == "--quads")
        p.quadrilaterals = true;
      else if (arg == "--material")
        materialName = next();
      else if (arg == "--clamp") {
        p.clampedFrom = std::stod(next());
        p.clampedTo = std::stod(next());
      } else if (arg == "--airfoil")
        airfoil = next();
      else if (arg == "--fit")
        fit = true;
      else if (arg == "--fit-parameters") {
        fitParameters = FitParameters::parse(next());
        fit = true;
      } else if (arg == "-h" || arg == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (!arg.empty() && arg[0] == '-')
        return fail("unknown option " + arg);
      else
        output = arg;
    } catch (const std::exception& error) {
      return fail(error.what());
    }
  }
  if (output.empty())
    return fail("no OUTPUT.bdf given");
  if (materialName == "spain")
    p.material = {3.4497e9, 1.03425e9, 0.31, 0.44818e9, 418.20};
  else if (materialName != "romanelli")
    return fail("unknown material '" + materialName + "' (romanelli or spain)");
  try {
    p.halfThickness = readHalfThicknessTable(airfoil);
    if (fit) {
      const MaterialFit result =
          fitAgardMaterial(p, {9.5992, 38.1650, 48.3482, 91.5448}, fitParameters);
      std::printf("make-agard-plate: model updating (%s set, %d Gauss-Newton iterations), fitted "
                  "vs published:\n",
                  materialName.c_str(), result.iterations);
      std::printf("  E1  %.5g Pa vs %.5g (%+.1f %%)\n  E2  %.5g Pa vs %.5g (%+.1f %%)\n  G12 %.5g "
                  "Pa vs %.5g (%+.1f %%)\n",
                  result.fitted.e1, result.published.e1,
                  100 * (result.fitted.e1 / result.published.e1 - 1), result.fitted.e2,
                  result.published.e2, 100 * (result.fitted.e2 / result.published.e2 - 1),
                  result.fitted.g12, result.published.g12,
                  100 * (result.fitted.g12 / result.published.g12 - 1));
      p.material = result.fitted;
      materialName += " fitted (E1 " + std::to_string(result.fitted.e1) + ", E2 " +
                      std::to_string(result.fitted.e2) + ", G12 " +
                      std::to_string(result.fitted.g12) + ")";
    }
    const ShellModel model = agardWingModel(p);
    std::ofstream out(output);
    if (!out)
      return fail("cannot write " + output);
    out << "$ AGARD wing 445.6, weakened model, as a flat plate of varying thickness (Tether "
           "make-agard-plate).\n"
        << "$ " << p.chordwiseNodes << " x " << p.spanwiseNodes << " nodes, "
        << (p.quadrilaterals ? "CQUAD4" : "CTRIA3") << ", material " << materialName
        << ", root clamped from x/c " << p.clampedFrom << " to " << p.clampedTo << ".\n"
        << "$ Planform NASA TM-100492 Fig. 1; thickness 2 x chord x NACA 65A004 (" << airfoil
        << ").\n"
        << "$ Frame: x streamwise aft from the root leading edge, y spanwise, z up. SI units "
           "(WTMASS 1).\n"
        << "$ Material 1 axis along the mid-chord sweep line (CORD2R 1 x axis).\n";
    writeBulkData(bulkDataFromShellModel(model, 10), out);
    out << "ENDDATA\n";
    const ModalResult modes = computeModes(assembleShell(model).reducedSystem(), 4);
    const double reference[4] = {9.5992, 38.1650, 48.3482, 91.5448};
    std::printf("make-agard-plate: wrote %s (%zu grids, %zu elements)\n", output.c_str(),
                model.nodes.size(), model.elements.size());
    for (int m = 0; m < 4; ++m)
      std::printf("  mode %d: %8.3f Hz  (reference %8.4f Hz, %+5.1f %%)\n", m + 1,
                  modes.frequencies(m), reference[m],
                  100 * (modes.frequencies(m) / reference[m] - 1));
  } catch (const std::exception& error) {
    std::cerr << "make-agard-plate: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
