#include "cli/options_parser.hpp"

#include <boost/program_options.hpp>

#include <cmath>
#include <memory>
#include <sstream>

#include "mixquad/io.hpp"
#include "mixquad/refinement_files.hpp"

namespace po = boost::program_options;

namespace mixquad::cli {

namespace {

// The library's defaults: --help shows them, and no default is stated twice.
const Options kDefaults{};

po::options_description describe_options() {
  po::options_description d("Options");
  d.add_options()
      ("help,h", "show this help and exit")
      ("version", "print the version and exit")
      ("poly,p", po::value<std::string>()->value_name("FILE"), "input domain: Triangle .poly, OFF, GeoJSON (.geojson, .json) or WKT (.wkt)")
      ("mdl,d", po::value<std::string>()->value_name("FILE"), "input domain: MixedQuadTree .mdl")
      ("output,u", po::value<std::string>()->value_name("NAME"),
       "output name without extension (default: the input's name)")
      ("all,a", po::value<int>()->value_name("N"), "refine every quadrant inside or crossing the domain to level N")
      ("surface,s", po::value<int>()->value_name("N"), "refine quadrants crossing the boundary to level N")
      ("vtk,v", po::bool_switch(), "write NAME.vtk (legacy VTK; the default when no format is chosen)")
      ("gmsh,x", po::bool_switch(), "write NAME.msh (Gmsh MSH 2.2 ASCII)")
      ("off,o", po::bool_switch(), "write NAME.off (OFF)")
      ("m3d,m", po::bool_switch(), "write NAME.m3d (MixedQuadTree M3D)")
      ("mvm,i", po::bool_switch(), "write NAME.mvm (MVM)")
      ("getfem,g", po::bool_switch(), "write NAME.gmf (GetFEM mesh)")
      ("vtu", po::bool_switch(), "write NAME.vtu (VTK XML unstructured grid)")
      ("msh41", po::bool_switch(), "write NAME.msh in Gmsh MSH 4.1 instead of 2.2 (with or without -x)")
      ("medit", po::bool_switch(), "write NAME.mesh (Medit/GMF ASCII: meshio, Gmsh, MMG)")
      ("quality,q", po::bool_switch(),
       "add per-cell level, type, min angle and scaled Jacobian (VTK, VTU and MSH files)")
      ("binary", po::bool_switch(), "write the .vtk and .vtu files with binary data (smaller, faster; the others stay ASCII)")
      ("svg", po::bool_switch(), "write NAME.svg, a picture of the mesh and the input")
      ("transitions", po::value<std::string>()->value_name("STYLE")->default_value("quad"),
       "transition patterns: 'quad' (quad-rich, through the quadrant centre) or 'reference' (MixedQuadTree's)")
      ("kernel", po::value<std::string>()->value_name("K")->default_value("epick"),
       "geometry kernel: epick (exact predicates), epeck (exact constructions), fast (plain doubles)")
      ("feature-angle", po::value<double>()->value_name("DEG")->default_value(kDefaults.features.max_deg - 180.0),
       "a vertex is a sharp feature when its angle differs from 180 degrees by more than DEG")
      ("all-quad", po::bool_switch(),
       "quads only: every element of the mixed mesh split into quads (half as wide), then smoothed")
      ("no-smooth", po::bool_switch(), "skip the constrained smoothing of the boundary band")
      ("staircase", po::bool_switch(), "skip boundary fitting: keep the quadtree's staircase boundary (for inspection)")
      ("check", po::bool_switch(),
       "check the mesh before writing (the default: orientation, degenerate elements, conformity, duplicate "
       "nodes, fit to the input, features, coverage); an invalid mesh is never written: exit 1")
      ("no-check", po::bool_switch(), "skip the check (to inspect a mesh the checker rejects)")
      ("report-json", po::value<std::string>()->value_name("FILE"),
       "write the checker's findings, the quality summary and the stage times to FILE as JSON")
      ("report", po::bool_switch(), "print the quality summary: angles, scaled Jacobians, histograms")
      ("stats", po::bool_switch(), "print the seconds and the peak resident memory of every stage")
      ("verify-predicates", po::bool_switch(),
       "decide every geometric query with the kernel and with exact arithmetic; report disagreements per stage")
      ("quiet", po::bool_switch(), "print nothing but warnings and errors")
      ("max-elements", po::value<std::string>()->value_name("N")->default_value(std::to_string(default_max_elements())),
       "stop with an error, before the memory is spent, when the mesh would have more than N elements (default: what "
       "80 % of this machine's memory holds)");
  po::options_description r("Refinement (all combine: a quadrant takes the highest level asked of it)");
  r.add_options()
      ("block,b", po::value<std::string>()->value_name("FILE"),
       "block regions: quadrants meeting each block of FILE.reg get its level")
      ("region,r", po::value<std::vector<std::string>>()->multitoken()->composing()->value_name("FILE LEVEL"),
       "quadrants inside or crossing the closed polylines of FILE (.poly, .mdl) get LEVEL; repeatable")
      ("drawing,w", po::value<std::vector<std::string>>()->multitoken()->composing()->value_name("FILE LEVEL"),
       "quadrants the segments of FILE (.poly, open polylines allowed) meet get LEVEL; repeatable")
      ("constraint", po::value<std::vector<std::string>>()->composing()->value_name("FILE"),
       "the mesh follows the segments of FILE (.poly; open polylines inside the domain, ending inside it or on "
       "its boundary: cracks, faults, sensor lines); repeatable")
      ("size-at", po::value<std::vector<std::string>>()->composing()->value_name("X,Y,H"),
       "size field: quadrants near (X,Y) at most H wide, growing with the distance (see --grading); repeatable")
      ("grading", po::value<double>()->value_name("G")->default_value(kDefaults.grading),
       "how fast the --size-at sizes grow: H + G * distance")
      ("max-size", po::value<double>()->value_name("H"), "no quadrant wider than H")
      ("octant,c", po::value<std::string>()->value_name("FILE"),
       "start from the quadtree FILE.oct a previous run wrote (same input), keeping its alignment")
      ("list,l", po::value<std::string>()->value_name("FILE"),
       "refine the listed elements (0-based indices, one per line) of the mesh made from -c FILE.oct one level")
      ("no-oct", po::bool_switch(), "do not write NAME.oct (the final quadtree, for -c)");
  d.add(r);
  return d;
}

std::string help_text(const po::options_description& d) {
  std::ostringstream s;
  s << "mixquad: conforming quad-dominant meshes of 2D polygonal domains with a quadtree\n\n"
       "usage: mixquad -p INPUT.poly [-u NAME] [-a N] [-s N] [-v] [-q] [options]\n"
       "       mixquad -d INPUT.mdl  ...\n\n"
       "examples: mixquad -p data/a.poly -a 2 -s 6 -u a_mesh -v\n"
       "          mixquad -p data/a.poly -c a_mesh.oct -l elements.txt -u a_finer   (re-mesh, listed elements finer)\n\n"
    << d
    << "\nLevels: level N has cells no larger than mesher_roi's level N (its roots are 1.01 x the domain's\n"
       "shorter extent; mixquad's are the largest power of two not above that, so at most twice finer).\n"
       "\nFile layouts: docs/formats.md. Every output is written to a temporary file and renamed.\n"
       "Exit status: 0 success, 2 bad input or usage, 1 internal error.\n";
  return s.str();
}

Kernel parse_kernel(const std::string& s) {
  if (s == "epick") return Kernel::Epick;
  if (s == "epeck") return Kernel::Epeck;
  if (s == "fast") return Kernel::Fast;
  throw UsageError{"--kernel must be epick, epeck or fast, not '" + s + "'"};
}

TransitionStyle parse_transitions(const std::string& s) {
  if (s == "quad") return TransitionStyle::QuadRich;
  if (s == "reference") return TransitionStyle::Reference;
  throw UsageError{"--transitions must be quad or reference, not '" + s + "'"};
}

int parse_level(const po::variables_map& vm, const char* name, const char* flag) {
  if (!vm.count(name)) return 0;
  const int level = vm[name].as<int>();
  if (level < 0 || level > kMaxRequestedLevel)
    throw UsageError{std::string(flag) + " " + std::to_string(level) + ": the level must be between 0 and " +
                     std::to_string(kMaxRequestedLevel)};
  return level;
}

double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw UsageError{what + ": '" + text + "' is not a number"};
  return value;
}

double parse_positive(const po::variables_map& vm, const char* name, const std::string& what) {
  const double v = vm[name].as<double>();
  if (!(v > 0) || !std::isfinite(v)) throw UsageError{what + " must be a positive number"};
  return v;
}

// "-r FILE LEVEL -r FILE2 LEVEL2" arrives as one list of tokens.
std::vector<LeveledFile> parse_leveled_files(const po::variables_map& vm, const char* name, const char* flag) {
  std::vector<LeveledFile> out;
  if (!vm.count(name)) return out;
  const auto& tokens = vm[name].as<std::vector<std::string>>();
  if (tokens.size() % 2 != 0) throw UsageError{std::string(flag) + " takes a file and a level: " + flag + " FILE LEVEL"};
  for (std::size_t i = 0; i < tokens.size(); i += 2) {
    const double level = parse_number(tokens[i + 1], std::string(flag) + " " + tokens[i] + " LEVEL");
    if (level != std::floor(level) || level < 0 || level > kMaxRequestedLevel)
      throw UsageError{std::string(flag) + " " + tokens[i] + " " + tokens[i + 1] + ": the level must be an integer between 0 and " +
                       std::to_string(kMaxRequestedLevel)};
    out.push_back(LeveledFile{tokens[i], static_cast<int>(level)});
  }
  return out;
}

std::vector<SizePoint> parse_size_points(const po::variables_map& vm) {
  std::vector<SizePoint> out;
  if (!vm.count("size-at")) return out;
  for (const std::string& spec : vm["size-at"].as<std::vector<std::string>>()) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t comma; (comma = spec.find(',', start)) != std::string::npos; start = comma + 1)
      parts.push_back(spec.substr(start, comma - start));
    parts.push_back(spec.substr(start));
    if (parts.size() != 3) throw UsageError{"--size-at takes X,Y,H (three numbers, comma separated), not '" + spec + "'"};
    const SizePoint p{parse_number(parts[0], "--size-at X"), parse_number(parts[1], "--size-at Y"),
                      parse_number(parts[2], "--size-at H")};
    if (!(p.size > 0)) throw UsageError{"--size-at " + spec + ": the size H must be positive"};
    out.push_back(p);
  }
  return out;
}

