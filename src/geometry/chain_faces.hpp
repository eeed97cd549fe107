// The faces of an input made of chains that meet at junctions (T- and X-junctions of
// interfaces): the plane graph's half-edges are sorted around each junction by exact
// predicates and walked into cycles, each bounded face is the counter-clockwise cycle around it
// (the component's outer boundary is its one clockwise cycle), and components nest by ray
// parity, as loops do. Included only by cgal_geometry.hpp.
#pragma once

#include <CGAL/enum.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/disjoint_sets.hpp"
#include "core/odd_counts.hpp"
#include "geometry/geometry.hpp"

namespace mixquad {

// The chains as the geometry layer holds them while validating: chain k is
// pts[offset[k] .. offset[k+1]), open when next of its last point is kChainEnd; `vertex` is
// each point's input vertex, shared by the copies of a junction.
template <class K>
struct ChainSet {
  const std::vector<typename K::Point_2>& pts;
  const std::vector<std::uint32_t>& next;
  const std::vector<std::uint32_t>& offset;
  const std::vector<std::uint32_t>& vertex;
  std::size_t num_chains() const { return offset.size() - 1; }
  bool open(std::size_t k) const { return next[offset[k + 1] - 1] == kChainEnd; }
};

// A junction where the domain touches itself: one face on two sides of it, or domain sectors
// apart (two regions meeting at a point only).
struct PinchedJunction {
  std::uint32_t vertex = kChainEnd;  // input vertex, kChainEnd for none
  std::size_t degree = 0;
};

template <class K>
class ChainFaces {
 public:
  using Point_2 = typename K::Point_2;
  static constexpr int kUnbounded = -1;

  // `crossings(p, visit)` calls visit(s) for every segment a ray from p crosses (counted once
  // per crossing, the half-open rule), p off every segment.
  template <class Crossings>
  ChainFaces(const ChainSet<K>& chains, Crossings crossings) : chains_(chains) {
    sort_around_junctions();
    trace_cycles();
    find_outer_cycles();
    nest_components(crossings);
  }

  int num_faces() const { return static_cast<int>(face_cycle_.size()); }
  // The face on the left (right) of chain k as it runs, kUnbounded outside every face.
  int left_face(std::size_t k) const { return face_of_cycle_[cycle_of_[2 * k]]; }
  int right_face(std::size_t k) const { return face_of_cycle_[cycle_of_[2 * k + 1]]; }
  // The number of components around the face's component: loops nested in loops alternate
  // between domain and hole by it.
  int depth(int face) const { return component_depth_[component_of_cycle_[face_cycle_[face]]]; }
  // The face holding p (off the chains), kUnbounded for none.
  template <class Crossings>
  int face_at(const Point_2& p, Crossings crossings) const {
    const int cycle = innermost_cycle(p, crossings, kNoComponent);
    return cycle < 0 ? kUnbounded : face_of_cycle_[cycle];
  }

  // The first junction (in input vertex order) where the domain (faces marked in `included`)
  // touches itself: a domain face in two sectors around it (not merely on both sides of a
  // chain inside it), or domain sectors apart.
  PinchedJunction first_pinch(const std::vector<char>& included) const {
    for (const auto& [w, begin, end] : junctions_) {
      std::vector<int> faces;  // around w, counter-clockwise: the sector after each half-edge
      for (std::size_t i = begin; i < end; ++i) faces.push_back(face_of_cycle_[cycle_of_[outgoing_[i]]]);
      // A chain with one face on both sides (a constraint inside it) does not part the face.
      std::vector<int> parted;
      for (std::size_t i = 0; i < faces.size(); ++i)
        if (faces[i] != faces[(i + faces.size() - 1) % faces.size()]) parted.push_back(faces[i]);
      if (parted.empty()) parted.push_back(faces[0]);
      faces = std::move(parted);
      std::size_t changes = 0;
      for (std::size_t i = 0; i < faces.size(); ++i)
        changes += in_domain(faces[i], included) != in_domain(faces[(i + 1) % faces.size()], included);
      std::vector<int> sorted;  // the domain faces around w
      for (const int f : faces)
        if (in_domain(f, included)) sorted.push_back(f);
      std::sort(sorted.begin(), sorted.end());
      const bool repeated = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
      if (repeated || changes > 2) return PinchedJunction{w, end - begin};
    }
    return PinchedJunction{};
  }

