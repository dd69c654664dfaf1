#pragma once
// A die surface taken apart for placing particles on it: its edges with their two faces,
// flat patches (connected triangles in one plane, however the mesher split them), the sharp
// edges chained into curves, and the corners where curves meet or bend.
#include <cstdint>
#include <vector>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct MeshEdge {
    std::uint32_t a, b;      // vertices
    std::uint32_t t0, t1;    // adjacent triangles
    bool convex;             // the cavity is convex there: offsets of the two faces diverge
};

struct FlatPatch {
    std::vector<std::uint32_t> triangles;
    Vec3d normal;            // outward; every triangle's is within flat_angle of it
};

// A polyline along sharp edges from corner to corner, or a closed loop with no corner on it.
struct FeatureCurve {
    std::vector<std::uint32_t> vertices;  // in order; a loop's first vertex is not repeated
    std::vector<std::uint32_t> edges;     // edges[i] (into SurfaceFeatures::edges) joins vertices i and i + 1
    bool closed = false;
};

struct SurfaceFeatures {
    std::vector<MeshEdge> edges;          // every edge shared by exactly two triangles
    std::vector<FlatPatch> patches;       // each triangle in exactly one
    std::vector<FeatureCurve> curves;
    std::vector<std::uint32_t> corners;   // vertices that end curves, ascending
};

struct FeatureAngles {
    double sharp = 30;       // degrees between face normals from which an edge is sharp
    double flat = 0.5;       // degrees a patch's triangles may turn from its first one
    double bend = 30;        // degrees a curve may turn at a vertex without a corner there
};

// Deterministic: patches, curves and corners come in mesh order.
SurfaceFeatures surface_features(const SurfaceMesh& mesh, const FeatureAngles& angles = {});

}  // namespace sphcast
