#pragma once
// Interface quasi-Newton methods (preCICE's BaseQNAcceleration): the columns of residual and
// iterate differences, their QR factorisation, filters, preconditioner and window handling, shared
// by the two update rules — IQN-ILS (below) and IQN-IMVJ (IQNIMVJAcceleration.hpp).
//
// IQN-ILS, inverse Jacobian from a least-squares model (Degroote et al. 2009, "Performance of a
// new partitioned procedure versus a monolithic procedure in fluid-structure interaction",
// Sec. 3; Haelterman et al. 2016; preCICE docs "acceleration:IQN-ILS"):
//
//   V = [dr_0, ..., dr_{n-1}],  dr_i = r_i - r_{i-1}       (newest column first)
//   W = [dx~_0, ..., dx~_{n-1}], dx~_i = x~_i - x~_{i-1}
//   alpha = argmin ||P V alpha + P r_k||   (Degroote 2009, eq. 12, with the preconditioner P)
//   x_{k+1} = x~_k + W alpha              (Degroote 2009, eq. 13)
//
// As in preCICE the listed data are "primary": only their residuals build V, the preconditioner
// and the least-squares problem; W, the update and the relaxation cover every data the scheme
// accelerates (serial: all the second participant sends; parallel and multi: all exchanged).
// V and W are stored unscaled; the QR factorisation is of P V. It is updated incrementally
// (Givens insertion at the front, deletion at the back) while the weights are unchanged and the
// filter is not QR2; it is recomputed from scratch (column by column, newest first) when the
// preconditioner weights change, and in every iteration for QR2 (as preCICE does).
//
// Filters (preCICE docs, "filter"; Haelterman et al. 2016, Sec. 4):
//   QR1: after the factorisation, delete every column i with |R_ii| < limit * ||R||_F (the
//        Frobenius norm is taken once, before any deletion).
//   QR2: while (re)building the factorisation newest column first, a column whose part
//        orthogonal to the previously accepted (newer) columns has norm < limit * ||column|| is
//        deleted (so older, redundant information is what goes).
//   QR1-absolute: as QR1 with the threshold limit itself.
//   QR3: the factorisation is kept up to date as for QR1; it is rebuilt the QR2 way when the
//        preconditioner weights change or when some |R_ii| (but the newest) < limit ||P v_i||.
//   Independently of the filter, columns that are numerically dependent (||v_orth|| <= 1e-12
//   ||v||, e.g. zero columns from repeated iterates) are never accepted.
// Deleted columns are removed from V and W alike.
//
// Window handling as preCICE's (BaseQNAcceleration): the converged iterate's difference is added
// too, when the window converges. The first iteration of a window has no new difference; it uses
// constant relaxation with the initial relaxation in the first window (until a window needed more
// than one iteration), when enforce-initial-relaxation is set, or when no column exists;
// otherwise the kept columns give a quasi-Newton step. max-used-iterations caps the columns
// (oldest dropped); time-windows-reused = N keeps the columns of the last N windows that added
// any (the current one included), the oldest window dropped first. With N = 0 the last window's
// columns serve the next window's first iteration and are cleared after it (kept aside for a
// window that converges at once: the one after it reuses them).
#include "acceleration/Acceleration.hpp"
#include "acceleration/Preconditioner.hpp"
#include "acceleration/QRFactorization.hpp"

#include <Eigen/Core>

#include <deque>
#include <string>

namespace tether::acceleration {

class QuasiNewtonAcceleration : public Acceleration {
public:
  /// `name` ("IQN-ILS", "IQN-IMVJ") names the method in errors.
  QuasiNewtonAcceleration(const config::AccelerationConfig& config, std::vector<DataBlock> blocks,
                          const InnerProducts& products, std::string name);

  void performAcceleration(std::span<double> values, std::span<const double> previous,
                           int iteration) override;
  void iterationsConverged(std::span<const double> values,
                           std::span<const double> previous) override;
  std::optional<Columns> columns() const override { return Columns{cols_, deleted_, dropped_}; }

