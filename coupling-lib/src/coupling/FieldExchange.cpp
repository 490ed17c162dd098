// Wire format of the scheme's messages. Per field per exchange: [sampleCount, s_1..s_n], then
// one message with the values of each sample, sent from and received into the waveform's own
// sample buffers, so large fields are never copied into or out of a message;
// plus one int message [converged, window, iteration] from the second to the first participant
// of implicit schemes, which also detects participants that are out of step.
#include "coupling/CouplingScheme.hpp"

#include <tether/Error.hpp>

#include <algorithm>

namespace tether::coupling {
namespace {
void sendSamples(m2n::Channel& channel, const CouplingData& field, int firstSample) {
  const Waveform& w = *field.waveform;
  const int count = w.sampleCount() - firstSample;
  std::vector<double> header{static_cast<double>(count)};
  for (int i = firstSample; i < w.sampleCount(); ++i)
    header.push_back(w.time(i));
  channel.send(std::span<const double>(header));
  for (int i = firstSample; i < w.sampleCount(); ++i)
    channel.sendSample(field.mesh, field.components, w.values(i));
}
} // namespace

void CouplingScheme::handshake(Peer& peer, bool sender) {
  auto scope = profiler_.scope(sender ? "m2n.send.interSync" : "m2n.receive.interSync");
  const int ack[1] = {1};
  if (sender) {
    peer.channel->send(std::span<const int>(ack));
    peer.channel->receiveInts();
    peer.channel->send(std::span<const int>(ack));
  } else {
    peer.channel->receiveInts();
    peer.channel->send(std::span<const int>(ack));
    peer.channel->receiveInts();
  }
}

void CouplingScheme::sendFields(Peer& peer) {
  if (synchronized_ && !peer.sends.empty())
    handshake(peer, true);
  auto scope = profiler_.scope("m2n.send");
  for (auto& field : peer.sends) {
    const Waveform& w = *field.waveform;
    // Without substeps only the window end travels; the receiver interpolates from the start.
    const int first = w.sampleCount() == 1 ? 0 : (field.substeps ? 1 : w.sampleCount() - 1);
    sendSamples(*peer.channel, field, first);
  }
}

void CouplingScheme::receiveFields(Peer& peer, bool lagged) {
  if (synchronized_ && !peer.receives.empty())
    handshake(peer, false);
  auto scope = profiler_.scope("m2n.receive");
  m2n::Channel& channel = *peer.channel;
  for (auto& field : peer.receives) {
    const std::vector<double> header = channel.receiveDoubles();
    const int count = header.empty() ? -1 : static_cast<int>(header[0]);
    if (count < 1 || header.size() != 1 + static_cast<std::size_t>(count))
      throw Error("'" + local_ + "' received a malformed message for data '" + field.label() +
                  "' from '" + peer.name + "'; do both participants use the same configuration?");
    Waveform& w = *field.waveform;
    const double* times = header.data() + 1;
    w.keepStartOnly();
    if (lagged) {
      // Data of the partner's previous window, used as a constant over this one.
      messageBuffer_.resize(w.valueCount());
      for (int i = 0; i + 1 < count; ++i)
        channel.receiveSample(field.mesh, field.components, std::span<double>(messageBuffer_));
      channel.receiveSample(field.mesh, field.components, w.values(0));
      continue;
    }
    // Each sample arrives straight in its waveform slot: no copy of large fields.
    for (int i = 0; i < count; ++i) {
      const std::span<double> slot =
          times[i] <= 0.0 ? (w.keepStartOnly(), w.values(0)) : w.appendSlot(times[i]);
      // Without initial data the first window starts from zero, as in preCICE (the start
      // sample keeps the zeros it was allocated with).
      channel.receiveSample(field.mesh, field.components, slot);
    }
  }
}

void CouplingScheme::sendInitialFields(Peer& peer) {
  for (auto& field : peer.sends)
    if (field.initialize) {
      sendSamples(*peer.channel, field, 0);
    }
}

void CouplingScheme::receiveInitialFields(Peer& peer) {
  for (auto& field : peer.receives)
    if (field.initialize) {
      const std::vector<double> header = peer.channel->receiveDoubles();
      if (header.size() != 2 || header[0] != 1.0)
        throw Error("'" + local_ + "' received malformed initial data '" + field.label() +
                    "' from '" + peer.name + "'");
      field.waveform->keepStartOnly();
      peer.channel->receiveSample(field.mesh, field.components, field.waveform->values(0));
    }
}

void CouplingScheme::sendConvergence(Peer& peer, bool converged) {
  const int message[3] = {converged ? 1 : 0, windows_.window(), iteration_};
  peer.channel->send(std::span<const int>(message));
}

bool CouplingScheme::receiveConvergence(Peer& peer) {
  const std::vector<int> message = peer.channel->receiveInts();
  if (message.size() != 3 || message[1] != windows_.window() || message[2] != iteration_)
    throw Error("'" + local_ + "' and '" + peer.name +
                "' are out of step (time window / iteration differ); do both use the same "
                "configuration file?");
  return message[0] == 1;
}

} // namespace tether::coupling