void parse_refinement(const po::variables_map& vm, Request& r) {
  if (vm.count("block")) r.block_file = vm["block"].as<std::string>();
  r.region_files = parse_leveled_files(vm, "region", "-r");
  r.drawing_files = parse_leveled_files(vm, "drawing", "-w");
  if (vm.count("constraint")) r.constraint_files = vm["constraint"].as<std::vector<std::string>>();
  r.options.size_points = parse_size_points(vm);
  r.options.grading = vm["grading"].as<double>();
  if (!(r.options.grading >= 0) || !std::isfinite(r.options.grading)) throw UsageError{"--grading must be 0 or more"};
  if (vm.count("max-size")) r.options.max_size = parse_positive(vm, "max-size", "--max-size");
  if (vm.count("octant")) r.oct_file = vm["octant"].as<std::string>();
  if (vm.count("list")) r.list_file = vm["list"].as<std::string>();
  if (!r.list_file.empty() && r.oct_file.empty())
    throw UsageError{"-l needs -c FILE.oct: the element indices are those of the mesh made from it"};
  r.write_oct = !vm["no-oct"].as<bool>();
}

std::vector<MeshFormat> parse_formats(const po::variables_map& vm) {
  const std::pair<const char*, MeshFormat> flags[] = {
      {"vtk", MeshFormat::Vtk}, {"vtu", MeshFormat::Vtu}, {"off", MeshFormat::Off},     {"m3d", MeshFormat::M3d},
      {"mvm", MeshFormat::Mvm}, {"getfem", MeshFormat::GetFem}, {"medit", MeshFormat::Medit}};
  std::vector<MeshFormat> formats;
  for (const auto& [name, format] : flags)
    if (vm[name].as<bool>()) formats.push_back(format);
  if (vm["msh41"].as<bool>()) formats.push_back(MeshFormat::Gmsh41);
  else if (vm["gmsh"].as<bool>()) formats.push_back(MeshFormat::Gmsh22);
  return formats;
}

}  // namespace

