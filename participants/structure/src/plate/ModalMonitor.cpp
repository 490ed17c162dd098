#include "plate/ModalMonitor.hpp"

#include <stdexcept>

namespace tether::structure {

ModalMonitor::ModalMonitor(const SecondOrderSystem& system, ModalResult modes,
                           const std::string& path)
    : modes_(std::move(modes)), out_(path) {
  if (!out_)
    throw std::runtime_error("cannot write " + path);
  // Phi' M Phi = I for mass-normalized shapes, so Phi' M recovers q exactly from u = Phi q.
  projector_ = modes_.shapes.transpose() * system.mass;
  // The wind-off frequencies first, as a comment: the tool weighs the coordinates with them.
  out_ << "# frequencies_hz:";
  for (Eigen::Index m = 0; m < modes_.frequencies.size(); ++m)
    out_ << ' ' << modes_.frequencies(m);
  out_ << "\ntime";
  for (int m = 1; m <= count(); ++m)
    out_ << ",q" << m;
  out_ << '\n';
  out_.precision(12);
}

void ModalMonitor::record(double time, const Vector& u) {
  const Vector q = projector_ * u;
  out_ << time;
  for (Eigen::Index m = 0; m < q.size(); ++m)
    out_ << ',' << q(m);
  out_ << '\n';
}

} // namespace tether::structure
