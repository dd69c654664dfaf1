#pragma once
// What sphcast needs from a DXF file, as dxflib reports it: the $INSUNITS header and the
// model-space curve entities with their layers, in file units and file order.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sphcast/geometry/tessellate.hpp"

namespace sphcast {

struct DxfEntity {
    enum class Type { line, arc, circle, ellipse, polyline, spline, unsupported };
    Type type = Type::unsupported;
    std::string name;   // DXF entity name, for messages
    std::string layer;
    // Planar curves in an object coordinate system whose normal is -z (mirrored drawings,
    // extrusion 0 0 -1): x is negated to get world coordinates.
    bool mirrored = false;
    std::vector<Vec2d> points;  // line: its ends; polyline: vertices; ellipse: centre, major axis end
    std::vector<double> bulges; // polyline, per vertex
    bool closed = false;        // polyline
    Vec2d centre;               // arc, circle
    double radius = 0;          // arc, circle; ellipse: minor/major ratio
    double angle0 = 0, angle1 = 0;  // arc: degrees; ellipse: parameter in radians
    SplineDef spline;
};

struct DxfDrawing {
    std::optional<int> insunits;
    std::vector<DxfEntity> entities;
};

// Throws InputError naming the file when it is missing, unreadable or not an ASCII DXF.
DxfDrawing read_dxf_entities(const std::filesystem::path& file);

}  // namespace sphcast
