#include "solver/UnsteadySolver.hpp"
#include "solver/UpdateLimiter.hpp"

#include "solver/SteadySolver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace flow {

UnsteadySolver::UnsteadySolver(EulerDiscretization& discretization, DualMesh& mesh,
                               const FlowConditions& conditions, std::vector<State> initial,
                               UnsteadySettings settings)
    : disc_(discretization), mesh_(mesh), conditions_(conditions), settings_(settings),
      system_(mesh, discretization.variables(), settings.linearTolerance, 100),
      U_(std::move(initial)), V_(mesh.volumes()) {}

UnsteadyCheckpoint UnsteadySolver::checkpoint() const {
  return {U_,
          Uold_,
          Uolder_,
          V_,
          Vold_,
          Volder_,
          edgeSwept_,
          boundarySwept_,
          previousEdgeSwept_,
          previousBoundarySwept_,
          mesh_.metrics(),
          time_,
          previousDt_,
          steps_};
}

void UnsteadySolver::restore(const UnsteadyCheckpoint& saved) {
  U_ = saved.U;
  Uold_ = saved.Uold;
  Uolder_ = saved.Uolder;
  V_ = saved.V;
  Vold_ = saved.Vold;
  Volder_ = saved.Volder;
  edgeSwept_ = saved.edgeSwept;
  boundarySwept_ = saved.boundarySwept;
  previousEdgeSwept_ = saved.previousEdgeSwept;
  previousBoundarySwept_ = saved.previousBoundarySwept;
  guess_.clear();
  mesh_.restore(saved.mesh);
  time_ = saved.time;
  previousDt_ = saved.previousDt;
  steps_ = saved.steps;
}

void UnsteadySolver::startNextStepFrom(std::vector<State> guess, bool keepPreconditioner) {
  guess_ = std::move(guess);
  keepPreconditioner_ = keepPreconditioner && assembledForStep_ == steps_;
}

