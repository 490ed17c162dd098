#include "coupling/CouplingScheme.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <utility>

namespace tether::coupling {

using config::SchemeType;

CouplingScheme::CouplingScheme(const config::CouplingSchemeConfig& config,
                               std::string localParticipant, utils::Logger& logger,
                               utils::Profiler& profiler)
    : config_(config), local_(std::move(localParticipant)),
      type_(config.type == SchemeType::Multi ? SchemeType::ParallelImplicit : config.type),
      isFirst_(config.type == SchemeType::Multi ? local_ != config.controller
                                                : local_ == config.first),
      logger_(logger), profiler_(profiler), windows_(config) {
  for (const auto& [first, second] : config.pairs())
    if (first == local_ || second == local_)
      peers_.emplace_back().name = first == local_ ? second : first;
  if (peers_.empty())
    throw Error("internal: '" + local_ + "' is not part of its coupling scheme");
}

void CouplingScheme::addData(CouplingData data, bool sends, const std::string& peer) {
  for (Peer& p : peers_)
    if (p.name == peer) {
      (sends ? p.sends : p.receives).push_back(std::move(data));
      return;
    }
  throw Error("internal: '" + peer + "' is not a peer of '" + local_ + "' in its coupling scheme");
}

void CouplingScheme::setChannel(const std::string& peer, m2n::Channel& channel) {
  for (Peer& p : peers_)
    if (p.name == peer)
      p.channel = &channel;
}

template <class F> void CouplingScheme::forEachData(F&& f) {
  for (Peer& p : peers_)
    for (auto* list : {&p.sends, &p.receives})
      for (CouplingData& d : *list)
        f(d);
}

CouplingData* CouplingScheme::find(const std::string& data, const std::string& mesh) {
  CouplingData* found = nullptr;
  forEachData([&](CouplingData& d) {
    if (!found && d.data == data && d.mesh == mesh)
      found = &d;
  });
  return found;
}

bool CouplingScheme::isReceived(const CouplingData& d) const {
  return std::any_of(peers_.begin(), peers_.end(), [&](const Peer& p) {
    return std::any_of(p.receives.begin(), p.receives.end(),
                       [&](const CouplingData& r) { return &r == &d; });
  });
}

void CouplingScheme::receiveAll(bool lagged) {
  for (Peer& p : peers_)
    receiveFields(p, lagged);
}

void CouplingScheme::initialize() {
  for (const Peer& p : peers_)
    if (!p.channel)
      throw Error("internal: no channel to '" + p.name + "' in the coupling scheme of '" + local_ +
                  "'");
  initializeMeasuresAndAcceleration();
  // Initial data goes first participant first in every scheme; in a serial scheme the first's
  // initial values are the start of the second's first window (what it reads at the window
  // start), then the first's window 1 arrives as its end.
  const bool serial = config_.isSerial();
  if (serial && isFirst_) {
    sendInitialFields(only());
    receiveInitialFields(only());
  } else if (serial) {
    receiveInitialFields(only());
    sendInitialFields(only());
    receiveFields(only(), /*lagged=*/false); // the first participant's window 1
  } else if (isFirst_) {
    sendInitialFields(only());
    receiveInitialFields(only());
  } else {
    for (Peer& p : peers_) { // the second, or a multi scheme's controller
      receiveInitialFields(p);
      sendInitialFields(p);
    }
  }
  startIterations();
}

void CouplingScheme::initializeMeasuresAndAcceleration() {
  // Convergence and acceleration are the second participant's job (preCICE convention).
  if (isImplicit() && !isFirst_) {
    // Distributed data: weights count each vertex once over the ranks.
    auto products = [&](std::vector<double> weights) {
      return ranks_ ? acceleration::InnerProducts(ranks_, std::move(weights))
                    : acceleration::InnerProducts();
    };
    auto weightsOf = [](const CouplingData& d) {
      return d.weights.empty() ? std::vector<double>(d.valueCount(), 1.0) : d.weights;
    };
    for (const auto& m : config_.measures) {
      const CouplingData* d = find(m.data, m.mesh);
      if (!d)
        throw Error("internal: convergence measure on data '" + m.data + "' that '" + local_ +
                    "' does not exchange");
      measures_.emplace_back(m);
      measureProducts_.push_back(products(weightsOf(*d)));
      find(m.data, m.mesh)->tracked = true;
    }
    if (config_.acceleration) {
      std::vector<acceleration::DataBlock> blocks;
      std::vector<double> weights;
      int offset = 0;
      for (const auto& a : config_.acceleration->data) {
        CouplingData* d = find(a.data, a.mesh);
        if (!d)
          throw Error("internal: acceleration of data '" + a.data + "' that '" + local_ +
                      "' does not exchange");
        accelerated_.push_back(d);
        d->tracked = true;
        const auto w = weightsOf(*d);
        weights.insert(weights.end(), w.begin(), w.end());
        blocks.push_back({a.data + "@" + a.mesh, offset, d->valueCount(), a.scaling});
        offset += d->valueCount();
      }
      // preCICE updates the data it does not list too, with the listed data's relaxation or
      // quasi-Newton coefficients: in a serial scheme all the second participant sends, in a
      // parallel or multi scheme all exchanged data.
      forEachData([&](CouplingData& d) {
        if ((config_.isSerial() && isReceived(d)) ||
            std::find(accelerated_.begin(), accelerated_.end(), &d) != accelerated_.end())
          return;
        accelerated_.push_back(&d);
        d.tracked = true;
        const auto w = weightsOf(d);
        weights.insert(weights.end(), w.begin(), w.end());
        blocks.push_back({d.data + "@" + d.mesh, offset, d.valueCount(), 1.0, false});
        offset += d.valueCount();
      });
      accelerationProducts_ = products(std::move(weights));
      acceleration_ = acceleration::createAcceleration(*config_.acceleration, std::move(blocks),
                                                       accelerationProducts_);
      accelerationValues_.resize(offset);
      accelerationPrevious_.resize(offset);
    }
  }
}

void CouplingScheme::startIterations() {
  iteration_ = 1;
  writeCheckpoint_ = isImplicit() && windows_.ongoing();
  // Only measured or accelerated fields need the previous iterate; copying every field each
  // window would cost a pass over memory per field (about 3 ms for 1e6 vectors).
  forEachData([](CouplingData& d) {
    if (d.tracked) {
      auto start = std::as_const(*d.waveform).values(0); // read only: keeps the sample's id
      d.previousIteration.assign(start.begin(), start.end());
    }
  });
  for (auto& m : measures_)
    m.newWindow();
}

void CouplingScheme::moveToNextWindow() {
  forEachData([](CouplingData& d) {
    if (d.movesWaveform)
      d.waveform->moveToNextWindow();
  });
  windows_.nextWindow();
  windowComplete_ = true;
  startIterations();
}

void CouplingScheme::completeWindow() {
  windowComplete_ = false;
  const bool lagged = true;
  switch (type_) {
  case SchemeType::SerialExplicit:
    sendFields(only());
    if (isFirst_) {
      receiveFields(only(), lagged);
      moveToNextWindow();
    } else {
      moveToNextWindow();
      if (isCouplingOngoing())
        receiveFields(only(), !lagged);
    }
    return;
  case SchemeType::ParallelExplicit:
    if (isFirst_) {
      sendFields(only());
      receiveFields(only(), lagged);
    } else {
      receiveFields(only(), lagged);
      sendFields(only());
    }
    moveToNextWindow();
    return;
  case SchemeType::SerialImplicit:
  case SchemeType::ParallelImplicit:
  case SchemeType::Multi:
    break;
  }

  bool converged;
  maxIterationsReached_ = false;
  if (isFirst_) {
    sendFields(only());
    converged = receiveConvergence(only());
    receiveFields(only(), !lagged);
  } else {
    // Parallel: the first participants' iterates of this window (a multi scheme's controller:
    // all of them), then one decision for all.
    if (!config_.isSerial())
      receiveAll(!lagged);
    converged = measureAndAccelerate();
    for (Peer& p : peers_) {
      sendConvergence(p, converged);
      sendFields(p);
    }
  }
  ++totalIterations_;
  if (logs_ && converged)
    logs_->windowCompleted(windows_.window(), totalIterations_, iteration_,
                           iteration_ >= config_.minIterations &&
                               (config_.maxIterations < 0 || iteration_ < config_.maxIterations),
                           acceleration_ ? acceleration_->columns() : std::nullopt);
  logger_.info("coupling", "time window " + std::to_string(windows_.window()) + " iteration " +
                               std::to_string(iteration_) +
                               (!converged              ? ": not converged, repeating"
                                : maxIterationsReached_ ? ": max-iterations reached, moving on"
                                                        : ": converged"));
  if (converged) {
    moveToNextWindow();
    if (config_.isSerial() && !isFirst_ && isCouplingOngoing())
      receiveFields(only(), !lagged); // the first participant's next window
    return;
  }
  for (Peer& p : peers_)
    for (auto& d : p.sends)
      d.waveform->keepStartOnly();
  ++iteration_;
  windows_.repeatWindow();
  readCheckpoint_ = true;
  if (config_.isSerial() && !isFirst_)
    receiveFields(only(), !lagged); // the first participant's next iterate
}

void CouplingScheme::writeIterationLogs() {
  if (isImplicit())
    logs_ = std::make_unique<IterationLogs>(local_, isFirst_ ? nullptr : &measures_,
                                            !isFirst_ && acceleration_ && acceleration_->columns());
}

void CouplingScheme::holdWindow() {
  if (isImplicit())
    throw Error("internal: an implicit coupling scheme cannot hold its window");
  for (auto& d : only().sends)
    d.waveform->keepStartOnly();
  windows_.repeatWindow();
}

bool CouplingScheme::measureAndAccelerate() {
  bool allConverged = true, oneSuffices = false;
  std::string report;
  for (std::size_t i = 0; i < measures_.size(); ++i) {
    ConvergenceMeasure& m = measures_[i];
    CouplingData* d = find(m.config().data, m.config().mesh);
    // preCICE stores the first previous iterate after the participant's own initial data but
    // before the partner's: in the very first iteration received data are measured against
    // zero, initialized or not.
    const bool first = windows_.window() == 1 && iteration_ == 1 && isReceived(*d);
    if (first)
      zeros_.assign(d->previousIteration.size(), 0.0);
    const bool ok = m.measure(first ? zeros_ : d->previousIteration,
                              std::as_const(*d->waveform).last(), measureProducts_[i]);
    allConverged = allConverged && ok;
    oneSuffices = oneSuffices || (ok && m.config().suffices);
    report += (report.empty() ? "" : "; ") + m.describe();
  }
  if (!report.empty())
    logger_.info("coupling", report);
  if (logs_)
    logs_->iteration(windows_.window(), iteration_, measures_);
  bool converged = (allConverged || oneSuffices) && iteration_ >= config_.minIterations;
  if (!converged && iteration_ >= config_.maxIterations) {
    for (const auto& m : measures_)
      if (m.config().strict && !m.converged())
        throw Error("strict convergence measure on data '" + m.config().data + "' (" +
                    m.config().where.file + ":" + std::to_string(m.config().where.line) +
                    ") did not converge within max-iterations " +
                    std::to_string(config_.maxIterations) + " in time window " +
                    std::to_string(windows_.window()) + ": " + m.describe());
    // With min-iterations == max-iterations the user asked for a fixed count: no warning.
    if (!measures_.empty() && config_.minIterations < config_.maxIterations)
      logger_.warning("coupling", "time window " + std::to_string(windows_.window()) +
                                      " did not converge within max-iterations " +
                                      std::to_string(config_.maxIterations) + "; moving on");
    maxIterationsReached_ = true;
    converged = true;
  }
  if (acceleration_) {
    gatherAccelerated();
    if (converged)
      acceleration_->iterationsConverged(accelerationValues_, accelerationPrevious_);
    else
      accelerate();
  }
  forEachData([](CouplingData& d) {
    if (d.tracked) {
      auto end = std::as_const(*d.waveform).last();
      d.previousIteration.assign(end.begin(), end.end());
    }
  });
  return converged;
}

void CouplingScheme::gatherAccelerated() {
  std::size_t offset = 0;
  for (CouplingData* d : accelerated_) {
    auto end = std::as_const(*d->waveform).last();
    std::copy(end.begin(), end.end(), accelerationValues_.begin() + offset);
    std::copy(d->previousIteration.begin(), d->previousIteration.end(),
              accelerationPrevious_.begin() + offset);
    offset += end.size();
  }
}

void CouplingScheme::accelerate() {
  auto scope = profiler_.scope("acceleration");
  acceleration_->performAcceleration(accelerationValues_, accelerationPrevious_, iteration_);
  // The acceleration corrects the window end; substep samples get the same correction scaled
  // linearly in time, so the start value (already converged) stays fixed.
  std::size_t offset = 0;
  for (CouplingData* d : accelerated_) {
    Waveform& w = *d->waveform;
    const int n = w.valueCount();
    std::vector<double> correction(n);
    auto end = w.last();
    for (int i = 0; i < n; ++i)
      correction[i] = accelerationValues_[offset + i] - end[i];
    for (int s = 1; s < w.sampleCount(); ++s) {
      auto v = w.values(s);
      const double weight = w.time(s) / w.time(w.sampleCount() - 1);
      for (int i = 0; i < n; ++i)
        v[i] += weight * correction[i];
    }
    offset += n;
  }
}

} // namespace tether::coupling
