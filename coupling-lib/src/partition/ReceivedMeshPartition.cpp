#include "partition/ReceivedMeshPartition.hpp"

#include <tether/Error.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace tether::partition {
namespace {

// Int message cursor with bounds checks: the messages are internal, but a mismatch must not
// read past the end.
struct Reader {
  const std::vector<int>& m;
  std::size_t at = 0;
  int next() {
    if (at >= m.size())
      throw Error("internal: point-to-point set-up message too short");
    return m[at++];
  }
  std::vector<int> list() {
    const int n = next();
    if (n < 0 || at + n > m.size())
      throw Error("internal: point-to-point set-up message malformed");
    std::vector<int> l(m.begin() + at, m.begin() + at + n);
    at += n;
    return l;
  }
};

void appendList(std::vector<int>& m, const std::vector<int>& l) {
  m.push_back(static_cast<int>(l.size()));
  m.insert(m.end(), l.begin(), l.end());
}

// The mesh's element lists with their vertices per element.
struct ElementList {
  const std::vector<int>* ids;
  std::size_t per;
};

std::vector<ElementList> elementLists(const mesh::Mesh& m) {
  return {{&m.edges(), 2}, {&m.triangles(), 3}, {&m.quads(), 4}, {&m.tetrahedra(), 4}};
}

// Which vertices rank r keeps: inside a wanted box, or in an element reaching into one.
std::vector<char> keptVertices(const mesh::Mesh& global, const Needs& needs) {
  const int n = global.vertexCount();
  std::vector<char> keeps(n, 0);
  for (int v = 0; v < n; ++v) {
    const auto x = global.vertex(v);
    for (std::size_t b = 0; b < needs.wanted.size() && !keeps[v]; ++b)
      keeps[v] = inside(needs.wanted[b].data(), x);
  }
  for (const ElementList& list : elementLists(global)) {
    const std::vector<char> reached(keeps);
    for (std::size_t e = 0; e + list.per <= list.ids->size(); e += list.per) {
      bool any = false;
      for (std::size_t i = 0; i < list.per; ++i)
        any = any || reached[(*list.ids)[e + i]];
      if (any)
        for (std::size_t i = 0; i < list.per; ++i)
          keeps[(*list.ids)[e + i]] = 1;
    }
  }
  return keeps;
}

} // namespace

Box boundingBox(const mesh::Mesh& m) {
  const int d = m.dimensions();
  Box box;
  for (int v = 0; v < m.vertexCount(); ++v) {
    const auto x = m.vertex(v);
    if (box.empty())
      for (int k = 0; k < d; ++k)
        box.insert(box.end(), {x[k], x[k]});
    for (int k = 0; k < d; ++k) {
      box[2 * k] = std::min(box[2 * k], x[k]);
      box[2 * k + 1] = std::max(box[2 * k + 1], x[k]);
    }
  }
  return box;
}

Box enlarged(Box box, double factor) {
  double longest = 0.0;
  for (std::size_t k = 0; k < box.size(); k += 2)
    longest = std::max(longest, box[k + 1] - box[k]);
  for (std::size_t k = 0; k < box.size(); k += 2) {
    box[k] -= factor * longest;
    box[k + 1] += factor * longest;
  }
  return box;
}

bool inside(const double* box, std::span<const double> x) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] < box[2 * k] || x[k] > box[2 * k + 1])
      return false;
  return true;
}

Box everything(int dimensions) {
  const double infinity = std::numeric_limits<double>::infinity();
  Box box;
  for (int k = 0; k < dimensions; ++k)
    box.insert(box.end(), {-infinity, infinity});
  return box;
}

std::vector<double> Needs::encode() const {
  std::vector<double> message{double(wanted.size()), double(core.size())};
  for (const auto* list : {&wanted, &core})
    for (const Box& b : *list)
      message.insert(message.end(), b.begin(), b.end());
  return message;
}

Needs Needs::decode(std::span<const double> q, int dimensions, int rank) {
  const std::size_t boxSize = 2 * static_cast<std::size_t>(dimensions);
  if (q.size() < 2 || q[0] < 0 || q[1] < 0 ||
      q.size() != 2 + static_cast<std::size_t>(q[0] + q[1]) * boxSize)
    throw Error("internal: malformed mesh request from rank " + std::to_string(rank));
  Needs needs;
  const int wanted = static_cast<int>(q[0]), core = static_cast<int>(q[1]);
  for (int b = 0; b < wanted + core; ++b) {
    Box box(q.begin() + 2 + b * boxSize, q.begin() + 2 + (b + 1) * boxSize);
    (b < wanted ? needs.wanted : needs.core).push_back(std::move(box));
  }
  return needs;
}

