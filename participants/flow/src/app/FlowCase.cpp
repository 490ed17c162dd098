#include "app/FlowCase.hpp"

#include "InputFile.hpp"
#include "io/ParallelOutput.hpp"
#include "io/SolutionWriter.hpp"
#include "mesh/AirfoilCMesh.hpp"
#include "mesh/Extrusion.hpp"
#include "mesh/GmshReader.hpp"
#include "mesh/NodeOrdering.hpp"
#include "parallel/MeshDistribution.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <ostream>
#include <stdexcept>

namespace flow {
using participant::InputFile;

const std::map<std::string, std::string>& flowCaseKeys() {
  static const std::map<std::string, std::string> keys = {
      {"mesh.file", "-"},        // a Gmsh .msh file, or
      {"mesh.airfoil", "-"},     // airfoil coordinates for a generated C-mesh
      {"mesh.preset", "thesis"}, // thesis (321 x 31) or coarse
      {"mesh.farfield", "20"},   // chords
      {"mesh.triangles", "false"},
      {"mesh.airfoil_points", "0"}, // 0: the preset's; else C-mesh points on the airfoil
      {"mesh.wake_points", "0"},
      {"mesh.normal_points", "0"},
      {"mesh.first_cell", "0"},     // first wall-normal cell height, chords
      {"mesh.renumber", "rcm"},     // rcm (reverse Cuthill-McKee: cache-friendly) or none
      {"mesh.extrude_layers", "0"}, // > 0: extrude the 2D mesh into a 3D slab (side-root/-tip)
      {"mesh.extrude_span", "1"},
      {"flow.mach", ""},
      {"flow.alpha", "0"},
      {"reference.length", "1"},
      {"reference.area", "1"},
      {"reference.moment_centre", "0.25 0 0"},
      {"scheme.limiter", "van-albada"}, // van-albada, venkatakrishnan, first-order
      {"scheme.entropy_fix", "0.1"},
      {"scheme.flux", "roe"}, // roe or jst
      {"scheme.jst_kappa2", "0.5"},
      {"scheme.jst_kappa4", "0.02"},
      {"scheme.jst_first_order", "0"}, // the thesis' eps1: constant second difference
      {"steady.max_iterations", "500"},
      {"steady.residual_drop", "1e-10"},
      {"steady.cfl_start", "10"},
      {"steady.cfl_max", "1e4"},
      {"steady.print_every", "10"},
      {"run.mode", "steady"},                // steady or pitching
      {"pitching.amplitude", "1"},           // degrees
      {"pitching.reduced_frequency", "0.1"}, // k = omega c / (2 U)
      {"pitching.pivot", "0.25 0 0"},
      {"pitching.cycles", "5"},
      {"pitching.steps_per_cycle", "100"},
      {"pitching.newton_drop", "1e-3"},
      {"pitching.max_newton", "10"},
      {"pitching.extrapolate", "true"}, // Newton starts from the linear extrapolation in time
      {"output.directory", "output"},
      {"parallel.partitioner", "ptscotch"}, // several MPI ranks: ptscotch or rcb
      // run.mode = coupled (adapter.cpp): the wall as a coupling mesh, SI at the interface.
      {"coupling.config", "-"},
      {"coupling.participant", "Fluid"},
      {"coupling.mesh", "Fluid-Mesh"},
      {"coupling.wall", "-"},      // wall markers (space separated); default: every wall marker
      {"coupling.write", "force"}, // force or pressure
      {"coupling.force", "Force"},
      {"coupling.pressure_data", "Pressure"},
      {"coupling.displacement", "Displacement"},
      {"coupling.time_step", "0"},                // seconds; 0: the coupling's time-window size
      {"coupling.length_scale", "1"},             // metres per mesh unit
      {"coupling.density", "1"},                  // free-stream density, kg/m^3
      {"coupling.pressure", "0.714285714285714"}, // free-stream pressure, Pa (default 1/gamma)
      {"coupling.output_every", "10"},            // windows between VTU snapshots (0: none)
      {"coupling.warm_start", "true"}, // a repeated sub-iteration starts Newton from the last one
      {"coupling.keep_preconditioner", "true"},   // ... and its preconditioner
      {"deformation.method", "two-zone-laplace"}, // two-zone-laplace, inverse-distance, rigid
      {"deformation.inner_zone", "0"}, // inner-zone distance from the wall, mesh units (0: default)
      {"deformation.tolerance", "1e-10"},
      {"deformation.min_volume_ratio", "0.05"},
  };
  return keys;
}

namespace {

BoundaryKind parseKind(const InputFile& in, const std::string& key) {
  const std::string v = in.text(key);
  if (v == "wall")
    return BoundaryKind::Wall;
  if (v == "farfield")
    return BoundaryKind::FarField;
  if (v == "symmetry")
    return BoundaryKind::Symmetry;
  throw std::runtime_error(in.file() + ": '" + key + " = " + v +
                           "': the boundary kind must be wall, farfield or symmetry");
}

VolumeMesh loadPlanarOrFileMesh(const InputFile& in);

VolumeMesh loadMesh(const InputFile& in) {
  VolumeMesh mesh = loadPlanarOrFileMesh(in);
  const int layers = in.integer("mesh.extrude_layers");
  if (layers > 0)
    mesh = extrude(mesh, layers, in.number("mesh.extrude_span"));
  const std::string renumber = in.text("mesh.renumber");
  if (renumber == "rcm")
    return renumberNodes(mesh, reverseCuthillMcKee(mesh));
  if (renumber != "none")
    throw std::runtime_error(in.file() + ": mesh.renumber must be rcm or none, not '" + renumber +
                             "'");
  return mesh;
}

VolumeMesh loadPlanarOrFileMesh(const InputFile& in) {
  const bool hasFile = in.text("mesh.file") != "-", hasAirfoil = in.text("mesh.airfoil") != "-";
  if (hasFile == hasAirfoil)
    throw std::runtime_error(in.file() + ": give exactly one of mesh.file (a Gmsh mesh) and "
                                         "mesh.airfoil (coordinates for a generated C-mesh)");
  if (hasFile)
    return readGmsh(in.path("mesh.file"));
  const std::string preset = in.text("mesh.preset");
  if (preset != "thesis" && preset != "coarse")
    throw std::runtime_error(in.file() + ": mesh.preset must be thesis or coarse, not '" + preset +
                             "'");
  CMeshOptions options = preset == "thesis" ? thesisCMesh() : coarseCMesh();
  options.farfieldRadius = in.number("mesh.farfield");
  if (in.integer("mesh.airfoil_points") > 0)
    options.airfoilPoints = in.integer("mesh.airfoil_points");
  if (in.integer("mesh.wake_points") > 0)
    options.wakePoints = in.integer("mesh.wake_points");
  if (in.integer("mesh.normal_points") > 0)
    options.normalPoints = in.integer("mesh.normal_points");
  if (in.number("mesh.first_cell") > 0)
    options.firstCellHeight = in.number("mesh.first_cell");
  options.triangles = in.flag("mesh.triangles");
  return makeAirfoilCMesh(readAirfoil(in.path("mesh.airfoil")), options);
}

std::vector<Vec3> rotated(const std::vector<Vec3>& nodes, const Vec3& pivot, double noseUp,
                          int dim) {
  // Nose-up pitch in 2D (x aft, y up) is a clockwise rotation about z; in 3D (y span) a
  // rotation about +y that lifts the leading edge: x' = x cos + z sin... with angle -noseUp.
  std::vector<Vec3> out(nodes.size());
  const double c = std::cos(noseUp), s = std::sin(noseUp);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double dx = nodes[i][0] - pivot[0];
    const double dv = (dim == 2 ? nodes[i][1] : nodes[i][2]) - (dim == 2 ? pivot[1] : pivot[2]);
    out[i] = nodes[i];
    out[i][0] = pivot[0] + c * dx + s * dv;
    (dim == 2 ? out[i][1] : out[i][2]) = (dim == 2 ? pivot[1] : pivot[2]) - s * dx + c * dv;
  }
  return out;
}

// The mesh loaded on rank 0; a failure there (bad file, bad key) stops every rank with the
// same message instead of leaving the others waiting for their pieces.
VolumeMesh loadMeshOnRoot(const InputFile& in, MPI_Comm comm) {
  int rank;
  MPI_Comm_rank(comm, &rank);
  VolumeMesh mesh;
  std::string failure;
  if (rank == 0)
    try {
      mesh = loadMesh(in);
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty())
        failure = "the mesh could not be loaded";
    }
  int length = static_cast<int>(failure.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length > 0) {
    failure.resize(length);
    MPI_Bcast(failure.data(), length, MPI_CHAR, 0, comm);
    throw std::runtime_error(failure);
  }
  return mesh;
}

