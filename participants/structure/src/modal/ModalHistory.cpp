#include "modal/ModalHistory.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace tether::structure {
namespace {

// The wind-off frequencies and generalized masses (and damping ratios), as comments: a flutter
// tool weighs the modal coordinates with them (the energy of mode j is M_j omega_j^2 q_j^2 / 2)
// and builds its structure from them.
void writeModeComments(std::ostream& csv, const ModeSet& modes, bool damping) {
  csv << "# frequencies_hz:";
  for (const Mode& mode : modes.modes)
    csv << ' ' << mode.frequency;
  csv << "\n# generalized_masses:";
  for (const Mode& mode : modes.modes)
    csv << ' ' << mode.generalizedMass;
  if (damping) {
    csv << "\n# damping_ratios:";
    for (const Mode& mode : modes.modes)
      csv << ' ' << mode.dampingRatio;
  }
  csv << '\n';
}

} // namespace

ModalHistory::ModalHistory(const ModalSetup& setup, std::ostream& log)
    : setup_(setup), log_(log),
      path_((std::filesystem::path(setup.outputDirectory) / "history.csv").string()) {
  std::filesystem::create_directories(setup.outputDirectory);
  csv_.open(path_);
  if (!csv_)
    throw std::runtime_error(path_ + ": cannot write the history");
  const SparseMatrix gu = displacementOperator(setup.modes);
  monitor_ = gu.middleRows(3 * setup.monitorPoint, 3);
  const Eigen::Vector3d& p = setup.modes.points[setup.monitorPoint];
  char where[128];
  std::snprintf(where, sizeof where, "# monitored point %d at (%.6g, %.6g, %.6g) m\n",
                setup.monitorPoint, p.x(), p.y(), p.z());
  csv_ << where;
  writeModeComments(csv_, setup.modes, false);
  csv_ << "time";
  for (int n : setup.modeNumbers)
    csv_ << ",q" << n;
  csv_ << ",ux,uy,uz\n";
}

void ModalHistory::record(const TimeIntegrator& integrator) {
  const int step = integrator.state().step;
  const Vector& q = integrator.displacement();
  const Eigen::Vector3d u = monitor_ * q;
  if (step % setup_.outputEvery == 0) {
    char field[32];
    std::snprintf(field, sizeof field, "%.9g", integrator.time());
    csv_ << field;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      std::snprintf(field, sizeof field, ",%.9e", q(i));
      csv_ << field;
    }
    for (int c = 0; c < 3; ++c) {
      std::snprintf(field, sizeof field, ",%.9e", u(c));
      csv_ << field;
    }
    csv_ << '\n';
  }
  if (setup_.printEvery > 0 && step % setup_.printEvery == 0) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "structure-modal: step %d  t = %.5f s  u_monitor = (%.4e, %.4e, %.4e) m\n", step,
                  integrator.time(), u.x(), u.y(), u.z());
    log_ << line << std::flush;
  }
}

GeneralizedForceHistory::GeneralizedForceHistory(const ModalSetup& setup)
    : path_((std::filesystem::path(setup.outputDirectory) / "forced-motion.csv").string()) {
  std::filesystem::create_directories(setup.outputDirectory);
  csv_.open(path_);
  if (!csv_)
    throw std::runtime_error(path_ + ": cannot write the forced-motion record");
  csv_.precision(17); // the structure a flutter model is built with: every digit
  writeModeComments(csv_, setup.modes, true);
  csv_ << "time";
  for (int n : setup.modeNumbers)
    csv_ << ",q" << n;
  for (int n : setup.modeNumbers)
    csv_ << ",Q" << n;
  csv_ << '\n';
}

void GeneralizedForceHistory::record(double time, const Vector& q, const Vector& load) {
  char field[32];
  std::snprintf(field, sizeof field, "%.9g", time);
  csv_ << field;
  for (const Vector* v : {&q, &load})
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      std::snprintf(field, sizeof field, ",%.12e", (*v)(i));
      csv_ << field;
    }
  csv_ << '\n' << std::flush; // a run cut short keeps what it computed
}

} // namespace tether::structure