 private:
  static constexpr std::uint32_t kNoComponent = kChainEnd;
  struct Junction {
    std::uint32_t vertex;
    std::size_t begin, end;  // its outgoing half-edges: outgoing_[begin .. end)
  };

  // Half-edge h runs along chain h / 2, forwards for even h. Its first point, and the point
  // after it.
  std::uint32_t tail_point(std::uint32_t h) const {
    const std::size_t k = h / 2;
    return h % 2 == 0 ? chains_.offset[k] : chains_.offset[k + 1] - 1;
  }
  std::uint32_t second_point(std::uint32_t h) const { return h % 2 == 0 ? tail_point(h) + 1 : tail_point(h) - 1; }
  static bool in_domain(int face, const std::vector<char>& included) { return face >= 0 && included[face]; }

  // Outgoing half-edges of each junction, counter-clockwise from the +x direction: exact
  // half-plane and orientation tests (no two leave in one direction: overlaps are refused).
  void sort_around_junctions() {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;  // (input vertex, half-edge)
    for (std::uint32_t k = 0; k < chains_.num_chains(); ++k)
      if (chains_.open(k))
        for (const std::uint32_t h : {2 * k, 2 * k + 1}) out.emplace_back(chains_.vertex[tail_point(h)], h);
    std::sort(out.begin(), out.end());
    position_.assign(2 * chains_.num_chains(), 0);
    junction_of_.assign(2 * chains_.num_chains(), 0);
    for (std::size_t i = 0; i < out.size();) {
      std::size_t j = i;
      while (j < out.size() && out[j].first == out[i].first) ++j;
      const Point_2& o = chains_.pts[tail_point(out[i].second)];
      auto upper = [&](const Point_2& q) {
        const CGAL::Comparison_result cy = CGAL::compare_y(q, o);
        return cy == CGAL::LARGER || (cy == CGAL::EQUAL && CGAL::compare_x(q, o) == CGAL::LARGER);
      };
      std::sort(out.begin() + i, out.begin() + j, [&](const auto& x, const auto& y) {
        const Point_2 &a = chains_.pts[second_point(x.second)], &b = chains_.pts[second_point(y.second)];
        const bool ua = upper(a), ub = upper(b);
        if (ua != ub) return ua;
        return CGAL::orientation(o, a, b) == CGAL::LEFT_TURN;
      });
      junctions_.push_back(Junction{out[i].first, outgoing_.size(), outgoing_.size() + (j - i)});
      for (std::size_t k = i; k < j; ++k) {
        position_[out[k].second] = static_cast<std::uint32_t>(outgoing_.size());
        outgoing_.push_back(out[k].second);
      }
      for (std::size_t k = i; k < j; ++k) junction_of_[out[k].second] = static_cast<std::uint32_t>(junctions_.size() - 1);
      i = j;
    }
  }

  // The half-edge after h around the face on h's left: at h's head, the outgoing half-edge
  // next clockwise from h's twin (the sharpest left turn). A loop without junctions is its own.
  std::uint32_t next_half_edge(std::uint32_t h) const {
    if (!chains_.open(h / 2)) return h;
    const std::uint32_t twin = h ^ 1u;
    const Junction& j = junctions_[junction_of_[twin]];
    const std::size_t n = j.end - j.begin;
    return outgoing_[j.begin + (position_[twin] - j.begin + n - 1) % n];
  }

  // Cycles of half-edges, each with its signed area (twice the area, on the kernel's numbers,
  // about the first point: the counter-clockwise cycles bound faces) and its component.
  void trace_cycles() {
    const std::size_t n = chains_.num_chains();
    DisjointSets components(n);
    for (const Junction& j : junctions_)
      for (std::size_t i = j.begin + 1; i < j.end; ++i) components.unite(outgoing_[j.begin] / 2, outgoing_[i] / 2);
    std::vector<typename K::FT> chain_area(n, 0);
    const Point_2& ref = chains_.pts[0];
    for (std::size_t k = 0; k < n; ++k)
      for (std::uint32_t s = chains_.offset[k]; s + 1 < chains_.offset[k + 1] + (chains_.open(k) ? 0 : 1); ++s)
        chain_area[k] += CGAL::area(ref, chains_.pts[s], chains_.pts[chains_.next[s]]);
    cycle_of_.assign(2 * n, kChainEnd);
    for (std::uint32_t h = 0; h < 2 * n; ++h) {
      if (cycle_of_[h] != kChainEnd) continue;
      const auto cycle = static_cast<std::uint32_t>(cycle_area_.size());
      typename K::FT area = 0;
      std::uint32_t e = h;
      do {
        cycle_of_[e] = cycle;
        area += e % 2 == 0 ? chain_area[e / 2] : -chain_area[e / 2];
        e = next_half_edge(e);
      } while (e != h);
      cycle_area_.push_back(CGAL::to_double(area));
      component_of_cycle_.push_back(components.find(h / 2));
    }
  }

