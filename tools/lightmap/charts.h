// Light-map charts: the seed's construction.  Sets of coplanar, edge-connected polygons;
// the AABB of each set in its projection plane; projection onto the dominant axis plane
// (or, optionally, the set's own plane); one chart index per polygon.  Curved charts are
// unfolded instead: every face keeps its own shape, turned about the edge it shares with
// a face already in the chart.
#ifndef FIXEL_LIGHTMAP_CHARTS_H
#define FIXEL_LIGHTMAP_CHARTS_H

#include <cstdint>
#include <string>
#include <vector>

#include "lm_math.h"
#include "obj.h"

namespace lm {

// Triangles of the mesh: corner indices into Mesh::corners.
struct Tri {
    uint32_t face;
    uint32_t c[3];
};

struct Geometry {
    Vec3 bmin, bmax;
    double diagonal = 0;             // of the bounding box of the used vertices
    std::vector<Vec3> face_normal;   // unit, Newell's method (0 for degenerate faces)
    std::vector<double> face_area;
    std::vector<uint8_t> degenerate;  // 1: reported and skipped
    std::vector<Tri> tris;            // ear-clipped polygons, non-degenerate faces only
    std::vector<uint32_t> face_tri_first, face_tri_count;
    std::vector<int32_t> weld;        // position -> welded representative (-1 unused)
    // Per corner, the shading normal: its vn (unit), else, in a smoothing group (`s N`),
    // the area-weighted mean of the group's face normals at its welded vertex, else 0
    // (the face normal is used).
    std::vector<Vec3> corner_normal;
    uint32_t degenerate_count = 0;
    double distance = 0;              // the coplanarity tolerance in use
    double weld_distance = 0;         // the welding tolerance in use (connectivity, degenerate faces)
};

struct ChartOptions {
    double angle_deg = 2.0;      // coplanar: normals within this angle of the chart's
    double distance = -1;        // coplanar: corners this close to the chart's plane;
                                 // < 0: 1e-4 of the mesh's bounding-box diagonal
    double weld = -1;            // positions this close are one vertex; < 0: 1e-5 of the diagonal
    // > 0: curved charts.  A chart grows across shared edges to every face whose normal is
    // within this many degrees of its seed face's (no plane-distance test) and whose
    // unfolded triangles overlap none of the chart's.  0: the seed's coplanar sets
    // (angle_deg and distance).
    double chart_angle_deg = 0;
    double texels_per_unit = 8;
    bool plane_projection = false;  // false: the seed's dominant axis plane (curved charts
                                    // are always projected on their own plane)
    int page_w = 256, page_h = 256; // charts larger than a page are scaled down to fit
    bool allow_rotate = true;
};

// Where a face's points land in its chart's plane: u = dot(p, U) + u0, v = dot(p, V) + v0.
struct PlaneMap {
    Vec3 U, V;
    double u0 = 0, v0 = 0;
};

// A triangle of a flattened chart: its map and its corners in the chart's plane.
struct ChartTri {
    PlaneMap map;
    Vec2 uv[3];
};

// How a chart's faces reach its plane (section 4 of docs/lightmap.md).
enum class Flattening : uint8_t {
    projected,  // by U, V: the seed's coplanar sets
    unfolded,   // each face turned about a shared edge (cracks left open)
    conformal,  // the unfolding's cracks closed by a least-squares conformal map
};

struct Chart {
    std::vector<uint32_t> faces;  // ascending
    Flattening flattening = Flattening::projected;
    // Flattened (curved) charts: every triangle of the faces, in face order, and per face
    // (parallel to `faces`) the index of its first one.  Empty when U, V project every face.
    std::vector<ChartTri> tri;
    std::vector<uint32_t> face_tri;
    Vec3 normal;                  // area-weighted, unit
    int axis = 0;                 // dominant axis of the normal (0 x, 1 y, 2 z)
    Vec3 U, V;                    // projection: u = dot(p, U), v = dot(p, V)
    double umin = 0, umax = 0, vmin = 0, vmax = 0;  // AABB in the projection plane
    double scale = 0;             // texels per unit of u and v
    bool scaled_down = false;     // did not fit a page at --texels-per-unit
    int w = 0, h = 0;             // texels, with a 1-texel border on every side
    // placement (pack.h)
    int page = -1, x = 0, y = 0;  // top-left texel in the page, rows from the top
    bool rotated = false;         // placed h wide and w tall
    double area = 0;              // world area of its faces
};

// Normals, areas, welding, triangulation, degenerate faces (appended to `warnings` as
// file:line).  distance_tol < 0: 1e-4 of the bounding-box diagonal; weld_tol < 0: 1e-5 of it.
void build_geometry(const Mesh &mesh, double distance_tol, double weld_tol, Geometry &geo,
                    std::vector<std::string> &warnings);

// Groups the faces into charts.  face_chart[f] is the chart of face f (-1: degenerate).
void build_charts(const Mesh &mesh, const Geometry &geo, const ChartOptions &opt,
                  std::vector<Chart> &charts, std::vector<int32_t> &face_chart,
                  std::vector<std::string> &warnings);

// A point of one of the chart's faces in the chart's plane (before the AABB and scale).
Vec2 chart_plane(const Chart &c, uint32_t face, Vec3 p);
// Light-map texel coordinates of a point of a face: chart-local (border included), and in
// its page (x right, y down from the page's top row), continuous, texel centres at +0.5.
Vec2 chart_local(const Chart &c, uint32_t face, Vec3 p);
Vec2 chart_to_page(const Chart &c, Vec2 local);
// Width and height of the chart's rectangle in its page (swapped when rotated).
inline int placed_w(const Chart &c) { return c.rotated ? c.h : c.w; }
inline int placed_h(const Chart &c) { return c.rotated ? c.w : c.h; }

}  // namespace lm

#endif
