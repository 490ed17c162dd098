#pragma once
// The flow solver as a coupling participant, without the coupling API (adapter.cpp drives it):
// the wall surface as the interface, dimensional in and out (the solver itself works with
// rho_inf = 1, c_inf = 1 and mesh lengths), mesh deformation from the wall displacements every
// step and sub-iteration, loads at the wall vertices, and checkpoints that rewind a time window
// bit for bit.
#include "app/FlowCase.hpp"
#include "mesh/WallSurface.hpp"

#include <functional>
#include <memory>

namespace flow {

/// SI units of the free stream and the mesh: dimensional = scale x non-dimensional.
struct FlowScales {
  double length = 1.0;                       // metres per mesh unit
  double density = 1.0;                      // rho_inf, kg/m^3
  double pressure = 1.0 / heatCapacityRatio; // p_inf, Pa (the default keeps the solver's units)
  double speedOfSound() const { return std::sqrt(heatCapacityRatio * pressure / density); }
  double time() const { return length / speedOfSound(); } // seconds per unit time
  double stress() const { return density * speedOfSound() * speedOfSound(); } // Pa per unit p
};

/// New coordinates of every mesh node for given wall-vertex displacements (mesh units).
using MeshDeformer = std::function<std::vector<Vec3>(const std::vector<Vec3>& wallDisplacements)>;

/// The deformation of the deformation.* keys for this wall; every update is checked for
/// inverted cells and a volume ratio below deformation.min_volume_ratio (clear error).
MeshDeformer makeMeshDeformer(const FlowSetup& setup, const WallSurface& wall);

/// The FlowScales of the coupling.* keys.
FlowScales flowScales(const participant::InputFile& in);

/// The wall markers of coupling.wall (default: every marker whose boundary kind is wall).
std::vector<std::string> couplingWallMarkers(const FlowSetup& setup);

struct CoupledFlowCheckpoint {
  UnsteadyCheckpoint solver;
};

class CoupledFlow {
public:
  CoupledFlow(FlowSetup& setup, WallSurface wall, MeshDeformer deformer, FlowScales scales,
              UnsteadySettings settings);

  const WallSurface& wall() const { return wall_; }
  /// Undeformed wall vertex positions, metres.
  std::vector<Vec3> wallPositions() const;
  /// One physical step of dtSeconds to the wall displacement given (metres, from the undeformed
  /// wall), the volume mesh deformed to match.
  StepReport step(double dtSeconds, const std::vector<Vec3>& wallDisplacement);
  /// Force on each wall vertex, N (3D) or N per metre of span (2D), global components.
  std::vector<Vec3> wallForces() const;
  /// p - p_inf at each wall vertex, Pa.
  std::vector<double> wallPressures() const;
  double time() const { return solver_.time() * scales_.time(); }
  const UnsteadySolver& solver() const { return solver_; }

  CoupledFlowCheckpoint checkpoint() const { return {solver_.checkpoint()}; }
  /// Back to the checkpoint. Without warmStart the repeated step is bit for bit the first try;
  /// with it, its Newton iteration starts from the state just computed (the previous
  /// sub-iteration's U^{n+1}): the same tolerance, reached in fewer iterations.
  /// `keepPreconditioner` (with `warmStart` only): the repeat also keeps the last try's
  /// first-order matrix and ILU (UnsteadySolver::startNextStepFrom).
  void restore(const CoupledFlowCheckpoint& saved, bool warmStart = false,
               bool keepPreconditioner = false) {
    std::vector<State> iterate = warmStart ? solver_.state() : std::vector<State>{};
    solver_.restore(saved.solver);
    if (warmStart)
      solver_.startNextStepFrom(std::move(iterate), keepPreconditioner);
  }

private:
  FlowSetup& setup_;
  WallSurface wall_;
  MeshDeformer deformer_;
  FlowScales scales_;
  UnsteadySolver solver_;
};

} // namespace flow