  // A component's outer boundary is its cycle of least (most negative) area; the others bound
  // its faces, numbered in cycle order.
  void find_outer_cycles() {
    const std::size_t n = chains_.num_chains();
    outer_cycle_.assign(n, kChainEnd);
    for (std::uint32_t c = 0; c < cycle_area_.size(); ++c) {
      std::uint32_t& outer = outer_cycle_[component_of_cycle_[c]];
      if (outer == kChainEnd || cycle_area_[c] < cycle_area_[outer]) outer = c;
    }
    face_of_cycle_.assign(cycle_area_.size(), kUnbounded);
    for (std::uint32_t c = 0; c < cycle_area_.size(); ++c) {
      if (outer_cycle_[component_of_cycle_[c]] == c) continue;
      face_of_cycle_[c] = static_cast<int>(face_cycle_.size());
      face_cycle_.push_back(c);
    }
  }

  // The face cycles (of components other than `skip`) whose crossing parity about p is odd
  // hold p; the innermost, of least area, is returned (-1 for none), and their number.
  template <class Crossings>
  int innermost_cycle(const Point_2& p, Crossings crossings, std::uint32_t skip, int* count = nullptr) const {
    std::vector<std::uint32_t> hits;
    crossings(p, [&](std::uint32_t s) {
      const std::size_t k = chain_of_point(s);
      if (component_of_cycle_[cycle_of_[2 * k]] == skip) return;
      hits.push_back(cycle_of_[2 * k]);
      hits.push_back(cycle_of_[2 * k + 1]);
    });
    int innermost = -1, around = 0;
    for (const std::uint32_t c : odd_counts(std::move(hits))) {
      if (outer_cycle_[component_of_cycle_[c]] == c) continue;
      ++around;
      if (innermost < 0 || cycle_area_[c] < cycle_area_[innermost]) innermost = static_cast<int>(c);
    }
    if (count) *count = around;
    return innermost;
  }

  std::size_t chain_of_point(std::uint32_t s) const {
    return static_cast<std::size_t>(std::upper_bound(chains_.offset.begin(), chains_.offset.end(), s) - chains_.offset.begin()) - 1;
  }

  // Each component's outer cycle lies in the innermost face of another component around one
  // of its points (components neither cross nor touch), and its depth counts those faces.
  template <class Crossings>
  void nest_components(Crossings crossings) {
    const std::size_t n = chains_.num_chains();
    component_depth_.assign(n, 0);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t component = component_of_cycle_[cycle_of_[2 * k]];
      const std::uint32_t outer = outer_cycle_[component];
      if (outer == kChainEnd || component != k) continue;  // each component once, at its root chain
      int around = 0;
      const int cycle = innermost_cycle(chains_.pts[chains_.offset[k]], crossings, component, &around);
      component_depth_[component] = around;
      face_of_cycle_[outer] = cycle < 0 ? kUnbounded : face_of_cycle_[cycle];
    }
  }

  const ChainSet<K>& chains_;
  std::vector<Junction> junctions_;
  std::vector<std::uint32_t> outgoing_;     // per junction, its half-edges counter-clockwise
  std::vector<std::uint32_t> position_;     // per half-edge leaving a junction: its index in outgoing_
  std::vector<std::uint32_t> junction_of_;  // per half-edge leaving a junction
  std::vector<std::uint32_t> cycle_of_;     // per half-edge
  std::vector<double> cycle_area_;          // per cycle, twice its signed area
  std::vector<std::uint32_t> component_of_cycle_;
  std::vector<std::uint32_t> outer_cycle_;  // per component (root chain), kChainEnd for other chains
  std::vector<int> face_of_cycle_;          // the face on the cycle's left
  std::vector<std::uint32_t> face_cycle_;   // per face, its counter-clockwise cycle
  std::vector<int> component_depth_;        // per component root chain
};

}  // namespace mixquad
