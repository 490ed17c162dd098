#include "acceleration/QuasiNewtonAcceleration.hpp"

#include "acceleration/Checks.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tether::acceleration {

namespace {
int totalSize(const std::vector<DataBlock>& blocks, bool primaryOnly = false) {
  int size = 0;
  for (const auto& block : blocks) {
    if (block.primary || !primaryOnly)
      size += block.size;
  }
  return size;
}
std::vector<DataBlock> primaryBlocks(std::vector<DataBlock> blocks) {
  std::erase_if(blocks, [](const DataBlock& b) { return !b.primary; });
  return blocks;
}
} // namespace

QuasiNewtonAcceleration::QuasiNewtonAcceleration(const config::AccelerationConfig& config,
                                                 std::vector<DataBlock> blocks,
                                                 const InnerProducts& products, std::string name)
    : name_(std::move(name)), omega_(config.relaxation),
      enforceInitialRelaxation_(config.enforceInitialRelaxation),
      maxColumns_(config.maxUsedIterations), windowsReused_(config.timeWindowsReused),
      filter_(config.filter), filterLimit_(config.filterLimit), size_(totalSize(blocks)),
      primary_(totalSize(blocks, true)),
      preconditioner_(config.preconditioner, config.preconditionerFreezeAfter,
                      primaryBlocks(std::move(blocks)), products),
      V_(primary_, 0), W_(size_, 0), residual_(size_), oldResidual_(size_), oldValues_(size_),
      scaled_(primary_) {
  checkRelaxation(omega_, name_ + " initial relaxation");
  if (maxColumns_ < 0 || windowsReused_ < 0) {
    throw Error(name_ + " needs max-used-iterations >= 0 and time-windows-reused >= 0, got " +
                std::to_string(maxColumns_) + " and " + std::to_string(windowsReused_));
  }
  if (filter_ != config::FilterType::None && !(filterLimit_ >= 0.0 && filterLimit_ < 1.0)) {
    throw Error("The " + name_ + " filter limit must be in [0, 1), got " +
                std::to_string(filterLimit_));
  }
  qr_.setInnerProducts(products);
  products_ = &products;
  preconditioner_.setUpdateOnThreshold(config.preconditionerUpdateOnThreshold);
  qr_.reset(primary_);
}

void QuasiNewtonAcceleration::makeRoomAtFront() {
  if (cols_ + 1 > V_.cols()) { // grow geometrically, at most to the column limit
    const int capacity = std::max(cols_ + 1, std::min(2 * cols_ + 4, maxColumns_ + 1));
    Eigen::MatrixXd v(primary_, capacity), w(size_, capacity);
    v.leftCols(cols_) = V_.leftCols(cols_);
    w.leftCols(cols_) = W_.leftCols(cols_);
    V_.swap(v);
    W_.swap(w);
    alpha_.resize(capacity);
  }
  for (int j = cols_; j > 0; --j) {
    V_.col(j) = V_.col(j - 1);
    W_.col(j) = W_.col(j - 1);
  }
  ++cols_;
  if (windowColumns_.empty())
    windowColumns_.push_front(0);
  ++windowColumns_.front();
}

void QuasiNewtonAcceleration::removeColumn(int j) {
  for (int c = j; c < cols_ - 1; ++c) {
    V_.col(c) = V_.col(c + 1);
    W_.col(c) = W_.col(c + 1);
  }
  --cols_;
  columnRemoved(j);
  // The window owning column j loses it; a window left without columns is forgotten (as in
  // preCICE, even the current one: its next column then counts for the window before).
  int first = 0;
  for (auto it = windowColumns_.begin(); it != windowColumns_.end(); ++it) {
    if (j < first + *it) {
      if (--*it == 0)
        windowColumns_.erase(it);
      break;
    }
    first += *it;
  }
}

void QuasiNewtonAcceleration::clearColumns() {
  cols_ = 0;
  columnsCleared();
  windowColumns_.assign(1, 0);
  qr_.reset(primary_);
  qrValid_ = true;
}

void QuasiNewtonAcceleration::rebuildQR(double limit) {
  qr_.reset(primary_);
  for (int j = 0; j < cols_;) {
    scaled_ = V_.col(j);
    preconditioner_.apply(scaled_);
    if (qr_.insertColumn(qr_.cols(), scaled_, limit)) {
      ++j;
    } else {
      removeColumn(j);
      ++deleted_;
    }
  }
  qrValid_ = true;
}

void QuasiNewtonAcceleration::applyQR1Filter() {
  // preCICE's QR1: newest column first, the threshold taken anew after each deletion, rounds
  // repeated until one deletes nothing; a single column is never deleted.
  const bool absolute = filter_ == config::FilterType::QR1Absolute;
  for (bool deleted = true; deleted && qr_.cols() > 1;) {
    deleted = false;
    for (int i = 0; i < qr_.cols();) {
      const double threshold = filterLimit_ * (absolute ? 1.0 : qr_.R().norm());
      if (std::abs(qr_.R()(i, i)) < threshold) {
        qr_.deleteColumn(i);
        removeColumn(i);
        ++deleted_;
        deleted = true;
      } else {
        ++i;
      }
    }
  }
}

bool QuasiNewtonAcceleration::qr3NeedsRebuild() {
  // Oldest to second-newest: a diagonal entry of R small against its (scaled) column.
  for (int i = cols_ - 1; i > 0; --i) {
    scaled_ = V_.col(i);
    preconditioner_.apply(scaled_);
    if (std::abs(qr_.R()(i, i)) < filterLimit_ * products_->norm(scaled_))
      return true;
  }
  return false;
}

