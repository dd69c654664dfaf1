#include "sphcast/geometry/chain.hpp"

#include <array>
#include <cstddef>
#include <string>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/point_text.hpp"

namespace sphcast {
namespace {

// Drops points within tol of their predecessor (and, for loops, a last point repeating the first).
std::vector<Vec2d> without_repeats(const std::vector<Vec2d>& pts, bool closed, double tol) {
    std::vector<Vec2d> out;
    for (const Vec2d& p : pts)
        if (out.empty() || norm(p - out.back()) > tol) out.push_back(p);
    if (closed)
        while (out.size() > 1 && norm(out.back() - out.front()) <= tol) out.pop_back();
    return out;
}

// Endpoint clusters: node ids for each open piece's two ends.
struct Graph {
    std::vector<Vec2d> node_at;
    std::vector<std::vector<std::size_t>> ends_at;  // per node: piece end ids (2 * piece + side)
    std::vector<std::array<std::size_t, 2>> node_of;  // per piece: nodes of its start and end
};

std::size_t node_for(Graph& g, const Vec2d& p, double tol) {
    for (std::size_t i = 0; i < g.node_at.size(); ++i)
        if (norm(g.node_at[i] - p) <= tol) return i;
    g.node_at.push_back(p);
    g.ends_at.emplace_back();
    return g.node_at.size() - 1;
}

Graph build_graph(const std::vector<std::vector<Vec2d>>& open, double tol) {
    Graph g;
    for (std::size_t k = 0; k < open.size(); ++k) {
        const std::size_t a = node_for(g, open[k].front(), tol);
        const std::size_t b = node_for(g, open[k].back(), tol);
        g.node_of.push_back({a, b});
        g.ends_at[a].push_back(2 * k);
        g.ends_at[b].push_back(2 * k + 1);
    }
    for (std::size_t i = 0; i < g.node_at.size(); ++i)
        if (g.ends_at[i].size() > 2)
            throw InputError(std::to_string(g.ends_at[i].size()) + " wall entity ends meet at " + point_text(g.node_at[i]) +
                             "; a contour may pass through a point only once: remove the duplicate, overlapping "
                             "or branching entity there");
    return g;
}

// Appends piece k to path, entered at `side` (0: its start), without repeating the joint.
void append_piece(std::vector<Vec2d>& path, const std::vector<Vec2d>& piece, int side) {
    if (side == 0) path.insert(path.end(), piece.begin() + 1, piece.end());
    else path.insert(path.end(), piece.rbegin() + 1, piece.rend());
}

// Follows the chain out of the piece end `exit` (2 * piece + side, side 1: its last point)
// through the pieces sharing each next node; returns whether it reached node `stop` (a loop).
bool walk(const Graph& g, const std::vector<std::vector<Vec2d>>& open, std::vector<bool>& used, std::size_t exit,
          std::size_t stop, std::vector<Vec2d>& path) {
    std::size_t node = g.node_of[exit / 2][exit % 2];
    std::size_t from_end = exit;
    while (node != stop) {
        std::size_t next = from_end;
        for (std::size_t e : g.ends_at[node])
            if (e != from_end) next = e;
        if (next == from_end) return false;
        const std::size_t piece = next / 2;
        const int side = int(next % 2);
        used[piece] = true;
        append_piece(path, open[piece], side);
        from_end = 2 * piece + (1 - side);
        node = g.node_of[piece][1 - side];
    }
    return true;
}

std::vector<Vec2d> reversed(std::vector<Vec2d> v) { return {v.rbegin(), v.rend()}; }

}  // namespace

Chains chain_pieces(const std::vector<Piece>& pieces, double tol) {
    Chains out;
    std::vector<std::vector<Vec2d>> open;
    for (const Piece& p : pieces) {
        auto pts = without_repeats(p.points, p.closed, tol);
        if (pts.size() < 2) continue;  // a zero-length entity joins nothing
        const bool ends_meet = pts.size() > 2 && norm(pts.back() - pts.front()) <= tol;
        if (p.closed || ends_meet) {
            if (ends_meet) pts.pop_back();
            if (pts.size() >= 3) out.loops.push_back(std::move(pts));
        } else {
            open.push_back(std::move(pts));
        }
    }
    const Graph g = build_graph(open, tol);
    std::vector<bool> used(open.size(), false);
    for (std::size_t k = 0; k < open.size(); ++k) {
        if (used[k]) continue;
        used[k] = true;
        std::vector<Vec2d> path = open[k];
        if (walk(g, open, used, 2 * k + 1, g.node_of[k][0], path)) {
            path.pop_back();  // the walk ended on the start point
            out.loops.push_back(std::move(path));
            continue;
        }
        // Open: grow the other way out of the piece's start, then join both halves.
        std::vector<Vec2d> back = reversed(open[k]);
        walk(g, open, used, 2 * k, g.node_at.size(), back);
        std::vector<Vec2d> full = reversed(std::move(back));
        full.insert(full.end(), path.begin() + std::ptrdiff_t(open[k].size()), path.end());
        out.open.push_back(std::move(full));
    }
    return out;
}

}  // namespace sphcast
