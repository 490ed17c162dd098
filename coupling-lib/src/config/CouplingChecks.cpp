// Semantic checks of coupling schemes: participants, time windows, iterations, exchanges,
// convergence measures and acceleration. Rules follow
// https://precice.org/configuration-coupling.html and
// https://precice.org/configuration-acceleration.html
#include "config/SemanticChecks.hpp"

#include "config/Suggestions.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace tether::config {
namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string schemeElement(const CouplingSchemeConfig& s) {
  switch (s.type) {
  case SchemeType::SerialExplicit:
    return "coupling-scheme:serial-explicit";
  case SchemeType::ParallelExplicit:
    return "coupling-scheme:parallel-explicit";
  case SchemeType::SerialImplicit:
    return "coupling-scheme:serial-implicit";
  case SchemeType::ParallelImplicit:
    return "coupling-scheme:parallel-implicit";
  case SchemeType::Multi:
    return "coupling-scheme:multi";
  }
  return "coupling-scheme";
}

std::string accelerationElement(const AccelerationConfig& a) {
  switch (a.type) {
  case AccelerationType::Constant:
    return "acceleration:constant";
  case AccelerationType::Aitken:
    return "acceleration:aitken";
  case AccelerationType::IQNILS:
    return "acceleration:IQN-ILS";
  case AccelerationType::IQNIMVJ:
    return "acceleration:IQN-IMVJ";
  }
  return "acceleration";
}

std::string measureElement(const ConvergenceMeasureConfig& m) {
  switch (m.type) {
  case MeasureType::Absolute:
    return "absolute-convergence-measure";
  case MeasureType::Relative:
    return "relative-convergence-measure";
  case MeasureType::ResidualRelative:
    return "residual-relative-convergence-measure";
  case MeasureType::AbsoluteOrRelative:
    return "absolute-or-relative-convergence-measure";
  }
  return "convergence-measure";
}

/// coupling-scheme:multi: defined, distinct participants, one of them the controller.
bool checkMultiParticipants(CheckContext& c, const CouplingSchemeConfig& s) {
  if (s.participants.size() < 2) {
    c.diagnostics.report(s.where, schemeElement(s), "",
                         "a multi coupling scheme needs at least two <participant name=\"...\"/>",
                         "list every coupled participant, one of them with control=\"yes\"");
    return false;
  }
  bool ok = true;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < s.participants.size(); ++i) {
    const std::string& name = s.participants[i];
    if (c.config.findParticipant(name) == nullptr) {
      c.diagnostics.report(s.participantWheres[i], "participant", "name",
                           "participant " + quoted(name) + " is not defined",
                           suggestName(name, c.participantNames()));
      ok = false;
    } else if (!seen.insert(name).second) {
      c.diagnostics.report(s.participantWheres[i], "participant", "name",
                           "participant " + quoted(name) + " is listed twice", "list it once");
      ok = false;
    }
  }
  if (ok && s.controller.empty()) {
    c.diagnostics.report(
        s.where, schemeElement(s), "",
        "no participant of the multi coupling scheme has control=\"yes\"",
        "mark the one that measures convergence and accelerates, e.g. <participant "
        "name=\"" +
            s.participants.front() + "\" control=\"yes\"/>");
    ok = false;
  }
  return ok;
}

/// Returns false if the scheme's participants are unusable for the remaining checks.
bool checkParticipants(CheckContext& c, const CouplingSchemeConfig& s) {
  if (s.isMulti())
    return checkMultiParticipants(c, s);
  if (s.first.empty() && s.second.empty()) {
    c.diagnostics.report(s.where, schemeElement(s), "",
                         "missing <participants first=\"...\" second=\"...\"/>");
    return false;
  }
  bool ok = true;
  for (const auto& [attribute, name] : {std::pair{"first", s.first}, {"second", s.second}}) {
    if (c.config.findParticipant(name) == nullptr) {
      c.diagnostics.report(s.participantsWhere, "participants", attribute,
                           "participant " + quoted(name) + " is not defined",
                           suggestName(name, c.participantNames()));
      ok = false;
    }
  }
  if (!ok)
    return false;
  if (s.first == s.second) {
    c.diagnostics.report(s.participantsWhere, "participants", "second",
                         "first and second are both " + quoted(s.first),
                         "a coupling scheme couples two different participants");
    return false;
  }
  return true;
}

