// The quadtree file (.oct), block regions (.reg) and element lists: readers and the writer.

#include "output_file.hpp"
#include "mixquad/refinement_files.hpp"
#include "core/lattice.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

using detail::DataLine;
using detail::TextLines;

constexpr const char* kQuadtreeMagic = "mixquad-quadtree";

DataLine take_line(TextLines& text, int after_line, const char* what) {
  if (text.at_end()) text.fail(after_line, std::string("the file ends before ") + what);
  return text.take();
}

// A line "<keyword> <count>" and the check that count data lines follow.
std::uint64_t take_section(TextLines& text, int after_line, const char* keyword) {
  const DataLine line = take_line(text, after_line, keyword);
  text.expect_fields(line, 2, "section line", std::string(keyword) + " <count>");
  if (line[0] != keyword)
    text.fail(line.number, "expected '" + std::string(keyword) + "', got '" + std::string(line[0]) + "'");
  const std::uint64_t count = text.count(line, 1, keyword);
  text.expect_lines(line, count, keyword);
  return count;
}

// Returns the number of the lattice line.
int read_header(TextLines& text, QuadtreeSnapshot& s) {
  const DataLine magic = text.take();
  if (magic[0] != kQuadtreeMagic)
    text.fail(magic.number, "not a mixquad quadtree file (expected '" + std::string(kQuadtreeMagic) + " " +
                                std::to_string(kQuadtreeFileVersion) + "')");
  text.expect_fields(magic, 2, "header", std::string(kQuadtreeMagic) + " <version>");
  if (text.integer(magic, 1, "version") != kQuadtreeFileVersion)
    text.fail(magic.number, "quadtree file version " + std::string(magic[1]) + " is not supported (this mixquad reads " +
                                std::to_string(kQuadtreeFileVersion) + ")");
  const DataLine lattice = take_line(text, magic.number, "the lattice line");
  text.expect_fields(lattice, 6, "lattice line", "lattice <origin x> <origin y> <root size> <roots x> <roots y>");
  if (lattice[0] != "lattice") text.fail(lattice.number, "expected 'lattice', got '" + std::string(lattice[0]) + "'");
  s.origin_x = text.coordinate(lattice, 1, "origin x");
  s.origin_y = text.coordinate(lattice, 2, "origin y");
  s.root_size = text.coordinate(lattice, 3, "root size");
  const std::uint64_t rx = text.count(lattice, 4, "roots x"), ry = text.count(lattice, 5, "roots y");
  if (!(s.root_size > 0)) text.fail(lattice.number, "the root size must be positive");
  if (rx < 1 || ry < 1 || rx > kMaxRootsPerAxis || ry > kMaxRootsPerAxis)
    text.fail(lattice.number, "roots per axis must be between 1 and " + std::to_string(kMaxRootsPerAxis));
  s.roots_x = static_cast<int>(rx);
  s.roots_y = static_cast<int>(ry);
  return lattice.number;
}

// Checks a leaf against the lattice and the previous leaf: aligned to its level, inside the
// root grid, after the previous leaf in Morton order and not inside it.
void check_leaf(const TextLines& text, int line, const QuadtreeSnapshot& s, const QuadtreeLeaf& leaf,
                const QuadtreeLeaf* previous) {
  if (leaf.level > kMaxLeafLevel) text.fail(line, "leaf level " + std::to_string(leaf.level) + " is above " + std::to_string(kMaxLeafLevel));
  const std::uint64_t side = std::uint64_t{1} << (kMaxDepth - leaf.level);
  if (leaf.x % side != 0 || leaf.y % side != 0) text.fail(line, "leaf corner is not aligned to its level");
  if (leaf.x + side > (std::uint64_t{1} << kMaxDepth) * s.roots_x || leaf.y + side > (std::uint64_t{1} << kMaxDepth) * s.roots_y)
    text.fail(line, "leaf lies outside the root grid");
  if (!previous) return;
  const std::uint64_t prev_side = std::uint64_t{1} << (kMaxDepth - previous->level);
  const std::uint64_t key = morton_key(leaf.x, leaf.y), prev_key = morton_key(previous->x, previous->y);
  if (key < prev_key + prev_side * prev_side) text.fail(line, "leaves are not in Morton order or overlap");
}

// Returns the number of the last line read.
int read_leaves(TextLines& text, int after_line, QuadtreeSnapshot& s) {
  const std::uint64_t n = take_section(text, after_line, "leaves");
  int last = after_line;
  s.leaves.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const DataLine line = text.take();
    text.expect_fields(line, 3, "leaf line", "<x> <y> <level>");
    QuadtreeLeaf leaf;
    leaf.x = text.index(line, 0, "leaf x");
    leaf.y = text.index(line, 1, "leaf y");
    const std::uint64_t level = text.count(line, 2, "leaf level");
    if (level > kMaxLeafLevel) text.fail(line.number, "leaf level " + std::to_string(level) + " is above " + std::to_string(kMaxLeafLevel));
    leaf.level = static_cast<std::uint8_t>(level);
    check_leaf(text, line.number, s, leaf, s.leaves.empty() ? nullptr : &s.leaves.back());
    s.leaves.push_back(leaf);
    last = line.number;
  }
  if (s.leaves.empty()) text.fail(after_line, "the quadtree has no leaves");
  return last;
}

