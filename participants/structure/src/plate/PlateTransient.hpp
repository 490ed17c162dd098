#pragma once
// The FE plate's transient response (analysis = transient), direct or by modal superposition:
// the integrator, the interface operators, the load.* force, and the records (history.csv,
// modal-history.csv, final.vtu). Standalone it steps itself (runStandalone); coupled, the
// program's adapter steps it through the coupling with observer() and extraLoad().
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include "InputFile.hpp"
#include "dynamics/StructuralInterface.hpp"
#include "dynamics/TimeIntegrator.hpp"
#include "plate/ModalMonitor.hpp"
#include "plate/PlateInput.hpp"

namespace tether::structure {

class PlateTransient {
public:
  PlateTransient(const participant::InputFile& in, const Plate& plate,
                 std::filesystem::path output);

  TimeIntegrator& integrator() { return *integrator_; }
  const StructuralInterface& interface() const { return interface_; }
  // The load.* force at t in the system's DOFs (0 after load.duration): alone, or added to the
  // coupled loads (the thesis' impulse start).
  Vector loadAt(double t) const;
  // Records one state: history.csv (monitor.grid, monitor.w_grids), modal-history.csv.
  void record(double t, const TimeIntegrator& state);
  std::function<void(double, const TimeIntegrator&, const Vector&)> observer() {
    return [this](double t, const TimeIntegrator& state, const Vector&) { record(t, state); };
  }
  std::function<Vector(double)> extraLoad() const {
    return [this](double t) { return loadAt(t); };
  }

  void runStandalone(); // time.steps steps under loadAt
  void finish();        // final.vtu and the summary line

private:
  Vector toFull(const Vector& q) const;

  const participant::InputFile& in_;
  const Plate& plate_;
  std::filesystem::path output_;
  Eigen::MatrixXd basis_; // modal superposition: mass-normalized modes; empty: direct
  StructuralInterface interface_;
  std::unique_ptr<TimeIntegrator> integrator_;
  Vector load_; // the load.* point load, system DOFs
  double duration_ = 0, dt_ = 0;
  bool halfSine_ = false;
  int monitor_ = -1;                  // node of monitor.grid
  std::vector<int> extra_, extraIds_; // monitor.w_grids: nodes and GRID ids
  std::ofstream history_;
  std::unique_ptr<ModalMonitor> modalMonitor_;
  std::chrono::steady_clock::time_point started_;
};

} // namespace tether::structure
