// createAcceleration: validates the data layout and builds the configured method.
#include "acceleration/Acceleration.hpp"
#include "acceleration/AitkenAcceleration.hpp"
#include "acceleration/ConstantRelaxation.hpp"
#include "acceleration/IQNIMVJAcceleration.hpp"
#include "acceleration/QuasiNewtonAcceleration.hpp"

#include <utility>

namespace tether::acceleration {

std::unique_ptr<Acceleration> createAcceleration(const config::AccelerationConfig& config,
                                                 std::vector<DataBlock> blocks,
                                                 const InnerProducts& products) {
  int size = 0, primary = 0;
  bool secondarySeen = false;
  for (const auto& block : blocks) {
    if (block.primary && secondarySeen)
      throw Error("Accelerated data \"" + block.name +
                  "\" is listed after data that is not: the listed data must come first");
    secondarySeen = secondarySeen || !block.primary;
    primary += block.primary ? block.size : 0;
    if (block.size < 0 || block.offset != size) {
      throw Error("Accelerated data \"" + block.name + "\" has offset " +
                  std::to_string(block.offset) + " and size " + std::to_string(block.size) +
                  ", but the data blocks must be contiguous, in order, starting at 0 (expected "
                  "offset " +
                  std::to_string(size) + ")");
    }
    size += block.size;
  }
  switch (config.type) {
  case config::AccelerationType::Constant:
    return std::make_unique<ConstantRelaxation>(config.relaxation, size);
  case config::AccelerationType::Aitken: {
    auto aitken = std::make_unique<AitkenAcceleration>(config.relaxation, size, primary, products);
    std::vector<DataBlock> listed;
    for (const DataBlock& b : blocks)
      if (b.primary)
        listed.push_back(b);
    if (listed.size() > 1)
      aitken->usePreconditioner(config, std::move(listed));
    return aitken;
  }
  case config::AccelerationType::IQNILS:
    return std::make_unique<IQNILSAcceleration>(config, std::move(blocks), products);
  case config::AccelerationType::IQNIMVJ:
    return std::make_unique<IQNIMVJAcceleration>(config, std::move(blocks), products);
  }
  throw Error("Unknown acceleration type");
}

} // namespace tether::acceleration
