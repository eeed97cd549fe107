// The chords the band follows: the input loops less the vertices that are not features, not
// used by the core, and lie within a rounding-level tolerance of the chord over them
// (Douglas-Peucker). Those vertices carry no shape - only wiggles of a few ulps, as in
// near-collinear chains - and keeping them would leave slivers of that width in the band.
// And the queries of the other walls near a point on a chord.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/geometry.hpp"

namespace mixquad {

struct Chords {
  std::vector<char> kept;               // per boundary vertex: a corner of the chords
  std::vector<std::uint32_t> chord;     // per boundary vertex: the chord (first vertex) it lies on
  std::vector<std::uint32_t> chord_end; // per kept vertex: its chord's other end (none from a chain's last point)
  double tolerance = 0;                 // how far a dropped vertex may lie from its chord
};

// The chords of boundary b, keeping the vertices marked in `kept` (and what Douglas-Peucker
// keeps besides).
Chords make_chords(const Boundary& b, std::vector<char> kept);

// The point at parameter t along chord c.
inline Point2 point_on_chord(const Boundary& b, const Chords& chords, std::uint32_t c, double t) {
  return point_along(b.points[c], b.points[chords.chord_end[c]], t);
}

// What other walls (boundary segments not on a given chord) leave room for near a point.
class Walls {
 public:
  Walls(const Geometry& g, const Chords& chords);

  // Whether p, a point to construct on chord c, keeps clear of every other boundary segment
  // (the neighbouring chords included, so of the chord's own end vertices too). Closer than
  // a few ulps, its rounded position could fall onto or across that wall, or onto a vertex:
  // where walls come that close only input vertices and chords are used.
  bool clear_of_other_walls(const Point2& p, std::uint32_t c) const;
  // The same for the foot p of vertex v on chord c, whose nearest other walls are v's own: from
  // those p keeps more than the length tolerance only (not on them by the checker's measure,
  // nor across them once rounded), so that a vertex two ulps above a wall still gets its foot.
  bool clear_of_other_walls(const Point2& p, std::uint32_t c, std::uint32_t v) const;

  // The width of the channel, spike or gap p (on chord c) lies in, up to `reach`: the distance
  // to the nearest other wall running alongside (within 30 degrees of parallel) whose nearest
  // point to p lies strictly inside it, and that point (p itself where none is in reach). Not
  // the neighbouring chord at an open corner (its nearest point is the corner), nor a wall
  // meeting this one across (a reflex corner).
  struct Channel {
    double width;
    Point2 across;
  };
  Channel channel_at(const Point2& p, std::uint32_t c, double reach) const;

  // The segments whose boxes come within r of p (scratch storage, valid until the next call).
  const std::vector<std::uint32_t>& segments_near(const Point2& p, double r) const;

 private:
  const Geometry& g_;
  const Chords& chords_;
  double clearance_;                          // see clear_of_other_walls
  double foot_clearance_;                     // from the walls at the vertex of a foot
  mutable std::vector<std::uint32_t> near_;  // scratch
};

// Chords with their walls, kept together (Walls refers to the chords): built once by boundary
// fitting, asked again by smoothing.
struct ChordWalls {
  ChordWalls(const Geometry& g, Chords c) : chords(std::move(c)), walls(g, chords) {}
  ChordWalls(const ChordWalls&) = delete;
  ChordWalls& operator=(const ChordWalls&) = delete;
  const Chords chords;
  const Walls walls;
};

}  // namespace mixquad