// Resident memory of this process, MB (Linux /proc; 0 if unavailable).
double residentMegabytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
    if (key == "VmRSS:") {
      double kb;
      status >> kb;
      return kb / 1024.0;
    }
  return 0.0;
}

// One line per rank: owned and ghost nodes, cells, memory.
void describeDistribution(const DualMesh& dual, const VolumeMesh& mesh, std::ostream& progress) {
  const Halo& halo = dual.halo();
  const std::vector<double> all = halo.gather(
      {static_cast<double>(halo.owned()), static_cast<double>(halo.local() - halo.owned()),
       static_cast<double>(mesh.cellCount()), residentMegabytes()});
  for (int r = 0; r < static_cast<int>(all.size()) / 4; ++r) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "flow: rank %d owns %.0f of %lld nodes (+%.0f ghosts), %.0f cells, %.0f MB\n", r,
                  all[4 * r], static_cast<long long>(halo.globalNodes()), all[4 * r + 1],
                  all[4 * r + 2], all[4 * r + 3]);
    progress << line;
  }
}

} // namespace

std::unique_ptr<FlowSetup> prepareFlowCase(const std::string& inputPath, std::ostream& progress,
                                           MPI_Comm comm) {
  auto setup = std::make_unique<FlowSetup>(inputPath);
  const InputFile& in = setup->in;
  int ranks;
  MPI_Comm_size(comm, &ranks);
  if (ranks == 1) {
    setup->mesh = loadMesh(in);
    setup->dual = std::make_unique<DualMesh>(setup->mesh);
  } else {
    const Partitioner partitioner = [&] {
      try {
        return partitionerFromName(in.text("parallel.partitioner"));
      } catch (const std::exception& e) {
        in.fail("parallel.partitioner", e.what());
      }
    }();
    LocalMesh local = distributeMesh(comm, loadMeshOnRoot(in, comm), partitioner);
    Halo halo = makeHalo(comm, local);
    setup->mesh = std::move(local.mesh);
    setup->dual = std::make_unique<DualMesh>(setup->mesh, std::move(halo));
    describeDistribution(*setup->dual, setup->mesh, progress);
  }
  const VolumeMesh& mesh = setup->mesh;
  DualMesh& dual = *setup->dual;
  FlowConditions& conditions = setup->conditions;
  conditions.mach = in.number("flow.mach");
  conditions.alphaDegrees = in.number("flow.alpha");
  conditions.referenceLength = in.number("reference.length");
  conditions.referenceArea = in.number("reference.area");
  conditions.momentCentre = in.vector3("reference.moment_centre");
  if (!(conditions.mach > 0.0))
    throw std::runtime_error(in.file() + ": flow.mach must be positive");
  const std::string mode = in.text("run.mode");
  if (mode != "steady" && mode != "pitching" && mode != "coupled")
    throw std::runtime_error(in.file() + ": run.mode must be steady, pitching or coupled, not '" +
                             mode + "'");
  std::map<std::string, BoundaryKind> kinds;
  for (const std::string& key : in.keysWithPrefix("boundary."))
    kinds[key.substr(9)] = parseKind(in, key);
  DiscretizationSettings scheme;
  const std::string limiter = in.text("scheme.limiter");
  if (limiter == "van-albada")
    scheme.limiter = Limiter::VanAlbada;
  else if (limiter == "venkatakrishnan")
    scheme.limiter = Limiter::Venkatakrishnan;
  else if (limiter == "first-order")
    scheme.secondOrder = false;
  else
    throw std::runtime_error(in.file() +
                             ": scheme.limiter must be van-albada, venkatakrishnan "
                             "or first-order, not '" +
                             limiter + "'");
  scheme.entropyFix = in.number("scheme.entropy_fix");
  const std::string flux = in.text("scheme.flux");
  if (flux != "roe" && flux != "jst")
    throw std::runtime_error(in.file() + ": scheme.flux must be roe or jst, not '" + flux + "'");
  scheme.flux = flux == "jst" ? FluxScheme::Jst : FluxScheme::Roe;
  scheme.kappa2 = in.number("scheme.jst_kappa2");
  scheme.kappa4 = in.number("scheme.jst_kappa4");
  scheme.jstFirstOrder = in.number("scheme.jst_first_order");
  setup->disc = std::make_unique<EulerDiscretization>(
      dual, kinds, conditions.freestream(mesh.dimension), scheme);
  EulerDiscretization& disc = *setup->disc;

  setup->outputDirectory =
      (std::filesystem::path(in.file()).parent_path() / in.text("output.directory"))
          .lexically_normal()
          .string();
  const std::string& outDir = setup->outputDirectory;
  if (isRoot(dual))
    std::filesystem::create_directories(outDir);
  MPI_Barrier(dual.halo().comm());
  progress << "flow: " << dual.halo().globalNodes() << " nodes"
           << (dual.halo().distributed() ? " on " + std::to_string(ranks) + " ranks" : "") << ", "
           << mesh.cellCount() << " cells, " << dual.edges().size() << " edges"
           << (dual.halo().distributed() ? " (rank 0)" : "") << "; M " << conditions.mach
           << ", alpha " << conditions.alphaDegrees << " deg; output in " << outDir << '\n';

  SteadySettings steady;
  steady.maxIterations = in.integer("steady.max_iterations");
  steady.residualDrop = in.number("steady.residual_drop");
  steady.cflStart = in.number("steady.cfl_start");
  steady.cflMax = in.number("steady.cfl_max");
  steady.printEvery = in.integer("steady.print_every");
  setup->U = freestreamState(disc);
  std::vector<State>& U = setup->U;
  {
    SteadySolver solver(disc, conditions, steady);
    setup->steady = solver.solve(U, progress);
  }
  const SteadyReport& report = setup->steady;
  const auto& f = report.forces;
  char line[256];
  std::snprintf(
      line, sizeof line,
      "steady: %s after %d iterations (log10 drop %.2f), %.2f s: CL %.5f CD %.6f CM %.5f\n",
      report.converged ? "converged" : "NOT converged", report.iterations,
      std::log10(report.residualDrop), report.seconds, f.lift, f.drag, f.moment);
  progress << line;
  writeVolumeSolution(outDir + "/steady", mesh, dual, U, conditions);
  writeSurfaceCp(outDir + "/steady-cp-", disc, U, conditions);

  return setup;
}

