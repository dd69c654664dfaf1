#pragma once
// A closed triangle surface bounding a die cavity, in metres, with triangles ordered so
// that their normals (right-hand rule) point out of the cavity.
//
// Queries (inside, nearest) use an acceleration index built on first use and kept with
// the mesh; it is not copied with the mesh, and reindex() must follow any edit of
// vertices or triangles made after a query. Queries on a const mesh are thread-safe.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "sphcast/geometry/vec3.hpp"

namespace sphcast {

using Triangle = std::array<std::uint32_t, 3>;

struct Box3 {
    Vec3d min, max;
    Vec3d size() const { return max - min; }
};

// The closest surface point to a query point, its distance and the outward unit normal
// there (the face normal inside a face, the mean of the adjacent faces at an edge, the
// angle-weighted mean at a vertex, so that the sign of (x - point) . normal tells the side).
struct NearestPoint {
    Vec3d point;
    double distance = 0;
    Vec3d normal;
    std::uint32_t triangle = 0;
};

// An edge used by other than exactly two triangles (a hole, a crack, a non-manifold fin).
struct BadEdge {
    Vec3d a, b;
    int uses = 0;  // triangles that use the edge
};

class SurfaceIndex;
struct SurfaceMesh;

// Owns the lazily built index; a copy starts without one.
class SurfaceIndexSlot {
public:
    SurfaceIndexSlot();
    SurfaceIndexSlot(const SurfaceIndexSlot&);
    SurfaceIndexSlot& operator=(const SurfaceIndexSlot&);
    ~SurfaceIndexSlot();
    const SurfaceIndex& get(const SurfaceMesh& mesh) const;
    void reset();

private:
    struct State;
    std::unique_ptr<State> state_;
};

struct SurfaceMesh {
    std::vector<Vec3d> vertices;
    std::vector<Triangle> triangles;

    Vec3d corner(std::uint32_t t, int k) const { return vertices[triangles[t][k]]; }
    // Unit normal of triangle t (zero for a degenerate triangle).
    Vec3d face_normal(std::uint32_t t) const;
    double triangle_area(std::uint32_t t) const;

    // Enclosed volume by the divergence theorem: positive when normals point outward.
    double volume() const;
    double area() const;
    Box3 bounds() const;
    double longest_edge() const;
    // Outward unit normal per vertex: the mean of the adjacent face normals weighted by
    // the triangle's angle at the vertex (independent of how the faces are split up).
    std::vector<Vec3d> vertex_normals() const;

    // Edges not shared by exactly two triangles, at most `max_reported` listed; their total count in `total`.
    std::vector<BadEdge> bad_edges(std::size_t max_reported, std::size_t* total = nullptr) const;
    bool closed() const;

    // Makes the orientation consistent across shared edges and outward: every connected
    // shell gets positive volume, or negative where it lies inside an odd number of other
    // shells (a core or an enclosed void). Throws InputError for a non-orientable surface.
    void orient_outward();

    // Generalized winding number: the solid angle of the surface seen from p over 4 pi
    // (1 inside, 0 outside, 1/2 on a smooth part of the surface). Exact but O(triangles).
    double winding_number(const Vec3d& p) const;

    // Whether p is inside the cavity: majority of three signed ray-crossing counts along
    // fixed oblique directions, each accelerated by a 2D bin grid. Points exactly on the
    // surface may go either way.
    bool inside(const Vec3d& p) const;

    NearestPoint nearest(const Vec3d& p) const;

    // Drops the query index, for use after vertices or triangles were edited.
    void reindex() { index_.reset(); }

private:
    SurfaceIndexSlot index_;
};

}  // namespace sphcast
