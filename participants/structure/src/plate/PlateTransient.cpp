#include "plate/PlateTransient.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "plate/ModalAnalysis.hpp"
#include "plate/PlateInterface.hpp"
#include "plate/ShellVtuWriter.hpp"

namespace tether::structure {

PlateTransient::PlateTransient(const participant::InputFile& in, const Plate& plate,
                               std::filesystem::path output)
    : in_(in), plate_(plate), output_(std::move(output)) {
  const std::string method = in.text("transient.method");
  if (method != "direct" && method != "modal")
    throw std::runtime_error(in.file() + ": transient.method must be direct or modal, not '" +
                             method + "'");
  // Modal superposition: q = Phi eta with mass-normalized modes, so M = I and K = diag(omega^2).
  SecondOrderSystem system = plate.system;
  if (method == "modal") {
    const ModalResult modes = computeModes(plate.system, in.integer("transient.modes"));
    basis_ = modes.shapes;
    const auto count = basis_.cols();
    system.mass = Eigen::MatrixXd::Identity(count, count).sparseView();
    Vector omega2 = (2 * M_PI * modes.frequencies).array().square();
    system.stiffness = Eigen::MatrixXd(omega2.asDiagonal()).sparseView();
    system.damping.resize(count, count);
    std::printf("structure-plate: modal superposition of %d modes (%.3f .. %.3f Hz)\n",
                static_cast<int>(count), modes.frequencies(0), modes.frequencies(count - 1));
  }
  const Eigen::MatrixXd* modal = basis_.size() ? &basis_ : nullptr;
  interface_ = plateInterface(plate.model, plate.assembled, modal);

  dt_ = in.number("time.step");
  integrator_ =
      makeTimeIntegrator(in.text("integrator"), system, dt_, in.number("integrator.rho_infinity"));
  const Vector reduced = plate.assembled.restrict(pointLoad(in, plate));
  load_ = modal ? Vector(basis_.transpose() * reduced) : reduced;
  duration_ = in.number("load.duration");
  const std::string shape = in.text("load.shape");
  if (shape != "constant" && shape != "half-sine")
    in.fail("load.shape", "must be constant or half-sine, not '" + shape + "'");
  halfSine_ = shape == "half-sine";
  if (halfSine_ && !(duration_ > 0))
    in.fail("load.shape", "a half-sine needs load.duration > 0");
  const Vector zero = Vector::Zero(system.size());
  integrator_->initialize(zero, zero, loadAt(0));

  if (in.integer("monitor.grid"))
    monitor_ = gridIndex(plate.model, in.integer("monitor.grid"), "monitor.grid");
  // More grids' vertical displacement, e.g. the tip's leading and trailing edge.
  if (in.text("monitor.w_grids") != "-") {
    std::istringstream ids(in.text("monitor.w_grids"));
    for (std::string id; ids >> id;) {
      int grid = 0;
      try {
        grid = std::stoi(id);
      } catch (const std::exception&) {
        in.fail("monitor.w_grids", "'" + id + "' is not a GRID id");
      }
      extra_.push_back(gridIndex(plate.model, grid, "monitor.w_grids"));
      extraIds_.push_back(grid);
    }
  }
  history_.open(output_ / "history.csv");
  history_ << "time,u,v,w,rx,ry,rz";
  for (const int id : extraIds_)
    history_ << ",w_" << id;
  history_ << '\n';
  history_.precision(12);
  if (const int count = in.integer("monitor.modes"); count > 0)
    modalMonitor_ = std::make_unique<ModalMonitor>(plate.system, computeModes(plate.system, count),
                                                   (output_ / "modal-history.csv").string());
  record(0, *integrator_);
  started_ = std::chrono::steady_clock::now();
}

// A half-sine pulse excites little above 1/duration: no ringing of the mesh's highest modes,
// which the three-level Newmark scheme does not damp.
Vector PlateTransient::loadAt(double t) const {
  if (duration_ > 0 && t >= duration_ - 1e-12 * dt_)
    return Vector::Zero(load_.size());
  const double factor = halfSine_ ? std::sin(M_PI * t / duration_) : 1.0;
  return Vector(factor * load_);
}

Vector PlateTransient::toFull(const Vector& q) const {
  return plate_.assembled.expand(basis_.size() ? Vector(basis_ * q) : q);
}

void PlateTransient::record(double t, const TimeIntegrator& state) {
  if (modalMonitor_)
    modalMonitor_->record(t, basis_.size() ? Vector(basis_ * state.displacement())
                                           : state.displacement());
  if (monitor_ < 0 && extra_.empty())
    return;
  const Vector full = toFull(state.displacement());
  history_ << t;
  for (int c = 0; c < 6; ++c)
    history_ << ',' << (monitor_ >= 0 ? full(6 * monitor_ + c) : 0.0);
  for (const int n : extra_)
    history_ << ',' << full(6 * n + 2);
  history_ << '\n';
}

void PlateTransient::runStandalone() {
  const int steps = in_.integer("time.steps");
  for (int step = 1; step <= steps; ++step) {
    integrator_->advance(loadAt(step * dt_));
    record(integrator_->time(), *integrator_);
    if (step % std::max(1, steps / 10) == 0 || step == steps)
      std::printf("structure-plate: step %d / %d, t = %.5g s\n", step, steps, integrator_->time());
  }
}

void PlateTransient::finish() {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  writeShellVtu(plate_.model, {{"displacement", toFull(integrator_->displacement())}},
                (output_ / "final.vtu").string());
  std::printf("structure-plate: transient done in %.3f s; wrote %s\n", seconds,
              (output_ / "history.csv").c_str());
}

} // namespace tether::structure