UnsteadySettings unsteadySettings(const InputFile& in) {
  UnsteadySettings unsteady;
  unsteady.residualDrop = in.number("pitching.newton_drop");
  unsteady.maxNewtonIterations = in.integer("pitching.max_newton");
  unsteady.extrapolate = in.flag("pitching.extrapolate");
  return unsteady;
}

FlowCaseResult runFlowCase(const std::string& inputPath, std::ostream& progress, MPI_Comm comm) {
  const auto start = std::chrono::steady_clock::now();
  const auto setup = prepareFlowCase(inputPath, progress, comm);
  const InputFile& in = setup->in;
  const VolumeMesh& mesh = setup->mesh;
  DualMesh& dual = *setup->dual;
  EulerDiscretization& disc = *setup->disc;
  const FlowConditions& conditions = setup->conditions;
  const std::string& outDir = setup->outputDirectory;
  if (in.text("run.mode") == "coupled")
    throw std::runtime_error(in.file() + ": run.mode = coupled is run by the coupled flow program "
                                         "(flow-solver built with the adapter)");
  FlowCaseResult result;
  result.nodes = static_cast<int>(dual.halo().globalNodes());
  result.steady = setup->steady;
  const std::vector<State>& U = setup->U;
  char line[256];
  if (in.text("run.mode") == "pitching") {
    // alpha(t) = alpha_mean + A sin(omega t), omega = 2 k U / c; U = M with c_inf = 1.
    const double amplitude = in.number("pitching.amplitude") * std::numbers::pi / 180.0;
    const double omega = 2.0 * in.number("pitching.reduced_frequency") * conditions.mach /
                         conditions.referenceLength;
    const int cycles = in.integer("pitching.cycles"),
              perCycle = in.integer("pitching.steps_per_cycle");
    const Vec3 pivot = in.vector3("pitching.pivot");
    const double dt = 2.0 * std::numbers::pi / omega / perCycle;
    const UnsteadySettings unsteady = unsteadySettings(in);
    const std::vector<Vec3> reference = dual.nodes();
    UnsteadySolver solver(disc, dual, conditions, U, unsteady);
    std::ofstream history; // rank 0 writes it
    if (isRoot(dual))
      history.open(outDir + "/pitching-history.csv");
    history.precision(15); // the coupling tests compare runs to 1e-10
    history << "step,time,alpha_deg,CL,CD,CM,newton,gmres,residual_drop\n";
    double cycleMin = 1e300, cycleMax = -1e300;
    for (int step = 1; step <= cycles * perCycle; ++step) {
      const double t = step * dt;
      const double pitch = amplitude * std::sin(omega * t);
      const StepReport r = solver.step(dt, rotated(reference, pivot, pitch, mesh.dimension));
      const double incidence = conditions.alphaDegrees + pitch * 180.0 / std::numbers::pi;
      result.steps.push_back(r);
      result.incidence.push_back(incidence);
      history << step << ',' << t << ',' << incidence << ',' << r.forces.lift << ','
              << r.forces.drag << ',' << r.forces.moment << ',' << r.newtonIterations << ','
              << r.linearIterations << ',' << r.residualDrop << '\n';
      cycleMin = std::min(cycleMin, r.forces.lift);
      cycleMax = std::max(cycleMax, r.forces.lift);
      if (step % perCycle == 0) {
        result.cycleLiftAmplitude.push_back(0.5 * (cycleMax - cycleMin));
        cycleMin = 1e300;
        cycleMax = -1e300;
      }
      if (step % std::max(1, perCycle / 10) == 0) {
        std::snprintf(line, sizeof line,
                      "pitching step %5d  t %8.3f  alpha %7.3f  CL %9.5f  CM %9.5f  Newton %2d  "
                      "GMRES %4d  drop %.1e%s\n",
                      step, t, incidence, r.forces.lift, r.forces.moment, r.newtonIterations,
                      r.linearIterations, r.residualDrop, r.converged ? "" : "  (not converged)");
        progress << line << std::flush;
      }
    }
    writeVolumeSolution(outDir + "/pitching-final", mesh, dual, solver.state(), conditions);
    for (std::size_t c = 0; c < result.cycleLiftAmplitude.size(); ++c)
      progress << "pitching cycle " << c + 1 << ": CL amplitude " << result.cycleLiftAmplitude[c]
               << '\n';
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress << "flow: done in " << result.seconds << " s\n";
  return result;
}

} // namespace flow
