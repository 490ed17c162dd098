#pragma once
// A linear coupled problem over a network of participants joined by two-participant coupling
// schemes (a chain or a star, so some participant is in two schemes): along every scheme a
// participant sends a linear combination of all it reads plus a source in vertex and time. The
// coupled answer of every window then follows from the schemes' semantics alone — what each side
// reads is the partner's value of this window (serial second, implicit: the converged fixed
// point) or of the previous one (serial first, parallel explicit) — by one small linear solve per
// vertex (`reference`), independent of the library. Run in threads by MultiSchemeTest and as
// separate processes through linear_network.cpp.
#include <tether/tether.hpp>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tether::testing::network {

struct Scheme {
  std::string type; // serial-explicit, parallel-explicit, serial-implicit, parallel-implicit, multi
  std::vector<std::string> members; // first and second, or a multi scheme's participants
  std::string controller;           // multi only
  bool implicit() const { return type == "multi" || type.find("implicit") != std::string::npos; }
  /// (first, second) of every exchanging pair; in a multi scheme (participant, controller).
  std::vector<std::pair<std::string, std::string>> pairs() const {
    if (type != "multi")
      return {{members[0], members[1]}};
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& m : members)
      if (m != controller)
        out.emplace_back(m, controller);
    return out;
  }
};

struct Network {
  std::vector<std::string> participants;
  std::vector<Scheme> schemes;
};

/// Left -(serial-explicit)- Middle -(serial-implicit, IQN-ILS)- Right.
inline Network chain() {
  return {
      {"Left", "Middle", "Right"},
      {{"serial-explicit", {"Left", "Middle"}, ""}, {"serial-implicit", {"Middle", "Right"}, ""}}};
}

/// Solid1 -(parallel-implicit, IQN-ILS)- Fluid -(parallel-explicit)- Solid2.
inline Network star() {
  return {{"Fluid", "Solid1", "Solid2"},
          {{"parallel-implicit", {"Fluid", "Solid1"}, ""},
           {"parallel-explicit", {"Fluid", "Solid2"}, ""}}};
}

/// Fluid, Solid1 and Solid2 in one coupling-scheme:multi controlled by Fluid (IQN-ILS over all
/// exchanged data): every window is the monolithic fixed point of all three.
inline Network multiStar() {
  return {{"Fluid", "Solid1", "Solid2"}, {{"multi", {"Fluid", "Solid1", "Solid2"}, "Fluid"}}};
}

inline Network named(const std::string& topology) {
  if (topology == "chain")
    return chain();
  if (topology == "star")
    return star();
  if (topology == "multi")
    return multiStar();
  throw std::invalid_argument("unknown topology '" + topology + "' (chain, star, multi)");
}

constexpr int vertexCount = 4;
constexpr int windowCount = 6;
constexpr double windowSize = 0.5;

inline std::string edge(const std::string& from, const std::string& to) {
  return from + "-" + to;
}

/// The partners of `p`, in scheme order.
inline std::vector<std::string> partners(const Network& n, const std::string& p) {
  std::vector<std::string> out;
  for (const Scheme& s : n.schemes)
    for (const auto& [first, second] : s.pairs())
      if (first == p || second == p)
        out.push_back(first == p ? second : first);
  return out;
}

/// Weight of what `p` reads from `via` in what it sends to `to`: feedback from the same partner
/// and cross-talk between partners, small enough for the implicit iterations to contract.
inline double weight(const std::string& p, const std::string& to, const std::string& via) {
  const double base = via == to ? 0.4 : -0.25;
  return base * (1.0 + 0.05 * static_cast<double>(p.size() % 3));
}

inline double source(const std::string& from, const std::string& to, int vertex, double t) {
  int code = 0;
  for (char ch : edge(from, to))
    code += static_cast<unsigned char>(ch);
  return (1.0 + vertex) * (1.0 + 0.3 * t) + 0.1 * (code % 7) + 0.05 * std::sin(3.0 * t + vertex);
}