void QuasiNewtonAcceleration::dropOldestColumns(int keep) {
  while (cols_ > keep) {
    if (qrValid_) {
      qr_.deleteColumn(cols_ - 1);
    }
    removeColumn(cols_ - 1);
    ++dropped_;
  }
}

void QuasiNewtonAcceleration::addDifference(const Eigen::Ref<const Eigen::VectorXd>& values) {
  // At the column limit the oldest goes first (preCICE shifts it out as the new one comes in).
  dropOldestColumns(std::max(0, maxColumns_ - 1));
  makeRoomAtFront();
  V_.col(0) = (residual_ - oldResidual_).head(primary_); // dr_k, of the listed data
  W_.col(0) = values - oldValues_;                       // dx~_k
  columnAdded();
  if (qrValid_ && filter_ != config::FilterType::QR2) {
    scaled_ = V_.col(0);
    preconditioner_.apply(scaled_);
    if (!qr_.insertColumn(0, scaled_)) {
      removeColumn(0); // numerically dependent (e.g. a repeated iterate)
      ++deleted_;
    }
  } else {
    qrValid_ = false;
  }
}

void QuasiNewtonAcceleration::filterColumns() {
  using config::FilterType;
  if (filter_ == FilterType::QR2 || (filter_ == FilterType::QR3 && !qrValid_)) {
    rebuildQR(filterLimit_);
  } else {
    if (!qrValid_)
      rebuildQR(0.0);
    if (filter_ == FilterType::QR1 || filter_ == FilterType::QR1Absolute)
      applyQR1Filter();
    if (filter_ == FilterType::QR3 && qr3NeedsRebuild())
      rebuildQR(filterLimit_);
  }
}

void QuasiNewtonAcceleration::performAcceleration(std::span<double> values,
                                                  std::span<const double> previous, int iteration) {
  checkSizes(values, previous, size_);
  const Eigen::Map<const Eigen::VectorXd> x(previous.data(), size_);
  Eigen::Map<Eigen::VectorXd> out(values.data(), size_); // x~_k on entry
  residual_ = out - x;
  const bool windowStart = iteration <= 1 || !hasOld_;
  if (windowStart) {
    deleted_ = dropped_ = 0;
  }
  const bool relax = windowStart && (firstWindow_ || enforceInitialRelaxation_);
  if (!windowStart) {
    addDifference(out);
  }
  oldResidual_ = residual_;
  oldValues_ = out;
  hasOld_ = true;
  if (relax) {
    out = x + omega_ * residual_; // constant relaxation with the initial relaxation
    return;
  }
  if (windowStart && cols_ == 0 && windowsReused_ == 0 && backupCols_ > 0) {
    // The last window converged at once and added nothing: the one before it gives the columns.
    cols_ = backupCols_;
    V_ = backupV_;
    W_ = backupW_;
    windowColumns_.assign(1, cols_);
    qrValid_ = false;
    columnsCleared();
  }
  if (preconditioner_.update(out.head(primary_), residual_.head(primary_), iteration)) {
    qrValid_ = false; // the factorisation is of P V: redo it with the new weights
  }
  filterColumns();
  // alpha = -(P V)^+ P r: the least-squares coefficients of the residual (Degroote 2009, eq. 12).
  scaled_ = residual_.head(primary_);
  preconditioner_.apply(scaled_);
  if (cols_ > 0)
    qr_.solveLeastSquares(scaled_, alpha_.head(cols_));
  quasiNewtonUpdate(out);
  if (windowStart && windowsReused_ == 0) {
    // The last window's columns served this first iteration only (preCICE: pending deletion).
    if (cols_ > 0) {
      backupV_ = V_.leftCols(cols_);
      backupW_ = W_.leftCols(cols_);
      backupCols_ = cols_;
    }
    clearColumns();
  }
}

void QuasiNewtonAcceleration::iterationsConverged(std::span<const double> values,
                                                  std::span<const double> previous) {
  checkSizes(values, previous, size_);
  if (hasOld_) { // the converged iterate's difference (preCICE adds it here)
    const Eigen::Map<const Eigen::VectorXd> x(previous.data(), size_);
    const Eigen::Map<const Eigen::VectorXd> out(values.data(), size_);
    residual_ = out - x;
    addDifference(out);
    firstWindow_ = false;
  }
  hasOld_ = false;
  if (!windowColumns_.empty() && windowColumns_.front() == 0)
    windowColumns_.pop_front(); // a window that added nothing does not count as reused
  windowConverged();
  preconditioner_.windowCompleted();
  if (windowsReused_ == 0 && enforceInitialRelaxation_) {
    clearColumns(); // the next window starts from relaxation anyway
    return;
  }
  // time-windows-reused = 0 keeps them for the next window's first iteration.
  if (windowsReused_ > 0 && static_cast<int>(windowColumns_.size()) > windowsReused_)
    dropOldestColumns(cols_ - windowColumns_.back()); // the oldest window (its entry goes too)
  windowColumns_.push_front(0);
}

void IQNILSAcceleration::quasiNewtonUpdate(Eigen::Ref<Eigen::VectorXd> out) {
  // Without columns preCICE's update is zero: x_{k+1} = x~_k.
  if (W().cols() > 0)
    out.noalias() += W() * alpha(); // Degroote 2009, eq. 13
}

} // namespace tether::acceleration