void checkTimeAndIterations(CheckContext& c, const CouplingSchemeConfig& s) {
  const std::string element = schemeElement(s);
  if (s.timeWindowSize <= 0.0)
    c.diagnostics.report(s.where, element, "", "missing <time-window-size value=\"...\"/>",
                         "Tether needs a fixed time window size greater than 0");
  if (!s.maxTime && !s.maxTimeWindows)
    c.diagnostics.report(s.where, element, "",
                         "needs <max-time value=\"...\"/> or <max-time-windows value=\"...\"/>",
                         "otherwise the coupling never ends");
  if (s.isImplicit() && s.maxIterations < 1)
    c.diagnostics.report(s.where, element, "",
                         "an implicit coupling scheme requires <max-iterations value=\"...\"/>",
                         "it bounds the iterations of a time window that does not converge");
}

void checkDeadlock(CheckContext& c, const CouplingSchemeConfig& s) {
  for (const auto& [first, second] : s.pairs())
    if (c.config.findM2N(first, second) == nullptr)
      c.diagnostics.report(s.where, schemeElement(s), "",
                           "participants " + quoted(first) + " and " + quoted(second) +
                               " have no m2n connection: both participants would wait for each "
                               "other forever in initialize()",
                           "add <m2n:sockets acceptor=\"" + first + "\" connector=\"" + second +
                               "\"/>");
}

void checkExchange(CheckContext& c, const CouplingSchemeConfig& s, const ExchangeConfig& e) {
  bool defined = true;
  if (c.config.findData(e.data) == nullptr) {
    c.diagnostics.report(e.where, "exchange", "data", "data " + quoted(e.data) + " is not defined",
                         suggestName(e.data, c.dataNames()));
    defined = false;
  }
  if (c.config.findMesh(e.mesh) == nullptr) {
    c.diagnostics.report(e.where, "exchange", "mesh", "mesh " + quoted(e.mesh) + " is not defined",
                         suggestName(e.mesh, c.meshNames()));
    defined = false;
  }
  std::string members;
  for (const std::string& m : s.members())
    members += (members.empty() ? "" : ", ") + quoted(m);
  for (const auto& [attribute, name] : {std::pair{"from", e.from}, {"to", e.to}}) {
    if (c.config.findParticipant(name) == nullptr) {
      c.diagnostics.report(e.where, "exchange", attribute,
                           "participant " + quoted(name) + " is not defined",
                           suggestName(name, s.members()));
      defined = false;
    } else if (!s.involves(name)) {
      c.diagnostics.report(e.where, "exchange", attribute,
                           "participant " + quoted(name) + " is not part of this coupling scheme",
                           "its participants are " + members);
      defined = false;
    }
  }
  if (!defined)
    return;
  if (e.from == e.to) {
    c.diagnostics.report(e.where, "exchange", "to", "from and to are both " + quoted(e.from),
                         "an exchange sends data to the other participant");
    return;
  }
  if (s.isMulti() && e.from != s.controller && e.to != s.controller) {
    c.diagnostics.report(e.where, "exchange", "from",
                         "neither " + quoted(e.from) + " nor " + quoted(e.to) +
                             " is the controller " + quoted(s.controller) +
                             " of this multi coupling scheme",
                         "in a multi scheme every exchange goes from or to the controller");
    return;
  }
  for (const auto& [attribute, name] : {std::pair{"from", e.from}, {"to", e.to}}) {
    const ParticipantConfig& p = *c.config.findParticipant(name);
    if (!c.uses(p, e.mesh)) {
      c.diagnostics.report(e.where, "exchange", "mesh",
                           "participant " + quoted(name) + " neither provides nor receives mesh " +
                               quoted(e.mesh) + ", so it cannot " +
                               (name == e.from ? "send" : "receive") + " data on it",
                           "exchange on a mesh one participant provides and the other receives");
      return;
    }
  }
  if (!c.meshUsesData(*c.config.findMesh(e.mesh), e.data))
    c.diagnostics.report(e.where, "exchange", "data",
                         "mesh " + quoted(e.mesh) + " does not use data " + quoted(e.data),
                         "add <use-data name=\"" + e.data + "\"/> to <mesh name=\"" + e.mesh +
                             "\">");
  // preCICE's rule: a constant waveform has no use for substeps, a spline needs them.
  const DataConfig& data = *c.config.findData(e.data);
  const std::string degree = "waveform-degree=\"" + std::to_string(data.waveformDegree) + "\"";
  if (data.waveformDegree == 0 && e.substeps)
    c.diagnostics.report(e.where, "exchange", "substeps",
                         "data " + quoted(e.data) + " has " + degree +
                             " (constant in time), so its substeps would never be used",
                         "set substeps=\"false\", or a waveform-degree of 1 or more to "
                         "interpolate between substeps");
  if (data.waveformDegree >= 2 && !e.substeps)
    c.diagnostics.report(e.where, "exchange", "substeps",
                         "data " + quoted(e.data) + " has " + degree +
                             ", which interpolates through the substeps, but they are not sent",
                         "set substeps=\"true\", or waveform-degree=\"1\" to interpolate "
                         "linearly between the window's ends");
}

