#include "sphcast/geometry/dxf_reader.hpp"

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <fstream>
#include <sstream>

#include "sphcast/core/error.hpp"
#include "sphcast/geometry/dxflib_guard.hpp"

namespace sphcast {
namespace {

std::string trimmed(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open the geometry file; check the path and its permissions");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// dxflib reads any text without complaint, so check the ASCII DXF signature ourselves: the
// first group (after 999 comments) is code 0 with value SECTION.
void check_signature(const std::string& text, const std::filesystem::path& file) {
    std::istringstream in(text);
    std::string code, value;
    while (std::getline(in, code) && std::getline(in, value)) {
        if (trimmed(code) == "999") continue;
        if (trimmed(code) == "0" && trimmed(value) == "SECTION") return;
        break;
    }
    const bool binary = code.rfind("AutoCAD Binary DXF", 0) == 0;
    throw InputError(file.string() + (binary ? ": is a binary DXF, which sphcast cannot read; save it as ASCII DXF"
                                             : ": is not a DXF file (an ASCII DXF starts with group code 0 and "
                                               "SECTION); export the drawing as ASCII DXF"));
}

class Collector : public DL_CreationAdapter {
public:
    DxfDrawing drawing;

    void setVariableInt(const std::string& key, int value, int) override {
        if (key == "$INSUNITS") drawing.insunits = value;
    }
    // Block definitions are only drawn where an INSERT places them; INSERT is reported as
    // unsupported, so their contents are skipped.
    void addBlock(const DL_BlockData&) override { in_block_ = true; }
    void endBlock() override { in_block_ = false; }

    void addLine(const DL_LineData& d) override {
        DxfEntity& e = add(DxfEntity::Type::line, "LINE", false);
        e.points = {Vec2d{{d.x1, d.y1}}, Vec2d{{d.x2, d.y2}}};
    }
    void addArc(const DL_ArcData& d) override {
        DxfEntity& e = add(DxfEntity::Type::arc, "ARC", true);
        e.centre = Vec2d{{d.cx, d.cy}};
        e.radius = d.radius;
        e.angle0 = d.angle1;
        e.angle1 = d.angle2;
    }
    void addCircle(const DL_CircleData& d) override {
        DxfEntity& e = add(DxfEntity::Type::circle, "CIRCLE", true);
        e.centre = Vec2d{{d.cx, d.cy}};
        e.radius = d.radius;
    }
    void addEllipse(const DL_EllipseData& d) override {
        DxfEntity& e = add(DxfEntity::Type::ellipse, "ELLIPSE", false);
        e.points = {Vec2d{{d.cx, d.cy}}, Vec2d{{d.mx, d.my}}};
        e.radius = d.ratio;
        e.angle0 = d.angle1;
        e.angle1 = d.angle2;
    }
    void addPolyline(const DL_PolylineData& d) override {
        // Flags 16 and 64 are 3D meshes, 8 a 3D polyline; only plain 2D polylines bound a cavity.
        const bool plain = (d.flags & (8 | 16 | 64)) == 0;
        DxfEntity& e = add(plain ? DxfEntity::Type::polyline : DxfEntity::Type::unsupported, "POLYLINE", plain);
        e.closed = (d.flags & 1) != 0;
        vertex_target_ = in_block_ ? nullptr : &e;
    }
    void addVertex(const DL_VertexData& d) override {
        if (!vertex_target_) return;
        vertex_target_->points.push_back(Vec2d{{d.x, d.y}});
        vertex_target_->bulges.push_back(d.bulge);
    }
    void addSpline(const DL_SplineData& d) override {
        DxfEntity& e = add(DxfEntity::Type::spline, "SPLINE", false);
        e.spline.degree = int(d.degree);
        e.spline.closed = (d.flags & 1) != 0;
        if (d.tangentStartX != 0 || d.tangentStartY != 0) e.spline.start_tangent = Vec2d{{d.tangentStartX, d.tangentStartY}};
        if (d.tangentEndX != 0 || d.tangentEndY != 0) e.spline.end_tangent = Vec2d{{d.tangentEndX, d.tangentEndY}};
        spline_target_ = in_block_ ? nullptr : &e.spline;
    }
    void addKnot(const DL_KnotData& d) override {
        if (spline_target_) spline_target_->knots.push_back(d.k);
    }
    // dxflib pairs the i-th weight (code 41) with the i-th control point, so rational splines
    // need a weight on every control point, which is how CAD programs write them.
    void addControlPoint(const DL_ControlPointData& d) override {
        if (!spline_target_) return;
        spline_target_->control.push_back(Vec2d{{d.x, d.y}});
        spline_target_->weights.push_back(d.w);
    }
    void addFitPoint(const DL_FitPointData& d) override {
        if (spline_target_) spline_target_->fit.push_back(Vec2d{{d.x, d.y}});
    }
    void addInsert(const DL_InsertData&) override { add(DxfEntity::Type::unsupported, "INSERT (block reference)", false); }

private:
    DxfEntity& add(DxfEntity::Type type, const std::string& name, bool planar) {
        vertex_target_ = nullptr;
        spline_target_ = nullptr;
        if (in_block_) {
            scratch_ = DxfEntity{};
            return scratch_;
        }
        DxfEntity e;
        e.type = type;
        e.name = name;
        e.layer = getAttributes().getLayer();
        e.mirrored = planar && getExtrusion()->getDirection()[2] < 0;
        drawing.entities.push_back(std::move(e));
        return drawing.entities.back();
    }

    bool in_block_ = false;
    DxfEntity scratch_;  // receives entities inside block definitions
    // Vertex, knot and control-point callbacks follow their entity's, so these pointers into
    // the entity list stay valid: the next add() (the only push_back) resets them first.
    DxfEntity* vertex_target_ = nullptr;
    SplineDef* spline_target_ = nullptr;
};

}  // namespace

DxfDrawing read_dxf_entities(const std::filesystem::path& file) {
    const std::string text = read_text(file);
    check_signature(text, file);
    try {
        check_dxflib_can_read(text);
    } catch (const InputError& e) {
        throw InputError(file.string() + ": " + e.what());
    }
    Collector collector;
    DL_Dxf dxf;
    if (!dxf.in(file.string(), &collector))
        throw InputError(file.string() + ": cannot read the geometry file; check the path and its permissions");
    return std::move(collector.drawing);
}

}  // namespace sphcast