void read_element_leaves(TextLines& text, int after_line, QuadtreeSnapshot& s) {
  const std::uint64_t n = take_section(text, after_line, "elements");
  s.element_leaf.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const DataLine line = text.take();
    text.expect_fields(line, 1, "element line", "<leaf index>");
    const std::uint32_t leaf = text.index(line, 0, "leaf index");
    if (leaf >= s.leaves.size())
      text.fail(line.number, "leaf index " + std::to_string(leaf) + " is out of range (" + std::to_string(s.leaves.size()) + " leaves)");
    s.element_leaf.push_back(leaf);
  }
}

}  // namespace

void write_quadtree_file(const QuadtreeSnapshot& s, const std::string& path) {
  detail::OutputFile out(path);
  out << kQuadtreeMagic << ' ' << kQuadtreeFileVersion << '\n'
      << "# lattice: origin x, origin y, root size, roots along x and y; a lattice unit is root size / 2^"
      << kMaxDepth << "\n"
      << "lattice " << s.origin_x << ' ' << s.origin_y << ' ' << s.root_size << ' ' << s.roots_x << ' ' << s.roots_y
      << "\n# leaves in Morton order: lower-left corner x y (lattice units), level\n"
      << "leaves " << s.leaves.size() << '\n';
  for (const QuadtreeLeaf& l : s.leaves) out << l.x << ' ' << l.y << ' ' << int{l.level} << '\n';
  out << "# per mesh element, in mesh order: the leaf (0-based) it lies in\n"
      << "elements " << s.element_leaf.size() << '\n';
  for (const std::uint32_t leaf : s.element_leaf) out << leaf << '\n';
  out.commit();
}

QuadtreeSnapshot read_quadtree_file(const std::string& path) {
  TextLines text(path);
  QuadtreeSnapshot s;
  s.file = path;
  const int lattice_line = read_header(text, s);
  const int leaves_end = read_leaves(text, lattice_line, s);
  read_element_leaves(text, leaves_end, s);
  if (!text.at_end()) text.fail(text.peek().number, "unexpected data after the element section");
  return s;
}

std::vector<BlockRefinement> read_block_file(const std::string& path) {
  TextLines text(path);
  const int header = text.peek().number;
  const std::uint64_t n = take_section(text, header, "n_regions");
  if (n == 0) text.fail(header, "n_regions is 0: no block to refine");
  std::vector<BlockRefinement> blocks;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (text.at_end())
      text.fail(header, "n_regions is " + std::to_string(n) + " but the file ends after " + std::to_string(i) + " regions");
    const DataLine lo = text.take();
    text.expect_fields(lo, 3, "min point line", "<x> <y> <z>");
    const DataLine hi = take_line(text, lo.number, "the region's max point");
    text.expect_fields(hi, 3, "max point line", "<x> <y> <z>");
    const DataLine level = take_line(text, hi.number, "the region's level");
    text.expect_fields(level, 1, "level line", "<level>");
    BlockRefinement b;
    b.xmin = text.coordinate(lo, 0, "x");
    b.ymin = text.coordinate(lo, 1, "y");
    text.coordinate(lo, 2, "z");
    b.xmax = text.coordinate(hi, 0, "x");
    b.ymax = text.coordinate(hi, 1, "y");
    text.coordinate(hi, 2, "z");
    if (b.xmax < b.xmin || b.ymax < b.ymin) text.fail(hi.number, "the max point is below the min point");
    const std::uint64_t l = text.count(level, 0, "level");
    if (l > static_cast<std::uint64_t>(kMaxRequestedLevel))
      text.fail(level.number, "level " + std::to_string(l) + " is above " + std::to_string(kMaxRequestedLevel));
    b.level = static_cast<int>(l);
    blocks.push_back(b);
  }
  if (!text.at_end()) text.fail(text.peek().number, "more regions than n_regions declares");
  return blocks;
}

std::vector<std::uint32_t> read_element_list(const std::string& path, std::size_t num_elements) {
  TextLines text(path);
  std::vector<std::uint32_t> elements;
  while (!text.at_end()) {
    const DataLine line = text.take();
    text.expect_fields(line, 1, "element line", "<element index>");
    const std::uint32_t e = text.index(line, 0, "element index");
    if (e >= num_elements)
      text.fail(line.number, "element " + std::to_string(e) + " is out of range (the mesh has " +
                                 std::to_string(num_elements) + " elements)");
    elements.push_back(e);
  }
  return elements;
}

}  // namespace mixquad