Request parse_command_line(int argc, const char* const* argv) {
  const po::options_description description = describe_options();
  po::variables_map vm;
  try {
    // No positional arguments: a stray word is an error, not silently ignored.
    const po::positional_options_description none;
    po::store(po::command_line_parser(argc, argv).options(description).positional(none).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError{e.what()};
  }
  Request r;
  r.help_text = help_text(description);
  if (vm.count("help")) { r.show_help = true; return r; }
  if (vm.count("version")) { r.show_version = true; return r; }
  if (vm.count("poly") && vm.count("mdl")) throw UsageError{"give one input: -p or -d, not both"};
  if (!vm.count("poly") && !vm.count("mdl")) throw UsageError{"no input: give -p FILE.poly or -d FILE.mdl"};
  r.input = vm.count("poly") ? vm["poly"].as<std::string>() : vm["mdl"].as<std::string>();
  if (vm.count("output")) {
    r.output_base = vm["output"].as<std::string>();
  } else {
    const std::size_t dot = r.input.find_last_of('.');
    const std::size_t slash = r.input.find_last_of('/');
    r.output_base = dot != std::string::npos && (slash == std::string::npos || dot > slash) ? r.input.substr(0, dot) : r.input;
  }
  if (r.output_base.empty()) throw UsageError{"-u: the output name is empty"};
  r.options.all_level = parse_level(vm, "all", "-a");
  r.options.surface_level = parse_level(vm, "surface", "-s");
  r.options.kernel = parse_kernel(vm["kernel"].as<std::string>());
  r.options.transitions = parse_transitions(vm["transitions"].as<std::string>());
  const double feature = vm["feature-angle"].as<double>();
  if (!(feature >= 0.0 && feature < 180.0)) throw UsageError{"--feature-angle must be in [0, 180) degrees"};
  r.options.features = FeatureAngles{180.0 - feature, 180.0 + feature};
  r.options.fit_boundary = !vm["staircase"].as<bool>();
  r.options.smooth = !vm["no-smooth"].as<bool>();
  r.options.all_quad = vm["all-quad"].as<bool>();
  r.options.verify_predicates = vm["verify-predicates"].as<bool>();
  r.write_svg = vm["svg"].as<bool>();
  r.formats = parse_formats(vm);
  if (r.formats.empty() && !r.write_svg) r.formats.push_back(MeshFormat::Vtk);
  r.quality = vm["quality"].as<bool>();
  r.binary = vm["binary"].as<bool>();
  if (vm["check"].as<bool>() && vm["no-check"].as<bool>()) throw UsageError{"--check and --no-check contradict"};
  r.options.check = !vm["no-check"].as<bool>();
  if (vm.count("report-json")) r.report_json = vm["report-json"].as<std::string>();
  r.report = vm["report"].as<bool>();
  r.stats = vm["stats"].as<bool>();
  r.quiet = vm["quiet"].as<bool>();
  parse_refinement(vm, r);
  const std::string max_elements = vm["max-elements"].as<std::string>();
  const double bound = parse_number(max_elements, "--max-elements");
  if (bound < 1 || bound != std::floor(bound) || bound > static_cast<double>(kMaxElementsLimit))
    throw UsageError{"--max-elements " + max_elements + ": give a whole number of elements, from 1 to " +
                     std::to_string(kMaxElementsLimit)};
  r.options.max_elements = static_cast<std::size_t>(bound);
  return r;
}

bool is_long_option(const std::string& name) {
  return describe_options().find_nothrow(name, /*approx=*/false) != nullptr;
}

Options load_domain_options(const Request& request) {
  Options options = request.options;
  for (const std::string& path : request.constraint_files) options.constraints.push_back(read_input(path));
  return options;
}

Options load_meshing_options(const Request& request) {
  Options options = request.options;
  if (!request.block_file.empty()) options.blocks = read_block_file(request.block_file);
  for (const auto& r : request.region_files) options.regions.push_back({read_input(r.path), r.level});
  for (const auto& w : request.drawing_files) options.drawings.push_back({read_input(w.path), w.level});
  if (request.oct_file.empty()) return options;
  auto start = std::make_shared<QuadtreeSnapshot>(read_quadtree_file(request.oct_file));
  if (!request.list_file.empty()) options.refine_elements = read_element_list(request.list_file, start->element_leaf.size());
  options.start_from = std::move(start);
  return options;
}

}  // namespace mixquad::cli
