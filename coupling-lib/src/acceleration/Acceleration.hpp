#pragma once
// Acceleration of the fixed-point iteration x_{k+1} = H(x_k) inside one implicit time window.
// The coupling scheme hands over the concatenation of all accelerated data (window-end values);
// the acceleration overwrites it with the next iterate. Residual r_k = H(x_k) - x_k.
#include "acceleration/InnerProducts.hpp"
#include "config/Configuration.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tether::acceleration {

/// One data field inside the concatenated vector: [offset, offset + size).
struct DataBlock {
  std::string name; // "Data@Mesh", for messages
  int offset = 0;
  int size = 0;
  double scaling = 1.0; // from <data scaling="..."/>, used by the constant preconditioner
  bool primary = true;  // listed in the acceleration; the others (after them) are only updated
};

class Acceleration {
public:
  virtual ~Acceleration() = default;

  /// One iteration. On entry `values` holds H(x_k) (what the solvers just produced), `previous`
  /// holds x_k (what they were given). On exit `values` holds x_{k+1}.
  /// `iteration` counts from 1 within the current time window.
  virtual void performAcceleration(std::span<double> values, std::span<const double> previous,
                                   int iteration) = 0;

  /// The current window converged (or hit max-iterations) with the solvers' output `values`
  /// (H(x_k)) from the input `previous` (x_k); neither is changed. Keeps what later windows may
  /// reuse (IQN: the last difference too, as preCICE adds it).
  virtual void iterationsConverged(std::span<const double> values,
                                   std::span<const double> previous) = 0;

  /// Least-squares columns (IQN) for preCICE's iterations log: used now, and deleted by the
  /// filter or dropped (column limit, old windows) since the current window's first iteration.
  struct Columns {
    int used = 0, deleted = 0, dropped = 0;
  };
  /// Empty for relaxation methods (their log has no column entries).
  virtual std::optional<Columns> columns() const { return std::nullopt; }
  /// Number of columns currently used (IQN), for logging and tests; 0 for relaxation methods.
  int usedColumns() const { return columns() ? columns()->used : 0; }
};

/// Builds the configured acceleration for data laid out as `blocks` (total size = sum of sizes;
/// the listed, primary blocks first).
/// `products` (kept by reference) computes its inner products; serial by default.
std::unique_ptr<Acceleration>
createAcceleration(const config::AccelerationConfig& config, std::vector<DataBlock> blocks,
                   const InnerProducts& products = serialInnerProducts());

} // namespace tether::acceleration
