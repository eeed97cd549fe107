// SVG picture of a mesh: one filled path per element type, the input loops on top.
#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include "atomic_file.hpp"
#include "mixquad/writers.hpp"

namespace mixquad {
namespace {

constexpr double kPicture = 1000.0;  // pixels on the longer side, margins included
constexpr double kMargin = 20.0;

// Maps model coordinates to pixels, y up. Coordinates are mapped here rather than by an SVG
// transform so that stroke widths are plain pixels whatever the model's units, and so that
// far-from-origin inputs (1e9 offsets) keep their detail in two decimals.
class Frame {
 public:
  Frame(const Mesh& mesh, const InputPolylines* input) {
    for (std::size_t i = 0; i < mesh.num_nodes(); ++i) add(mesh.xy[2 * i], mesh.xy[2 * i + 1]);
    if (input) {
      for (const Point2& p : input->points) add(p.x, p.y);
    }
    if (xmin_ > xmax_) xmin_ = ymin_ = xmax_ = ymax_ = 0.0;  // nothing to draw
    const double extent = std::max(xmax_ - xmin_, ymax_ - ymin_);
    scale_ = extent > 0.0 ? (kPicture - 2.0 * kMargin) / extent : 1.0;
  }
  double width() const { return (xmax_ - xmin_) * scale_ + 2.0 * kMargin; }
  double height() const { return (ymax_ - ymin_) * scale_ + 2.0 * kMargin; }
  void point(std::ostream& out, double x, double y) const {
    out << (x - xmin_) * scale_ + kMargin << ' ' << (ymax_ - y) * scale_ + kMargin;
  }

 private:
  void add(double x, double y) {
    xmin_ = std::min(xmin_, x);
    xmax_ = std::max(xmax_, x);
    ymin_ = std::min(ymin_, y);
    ymax_ = std::max(ymax_, y);
  }

  double xmin_ = std::numeric_limits<double>::infinity();
  double ymin_ = std::numeric_limits<double>::infinity();
  double xmax_ = -std::numeric_limits<double>::infinity();
  double ymax_ = -std::numeric_limits<double>::infinity();
  double scale_ = 1.0;
};

// One path with a closed subpath per listed cell ("M x y x y ... Z": the pairs after a moveto
// are implicit linetos).
void write_elements(const Mesh& mesh, const Frame& frame, const std::vector<std::size_t>& cells, const char* fill,
                    std::ostream& out) {
  if (cells.empty()) return;
  out << "<path fill=\"" << fill << "\" d=\"";
  for (const std::size_t c : cells) {
    out << 'M';
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) {
      const std::uint32_t v = mesh.cell_begin(c)[k];
      out << (k ? " " : "");
      frame.point(out, mesh.xy[2 * v], mesh.xy[2 * v + 1]);
    }
    out << 'Z';
  }
  out << "\"/>\n";
}

// The cells grouped by (colour, type): quads, triangles and polygons by type alone, or where
// the mesh has regions, by label first (the labels in increasing order take the palette's
// colours in turn), quads in a light tint, triangles and polygons in a darker one of its hue.
void write_cells(const Mesh& mesh, const Frame& frame, std::ostream& out) {
  static const char* const kQuadTint[] = {"#c6dbef", "#fdd0a2", "#c7e9c0", "#dadaeb", "#fcbba1", "#d9d9d9", "#f2e6a6", "#c7eae5"};
  static const char* const kTriangleTint[] = {"#6baed6", "#fd8d3c", "#74c476", "#9e9ac8", "#fb6a4a", "#969696", "#d9c23c", "#5ab4ac"};
  const bool by_label = mesh.has_regions();
  const std::vector<std::int32_t> labels = by_label ? mesh.distinct_labels() : std::vector<std::int32_t>{0};
  std::vector<std::size_t> slot(mesh.num_regions(), 0);  // per region: its label's place
  for (std::size_t r = 0; by_label && r < slot.size(); ++r)
    slot[r] = static_cast<std::size_t>(std::lower_bound(labels.begin(), labels.end(), mesh.region_label[r]) - labels.begin());
  auto kind = [&](std::size_t c) { return mesh.cell_type(c) == CellType::Quad ? 0 : mesh.cell_type(c) == CellType::Triangle ? 1 : 2; };
  std::vector<std::vector<std::size_t>> groups(3 * labels.size());
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) groups[3 * slot[mesh.cell_region[c]] + kind(c)].push_back(c);
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const std::size_t colour = k % (sizeof kQuadTint / sizeof kQuadTint[0]);
    write_elements(mesh, frame, groups[3 * k], by_label ? kQuadTint[colour] : "#cfe3f3", out);
    write_elements(mesh, frame, groups[3 * k + 1], by_label ? kTriangleTint[colour] : "#f4c28f", out);
    write_elements(mesh, frame, groups[3 * k + 2], by_label ? kTriangleTint[colour] : "#c7e9c0", out);
  }
}

// The assembled loops, or the raw segments of an input that was never assembled (the
// segments are then not trusted to reference existing vertices).
void write_input(const InputPolylines& input, const Frame& frame, std::ostream& out) {
  const auto& pts = input.points;
  out << "<path fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" d=\"";
  for (const InputLoop& loop : input.loops) {
    out << 'M';
    for (std::size_t k = 0; k < loop.vertices.size(); ++k) {
      out << (k ? " " : "");
      frame.point(out, pts[loop.vertices[k]].x, pts[loop.vertices[k]].y);
    }
    if (loop.closed) out << 'Z';
  }
  if (input.loops.empty()) {
    for (const InputSegment& s : input.segments) {
      if (s.a >= pts.size() || s.b >= pts.size()) continue;
      out << 'M';
      frame.point(out, pts[s.a].x, pts[s.a].y);
      out << ' ';
      frame.point(out, pts[s.b].x, pts[s.b].y);
    }
  }
  out << "\"/>\n";
}

}  // namespace

void write_svg(const Mesh& mesh, const InputPolylines* input, const std::string& path) {
  detail::AtomicFile file(path);
  std::ostream& out = file.stream();
  const Frame frame(mesh, input);
  out << std::fixed << std::setprecision(2);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << frame.width() << "\" height=\""
      << frame.height() << "\" viewBox=\"0 0 " << frame.width() << ' ' << frame.height() << "\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<g stroke=\"#444444\" stroke-width=\"0.5\" stroke-linejoin=\"round\">\n";
  write_cells(mesh, frame, out);
  out << "</g>\n";
  if (input) write_input(*input, frame, out);
  out << "</svg>\n";
  file.commit();
}

}  // namespace mixquad
