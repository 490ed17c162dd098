// Semantic checks of a participant in several coupling schemes (preCICE's compositional
// coupling): at most one implicit scheme per participant, one scheme per pair, the same time
// windows in all of a participant's schemes, no cycle of schemes, a received field in one scheme
// only (a sent one may go to several partners), and every received mesh coming from a partner.
#include "config/SemanticChecks.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace tether::config {
namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string lineOf(const CouplingSchemeConfig& s) {
  return "the coupling scheme on line " + std::to_string(s.where.line);
}

// Why equal windows: the composition steps all schemes together and holds the explicit ones
// while the implicit one repeats a window, which needs their windows to end at the same times.
void checkSameWindows(CheckContext& c, const std::string& participant,
                      const std::vector<const CouplingSchemeConfig*>& schemes) {
  const CouplingSchemeConfig& reference = *schemes.front();
  for (const CouplingSchemeConfig* s : schemes) {
    const bool same = s->timeWindowSize == reference.timeWindowSize &&
                      s->maxTime == reference.maxTime &&
                      s->maxTimeWindows == reference.maxTimeWindows;
    if (!same)
      c.diagnostics.report(
          s->where, "coupling-scheme", "",
          "participant " + quoted(participant) + " is in this scheme and in " + lineOf(reference) +
              ", whose time windows differ (time-window-size, max-time or max-time-windows); "
              "schemes of different time windows in one participant are not supported yet",
          "give all coupling schemes of " + quoted(participant) +
              " the same time-window-size and the same max-time or max-time-windows");
  }
}

void checkOneImplicit(CheckContext& c, const std::string& participant,
                      const std::vector<const CouplingSchemeConfig*>& schemes) {
  const CouplingSchemeConfig* implicit = nullptr;
  for (const CouplingSchemeConfig* s : schemes) {
    if (!s->isImplicit())
      continue;
    if (implicit)
      c.diagnostics.report(s->where, "coupling-scheme", "",
                           "participant " + quoted(participant) +
                               " is already in an implicit scheme (" + lineOf(*implicit) +
                               "); a participant may be in at most one implicit coupling scheme",
                           "make one of them explicit, or couple all of them in one "
                           "<coupling-scheme:multi>");
    else
      implicit = s;
  }
}

// A field may be sent to several partners (one waveform, moved on after the last scheme sent
// it); one that is received must come in one scheme and go nowhere else.
void checkFieldsInOneScheme(CheckContext& c, const std::string& participant,
                            const std::vector<const CouplingSchemeConfig*>& schemes) {
  std::map<std::pair<std::string, std::string>, std::pair<const CouplingSchemeConfig*, bool>> seen;
  for (const CouplingSchemeConfig* s : schemes)
    for (const ExchangeConfig& e : s->exchanges) {
      if (e.from != participant && e.to != participant)
        continue;
      const bool received = e.to == participant;
      const auto [it, inserted] = seen.emplace(std::pair{e.data, e.mesh}, std::pair{s, received});
      if (inserted || it->second.first == s || (!received && !it->second.second))
        continue;
      c.diagnostics.report(e.where, "exchange", "data",
                           "data " + quoted(e.data) + " on mesh " + quoted(e.mesh) +
                               " is already exchanged by " + quoted(participant) + " in " +
                               lineOf(*it->second.first) + " and " + quoted(participant) +
                               " receives it in one of them; a received "
                               "field may be exchanged in one coupling scheme only",
                           "exchange a separate data field (or mesh) with each partner");
    }
}

void checkReceivedFromPartners(CheckContext& c, const ParticipantConfig& p,
                               const std::vector<const CouplingSchemeConfig*>& schemes) {
  for (const ReceiveMeshConfig& r : p.receiveMeshes) {
    const bool partner = std::any_of(schemes.begin(), schemes.end(), [&](const auto* s) {
      if (s->isMulti() && s->controller.empty())
        return s->involves(r.from); // reported at the scheme already
      const auto pairs = s->pairs();
      return std::any_of(pairs.begin(), pairs.end(), [&](const auto& pair) {
        return (pair.first == p.name && pair.second == r.from) ||
               (pair.second == p.name && pair.first == r.from);
      });
    });
    if (!partner && c.config.findParticipant(r.from))
      c.diagnostics.report(r.where, "receive-mesh", "from",
                           quoted(p.name) + " receives mesh " + quoted(r.mesh) + " from " +
                               quoted(r.from) + ", but no coupling scheme couples the two",
                           "add a coupling scheme with both, or receive the mesh from a partner");
  }
}

/// A cycle of schemes (A-B, B-C, C-A) or two schemes of one pair: the schemes of a participant
/// run one after another, and only a forest of schemes is free of waits in a circle.
void checkNoCycle(CheckContext& c) {
  std::map<std::string, std::string> parent; // union-find over participants
  std::function<std::string(const std::string&)> root = [&](const std::string& x) {
    auto it = parent.find(x);
    if (it == parent.end() || it->second == x)
      return x;
    return it->second = root(it->second);
  };
  std::map<std::set<std::string>, int> pairs;
  for (const CouplingSchemeConfig& s : c.config.couplingSchemes)
    for (const auto& [first, second] : s.pairs()) {
      if (first.empty() || second.empty() || first == second)
        continue;
      const auto [it, inserted] = pairs.emplace(std::set{first, second}, s.where.line);
      if (!inserted) {
        c.diagnostics.report(s.participantsWhere, "participants", "",
                             quoted(first) + " and " + quoted(second) +
                                 " are already coupled by the coupling scheme on line " +
                                 std::to_string(it->second),
                             "exchange all their data in one coupling scheme");
        continue;
      }
      const std::string a = root(first), b = root(second);
      if (a == b) {
        c.diagnostics.report(s.participantsWhere, "participants", "",
                             "this scheme closes a cycle of coupling schemes through " +
                                 quoted(first) + " and " + quoted(second) +
                                 "; cycles of coupling schemes are not supported yet",
                             "couple the participants in a chain or a star, or use one "
                             "<coupling-scheme:multi>");
        continue;
      }
      parent[a] = b;
    }
}

} // namespace

void checkCompositions(CheckContext& c) {
  checkNoCycle(c);
  for (const ParticipantConfig& p : c.config.participants) {
    const std::vector<const CouplingSchemeConfig*> schemes = c.config.findCouplingSchemesOf(p.name);
    if (schemes.empty())
      continue;
    checkReceivedFromPartners(c, p, schemes);
    if (schemes.size() < 2)
      continue;
    checkOneImplicit(c, p.name, schemes);
    checkSameWindows(c, p.name, schemes);
    checkFieldsInOneScheme(c, p.name, schemes);
  }
}

} // namespace tether::config