StepReport UnsteadySolver::step(double dt, const std::vector<Vec3>& newNodes) {
  if (!(dt > 0))
    throw std::runtime_error("unsteady step: dt must be positive");
  const int n = mesh_.nodeCount(), nv = disc_.variables();
  // Shift time levels.
  Uolder_ = std::move(Uold_);
  Uold_ = U_;
  Volder_ = std::move(Vold_);
  Vold_ = V_;
  previousEdgeSwept_ = std::move(edgeSwept_);
  previousBoundarySwept_ = std::move(boundarySwept_);
  // Move the mesh: swept volumes over this step, then new metrics.
  mesh_.sweptVolumes(mesh_.nodes(), newNodes, edgeSwept_, boundarySwept_);
  mesh_.update(newNodes);
  V_ = mesh_.volumes();

  // BDF2 with variable step ratio r = dt / dt_prev (BDF1 on the first step).
  const bool bdf2 = steps_ > 0;
  const double r = bdf2 ? dt / previousDt_ : 0.0;
  const double a0 = bdf2 ? (1 + 2 * r) / (1 + r) : 1.0;
  const double a1 = bdf2 ? 1 + r : 1.0;
  const double a2 = bdf2 ? r * r / (1 + r) : 0.0;
  // Grid volume fluxes with the same weights: sum over faces = (a0 V^{n+1} - a1 V^n + a2
  // V^{n-1})/dt. Written as a0 S^{n+1} - a2 S^n with S the swept volumes (a0 - a1 + a2 = 0).
  auto combine = [&](const std::vector<double>& now, const std::vector<double>& before) {
    std::vector<double> theta(now.size());
    for (std::size_t k = 0; k < now.size(); ++k)
      theta[k] = (a0 * now[k] - (bdf2 ? a2 * before[k] : 0.0)) / dt;
    return theta;
  };
  disc_.setGridFluxes(combine(edgeSwept_, previousEdgeSwept_),
                      combine(boundarySwept_, previousBoundarySwept_));

  StepReport report;
  report.step = steps_ + 1;
  report.time = time_ + dt;
  std::vector<State> spatial, R, dU;
  std::vector<double> pseudo, diagonal(n);
  // R = the spatial residual plus the BDF time derivative, at the current U_; returns its norm.
  auto unsteadyResidual = [&](int iteration) {
    disc_.residual(U_, spatial);
    R = spatial;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < nv; ++k) {
        double unsteady = a0 * V_[i] * U_[i][k] - a1 * Vold_[i] * Uold_[i][k];
        if (bdf2)
          unsteady += a2 * Volder_[i] * Uolder_[i][k];
        R[i][k] += unsteady / dt;
      }
    const double norm = residualNorm(R, mesh_.halo());
    if (!std::isfinite(norm))
      throw std::runtime_error("unsteady step " + std::to_string(report.step) +
                               ", Newton iteration " + std::to_string(iteration) +
                               ": the residual is not a number");
    return norm;
  };
  // Newton from the current U_ to the tolerance relative to `first`; gives up at once where the
  // start's residual exceeds `worst`. `residualReady`: R already holds the start's residual.
  // `keep`: precondition with the matrix assembled before (startNextStepFrom).
  auto newton = [&](double first, double worst, bool residualReady, bool keep) {
    report.converged = false;
    for (int iteration = 0; iteration <= settings_.maxNewtonIterations; ++iteration) {
      const double norm = iteration == 0 && residualReady ? first : unsteadyResidual(iteration);
      if (iteration == 0 && norm > worst)
        return;
      report.residualDrop = norm / first;
      if (report.residualDrop <= settings_.residualDrop || norm <= settings_.absoluteTolerance) {
        report.converged = true;
        return;
      }
      if (iteration == settings_.maxNewtonIterations)
        return;
      disc_.localTimeSteps(U_, settings_.pseudoCfl, pseudo);
      for (int i = 0; i < n; ++i)
        diagonal[i] = a0 * V_[i] / dt + V_[i] / pseudo[i];
      // The first-order matrix only preconditions the matrix-free Newton: assemble it once per
      // step and keep its ILU for the step's later Newton iterations.
      if ((iteration == 0 && !keep) || !settings_.matrixFree) {
        system_.assemble(disc_, U_, diagonal);
        assembledForStep_ = steps_;
        ++report.assemblies;
      }
      // Newton on the full second-order residual, matrix-free; the assembled first-order matrix
      // preconditions (settings_.matrixFree = false: defect correction with that matrix alone).
      report.linearIterations +=
          (settings_.matrixFree ? system_.solveMatrixFree(disc_, U_, spatial, R, diagonal, dU)
                                : system_.solve(R, dU))
              .iterations;
      // As in the steady solver: at most a 20 % drop of density or energy per update (a no-op
      // in smooth, resolved steps; it keeps an overshooting update at a shock from going
      // negative).
      const double scale = limitUpdate(mesh_, U_, dU, nv).scale;
      report.limitedUpdates += scale < 1.0;
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < nv; ++k)
          U_[i][k] += scale * dU[i][k];
      ++report.newtonIterations;
    }
  };
  if (guess_.empty() && settings_.extrapolate && bdf2) {
    guess_ = U_;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < nv; ++k)
        guess_[i][k] += r * (Uold_[i][k] - Uolder_[i][k]);
  }
  // The convergence reference is always the residual of U^n on the new mesh, so a warm start
  // (startNextStepFrom, the extrapolation) meets the same tolerance as a cold one.
  const double reference = unsteadyResidual(0);
  const double first = reference > 0 ? reference : 1.0;
  const double unbounded = std::numeric_limits<double>::infinity();
  if (!guess_.empty()) {
    if (guess_.size() != U_.size())
      throw std::invalid_argument("unsteady step: the initial guess has " +
                                  std::to_string(guess_.size()) + " states for " +
                                  std::to_string(U_.size()) + " nodes");
    // A guess is only a shortcut: where Newton from it fails (a shock that moved by a cell
    // extrapolates into a non-physical double shock; measured at M 0.89 in the Isogai case),
    // the step starts again from U^n.
    std::vector<State> start = U_;
    U_ = std::move(guess_);
    guess_.clear();
    bool failed = false;
    try {
      // a guess worse than U^n is dropped at once
      newton(first, reference, false, keepPreconditioner_);
    } catch (const std::runtime_error&) {
      failed = true;
    }
    if (failed || !report.converged) {
      U_ = std::move(start);
      report.fellBack = true;
      newton(first, unbounded, false, false);
    }
  } else {
    newton(first, unbounded, reference > 0, false);
  }
  keepPreconditioner_ = false;
  time_ += dt;
  previousDt_ = dt;
  ++steps_;
  report.forces = computeForces(disc_, U_, conditions_);
  return report;
}

} // namespace flow
