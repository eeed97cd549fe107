// SVG picture of a mesh: one filled path per element type, the input loops on top.
#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>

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

// One path with a closed subpath per element of the type in the region label ("M x y x y ...
// Z": the pairs after a moveto are implicit linetos).
void write_elements(const Mesh& mesh, const Frame& frame, CellType type, std::int32_t label, const char* fill,
                    std::ostream& out) {
  bool open = false;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_type(c) != type || mesh.cell_label(c) != label) continue;
    if (!open) {
      out << "<path fill=\"" << fill << "\" d=\"";
      open = true;
    }
    out << 'M';
    for (std::size_t k = 0; k < mesh.cell_size(c); ++k) {
      const std::uint32_t v = mesh.cell_begin(c)[k];
      out << (k ? " " : "");
      frame.point(out, mesh.xy[2 * v], mesh.xy[2 * v + 1]);
    }
    out << 'Z';
  }
  if (open) out << "\"/>\n";
}

// A colour per region label (the labels in increasing order take the palette's colours in
// turn): quads in a light tint, triangles and polygons in a darker one of the same hue.
void write_regions(const Mesh& mesh, const Frame& frame, std::ostream& out) {
  static const char* const kQuadTint[] = {"#c6dbef", "#fdd0a2", "#c7e9c0", "#dadaeb", "#fcbba1", "#d9d9d9", "#f2e6a6", "#c7eae5"};
  static const char* const kTriangleTint[] = {"#6baed6", "#fd8d3c", "#74c476", "#9e9ac8", "#fb6a4a", "#969696", "#d9c23c", "#5ab4ac"};
  std::vector<std::int32_t> labels = mesh.region_label;
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const std::size_t colour = k % (sizeof kQuadTint / sizeof kQuadTint[0]);
    write_elements(mesh, frame, CellType::Quad, labels[k], kQuadTint[colour], out);
    write_elements(mesh, frame, CellType::Triangle, labels[k], kTriangleTint[colour], out);
    write_elements(mesh, frame, CellType::Polygon, labels[k], kTriangleTint[colour], out);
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
    out << 'Z';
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
  if (mesh.has_regions()) {
    write_regions(mesh, frame, out);
  } else {
    write_elements(mesh, frame, CellType::Quad, 0, "#cfe3f3", out);
    write_elements(mesh, frame, CellType::Triangle, 0, "#f4c28f", out);
    write_elements(mesh, frame, CellType::Polygon, 0, "#c7e9c0", out);
  }
  out << "</g>\n";
  if (input) write_input(*input, frame, out);
  out << "</svg>\n";
  file.commit();
}

}  // namespace mixquad