Partition partitionReceivedMesh(const mesh::Mesh& global, const std::vector<Needs>& needs,
                                std::span<const int> providerCounts) {
  const int n = global.vertexCount(), ranks = static_cast<int>(needs.size());
  const int providers = static_cast<int>(providerCounts.size());
  std::vector<int> offsets(providers + 1, 0);
  std::partial_sum(providerCounts.begin(), providerCounts.end(), offsets.begin() + 1);
  if (offsets.back() != n)
    throw Error("internal: the provider's rank counts do not add up to mesh '" + global.name() +
                "'");
  std::vector<std::vector<char>> keeps(ranks);
  std::vector<int> owner(n, -1);
  for (int r = 0; r < ranks; ++r) {
    keeps[r] = keptVertices(global, needs[r]);
    for (int v = 0; v < n; ++v)
      for (std::size_t b = 0; b < needs[r].core.size() && owner[v] < 0; ++b)
        if (inside(needs[r].core[b].data(), global.vertex(v)))
          owner[v] = r;
  }
  for (int v = 0; v < n; ++v) {
    if (owner[v] >= 0 && !keeps[owner[v]][v])
      owner[v] = -1; // in a core box but not kept (cannot happen) — fall back below
    for (int r = 0; r < ranks && owner[v] < 0; ++r)
      if (keeps[r][v])
        owner[v] = r;
  }
  Partition out;
  out.ranks.resize(ranks);
  std::vector<std::vector<int>> local(ranks, std::vector<int>(n, -1));
  for (int r = 0; r < ranks; ++r) {
    RankPart& part = out.ranks[r];
    for (int v = 0; v < n; ++v)
      if (keeps[r][v]) {
        local[r][v] = static_cast<int>(part.kept.size());
        part.kept.push_back(v);
        part.owned.push_back(owner[v] == r ? 1 : 0);
      }
    const auto lists = elementLists(global);
    for (std::size_t l = 0; l < lists.size(); ++l)
      for (std::size_t e = 0; e + lists[l].per <= lists[l].ids->size(); e += lists[l].per) {
        bool all = true;
        for (std::size_t i = 0; i < lists[l].per; ++i)
          all = all && keeps[r][(*lists[l].ids)[e + i]];
        if (all)
          for (std::size_t i = 0; i < lists[l].per; ++i)
            part.elements[l].push_back(local[r][(*lists[l].ids)[e + i]]);
      }
    part.toOwner.resize(ranks);
    part.fromHolders.resize(ranks);
    part.fromProvider.resize(providers);
    part.toProvider.resize(providers);
  }
  for (int v = 0; v < n; ++v) {
    const int o = owner[v];
    if (o < 0)
      continue;
    for (int r = 0; r < ranks; ++r)
      if (r != o && keeps[r][v]) {
        out.ranks[r].toOwner[o].push_back(local[r][v]);
        out.ranks[o].fromHolders[r].push_back(local[o][v]);
      }
  }
  ProviderMaps& maps = out.provider;
  maps.receivingRanks = ranks;
  maps.sends.assign(providers, std::vector<std::vector<int>>(ranks));
  maps.receives.assign(providers, std::vector<std::vector<int>>(ranks));
  for (int y = 0; y < providers; ++y)
    for (int r = 0; r < ranks; ++r)
      for (int v = offsets[y]; v < offsets[y + 1]; ++v) {
        if (keeps[r][v]) {
          maps.sends[y][r].push_back(v - offsets[y]);
          out.ranks[r].fromProvider[y].push_back(local[r][v]);
        }
        if (owner[v] == r) {
          maps.receives[y][r].push_back(v - offsets[y]);
          out.ranks[r].toProvider[y].push_back(local[r][v]);
        }
      }
  return out;
}

// [providers, kept, owned, 4 element lists, per rank z: toOwner, fromHolders, per provider y:
// fromProvider, toProvider]
std::vector<int> encodeRankPart(const RankPart& part) {
  std::vector<int> m{static_cast<int>(part.fromProvider.size())};
  appendList(m, part.kept);
  appendList(m, part.owned);
  for (const auto& e : part.elements)
    appendList(m, e);
  for (std::size_t z = 0; z < part.toOwner.size(); ++z) {
    appendList(m, part.toOwner[z]);
    appendList(m, part.fromHolders[z]);
  }
  for (std::size_t y = 0; y < part.fromProvider.size(); ++y) {
    appendList(m, part.fromProvider[y]);
    appendList(m, part.toProvider[y]);
  }
  return m;
}

RankPart decodeRankPart(const std::vector<int>& message, int receivingRanks) {
  Reader in{message};
  RankPart part;
  const int providers = in.next();
  part.kept = in.list();
  part.owned = in.list();
  for (auto& e : part.elements)
    e = in.list();
  part.toOwner.resize(receivingRanks);
  part.fromHolders.resize(receivingRanks);
  for (int z = 0; z < receivingRanks; ++z) {
    part.toOwner[z] = in.list();
    part.fromHolders[z] = in.list();
  }
  part.fromProvider.resize(providers);
  part.toProvider.resize(providers);
  for (int y = 0; y < providers; ++y) {
    part.fromProvider[y] = in.list();
    part.toProvider[y] = in.list();
  }
  return part;
}

// [receiving ranks, per provider rank y: per receiving rank r: y's sends to r, y's receives]
std::vector<int> encodeProviderMaps(const ProviderMaps& maps) {
  std::vector<int> m{maps.receivingRanks};
  for (std::size_t y = 0; y < maps.sends.size(); ++y)
    for (int r = 0; r < maps.receivingRanks; ++r) {
      appendList(m, maps.sends[y][r]);
      appendList(m, maps.receives[y][r]);
    }
  return m;
}

RankMaps decodeProviderMaps(const std::vector<int>& message, int providerRanks, int rank) {
  Reader in{message};
  const int receivingRanks = in.next();
  RankMaps mine;
  for (int y = 0; y < providerRanks; ++y)
    for (int x = 0; x < receivingRanks; ++x) {
      std::vector<int> sends = in.list(), receives = in.list();
      if (y == rank) {
        mine.sends.push_back(std::move(sends));
        mine.receives.push_back(std::move(receives));
      }
    }
  return mine;
}

} // namespace tether::partition
