// --report-json: one run's checker findings, quality summary and stage times as JSON, for
// regression runs over many inputs that aggregate results without parsing text.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "mixquad/mixquad.hpp"
#include "mixquad/quality.hpp"

namespace mixquad {

namespace {

std::string quoted(const std::string& text) {
  std::string s = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      s += escaped;
    } else {
      s += c;
    }
  }
  return s + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string number(std::size_t v) { return std::to_string(v); }

template <class Array>
std::string list(const Array& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i]);
  return s + "]";
}

std::string check_json(const MeshCheckReport& r) {
  std::string s = "{\"valid\": " + std::string(r.valid() ? "true" : "false");
  s += ", \"problems\": " + quoted(r.problems());
  const std::pair<const char*, std::size_t> counts[] = {
      {"inverted", r.inverted}, {"degenerate", r.degenerate}, {"nonconvex", r.nonconvex},
      {"bad_edges", r.bad_edges}, {"hanging_nodes", r.hanging_nodes}, {"duplicate_nodes", r.duplicate_nodes},
      {"unused_nodes", r.unused_nodes}, {"boundary_edges", r.boundary_edges},
      {"open_boundary_nodes", r.open_boundary_nodes}, {"boundary_loops", r.boundary_loops},
      {"input_loops", r.input_loops}, {"nodes_off_boundary", r.nodes_off_boundary},
      {"missing_features", r.missing_features}, {"cells_outside", r.cells_outside}, {"misfit_regions", r.misfit_regions},
      {"unfollowed_constraints", r.unfollowed_constraints}};
  for (const auto& [name, value] : counts) s += std::string(", \"") + name + "\": " + number(value);
  return s + ", \"area_error\": " + number(r.area_error) + ", \"area_tolerance\": " + number(r.area_tolerance) + "}";
}

std::string quality_json(const QualityReport& q) {
  return "{\"quads\": " + number(q.quads) + ", \"triangles\": " + number(q.triangles) +
         ", \"polygons\": " + number(q.polygons) + ", \"area\": " + number(q.area) + ", \"min_angle_deg\": " + number(q.min_angle) +
         ", \"max_angle_deg\": " + number(q.max_angle) + ", \"min_scaled_jacobian\": " + number(q.min_jacobian) +
         ", \"min_quad_scaled_jacobian\": " + number(q.min_quad_jacobian) +
         ", \"min_angle_histogram\": {\"bin_width_deg\": 10, \"counts\": " + list(q.min_angle_histogram) +
         "}, \"scaled_jacobian_histogram\": {\"bin_width\": 0.1, \"counts\": " + list(q.jacobian_histogram) + "}}";
}

std::string floors_json(const QualityFloorReport& r) {
  return "{\"met\": " + std::string(r.met() ? "true" : "false") + ", \"min_angle_deg\": " +
         number(r.floors.min_angle_deg) + ", \"min_quad_jacobian\": " + number(r.floors.min_quad_jacobian) +
         ", \"small_input_angle_deg\": " + number(r.floors.small_input_angle_deg) +
         ", \"small_angle_cells\": " + number(r.small_angle_cells) + ", \"low_jacobian_quads\": " +
         number(r.low_jacobian_quads) + ", \"worst_angle_deg\": " + number(r.worst_angle_deg) +
         ", \"worst_quad_jacobian\": " + number(r.worst_quad_jacobian) + "}";
}

}  // namespace

std::string run_report_json(const std::string& input, const RunOutcome& outcome) {
  std::string s = "{\n  \"mixquad\": " + quoted(version()) + ",\n  \"input\": " + quoted(input);
  s += ",\n  \"status\": " + quoted(outcome.status) + ",\n  \"error\": " + quoted(outcome.error);
  s += ",\n  \"check\": " + (outcome.check ? check_json(*outcome.check) : std::string("null"));
  if (outcome.result) {
    const MeshStats& st = outcome.result->stats;
    s += ",\n  \"nodes\": " + number(outcome.result->mesh.num_nodes());
    s += ",\n  \"elements\": " + number(outcome.result->mesh.num_cells());
    s += ",\n  \"leaves\": " + number(st.leaves) + ",\n  \"max_level\": " + std::to_string(st.max_level);
    const Mesh& mesh = outcome.result->mesh;
    s += ",\n  \"quality\": " + quality_json(quality_report(mesh));
    s += ",\n  \"floors\": " + (outcome.floors ? floors_json(*outcome.floors) : std::string("null"));
    // Per region label (labels in increasing order): the same summary over its cells.
    const std::vector<LabelQuality> by_label = quality_by_label(mesh);
    s += ",\n  \"regions\": [";
    for (std::size_t i = 0; i < by_label.size(); ++i)
      s += std::string(i ? ", " : "") + "{\"label\": " + std::to_string(by_label[i].label) +
           ", \"quality\": " + quality_json(by_label[i].quality) + "}";
    s += "]";
    s += ",\n  \"stage_seconds\": {";
    for (std::size_t i = 0; i < st.stages.size(); ++i)
      s += (i ? ", " : "") + quoted(st.stages[i].stage) + ": " + number(st.stages[i].seconds);
    s += "},\n  \"stage_peak_rss_mb\": {";
    for (std::size_t i = 0; i < st.stages.size(); ++i)
      s += (i ? ", " : "") + quoted(st.stages[i].stage) + ": " + number(st.stages[i].peak_rss_bytes / 1e6);
    s += "},\n  \"total_seconds\": " + number(st.total_seconds());
  }
  return s + "\n}\n";
}

void write_run_report_json(const std::string& path, const std::string& input, const RunOutcome& outcome) {
  detail::AtomicFile file(path);
  file.stream() << run_report_json(input, outcome);
  file.commit();
}

}  // namespace mixquad
