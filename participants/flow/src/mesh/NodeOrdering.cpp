#include "mesh/NodeOrdering.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mesh/CellTopology.hpp"

namespace flow {
namespace {

struct Graph {
  std::vector<int> offsets, adjacency;
  int degree(int i) const { return offsets[i + 1] - offsets[i]; }
  // Cuthill-McKee's order among candidates: least degree first, ties by number (deterministic).
  bool before(int a, int b) const {
    return degree(a) < degree(b) || (degree(a) == degree(b) && a < b);
  }
};

// Breadth-first levels from `start` over the nodes not yet numbered; returns the nodes of the
// last level and the number of levels.
int levelStructure(const Graph& g, int start, const std::vector<char>& numbered,
                   std::vector<int>& level, std::vector<int>& lastLevel) {
  std::vector<int> front{start}, next;
  level[start] = 0;
  std::vector<int> touched{start};
  int depth = 0;
  while (true) {
    next.clear();
    for (int i : front)
      for (int k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
        const int j = g.adjacency[k];
        if (!numbered[j] && level[j] < 0) {
          level[j] = depth + 1;
          next.push_back(j);
          touched.push_back(j);
        }
      }
    if (next.empty())
      break;
    front.swap(next);
    ++depth;
  }
  lastLevel = front;
  for (int i : touched)
    level[i] = -1; // leave the scratch array clean for the next call
  return depth;
}

// George & Liu's pseudo-peripheral node: move to a least-degree node of the last level while
// that makes the level structure deeper.
int pseudoPeripheralNode(const Graph& g, int start, const std::vector<char>& numbered,
                         std::vector<int>& level) {
  std::vector<int> last;
  int depth = levelStructure(g, start, numbered, level, last);
  for (int round = 0; round < 8; ++round) {
    const int candidate =
        *std::min_element(last.begin(), last.end(), [&](int a, int b) { return g.before(a, b); });
    std::vector<int> candidateLast;
    const int candidateDepth = levelStructure(g, candidate, numbered, level, candidateLast);
    if (candidateDepth <= depth)
      break;
    start = candidate;
    depth = candidateDepth;
    last.swap(candidateLast);
  }
  return start;
}

} // namespace

void nodeGraph(const VolumeMesh& mesh, std::vector<int>& offsets, std::vector<int>& adjacency) {
  const int n = mesh.nodeCountTotal();
  std::vector<std::vector<int>> neighbours(n);
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const int* nodes = &mesh.cellNodes[mesh.cellOffsets[c]];
    for (const auto& e : topology(mesh.cellTypes[c]).edges) {
      neighbours[nodes[e[0]]].push_back(nodes[e[1]]);
      neighbours[nodes[e[1]]].push_back(nodes[e[0]]);
    }
  }
  offsets.assign(n + 1, 0);
  adjacency.clear();
  for (int i = 0; i < n; ++i) {
    auto& v = neighbours[i];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    adjacency.insert(adjacency.end(), v.begin(), v.end());
    offsets[i + 1] = static_cast<int>(adjacency.size());
  }
}

std::vector<int> reverseCuthillMcKee(const VolumeMesh& mesh) {
  Graph g;
  nodeGraph(mesh, g.offsets, g.adjacency);
  const int n = mesh.nodeCountTotal();
  std::vector<int> order; // Cuthill-McKee order: order[k] = old node numbered k
  order.reserve(n);
  std::vector<char> numbered(n, 0);
  std::vector<int> level(n, -1), neighbours;
  for (int seed = 0; seed < n; ++seed) {
    if (numbered[seed])
      continue; // a new connected component (or an isolated node) starts at the next free node
    const int start = pseudoPeripheralNode(g, seed, numbered, level);
    std::size_t head = order.size();
    order.push_back(start);
    numbered[start] = 1;
    while (head < order.size()) {
      const int i = order[head++];
      neighbours.clear();
      for (int k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
        if (!numbered[g.adjacency[k]])
          neighbours.push_back(g.adjacency[k]);
      std::sort(neighbours.begin(), neighbours.end(), [&](int a, int b) { return g.before(a, b); });
      for (int j : neighbours) {
        numbered[j] = 1;
        order.push_back(j);
      }
    }
  }
  std::vector<int> newIndex(n);
  for (int k = 0; k < n; ++k)
    newIndex[order[k]] = n - 1 - k; // reversed
  return newIndex;
}

VolumeMesh renumberNodes(const VolumeMesh& mesh, const std::vector<int>& newIndex) {
  const int n = mesh.nodeCountTotal();
  if (static_cast<int>(newIndex.size()) != n)
    throw std::invalid_argument("renumberNodes: " + std::to_string(newIndex.size()) +
                                " new indices for " + std::to_string(n) + " nodes");
  VolumeMesh out;
  out.dimension = mesh.dimension;
  out.markerNames = mesh.markerNames;
  out.nodes.resize(n);
  for (int i = 0; i < n; ++i)
    out.nodes.at(newIndex[i]) = mesh.nodes[i];
  auto lowestNode = [&](const std::vector<int>& offsets, const std::vector<int>& nodes, int c) {
    int lowest = n;
    for (int k = offsets[c]; k < offsets[c + 1]; ++k)
      lowest = std::min(lowest, newIndex[nodes[k]]);
    return lowest;
  };
  auto sortedBy = [&](int count, const std::vector<int>& offsets, const std::vector<int>& nodes) {
    std::vector<int> key(count), order(count);
    for (int c = 0; c < count; ++c)
      key[c] = lowestNode(offsets, nodes, c);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    return order;
  };
  std::vector<int> renamed;
  for (int c : sortedBy(mesh.cellCount(), mesh.cellOffsets, mesh.cellNodes)) {
    renamed.clear();
    for (int k = mesh.cellOffsets[c]; k < mesh.cellOffsets[c + 1]; ++k)
      renamed.push_back(newIndex[mesh.cellNodes[k]]);
    out.addCell(mesh.cellTypes[c], renamed.data());
  }
  for (int f : sortedBy(mesh.faceCount(), mesh.faceOffsets, mesh.faceNodes)) {
    renamed.clear();
    for (int k = mesh.faceOffsets[f]; k < mesh.faceOffsets[f + 1]; ++k)
      renamed.push_back(newIndex[mesh.faceNodes[k]]);
    out.addFace(mesh.faceMarkers[f], renamed.data(), static_cast<int>(renamed.size()));
  }
  return out;
}

int nodeBandwidth(const VolumeMesh& mesh) {
  int bandwidth = 0;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const int* nodes = &mesh.cellNodes[mesh.cellOffsets[c]];
    for (const auto& e : topology(mesh.cellTypes[c]).edges)
      bandwidth = std::max(bandwidth, std::abs(nodes[e[0]] - nodes[e[1]]));
  }
  return bandwidth;
}

} // namespace flow
