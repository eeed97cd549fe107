// Readers for the input formats. Every error is an InputError naming the file and line.
#pragma once

#include <string>

#include "mixquad/input.hpp"

namespace mixquad {

// Triangle .poly: optional attributes and boundary markers, 0- or 1-based indices, segments in
// any order, holes section, optional regional attributes, '#' comments, blank lines, CRLF.
InputPolylines read_poly(const std::string& path);
// MixedQuadTree .mdl: [Vertices, ...] (x y z with constant z) and [Edges, ...] or [Polyline, ...].
InputPolylines read_mdl(const std::string& path);
// OFF: vertices x y z (constant z), each face is a closed polyline.
InputPolylines read_off(const std::string& path);
// Chooses the reader by the file's extension (.poly, .mdl, .off).
InputPolylines read_input(const std::string& path);

// Topological checks and loop assembly (no geometry beyond exact coordinate equality):
// indices in range, no zero-length or duplicate segment, no two vertices with equal
// coordinates, every used vertex in exactly two segments. Fills `loops`.
void assemble_loops(InputPolylines& input);

}  // namespace mixquad