inline std::string config(const Network& n, const std::string& m2n, const std::string& exchange) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<precice-configuration>\n  <log enabled=\"false\"/>\n";
  for (const Scheme& s : n.schemes)
    for (const auto& [first, second] : s.pairs())
      for (const auto& [a, b] : {std::pair{first, second}, {second, first}})
        xml += "  <data:scalar name=\"" + edge(a, b) + "\"/>\n";
  for (const std::string& p : n.participants) {
    xml += "  <mesh name=\"" + p + "-Mesh\" dimensions=\"2\">";
    for (const std::string& q : partners(n, p))
      xml += "<use-data name=\"" + edge(p, q) + "\"/><use-data name=\"" + edge(q, p) + "\"/>";
    xml += "</mesh>\n";
  }
  for (const std::string& p : n.participants) {
    xml += "  <participant name=\"" + p + "\">\n    <provide-mesh name=\"" + p + "-Mesh\"/>\n";
    for (const Scheme& s : n.schemes)
      for (const auto& [first, second] : s.pairs())
        if (second == p) // the second receives the first's mesh and maps on it both ways
          xml += "    <receive-mesh name=\"" + first + "-Mesh\" from=\"" + first +
                 "\"/>\n    <mapping:nearest-neighbor direction=\"read\" from=\"" + first +
                 "-Mesh\" to=\"" + p + "-Mesh\" constraint=\"consistent\"/>\n" +
                 "    <mapping:nearest-neighbor direction=\"write\" from=\"" + p + "-Mesh\" to=\"" +
                 first + "-Mesh\" constraint=\"consistent\"/>\n";
    for (const std::string& q : partners(n, p))
      xml += "    <write-data name=\"" + edge(p, q) + "\" mesh=\"" + p +
             "-Mesh\"/>\n    <read-data name=\"" + edge(q, p) + "\" mesh=\"" + p + "-Mesh\"/>\n";
    xml += "  </participant>\n";
  }
  for (const Scheme& s : n.schemes)
    for (const auto& [first, second] : s.pairs())
      xml += "  <" + m2n + " acceptor=\"" + first + "\" connector=\"" + second +
             "\" exchange-directory=\"" + exchange + "\"/>\n";
  for (const Scheme& s : n.schemes) {
    xml += "  <coupling-scheme:" + s.type + ">\n";
    if (s.type == "multi")
      for (const std::string& m : s.members)
        xml += "    <participant name=\"" + m + "\"" +
               (m == s.controller ? " control=\"yes\"" : "") + "/>\n";
    else
      xml += "    <participants first=\"" + s.members[0] + "\" second=\"" + s.members[1] + "\"/>\n";
    xml += "    <max-time-windows value=\"" + std::to_string(windowCount) +
           "\"/>\n    <time-window-size value=\"" + std::to_string(windowSize) + "\"/>\n";
    // (data, mesh, from, to) of every exchange: both directions of each pair, on the pair's
    // first participant's mesh.
    std::vector<std::array<std::string, 4>> exchanges;
    for (const auto& [first, second] : s.pairs())
      for (const auto& [a, b] : {std::pair{first, second}, {second, first}})
        exchanges.push_back({edge(a, b), first + "-Mesh", a, b});
    if (s.implicit()) {
      xml += "    <max-iterations value=\"40\"/>\n";
      for (const auto& e : exchanges)
        xml += "    <relative-convergence-measure data=\"" + e[0] + "\" mesh=\"" + e[1] +
               "\" limit=\"1e-13\"/>\n";
      xml += "    <acceleration:IQN-ILS>\n";
      // Serial: what the second sends; parallel and multi: everything exchanged.
      for (const auto& e : exchanges)
        if (s.type != "serial-implicit" || e[2] == s.members[1])
          xml += "      <data name=\"" + e[0] + "\" mesh=\"" + e[1] + "\"/>\n";
      xml +=
          "      <initial-relaxation value=\"0.5\"/>\n      <max-used-iterations value=\"20\"/>\n"
          "      <time-windows-reused value=\"0\"/>\n    </acceleration:IQN-ILS>\n";
    }
    for (const auto& e : exchanges)
      xml += "    <exchange data=\"" + e[0] + "\" mesh=\"" + e[1] + "\" from=\"" + e[2] +
             "\" to=\"" + e[3] + "\"/>\n";
    xml += "  </coupling-scheme:" + s.type + ">\n";
  }
  return xml + "</precice-configuration>\n";
}

/// Per received edge: the window-end values read in each completed window (window-major).
using Histories = std::map<std::string, std::vector<double>>;

