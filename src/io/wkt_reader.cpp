// WKT reader: one POLYGON or MULTIPOLYGON (keywords in any case, any blanks and line breaks),
// parsed by Boost.Geometry's read_wkt. Boost fills a missing coordinate with 0 and splits
// tokens at spaces only, so a scan comes first: it checks that every position is exactly
// "x y", notes the line each ring starts on, and hands Boost the text with every blank a space.
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/io/wkt/read.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "io/rings.hpp"
#include "mixquad/io.hpp"
#include "text_lines.hpp"

namespace mixquad {
namespace {

namespace bg = boost::geometry;
using BoostPoint = bg::model::d2::point_xy<double>;
using BoostPolygon = bg::model::polygon<BoostPoint, /*clockwise=*/true, /*closed=*/true>;
using BoostMultiPolygon = bg::model::multi_polygon<BoostPolygon>;

struct Token {
  std::string_view text;  // "(", ")", "," or a word
  int line = 0;
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t k = 0;
  while (k < text.size()) {
    const char c = text[k];
    if (is_blank(c)) {
      line += c == '\n';
      ++k;
    } else if (c == '(' || c == ')' || c == ',') {
      tokens.push_back(Token{text.substr(k, 1), line});
      ++k;
    } else {
      const std::size_t start = k;
      while (k < text.size() && !is_blank(text[k]) && text[k] != '(' && text[k] != ')' && text[k] != ',') ++k;
      tokens.push_back(Token{text.substr(start, k - start), line});
    }
  }
  return tokens;
}

std::string upper(std::string_view word) {
  std::string s(word);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

class WktScan {
 public:
  WktScan(const std::string& path, std::string_view text) : path_(path), tokens_(tokenize(text)) {}

  // Checks the keyword and every position; returns the rings' places in text order.
  std::vector<detail::RingPlace> rings() {
    if (tokens_.empty()) fail(1, "no data: expected POLYGON or MULTIPOLYGON");
    check_keyword();
    std::vector<detail::RingPlace> places;
    int depth = 0, polygon = 0, ring = 0;
    for (std::size_t k = 1; k < tokens_.size(); ++k) {
      const std::string_view t = tokens_[k].text;
      if (t == "(") {
        ++depth;
        if (multi_ && depth == 2) ++polygon, ring = 0;
        if (depth == ring_depth()) places.push_back({ring_name(polygon, ++ring), tokens_[k].line});
        if (is_innermost(k)) check_positions(k);
      } else if (t == ")") {
        --depth;
      }
    }
    return places;
  }

  bool multi() const { return multi_; }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw InputError(path_, line, what); }

  int ring_depth() const { return multi_ ? 3 : 2; }

  std::string ring_name(int polygon, int ring) const {
    const std::string name = "ring " + std::to_string(ring);
    return multi_ ? "polygon " + std::to_string(polygon) + ", " + name : name;
  }

  void check_keyword() {
    const Token& first = tokens_[0];
    const std::string keyword = upper(first.text);
    multi_ = keyword == "MULTIPOLYGON";
    if (!multi_ && keyword != "POLYGON") {
      static const char* const kOtherTypes[] = {"POINT", "LINESTRING", "MULTIPOINT", "MULTILINESTRING",
                                                "GEOMETRYCOLLECTION", "TRIANGLE", "TIN", "POLYHEDRALSURFACE"};
      const bool geometry = std::find(std::begin(kOtherTypes), std::end(kOtherTypes), keyword) != std::end(kOtherTypes);
      fail(first.line, geometry ? "a " + keyword + " where a POLYGON or MULTIPOLYGON is needed"
                                : "expected POLYGON or MULTIPOLYGON, got '" + detail::one_line(std::string(first.text), 40) + "'");
    }
    if (tokens_.size() < 2) fail(first.line, keyword + " has no coordinates");
    const std::string next = upper(tokens_[1].text);
    if (next == "EMPTY") fail(tokens_[1].line, keyword + " EMPTY: nothing to mesh");
    if (next == "Z" || next == "M" || next == "ZM")
      fail(tokens_[1].line, keyword + " " + next + ": only x y positions are supported");
  }

  // The group opened at k holds no other group: it is a list of positions.
  bool is_innermost(std::size_t k) const {
    for (std::size_t j = k + 1; j < tokens_.size(); ++j) {
      if (tokens_[j].text == "(") return false;
      if (tokens_[j].text == ")") return true;
    }
    return true;
  }

  // Every comma-separated item of the group opened at k is two words.
  void check_positions(std::size_t k) const {
    std::size_t words = 0;
    for (std::size_t j = k + 1; j < tokens_.size(); ++j) {
      const std::string_view t = tokens_[j].text;
      const bool item_ends = t == "," || t == ")";
      if (!item_ends) {
        ++words;
        continue;
      }
      const bool empty_group = t == ")" && j == k + 1;
      if (words != 2 && !empty_group)
        fail(tokens_[j].line, "a position has " + std::to_string(words) + (words == 1 ? " number" : " numbers") + ", expected 'x y'" +
                                  (words > 2 ? " (Z and M coordinates are not supported)" : ""));
      if (t == ")") return;
      words = 0;
    }
  }

  std::string path_;
  std::vector<Token> tokens_;
  bool multi_ = false;
};

// Boost's message without the text it quotes after " in '": one short line.
std::string boost_problem(const std::exception& e) {
  std::string what = e.what();
  const std::size_t quote = what.find(" in '");
  if (quote != std::string::npos) what = what.substr(0, quote);
  return detail::one_line(what, 160);
}

std::vector<Point2> positions(const BoostPolygon::ring_type& ring) {
  std::vector<Point2> out;
  out.reserve(ring.size());
  for (const BoostPoint& p : ring) out.push_back(Point2{p.x(), p.y()});
  return out;
}

}  // namespace

InputPolylines read_wkt(const std::string& path) {
  InputPolylines input;
  input.file = path;
  const detail::FileBytes bytes(path);
  const std::string_view text = bytes.view();
  if (text.empty()) throw InputError(path, 0, "empty file");
  if (text.find('\0') != std::string_view::npos) throw InputError(path, 0, "binary data (a NUL byte)");
  WktScan scan(path, text);
  const std::vector<detail::RingPlace> places = scan.rings();
  std::string spaced(text);
  std::replace_if(spaced.begin(), spaced.end(), is_blank, ' ');
  BoostMultiPolygon polygons;
  try {
    if (scan.multi()) {
      bg::read_wkt(spaced, polygons);
    } else {
      polygons.resize(1);
      bg::read_wkt(spaced, polygons[0]);
    }
  } catch (const std::exception& e) {
    throw InputError(path, 0, "invalid WKT: " + boost_problem(e));
  }
  std::size_t next_place = 0;
  detail::RingSet rings(input);
  auto add = [&](const BoostPolygon::ring_type& ring) {
    // The scan met the same rings in the same order.
    const detail::RingPlace place =
        next_place < places.size() ? places[next_place] : detail::RingPlace{"ring " + std::to_string(next_place + 1), 0};
    ++next_place;
    return rings.add(positions(ring), place);
  };
  // Each polygon is a region (label 0): the face inside its outer ring.
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const detail::AddedRing outer = add(polygons[k].outer());
    input.loop_labels.push_back(
        LoopLabel{outer.first, 0, "polygon " + std::to_string(k + 1), outer.second, outer.counterclockwise});
    for (const auto& inner : polygons[k].inners()) add(inner);
  }
  return input;
}

}  // namespace mixquad
