#include "cli/options_parser.hpp"

#include <boost/program_options.hpp>

#include <sstream>

namespace po = boost::program_options;

namespace mixquad::cli {

namespace {

// mesher_roi flags that later mixquad versions bring: refused clearly until they exist.
struct PlannedFlag {
  const char* spec;
  const char* what;
};
constexpr PlannedFlag kPlanned[] = {
    {"block,b", "block refinement (-b FILE.reg)"},
    {"region,r", "region refinement (-r FILE LEVEL)"},
    {"drawing,w", "drawing refinement (-w FILE LEVEL)"},
    {"octant,c", "re-meshing from a quadtree file (-c FILE.oct)"},
    {"list,l", "element-list refinement (-l LIST)"},
    {"gmsh,x", "Gmsh output (-x)"},
    {"off,o", "OFF output (-o)"},
    {"m3d,m", "M3D output (-m)"},
    {"mvm,i", "MVM output (-i)"},
    {"getfem,g", "GetFem output (-g)"},
};

po::options_description describe_options() {
  po::options_description d("Options");
  d.add_options()
      ("help,h", "show this help and exit")
      ("version", "print the version and exit")
      ("poly,p", po::value<std::string>()->value_name("FILE"), "input domain: Triangle .poly (or .off)")
      ("mdl,d", po::value<std::string>()->value_name("FILE"), "input domain: MixedQuadTree .mdl")
      ("output,u", po::value<std::string>()->value_name("NAME"),
       "output name without extension (default: the input's name)")
      ("all,a", po::value<int>()->value_name("N"), "refine every quadrant inside or crossing the domain to level N")
      ("surface,s", po::value<int>()->value_name("N"), "refine quadrants crossing the boundary to level N")
      ("vtk,v", po::bool_switch(), "write NAME.vtk (legacy VTK; the default format)")
      ("quality,q", po::bool_switch(), "add per-cell level, type, min angle and scaled Jacobian to the VTK file")
      ("svg", po::bool_switch(), "write NAME.svg, a picture of the mesh and the input")
      ("transitions", po::value<std::string>()->value_name("STYLE")->default_value("quad"),
       "transition patterns: 'quad' (quad-rich, through the quadrant centre) or 'reference' (MixedQuadTree's)")
      ("kernel", po::value<std::string>()->value_name("K")->default_value("epick"),
       "geometry kernel: epick (exact predicates), epeck (exact constructions), fast (plain doubles)")
      ("feature-angle", po::value<double>()->value_name("DEG")->default_value(5.0),
       "a vertex is a sharp feature when its angle differs from 180 degrees by more than DEG")
      ("no-smooth", po::bool_switch(), "skip the constrained smoothing of the boundary band")
      ("staircase", po::bool_switch(), "skip boundary fitting: keep the quadtree's staircase boundary (for inspection)")
      ("check", po::bool_switch(),
       "check the mesh before writing (orientation, conformity, fit to the input, features, coverage); "
       "fail with exit 1 if invalid")
      ("report", po::bool_switch(), "print the quality summary: angles, scaled Jacobians, histograms")
      ("quiet", po::bool_switch(), "print nothing but warnings and errors");
  for (const PlannedFlag& f : kPlanned)
    d.add_options()(f.spec, po::value<std::vector<std::string>>()->multitoken()->zero_tokens(), f.what);
  return d;
}

std::string help_text(const po::options_description& d) {
  std::ostringstream s;
  s << "mixquad: conforming quad-dominant meshes of 2D polygonal domains with a quadtree\n\n"
       "usage: mixquad -p INPUT.poly [-u NAME] [-a N] [-s N] [-v] [-q] [options]\n"
       "       mixquad -d INPUT.mdl  ...\n\n"
       "example: mixquad -p data/a.poly -a 2 -s 6 -u a_mesh -v\n\n"
    << d
    << "\nNot available yet (refused): -b, -r, -w, -c, -l, -x, -o, -m, -i, -g.\n"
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

}  // namespace

Request parse_command_line(int argc, const char* const* argv) {
  const po::options_description description = describe_options();
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(description).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError{e.what()};
  }
  Request r;
  r.help_text = help_text(description);
  if (vm.count("help")) { r.show_help = true; return r; }
  if (vm.count("version")) { r.show_version = true; return r; }
  for (const PlannedFlag& f : kPlanned) {
    const std::string name(f.spec, std::string(f.spec).find(','));
    if (vm.count(name)) throw UsageError{std::string(f.what) + " is not available in this version of mixquad"};
  }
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
  r.write_svg = vm["svg"].as<bool>();
  r.write_vtk = vm["vtk"].as<bool>() || !r.write_svg;
  r.quality = vm["quality"].as<bool>();
  r.check = vm["check"].as<bool>();
  r.report = vm["report"].as<bool>();
  r.quiet = vm["quiet"].as<bool>();
  return r;
}

}  // namespace mixquad::cli
