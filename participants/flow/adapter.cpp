#include "adapter.hpp"

#include "app/CoupledFlow.hpp"
#include "io/ParallelOutput.hpp"

#include <tether/MPI.hpp>
#include <tether/Participant.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace flow {
namespace {

// Interface values (dim components per vertex) <-> 3-component vectors.
std::vector<double> flatten(const std::vector<Vec3>& v, int dim) {
  std::vector<double> out;
  out.reserve(v.size() * dim);
  for (const auto& x : v)
    for (int d = 0; d < dim; ++d)
      out.push_back(x[d]);
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& v, int dim) {
  std::vector<Vec3> out(v.size() / dim, Vec3{0, 0, 0});
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int d = 0; d < dim; ++d)
      out[k][d] = v[k * dim + d];
  return out;
}

} // namespace

MPI_Comm flowCommunicator() {
  return tether::applicationCommunicator();
}

void runCoupledFlowCase(const std::string& inputPath, std::ostream& progress, MPI_Comm comm) {
  const auto setup = prepareFlowCase(inputPath, progress, comm);
  const auto& in = setup->in;
  if (in.text("run.mode") != "coupled")
    throw std::runtime_error(in.file() + ": runCoupledFlowCase needs run.mode = coupled");
  if (in.text("coupling.config") == "-")
    in.fail("coupling.config", "run.mode = coupled needs the preCICE configuration file");
  const std::string write = in.text("coupling.write");
  if (write != "force" && write != "pressure")
    in.fail("coupling.write", "must be force or pressure, not '" + write + "'");
  // Each rank couples the wall nodes it owns.
  const Halo& halo = setup->dual->halo();
  WallSurface wall = ownedPart(extractWallSurface(setup->mesh, couplingWallMarkers(*setup)), halo);
  MeshDeformer deformer = makeMeshDeformer(*setup, wall);
  CoupledFlow flow(*setup, std::move(wall), std::move(deformer), flowScales(in),
                   unsteadySettings(in));

  MPI_Comm participantComm = comm;
  tether::Participant participant(in.text("coupling.participant"), in.path("coupling.config"),
                                  halo.rank(), halo.size(), &participantComm);
  const std::string mesh = in.text("coupling.mesh");
  const int dim = setup->mesh.dimension;
  if (participant.getMeshDimensions(mesh) != dim)
    throw std::runtime_error(in.file() + ": mesh '" + mesh + "' has " +
                             std::to_string(participant.getMeshDimensions(mesh)) +
                             " dimensions in the configuration, the flow mesh " +
                             std::to_string(dim));
  const std::vector<double> positions = flatten(flow.wallPositions(), dim);
  std::vector<tether::VertexID> ids(flow.wall().nodes.size());
  participant.setMeshVertices(mesh, positions, ids);
  if (participant.requiresMeshConnectivityFor(mesh)) {
    for (const auto& e : flow.wall().edges)
      participant.setMeshEdge(mesh, ids[e[0]], ids[e[1]]);
    for (const auto& t : flow.wall().triangles)
      participant.setMeshTriangle(mesh, ids[t[0]], ids[t[1]], ids[t[2]]);
  }
  const std::string loadName =
      write == "force" ? in.text("coupling.force") : in.text("coupling.pressure_data");
  auto writeLoads = [&] {
    if (write == "force")
      participant.writeData(mesh, loadName, ids, flatten(flow.wallForces(), dim));
    else
      participant.writeData(mesh, loadName, ids, flow.wallPressures());
  };
  if (participant.requiresInitialData())
    writeLoads();
  participant.initialize();

  const std::string displacementName = in.text("coupling.displacement");
  const double ownStep = in.number("coupling.time_step");
  const int outputEvery = in.integer("coupling.output_every");
  const bool warmStart = in.flag("coupling.warm_start");
  const bool keepPreconditioner = in.flag("coupling.keep_preconditioner");
  std::ofstream history; // rank 0 writes it
  if (isRoot(*setup->dual))
    history.open(setup->outputDirectory + "/coupled-history.csv");
  history.precision(15); // the coupling tests compare runs to 1e-10
  // Per window: the last sub-iteration's Newton and GMRES iterations, the sub-iterations, and over
  // all of them the flow steps that ended unconverged and the warm starts Newton could not use.
  history << "window,time,CL,CD,CM,newton,gmres,iterations,unconverged,fallbacks\n";
  std::vector<double> displacement(ids.size() * dim);
  CoupledFlowCheckpoint saved = flow.checkpoint();
  int window = 0, iterations = 1, unconverged = 0, fallbacks = 0;
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) {
      saved = flow.checkpoint();
      iterations = 1;
    }
    const double dt = ownStep > 0 ? std::min(ownStep, participant.getMaxTimeStepSize())
                                  : participant.getMaxTimeStepSize();
    participant.readData(mesh, displacementName, ids, dt, displacement);
    const StepReport r = flow.step(dt, unflatten(displacement, dim));
    unconverged += r.converged ? 0 : 1;
    fallbacks += r.fellBack ? 1 : 0;
    writeLoads();
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint()) {
      flow.restore(saved, warmStart, keepPreconditioner);
      ++iterations;
      continue;
    }
    if (!participant.isTimeWindowComplete())
      continue;
    ++window;
    history << window << ',' << flow.time() << ',' << r.forces.lift << ',' << r.forces.drag << ','
            << r.forces.moment << ',' << r.newtonIterations << ',' << r.linearIterations << ','
            << iterations << ',' << unconverged << ',' << fallbacks << '\n';
    unconverged = fallbacks = 0;
    // An unconverged step says how far its residual got (log10 of the drop), so a stall near
    // the tolerance can be told from a diverging Newton.
    char unconvergedNote[80] = "";
    if (!r.converged)
      std::snprintf(unconvergedNote, sizeof unconvergedNote,
                    "  (flow step not converged: log10 drop %.2f)", std::log10(r.residualDrop));
    char line[240];
    std::snprintf(
        line, sizeof line,
        "coupled window %5d  t %.6g s  CL %9.5f  CM %9.5f  Newton %2d  iterations %2d%s%s\n",
        window, flow.time(), r.forces.lift, r.forces.moment, r.newtonIterations, iterations,
        unconvergedNote, r.fellBack ? "  (Newton from the guess failed: restarted from U^n)" : "");
    progress << line << std::flush;
    if (outputEvery > 0 && window % outputEvery == 0)
      writeVolumeSolution(setup->outputDirectory + "/coupled-" + std::to_string(window),
                          setup->mesh, *setup->dual, flow.solver().state(), setup->conditions);
  }
  participant.finalize();
  progress << "flow: coupling ended after " << window << " time windows, t = " << flow.time()
           << " s\n";
}

} // namespace flow
