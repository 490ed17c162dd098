#pragma once
// Structured C-mesh around a 2D airfoil, returned as an unstructured flow::VolumeMesh (quads, or
// triangles by splitting them) with the boundary markers "airfoil" (wall) and "farfield" (the
// outer C and the two outflow segments).
//
// Grid index space (i along the C, j from the wall out), i running
//   downstream end of the lower wake -> TE -> lower surface -> LE -> upper surface -> TE -> upper
//   wake end,
// so i-points = 2 * wakePoints + airfoilPoints, with the TE counted at both ends of the airfoil
// range (the way "320 points wrapped around the profile and its wake, 270 on the profile" counts in
// the thesis). On the wall line j = 0 the lower and upper wake points (and the TE) are the same
// nodes: the cut is seamless, there are wakePoints + airfoilPoints - 1 nodes on j = 0
// and airfoilPoints - 1 wall faces (= distinct wall nodes).
//
// Geometry: the airfoil is a natural cubic spline through the coordinates, parametrised by chord
// length, re-sampled with a cosine/uniform blend in arc length on each surface (clustering at the
// LE and TE). The wake is the line y = y_TE from the TE to the outflow boundary, geometrically
// stretched from the TE spacing. The outer boundary is a semicircle of radius (R + 1) chords
// centred on the TE, so it is R chords ahead of the LE, closed by the lines y = y_TE +- (R + 1) c
// to the outflow boundary R chords behind the TE. The interior is algebraic (two-boundary Hermite)
// interpolation between the wall and the outer boundary, leaving the wall along its normal, with
// geometric stretching in j from firstCellHeight; the normal term fades out over the last half
// chord before the TE, where the fluid has a concave corner. If a quad came out non-convex (some
// corner triangle with area <= 0), the wall-normal term is halved until none is (pure linear
// interpolation last); if even that fails, it throws. The thesis preset ends at half the weight.
#include "mesh/VolumeMesh.hpp"

#include <array>
#include <istream>
#include <string>
#include <vector>

namespace flow {

using Point2 = std::array<double, 2>;

/// Airfoil coordinates from a .dat file, returned in Selig order (TE -> upper -> LE -> lower ->
/// TE). Detects the layout: Lednicer (a "NU NL" counts line, then upper and lower surfaces each
/// from LE to TE), Selig (one loop TE -> upper -> LE -> lower -> TE), or a symmetric half table
/// (one surface from LE to TE, y >= 0, lower = -upper, as in participants/flow/data/airfoils).
/// Lines starting with '#' and a leading name line are skipped.
std::vector<Point2> readAirfoil(const std::string& path);
std::vector<Point2> parseAirfoil(std::istream& in, const std::string& name);

struct CMeshOptions {
  int airfoilPoints = 129;        // i-points on the airfoil, TE counted twice (>= 9)
  int wakePoints = 16;            // i-points on each side of the wake, TE excluded (>= 2)
  int normalPoints = 25;          // j-points from the wall to the far field, both included (>= 3)
  double farfieldRadius = 20;     // R in chords (see above); any value >= 2
  double firstCellHeight = 0.004; // wall-normal height of the first cell, in chords
  double clustering = 0.85;       // 1: pure cosine in arc length, 0: uniform
  double orthogonality = 1.0;     // weight of the wall-normal term (halved until no cell inverts)
  // A blunt TE (gap > 1e-9 chords) is closed to a sharp one by moving both TE points to their mean
  // (the surfaces then end in a short ramp over the last input segment: thickness changes only
  // there). Without it a blunt TE is an error; the C-mesh has no base boundary.
  bool closeBluntTrailingEdge = true;
  bool triangles = false; // split each quad along its better diagonal
};

/// The thesis' 320 x 31 C-mesh (Zheng 2005, sec. 4.4: 320 points around the airfoil and wake, 270
/// of them on the airfoil, 31 from the wall to the outer boundary, far field 20 chords away),
/// made 321 x 31 so that it is mirror-symmetric (see the .cpp).
CMeshOptions thesisCMesh();
/// A small mesh for tests: 41 + 2 * 8 = 57 x 9 points.
CMeshOptions coarseCMesh();

VolumeMesh makeAirfoilCMesh(const std::vector<Point2>& seligLoop, const CMeshOptions& options);

/// Signed area of a 2D cell of the mesh (positive for counter-clockwise nodes).
double cellArea2D(const VolumeMesh& mesh, int cell);

} // namespace flow
