#pragma once
// Unsteady ALE time stepping: BDF2 (BDF1 on the first step) with dual time stepping (thesis
// §3.1.4): each physical step solves
//   (a0 V^{n+1} U^{n+1} - a1 V^n U^n + a2 V^{n-1} U^{n-1}) / dt + R(U^{n+1}) = 0
// by Newton-Krylov on the first-order Jacobian, with a pseudo-time term for robustness.
// Grid fluxes come from exact swept volumes combined with the same BDF weights, so the
// geometric conservation law holds discretely and a uniform flow stays uniform on any motion.
#include "solver/EulerDiscretization.hpp"
#include "solver/FlowConditions.hpp"
#include "solver/Forces.hpp"
#include "solver/ImplicitSystem.hpp"

#include <iosfwd>
#include <vector>

namespace flow {

struct UnsteadySettings {
  double residualDrop = 1e-3; // inner convergence: unsteady residual reduced by this factor
  double absoluteTolerance = 1e-12;
  int maxNewtonIterations = 20;
  double pseudoCfl = 1e6;       // dual time step; large = pure Newton
  bool matrixFree = true;       // Jacobian-free Newton-Krylov (else first-order defect correction)
  double linearTolerance = 0.1; // GMRES relative tolerance per Newton step (inexact Newton)
  bool extrapolate = true;      // start Newton from U^n + (dt/dt_prev)(U^n - U^{n-1})
};

struct StepReport {
  int step = 0;
  double time = 0.0;
  int newtonIterations = 0;
  int linearIterations = 0;
  double residualDrop = 1.0;
  bool converged = false;
  int limitedUpdates = 0; // Newton updates scaled back to keep density and energy positive
  bool fellBack = false;  // Newton from the guess failed; the step started again from U^n
  int assemblies = 0;     // first-order matrices assembled and factorised (0: one kept)
  ForceCoefficients forces;
};

/// Everything a step depends on — solution and volumes at n, n-1, n-2, swept volumes, node
/// coordinates, time — so that an implicit coupling can repeat a time window bit for bit.
struct UnsteadyCheckpoint {
  std::vector<State> U, Uold, Uolder;
  std::vector<double> V, Vold, Volder;
  std::vector<double> edgeSwept, boundarySwept, previousEdgeSwept, previousBoundarySwept;
  DualMesh::Metrics mesh;
  double time = 0.0, previousDt = 0.0;
  int steps = 0;
};

class UnsteadySolver {
public:
  UnsteadySolver(EulerDiscretization& discretization, DualMesh& mesh,
                 const FlowConditions& conditions, std::vector<State> initial,
                 UnsteadySettings settings = {});

  /// Advances by dt, moving the nodes to `newNodes` (pass the current nodes for a fixed mesh).
  StepReport step(double dt, const std::vector<Vec3>& newNodes);

  UnsteadyCheckpoint checkpoint() const;
  /// Back to a checkpoint: the state, the time levels and the mesh (its saved metrics, the same
  /// bits as recomputing them from the saved nodes).
  void restore(const UnsteadyCheckpoint& saved);

  /// The next step's Newton iteration starts from `guess` instead of U^n (e.g. the previous
  /// coupling sub-iteration's U^{n+1}). Its convergence is still measured against the residual
  /// of U^n, so the step meets the same tolerance as without a guess, in fewer iterations; a
  /// guess Newton cannot use is dropped for U^n (StepReport::fellBack).
  /// `keepPreconditioner`: when this step was tried before (a coupling sub-iteration after
  /// restore), precondition with the first-order matrix and ILU that try assembled instead of
  /// assembling them again; the guess lies within the coupling's correction of that try's state,
  /// so the preconditioner is as good and the answer changes only within the Newton tolerance
  /// (the assembly and factorisation were a seventh of a coupled AGARD step).
  void startNextStepFrom(std::vector<State> guess, bool keepPreconditioner = false);

  const std::vector<State>& state() const { return U_; }
  double time() const { return time_; }
  int steps() const { return steps_; }

private:
  EulerDiscretization& disc_;
  DualMesh& mesh_;
  FlowConditions conditions_;
  UnsteadySettings settings_;
  ImplicitSystem system_;
  std::vector<State> U_, Uold_, Uolder_;
  std::vector<State> guess_; // empty: the next step starts from U^n
  std::vector<double> V_, Vold_, Volder_;
  std::vector<double> edgeSwept_, boundarySwept_, previousEdgeSwept_, previousBoundarySwept_;
  double time_ = 0.0, previousDt_ = 0.0;
  int steps_ = 0;
  int assembledForStep_ = -1;       // steps_ when system_ was last assembled
  bool keepPreconditioner_ = false; // the next step reuses it (startNextStepFrom)
};

} // namespace flow