bool isExchanged(const CouplingSchemeConfig& s, const std::string& data, const std::string& mesh) {
  return std::any_of(s.exchanges.begin(), s.exchanges.end(),
                     [&](const ExchangeConfig& e) { return e.data == data && e.mesh == mesh; });
}

std::string exchangedPairs(const CouplingSchemeConfig& s) {
  std::string list;
  for (const ExchangeConfig& e : s.exchanges)
    list += (list.empty() ? "" : ", ") + quoted(e.data) + " on " + quoted(e.mesh);
  return list.empty() ? "the scheme exchanges no data" : "exchanged are " + list;
}

void checkMeasures(CheckContext& c, const CouplingSchemeConfig& s) {
  std::map<std::pair<std::string, std::string>, int> seen;
  for (const ConvergenceMeasureConfig& m : s.measures) {
    if (!isExchanged(s, m.data, m.mesh)) {
      c.diagnostics.report(m.where, measureElement(m), "data",
                           "data " + quoted(m.data) + " on mesh " + quoted(m.mesh) +
                               " is not exchanged in this coupling scheme",
                           exchangedPairs(s));
      continue;
    }
    const auto [it, inserted] = seen.emplace(std::pair{m.data, m.mesh}, m.where.line);
    if (!inserted)
      c.diagnostics.report(m.where, measureElement(m), "data",
                           "data " + quoted(m.data) + " on mesh " + quoted(m.mesh) +
                               " already has a convergence measure",
                           "the first one is on line " + std::to_string(it->second));
  }
}

void checkAcceleration(CheckContext& c, const CouplingSchemeConfig& s) {
  if (!s.acceleration)
    return;
  const AccelerationConfig& a = *s.acceleration;
  const std::string element = accelerationElement(a);
  if (a.type != AccelerationType::Constant && a.data.empty())
    c.diagnostics.report(a.where, element, "",
                         "needs at least one <data name=\"...\" mesh=\"...\"/>",
                         "name the exchanged data to accelerate, e.g. the displacements");
  for (const AccelerationDataConfig& d : a.data) {
    if (!isExchanged(s, d.data, d.mesh)) {
      c.diagnostics.report(d.where, "data", "name",
                           "acceleration data " + quoted(d.data) + " on mesh " + quoted(d.mesh) +
                               " is not exchanged in this coupling scheme",
                           exchangedPairs(s));
      continue;
    }
    // preCICE: a serial-implicit scheme accelerates on the first participant, i.e. the data it
    // receives from the second.
    if (s.type == SchemeType::SerialImplicit) {
      const bool fromSecond =
          std::any_of(s.exchanges.begin(), s.exchanges.end(), [&](const ExchangeConfig& e) {
            return e.data == d.data && e.mesh == d.mesh && e.from == s.second && e.to == s.first;
          });
      if (!fromSecond)
        c.diagnostics.report(d.where, "data", "name",
                             "in a serial-implicit scheme, acceleration data must be sent from the "
                             "second participant " +
                                 quoted(s.second) + " to the first " + quoted(s.first) + ", but " +
                                 quoted(d.data) + " is not",
                             "accelerate the data " + quoted(s.first) + " receives");
    }
  }
}

} // namespace

void checkCouplingSchemes(CheckContext& c) {
  for (const CouplingSchemeConfig& s : c.config.couplingSchemes) {
    if (!checkParticipants(c, s)) {
      checkTimeAndIterations(c, s);
      continue;
    }
    checkTimeAndIterations(c, s);
    checkDeadlock(c, s);
    std::map<std::tuple<std::string, std::string, std::string, std::string>, int> seen;
    for (const ExchangeConfig& e : s.exchanges) {
      const auto [it, inserted] =
          seen.emplace(std::tuple{e.data, e.mesh, e.from, e.to}, e.where.line);
      if (!inserted) {
        c.diagnostics.report(e.where, "exchange", "", "the same exchange is defined twice",
                             "the first one is on line " + std::to_string(it->second));
        continue;
      }
      checkExchange(c, s, e);
    }
    checkMeasures(c, s);
    checkAcceleration(c, s);
  }
  for (const ParticipantConfig& p : c.config.participants) {
    if (c.config.findCouplingSchemesOf(p.name).empty())
      c.diagnostics.report(p.where, "participant", "name",
                           "participant " + quoted(p.name) + " is not part of any coupling scheme",
                           "its initialize() would have no partner; add it to a "
                           "<coupling-scheme:...> <participants/>");
  }
}

} // namespace tether::config
