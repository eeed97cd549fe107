// Readers for the input formats. Every error is an InputError naming the file and line.
#pragma once

#include <string>
#include <vector>

#include "mixquad/input.hpp"

namespace mixquad {

// Triangle .poly: optional attributes and boundary markers, 0- or 1-based indices, segments in
// any order, holes section, optional regional attributes, '#' comments, blank lines, CRLF.
InputPolylines read_poly(const std::string& path);
// MixedQuadTree .mdl: [Vertices, ...] (x y z with constant z) and [Edges, ...] or [Polyline, ...].
InputPolylines read_mdl(const std::string& path);
// OFF: vertices x y z (constant z), each face is a closed polyline.
InputPolylines read_off(const std::string& path);
// GeoJSON: Polygon and MultiPolygon geometries, bare or in a Feature, FeatureCollection or
// GeometryCollection; each ring is a loop (interior rings bound holes), positions [x, y, ...].
// Errors name the place: "FILE: feature 3, polygon 2, ring 1: the ring is not closed".
InputPolylines read_geojson(const std::string& path);
// WKT: one POLYGON or MULTIPOLYGON of x y positions, read with Boost.Geometry; errors name the
// line and the ring ("FILE:4: polygon 2, ring 1: ...").
InputPolylines read_wkt(const std::string& path);
// Loops given in memory (the Python module's lists of arrays): each a closed polyline, its first
// point repeated at the end or not. Vertices are named "loop 2, point 5" in messages, which
// name `source` as the file; `holes` are hole points (Triangle's rule), empty for nesting.
InputPolylines polylines_from_loops(const std::vector<std::vector<Point2>>& loops,
                                    const std::vector<Point2>& holes, const std::string& source);
// Chooses the reader by the file's extension (.poly, .mdl, .off, .geojson, .json, .wkt).
InputPolylines read_input(const std::string& path);

// Topological checks and loop assembly (no geometry beyond exact coordinate equality):
// indices in range, no zero-length or duplicate segment, no two vertices with equal
// coordinates, every used vertex in two segments or a junction of more. Fills `loops` with the
// chains between junctions and the loops without one.
void assemble_loops(InputPolylines& input);

}  // namespace mixquad
