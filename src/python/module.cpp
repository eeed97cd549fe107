// The Python module: `import mixquad; m = mixquad.mesh("a.poly", surface=6)`.
//
// Keyword options are the command line's long options with '_' for '-', turned back into
// command-line tokens and parsed by the CLI's own parser: one set of names, defaults, ranges
// and messages for both. The mesh is returned as NumPy arrays; the GIL is released while the
// domain is validated and meshed.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "cli/options_parser.hpp"
#include "mixquad/mixquad.hpp"

namespace py = pybind11;

namespace {

// What the command line writes or prints: here the mesh is returned instead.
const std::set<std::string> kOutputOptions = {"poly",  "mdl",    "output", "vtk",    "gmsh",        "off",
                                              "m3d",   "mvm",    "getfem", "vtu",    "msh41",       "medit",
                                              "quality", "binary", "svg",  "report", "report-json", "stats", "quiet", "no-oct",
                                              "help",  "version"};

// A number as the command line would spell it, exactly (17 significant digits for doubles).
std::string number_token(const py::handle& value) {
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value.cast<double>());
  return text;
}

std::string scalar_token(const std::string& flag, const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return number_token(value);
  throw py::type_error(flag + ": expected a number or a string, got " + std::string(py::str(value.get_type())));
}

bool is_sequence(const py::handle& value) { return py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value); }

// One occurrence of a flag's value: a scalar, or a tuple of them (-r FILE LEVEL; --size-at takes
// its three numbers comma-joined, as on the command line).
void append_occurrence(const std::string& name, const py::handle& value, std::vector<std::string>& argv) {
  const std::string flag = "--" + name;
  argv.push_back(flag);
  if (!is_sequence(value)) return argv.push_back(scalar_token(flag, value));
  std::vector<std::string> parts;
  for (const py::handle item : value) parts.push_back(scalar_token(flag, item));
  if (name != "size-at") return argv.insert(argv.end(), parts.begin(), parts.end()), void();
  std::string joined;
  for (const std::string& part : parts) joined += (joined.empty() ? "" : ",") + part;
  argv.push_back(joined);
}

// keyword=value -> command-line tokens. True switches a flag on; False switches it off, which is
// its "no-" twin where there is one (smooth=False is --no-smooth). A list of values repeats the
// flag (size_at=[(0, 0, 0.1), (1, 1, 0.2)]).
void append_option(const std::string& keyword, const py::handle& value, std::vector<std::string>& argv) {
  std::string name = keyword;
  std::replace(name.begin(), name.end(), '_', '-');
  if (kOutputOptions.count(name))
    throw py::value_error("mixquad.mesh: '" + keyword +
                          "' is an output option of the command line: the mesh is returned (see Mesh.write)");
  const bool is_option = mixquad::cli::is_long_option(name);
  const bool has_twin = mixquad::cli::is_long_option("no-" + name);
  if (py::isinstance<py::bool_>(value) && (is_option || has_twin)) {
    const bool on = value.cast<bool>();
    if (on && is_option) argv.push_back("--" + name);
    if (!on && has_twin) argv.push_back("--no-" + name);
    return;
  }
  if (!is_option) throw py::value_error("mixquad.mesh: unknown option '" + keyword + "'");
  const bool repeated = py::isinstance<py::list>(value) && py::len(value) > 0 && is_sequence(value[py::int_(0)]);
  if (!repeated) return append_occurrence(name, value, argv);
  for (const py::handle item : value) append_occurrence(name, item, argv);
}

std::vector<mixquad::Point2> points_of(const py::handle& array_like, const std::string& what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array_like);
  if (!array || array.ndim() != 2 || array.shape(1) != 2)
    throw py::value_error("mixquad.mesh: " + what + " must be an (n, 2) array of coordinates");
  std::vector<mixquad::Point2> out(static_cast<std::size_t>(array.shape(0)));
  const auto view = array.unchecked<2>();
  for (py::ssize_t k = 0; k < array.shape(0); ++k) out[k] = mixquad::Point2{view(k, 0), view(k, 1)};
  return out;
}

// The result: the C++ mesh, kept for Mesh.write, and its arrays as NumPy sees them.
class PyMesh {
 public:
  PyMesh(mixquad::MeshResult result, mixquad::InputPolylines input, mixquad::CellQualityData quality)
      : result_(std::move(result)), input_(std::move(input)), quality_(std::move(quality)) {
    for (std::size_t k = 0; k < kOrder.size(); ++k) {
      type_start_[k] = order_.size();
      for (std::uint32_t c = 0; c < mesh().num_cells(); ++c)
        if (mesh().cell_type(c) == kOrder[k]) order_.push_back(c);
    }
    type_start_[kOrder.size()] = order_.size();
  }

