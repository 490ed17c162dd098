#include "participant/DataContext.hpp"

#include <algorithm>

namespace tether::impl {
namespace {

/// Where the sample at s goes: the start sample (s = nullopt, or a waveform restarted at 0) or
/// a new slot; the caller fills it.
std::span<double> slotFor(coupling::Waveform& w, std::optional<double> s) {
  if (!s) {
    w.keepStartOnly();
    return w.values(0);
  }
  return w.appendSlot(*s);
}

void reconcile(const DataContext& field, std::span<double> values, bool sum) {
  if (field.overlap)
    field.overlap->reconcile(values, field.components, sum);
}

/// Maps `in` into `out` (and the moments into `moments`), or zeros where this rank holds no
/// vertex of one side.
void mapOne(const MappedField& m, std::span<const double> in, std::span<const double> rotations,
            std::span<double> out, std::span<double> moments, int components) {
  if (!m.mapping) {
    std::fill(out.begin(), out.end(), 0.0);
    std::fill(moments.begin(), moments.end(), 0.0);
    return;
  }
  m.mapping->map(in, out, components, {rotations, moments});
}

} // namespace

void DataContext::pushWritten(std::optional<double> s) {
  if (isSent) {
    const std::span<double> slot = slotFor(waveform, s);
    std::copy(written.begin(), written.end(), slot.begin());
    reconcile(*this, slot, false); // on a received mesh: the owner's value on every copy
  }
  for (const MappedField& m : writeMappings) {
    const std::span<double> out = slotFor(m.target->waveform, s);
    const std::span<double> moments =
        m.moments ? slotFor(m.moments->waveform, s) : std::span<double>();
    const std::span<const double> rotations =
        m.rotations ? std::span<const double>(m.rotations->written) : std::span<const double>();
    mapOne(m, written, rotations, out, moments, components);
    reconcile(*m.target, out, m.conservative);
    if (m.moments)
      reconcile(*m.moments, moments, true);
  }
}

void DataContext::pullRead() {
  // A plain mapping into one target may reuse the mapped start: no companion, whose other
  // waveform could have changed, and no second mapping writing the same target.
  const bool reusable = readMappings.size() == 1;
  for (MappedField& m : readMappings) {
    const coupling::Waveform& source = m.source->waveform;
    if (m.rotations)
      rotationScratch_.resize(m.rotations->waveform.valueCount());
    const bool plain = reusable && m.mapping && !m.rotations && !m.moments;
    int first = 0;
    if (plain && source.id(0) == m.lastFrom && waveform.sampleCount() > 1) {
      waveform.moveToNextWindow(); // the previous window's mapped end is this window's start
      first = 1;
    } else if (plain && source.id(0) == m.startFrom) {
      waveform.keepStartOnly(); // another iteration of the same window
      first = 1;
    }
    m.startFrom = source.id(0);
    m.lastFrom = source.id(source.sampleCount() - 1);
    for (int i = first; i < source.sampleCount(); ++i) {
      const std::optional<double> s = i == 0 ? std::nullopt : std::optional(source.time(i));
      const std::span<double> out = slotFor(waveform, s);
      const std::span<double> moments =
          m.moments ? slotFor(m.moments->waveform, s) : std::span<double>();
      if (m.rotations) // the rotations at the same instant
        m.rotations->waveform.sample(source.time(i), rotationScratch_);
      mapOne(m, source.values(i), rotationScratch_, out, moments, components);
    }
  }
}

} // namespace tether::impl