  const Preconditioner& preconditioner() const { return preconditioner_; }
  const QRFactorization& qr() const { return qr_; }

protected:
  /// Adds the quasi-Newton step to `out` (= x~_k on entry); alpha() = -(P V)^+ P r is solved.
  virtual void quasiNewtonUpdate(Eigen::Ref<Eigen::VectorXd> out) = 0;
  // Hooks for methods that keep matrices in step with the columns (IMVJ's W~).
  virtual void columnAdded() {}            // V.col(0), W.col(0) are new
  virtual void columnRemoved(int /*j*/) {} // column j of V and W is gone
  virtual void columnsCleared() {}         // V and W were replaced or emptied
  virtual void windowConverged() {}        // after the window's last column, before trimming
  /// The configured filter on the current columns (rebuilding the factorisation if needed).
  void filterColumns();

  auto V() const { return V_.leftCols(cols_); }
  auto W() const { return W_.leftCols(cols_); }
  auto alpha() const { return alpha_.head(cols_); }
  const Eigen::VectorXd& residual() const { return residual_; } // r_k of every accelerated data
  int size() const { return size_; }
  int primarySize() const { return primary_; }
  int windowsReused() const { return windowsReused_; }
  bool enforcesInitialRelaxation() const { return enforceInitialRelaxation_; }
  const std::string& name() const { return name_; }

private:
  void makeRoomAtFront();           // shift V, W right by one column, cols_ + 1
  void removeColumn(int j);         // from V, W and the window bookkeeping (not from qr_)
  void rebuildQR(double limit);     // qr_ = QR(P V), dropping rejected columns
  void applyQR1Filter();            // QR1 and QR1-absolute
  bool qr3NeedsRebuild();           // QR3: is a diagonal entry of R small against its column?
  void dropOldestColumns(int keep); // until cols_ <= keep, counted as dropped
  /// Adds the difference to the last iterate (values = H(x_k), previous = x_k) at the front.
  void addDifference(const Eigen::Ref<const Eigen::VectorXd>& values);
  void clearColumns();

  std::string name_;
  double omega_;
  bool enforceInitialRelaxation_;
  int maxColumns_;
  int windowsReused_;
  config::FilterType filter_;
  double filterLimit_;
  int size_;    // all data the acceleration updates
  int primary_; // the listed data (first in the vector): residuals, V and the preconditioner
  Preconditioner preconditioner_;
  QRFactorization qr_;
  const InnerProducts* products_;
  bool qrValid_ = false;

  Eigen::MatrixXd V_, W_; // primary_ resp. size_ x capacity, columns [0, cols_) used, newest first
  int cols_ = 0;
  std::deque<int> windowColumns_{0}; // columns per window, front = current window

  bool hasOld_ = false;     // an iterate of this window is stored (not its first iteration)
  bool firstWindow_ = true; // no window has yet needed more than one iteration
  int deleted_ = 0, dropped_ = 0;
  // time-windows-reused = 0: the columns cleared after a first iteration, for a window after one
  // that converged at once.
  Eigen::MatrixXd backupV_, backupW_;
  int backupCols_ = 0;
  Eigen::VectorXd residual_, oldResidual_, oldValues_, scaled_, alpha_;
};

/// IQN-ILS: x_{k+1} = x~_k + W alpha.
class IQNILSAcceleration final : public QuasiNewtonAcceleration {
public:
  IQNILSAcceleration(const config::AccelerationConfig& config, std::vector<DataBlock> blocks,
                     const InnerProducts& products = serialInnerProducts())
      : QuasiNewtonAcceleration(config, std::move(blocks), products, "IQN-ILS") {}

private:
  void quasiNewtonUpdate(Eigen::Ref<Eigen::VectorXd> out) override;
};

} // namespace tether::acceleration