  const mixquad::Mesh& mesh() const { return result_.mesh; }

  py::array_t<double> points() const {
    py::array_t<double> out({static_cast<py::ssize_t>(mesh().num_nodes()), py::ssize_t{2}});
    std::copy(mesh().xy.begin(), mesh().xy.end(), out.mutable_data());
    return out;
  }

  // Triangles (k, 3) or quads (l, 4), in their rows of the module's order.
  py::array_t<std::int64_t> cells(mixquad::CellType type) const {
    const auto [first, last] = rows(type);
    const std::size_t corners = type == mixquad::CellType::Triangle ? 3 : 4;
    py::array_t<std::int64_t> out({static_cast<py::ssize_t>(last - first), static_cast<py::ssize_t>(corners)});
    std::int64_t* to = out.mutable_data();
    for (std::size_t r = first; r < last; ++r) to = std::copy(mesh().cell_begin(order_[r]), mesh().cell_begin(order_[r]) + corners, to);
    return out;
  }

  py::list polygons() const {
    const auto [first, last] = rows(mixquad::CellType::Polygon);
    py::list out;
    for (std::size_t r = first; r < last; ++r) {
      const std::uint32_t c = order_[r];
      py::array_t<std::int64_t> nodes(static_cast<py::ssize_t>(mesh().cell_size(c)));
      std::copy(mesh().cell_begin(c), mesh().cell_begin(c) + mesh().cell_size(c), nodes.mutable_data());
      out.append(nodes);
    }
    return out;
  }

  py::dict cell_data() const {
    py::dict out;
    out["region"] = gather(mesh().cell_labels());
    out["level"] = gather(quality_.level);
    out["min_angle"] = gather(quality_.min_angle);
    out["scaled_jacobian"] = gather(quality_.scaled_jacobian);
    return out;
  }

  py::dict stats() const {
    const mixquad::MeshStats& s = result_.stats;
    // A stage run twice (the band made again with exact constructions) adds its seconds up.
    py::dict stages, memory;
    for (const mixquad::StageTime& t : s.stages) {
      stages[py::str(t.stage)] = stages.contains(t.stage) ? stages[py::str(t.stage)].cast<double>() + t.seconds : t.seconds;
      memory[py::str(t.stage)] = static_cast<double>(t.peak_rss_bytes) / 1e6;
    }
    py::dict out;
    out["leaves"] = s.leaves;
    out["max_level"] = s.max_level;
    out["quads"] = s.quads;
    out["triangles"] = s.triangles;
    out["polygons"] = s.polygons;
    out["seconds"] = stages;
    out["peak_rss_mb"] = memory;
    out["warnings"] = s.warnings;
    return out;
  }

  // A meshio.Mesh with "triangle" and "quad" blocks and the cell data split to match.
  py::object to_meshio() const {
    if (result_.stats.polygons) throw py::value_error("Mesh.to_meshio: the mesh has polygons, which meshio cannot hold");
    const py::module_ meshio = py::module_::import("meshio");
    py::list blocks;
    std::vector<std::size_t> sizes;
    const std::pair<const char*, mixquad::CellType> kinds[] = {{"triangle", mixquad::CellType::Triangle},
                                                               {"quad", mixquad::CellType::Quad}};
    for (const auto& [name, type] : kinds) {
      py::array_t<std::int64_t> block = cells(type);
      if (block.shape(0) == 0) continue;
      sizes.push_back(static_cast<std::size_t>(block.shape(0)));
      blocks.append(py::make_tuple(name, block));
    }
    py::dict data;
    for (const auto& [key, values] : cell_data()) {
      py::list per_block;
      std::size_t start = 0;
      for (const std::size_t n : sizes) {
        per_block.append(values.attr("__getitem__")(
            py::slice(static_cast<py::ssize_t>(start), static_cast<py::ssize_t>(start + n), 1)));
        start += n;
      }
      data[key] = per_block;
    }
    return meshio.attr("Mesh")(points(), blocks, py::arg("cell_data") = data);
  }

