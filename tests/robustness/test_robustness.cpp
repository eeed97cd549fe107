// Robustness regressions against CGAL's predicates. For every input of data/robustness/ (and
// the shared corpus's syn_* stress cases): the fast kernel's disagreements with exact
// arithmetic (--verify-predicates) and whether its mesh is valid are recorded and printed,
// and its run must end in a documented way (a checked mesh with its decisions tallied, or
// InputError, InvalidMeshError, ResourceLimitError); epick, epeck and the default kernel must
// give valid meshes. A decision plain doubles get wrong pins the default kernel down: the
// suite fails if the default became the fast kernel.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "../test_support.hpp"
#include "geometry/geometry.hpp"
#include "mixquad/mixquad.hpp"

namespace mixquad {
namespace {

std::vector<std::string> robustness_inputs() {
  std::vector<std::string> files = test::files_in(test::source_dir() + "/data/robustness", ".poly");
  const std::string shared = test::shared_dir();
  for (const std::string& f : test::files_in(shared.empty() ? "" : shared + "/data/corpus", ".poly"))
    // The 100k-vertex circle and the 200-tooth comb take minutes on four kernels; the
    // guarantee matrix meshes them with the default one.
    if (std::filesystem::path(f).filename().string().rfind("syn_", 0) == 0 && f.find("100k") == std::string::npos &&
        f.find("comb") == std::string::npos)
      files.push_back(f);
  return files;
}

struct Outcome {
  bool accepted = false, meshed = false, valid = false;
  // What stopped the run, when it did not return a mesh: the errors generate_mesh and
  // Domain documents (InputError, ResourceLimitError, InvalidMeshError), or anything else.
  enum class Error { None, Input, ResourceLimit, InvalidMesh, Other } error = Error::None;
  std::size_t decisions = 0, disagreements = 0;
  bool tallies_consistent = true;  // no query disagreed more often than it was asked
  std::string problem;
};

Outcome mesh_with(const std::string& file, const Options& options) {
  Outcome o;
  try {
    const Domain domain = Domain::from_file(file, options);
    o.accepted = true;
    const MeshResult r = generate_mesh(domain, options);
    o.meshed = true;
    for (const PredicateCheck& c : r.stats.predicate_checks) {
      o.decisions += c.calls, o.disagreements += c.disagreements;
      o.tallies_consistent = o.tallies_consistent && c.calls > 0 && c.disagreements <= c.calls;
    }
    const MeshCheckReport check = check_fitted_mesh(r.mesh, domain);
    o.valid = check.valid();
    o.problem = check.problems();
  } catch (const InputError& e) {
    o.error = Outcome::Error::Input;
    o.problem = e.what();
  } catch (const ResourceLimitError& e) {
    o.error = Outcome::Error::ResourceLimit;
    o.problem = e.what();
  } catch (const InvalidMeshError& e) {
    o.error = Outcome::Error::InvalidMesh;
    o.problem = e.what();
  } catch (const std::exception& e) {
    o.error = Outcome::Error::Other;
    o.problem = e.what();
  }
  return o;
}

class Robustness : public ::testing::TestWithParam<std::string> {};

TEST_P(Robustness, ExactKernelsGiveValidMeshesAndTheFastOneIsRecorded) {
  const std::string& file = GetParam();
  for (const auto& [all, surface] : {std::pair{0, 3}, std::pair{0, 6}, std::pair{2, 5}}) {
    SCOPED_TRACE(file + " -a " + std::to_string(all) + " -s " + std::to_string(surface));
    Options options;
    options.all_level = all;
    options.surface_level = surface;
    const Outcome by_default = mesh_with(file, options);
    EXPECT_TRUE(by_default.valid) << "default kernel: " << by_default.problem;
    for (const Kernel k : {Kernel::Epick, Kernel::Epeck}) {
      options.kernel = k;
      const Outcome o = mesh_with(file, options);
      EXPECT_TRUE(o.valid) << (k == Kernel::Epick ? "epick: " : "epeck: ") << o.problem;
    }
    options.kernel = Kernel::Fast;
    options.verify_predicates = true;
    const Outcome fast = mesh_with(file, options);
    std::printf("robustness %-40s -a %d -s %d  fast: %s, %zu of %zu decisions disagreed with exact%s%s\n",
                std::filesystem::path(file).filename().c_str(), all, surface,
                !fast.accepted ? "input rejected"
                : fast.meshed  ? (fast.valid ? "valid mesh" : "INVALID mesh")
                               : "mesh refused",
                fast.disagreements, fast.decisions, fast.problem.empty() ? "" : ": ", fast.problem.c_str());
    // The fast kernel may decide wrongly, but the run must end in one of the documented ways:
    // a mesh that passed the checker (generate_mesh checks every mesh it returns), or the
    // input rejected (InputError, while building the domain), the mesh refused by the checker
    // (InvalidMeshError) or the size bound hit (ResourceLimitError). Never another exception.
    EXPECT_TRUE(fast.error != Outcome::Error::Other) << "fast kernel: undocumented error: " << fast.problem;
    if (fast.error == Outcome::Error::Input) {
      EXPECT_FALSE(fast.accepted) << "fast kernel: InputError after the domain was built: " << fast.problem;
    }
    EXPECT_EQ(fast.meshed, fast.error == Outcome::Error::None);
    if (fast.meshed) {
      EXPECT_TRUE(fast.valid) << "fast kernel: generate_mesh returned a mesh its checker rejects: " << fast.problem;
      // --verify-predicates compared the run's decisions with exact arithmetic.
      EXPECT_GT(fast.decisions, 0u) << "fast kernel: no decision was checked with verify_predicates on";
      EXPECT_LE(fast.disagreements, fast.decisions);
      EXPECT_TRUE(fast.tallies_consistent) << "fast kernel: a query tally with no calls or more disagreements than calls";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, Robustness, ::testing::ValuesIn(robustness_inputs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A point one rounding error right of the edge (0.1, 0.2) -> (0.7, 0.9): plain doubles find
// it on the edge, and a second point on its left (exactly: it is on the right).
TEST(RobustnessPredicates, TheDefaultKernelDecidesNearCollinearPointsExactly) {
  const InputPolylines triangle = test::make_input({{{0.1, 0.2}, {0.7, 0.9}, {0.1, 0.9}}});
  const Point2 on_edge_in_doubles{0.24277877625513483, 0.366575238964324};
  const Point2 left_in_doubles{0.602481449257876, 0.786228357467522};
  for (const Point2& p : {on_edge_in_doubles, left_in_doubles})
    EXPECT_EQ(exact_orientation({0.1, 0.2}, {0.7, 0.9}, p), -1);  // the truth: right of the edge, outside
  const Options defaults;
  const auto g = make_geometry(triangle, defaults.kernel, defaults.features);
  EXPECT_FALSE(g->on_boundary(on_edge_in_doubles));
  EXPECT_FALSE(g->contains(on_edge_in_doubles));
  EXPECT_FALSE(g->on_boundary(left_in_doubles));
  EXPECT_FALSE(g->contains(left_in_doubles));
  // The fast kernel does get it wrong: the check above is what pins the default down.
  const auto fast = make_geometry(triangle, Kernel::Fast, defaults.features);
  EXPECT_TRUE(fast->on_boundary(on_edge_in_doubles));
}

}  // namespace
}  // namespace mixquad