/// Runs participant `p`; `dieInWindow` > 0 makes it throw there (a participant that fails).
inline Histories participate(const Network& n, const std::string& p, const std::string& path,
                             int dieInWindow = 0) {
  tether::Participant participant(p, path, 0, 1);
  const std::string mesh = p + "-Mesh";
  std::vector<tether::VertexID> ids(vertexCount);
  for (int i = 0; i < vertexCount; ++i) {
    const double x[] = {static_cast<double>(i), 0.0};
    ids[i] = participant.setMeshVertex(mesh, x);
  }
  participant.initialize();
  const std::vector<std::string> others = partners(n, p);
  Histories histories;
  std::map<std::string, std::vector<double>> reads;
  int window = 1;
  while (participant.isCouplingOngoing()) {
    if (window == dieInWindow)
      throw std::runtime_error("participant '" + p + "' fails on purpose in window " +
                               std::to_string(window));
    const double dt = participant.getMaxTimeStepSize();
    for (const std::string& q : others) {
      reads[q].resize(vertexCount);
      participant.readData(mesh, edge(q, p), ids, dt, reads[q]);
    }
    const double t = window * windowSize;
    for (const std::string& to : others) {
      std::vector<double> out(vertexCount);
      for (int i = 0; i < vertexCount; ++i) {
        out[i] = source(p, to, i, t);
        for (const std::string& via : others)
          out[i] += weight(p, to, via) * reads[via][i];
      }
      participant.writeData(mesh, edge(p, to), ids, out);
    }
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint())
      continue;
    for (const std::string& q : others)
      histories[edge(q, p)].insert(histories[edge(q, p)].end(), reads[q].begin(), reads[q].end());
    ++window;
  }
  participant.finalize();
  return histories;
}

/// What `reader` reads from `partner` in their scheme: this window's value or the previous one.
inline bool readsCurrent(const Scheme& s, const std::string& reader) {
  if (s.implicit())
    return true;
  return s.type == "serial-explicit" && reader == s.members[1];
}

/// The coupled answer from the schemes' semantics: per window and vertex, every edge value
/// e = sum of weights times (this window's or the previous window's) read values plus the source,
/// a linear system in this window's values, solved by Gaussian elimination with pivoting.
inline Histories reference(const Network& n) {
  std::vector<std::pair<std::string, std::string>> edges; // (from, to)
  std::vector<const Scheme*> schemeOf;
  for (const Scheme& s : n.schemes)
    for (const auto& [first, second] : s.pairs()) {
      edges.emplace_back(first, second);
      edges.emplace_back(second, first);
      schemeOf.insert(schemeOf.end(), {&s, &s});
    }
  const int m = static_cast<int>(edges.size());
  auto indexOf = [&](const std::string& from, const std::string& to) {
    for (int k = 0; k < m; ++k)
      if (edges[k].first == from && edges[k].second == to)
        return k;
    throw std::logic_error("no edge " + edge(from, to));
  };
  Histories out;
  std::vector<std::vector<double>> previous(vertexCount, std::vector<double>(m, 0.0));
  for (int w = 1; w <= windowCount; ++w) {
    const double t = w * windowSize;
    for (int i = 0; i < vertexCount; ++i) {
      // A x = b over the edge values x of this window.
      std::vector<std::vector<double>> a(m, std::vector<double>(m + 1, 0.0));
      for (int k = 0; k < m; ++k) {
        const auto& [p, to] = edges[k];
        a[k][k] = 1.0;
        a[k][m] = source(p, to, i, t);
        for (const std::string& via : partners(n, p)) {
          const int j = indexOf(via, p);
          const double c = weight(p, to, via);
          if (readsCurrent(*schemeOf[j], p))
            a[k][j] -= c;
          else
            a[k][m] += c * previous[i][j];
        }
      }
      for (int c = 0; c < m; ++c) {
        int pivot = c;
        for (int r = c + 1; r < m; ++r)
          if (std::abs(a[r][c]) > std::abs(a[pivot][c]))
            pivot = r;
        std::swap(a[c], a[pivot]);
        for (int r = 0; r < m; ++r)
          if (r != c) {
            const double f = a[r][c] / a[c][c];
            for (int k = c; k <= m; ++k)
              a[r][k] -= f * a[c][k];
          }
      }
      std::vector<double> x(m);
      for (int k = 0; k < m; ++k)
        x[k] = a[k][m] / a[k][k];
      // What each reader saw in this window: this window's value or the previous one.
      for (int k = 0; k < m; ++k) {
        const auto& [from, to] = edges[k];
        const double seen = readsCurrent(*schemeOf[k], to) ? x[k] : previous[i][k];
        out[edge(from, to)].push_back(seen); // window-major: windows outside, vertices inside
      }
      previous[i] = x;
    }
  }
  return out;
}

} // namespace tether::testing::network