  // Writes the mesh; the format follows the extension as on the command line (.msh is MSH 2.2
  // unless msh41). quality adds the per-cell arrays where the format holds them; binary is for
  // .vtk and .vtu.
  void write(const std::string& path, bool quality, bool msh41, bool binary) const {
    const std::size_t dot = path.find_last_of('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    if (ext == ".svg") return mixquad::write_svg(mesh(), &input_, path);
    for (const mixquad::MeshFormat format : mixquad::kMeshFormats) {
      if (mixquad::format_extension(format) != ext) continue;
      if (ext == ".msh" && (format == mixquad::MeshFormat::Gmsh41) != msh41) continue;
      py::gil_scoped_release unlocked;
      return mixquad::write_mesh(mesh(), format, path, quality ? &quality_ : nullptr,
                                 binary ? mixquad::Encoding::Binary : mixquad::Encoding::Ascii);
    }
    throw py::value_error("Mesh.write: unknown extension '" + ext +
                          "' (.vtk, .vtu, .msh, .off, .m3d, .mvm, .gmf, .mesh or .svg)");
  }

 private:
  // The module's cell order: triangles, then quads, then any polygons. cells(), polygons() and
  // cell_data() all read their rows from it, so they line up.
  static constexpr std::array<mixquad::CellType, 3> kOrder = {mixquad::CellType::Triangle, mixquad::CellType::Quad,
                                                              mixquad::CellType::Polygon};

  std::pair<std::size_t, std::size_t> rows(mixquad::CellType type) const {
    const std::size_t k = static_cast<std::size_t>(std::find(kOrder.begin(), kOrder.end(), type) - kOrder.begin());
    return {type_start_[k], type_start_[k + 1]};
  }

  template <class T>
  py::array_t<T> gather(const std::vector<T>& values) const {
    py::array_t<T> out(static_cast<py::ssize_t>(order_.size()));
    T* data = out.mutable_data();
    for (std::size_t k = 0; k < order_.size(); ++k) data[k] = values[order_[k]];
    return out;
  }

  mixquad::MeshResult result_;
  mixquad::InputPolylines input_;
  mixquad::CellQualityData quality_;
  std::vector<std::uint32_t> order_;              // mesh cells, in the module's order
  std::array<std::size_t, kOrder.size() + 1> type_start_{};  // rows of each type in order_
};

void warn(const std::string& message) { PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1); }

// Validates and meshes without the GIL; every error the CLI reports with exit 2 is a ValueError
// carrying the CLI's message, an invalid mesh (never returned) a RuntimeError.
PyMesh run(const mixquad::cli::Request& request, const mixquad::InputPolylines* loops) {
  std::vector<std::string> warnings;
  try {
    py::gil_scoped_release unlocked;
    const mixquad::Options domain_options = mixquad::cli::load_domain_options(request);
    mixquad::Domain domain = loops ? mixquad::Domain::from_polylines(*loops, domain_options)
                                   : mixquad::Domain::from_file(request.input, domain_options);
    warnings = domain.warnings();
    mixquad::MeshResult result = mixquad::generate_mesh(domain, mixquad::cli::load_meshing_options(request));
    for (const std::string& w : result.stats.warnings) warnings.push_back("mixquad: warning: " + request.input + ": " + w);
    mixquad::CellQualityData quality = mixquad::compute_cell_quality(result.mesh);
    mixquad::InputPolylines input = domain.input();
    py::gil_scoped_acquire locked;
    for (const std::string& w : warnings) warn(w);
    return PyMesh(std::move(result), std::move(input), std::move(quality));
  } catch (const mixquad::InputError& e) {
    throw py::value_error(e.what());
  } catch (const mixquad::ResourceLimitError& e) {
    throw py::value_error("mixquad: " + request.input + ": " + e.what());
  } catch (const mixquad::InvalidMeshError& e) {
    throw std::runtime_error("mixquad: internal error: the mesh of " + request.input + " failed its check (" +
                             e.report().problems() + ")");
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("mixquad: ") + e.what());
  }
}

// Region seeds for loops given as arrays: (x, y, label) or (x, y, label, max_area) each.
std::vector<mixquad::RegionSeed> seeds_of(const py::object& region_seeds) {
  std::vector<mixquad::RegionSeed> seeds;
  if (region_seeds.is_none()) return seeds;
  if (!is_sequence(region_seeds))
    throw py::type_error("mixquad.mesh: region_seeds must be a list of (x, y, label[, max_area])");
  for (const py::handle item : region_seeds) {
    const py::sequence seed = py::reinterpret_borrow<py::sequence>(item);
    if (!is_sequence(item) || (seed.size() != 3 && seed.size() != 4))
      throw py::value_error("mixquad.mesh: each region seed is (x, y, label) or (x, y, label, max_area)");
    mixquad::RegionSeed r;
    r.point = {seed[0].cast<double>(), seed[1].cast<double>()};
    const py::object label = seed[2];
    if (!py::isinstance<py::int_>(label)) throw py::value_error("mixquad.mesh: a region's label must be an int");
    const long long value = label.cast<long long>();
    if (value < -1'000'000'000 || value > 1'000'000'000)
      throw py::value_error("mixquad.mesh: a region's label must be at most 1e9 in magnitude");
    r.label = static_cast<std::int32_t>(value);
    if (seed.size() == 4) r.max_area = std::max(0.0, seed[3].cast<double>());
    seeds.push_back(r);
  }
  return seeds;
}

PyMesh mesh(const py::object& domain, const py::object& holes, const py::object& region_seeds,
            const py::kwargs& options) {
  const bool from_file = py::isinstance<py::str>(domain) || py::hasattr(domain, "__fspath__");
  const std::string source = from_file ? py::str(py::module_::import("os").attr("fspath")(domain)).cast<std::string>()
                                       : std::string("<loops>");
  std::vector<std::string> argv = {"mixquad", "-p", source};
  for (const auto& [keyword, value] : options) append_option(keyword.cast<std::string>(), value, argv);
  std::vector<const char*> args;
  for (const std::string& a : argv) args.push_back(a.c_str());
  mixquad::cli::Request request;
  try {
    request = mixquad::cli::parse_command_line(static_cast<int>(args.size()), args.data());
  } catch (const mixquad::cli::UsageError& e) {
    throw py::value_error("mixquad.mesh: " + e.message);
  }
  if (from_file) {
    if (!holes.is_none()) throw py::value_error("mixquad.mesh: holes= goes with loops given as arrays, not with a file");
    if (!region_seeds.is_none())
      throw py::value_error("mixquad.mesh: region_seeds= goes with loops given as arrays (a file has its own)");
    return run(request, nullptr);
  }
  if (!is_sequence(domain)) throw py::type_error("mixquad.mesh: domain must be a file path or a list of (n, 2) arrays");
  std::vector<std::vector<mixquad::Point2>> loops;
  for (const py::handle loop : domain) loops.push_back(points_of(loop, "each loop"));
  const std::vector<mixquad::Point2> hole_points =
      holes.is_none() ? std::vector<mixquad::Point2>{} : points_of(holes, "holes");
  mixquad::InputPolylines input;
  try {
    input = mixquad::polylines_from_loops(loops, hole_points, source);
  } catch (const mixquad::InputError& e) {
    throw py::value_error(e.what());
  }
  input.region_seeds = seeds_of(region_seeds);
  return run(request, &input);
}

}  // namespace

PYBIND11_MODULE(mixquad, m) {
  m.doc() = "mixquad: conforming quad-dominant meshes of 2D polygonal domains with a quadtree";
  m.attr("__version__") = mixquad::version();
  py::class_<PyMesh>(m, "Mesh", "A mesh made by mixquad.mesh: NumPy arrays, 0-based, counter-clockwise.")
      .def_property_readonly("points", &PyMesh::points, "(n, 2) float64 node coordinates")
      .def_property_readonly(
          "triangles", [](const PyMesh& p) { return p.cells(mixquad::CellType::Triangle); },
          "(k, 3) int64 node indices")
      .def_property_readonly(
          "quads", [](const PyMesh& p) { return p.cells(mixquad::CellType::Quad); }, "(l, 4) int64 node indices")
      .def_property_readonly("polygons", &PyMesh::polygons, "cells of more than 4 nodes, one array each (rare)")
      .def_property_readonly("cell_data", &PyMesh::cell_data,
                             "region (label), level, min_angle (degrees) and scaled_jacobian per cell: triangles, then quads")
      .def_property_readonly("stats", &PyMesh::stats, "counts, seconds and peak memory (MB) per stage, and warnings of the run")
      .def("to_meshio", &PyMesh::to_meshio, "the mesh as a meshio.Mesh (needs meshio)")
      .def("write", &PyMesh::write, py::arg("path"), py::arg("quality") = false, py::arg("msh41") = false,
           py::arg("binary") = false,
           "write the mesh; the format follows the extension, as on the command line")
      .def("__repr__", [](const PyMesh& p) {
        return "<mixquad.Mesh: " + std::to_string(p.mesh().num_nodes()) + " nodes, " +
               std::to_string(p.mesh().num_cells()) + " cells>";
      });
  m.def("mesh", &mesh, py::arg("domain"), py::arg("holes") = py::none(), py::arg("region_seeds") = py::none(),
        "mesh(domain, holes=None, region_seeds=None, **options) -> Mesh\n\n"
        "domain: a file path (.poly, .mdl, .off, .geojson, .json, .wkt) or a list of loops, each an\n"
        "(n, 2) array (closing point optional); holes: hole points for loops given as arrays;\n"
        "region_seeds: their region seeds, (x, y, label) or (x, y, label, max_area) each (a seeded\n"
        "face is domain, so a seed inside a nested loop makes it an interface; cell_data['region']\n"
        "gives each cell's label).\n"
        "options: the command line's long options with '_' for '-', e.g. surface=6, all=3,\n"
        "kernel='epeck', smooth=False, size_at=[(0, 0, 0.1)], region=('r.poly', 7).\n"
        "Bad input raises ValueError with the command line's one-line message.");
}
