#include "charts.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <queue>
#include <unordered_map>

namespace lm {

namespace {

std::string where(const Mesh &m, const Face &f) {
    return m.path + ":" + std::to_string(f.line) + ": ";
}

struct CellKey {
    int64_t x, y, z;
    bool operator==(const CellKey &o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
    size_t operator()(const CellKey &k) const {
        return size_t(hash64(uint64_t(k.x) * 0x9E3779B1ull ^ hash64(uint64_t(k.y)) ^
                             (hash64(uint64_t(k.z)) << 1)));
    }
};

// Welds positions closer than tol: every used position maps to the first position (in
// file order) within tol of it.
void weld_positions(const Mesh &m, const std::vector<uint8_t> &used, double tol,
                    std::vector<int32_t> &weld) {
    weld.assign(m.positions.size(), -1);
    double cell = tol > 0 ? tol : 1e-12;
    std::unordered_map<CellKey, std::vector<int32_t>, CellHash> grid;
    grid.reserve(m.positions.size());
    for (size_t i = 0; i < m.positions.size(); i++) {
        if (!used[i]) continue;
        const Vec3 &p = m.positions[i];
        CellKey k{int64_t(std::floor(p.x / cell)), int64_t(std::floor(p.y / cell)),
                  int64_t(std::floor(p.z / cell))};
        int32_t best = -1;
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
                for (int dz = -1; dz <= 1; dz++) {
                    auto it = grid.find(CellKey{k.x + dx, k.y + dy, k.z + dz});
                    if (it == grid.end()) continue;
                    for (int32_t r : it->second)
                        if (length(m.positions[size_t(r)] - p) <= tol && (best < 0 || r < best)) best = r;
                }
        if (best < 0) {
            best = int32_t(i);
            grid[k].push_back(best);
        }
        weld[i] = best;
    }
}

// Ear clipping of a simple polygon given in 2D (any orientation).  Emits index triples into
// `out`; returns false when it had to cut a non-ear (self-intersecting polygon).
bool ear_clip(const std::vector<Vec2> &q, std::vector<std::array<uint32_t, 3>> &out) {
    size_t n = q.size();
    double area2 = 0;
    for (size_t i = 0; i < n; i++) area2 += cross(q[i], q[(i + 1) % n]);
    double sgn = area2 >= 0 ? 1.0 : -1.0;
    double scale = std::fabs(area2) + 1e-300;
    std::vector<uint32_t> idx(n);
    for (size_t i = 0; i < n; i++) idx[i] = uint32_t(i);
    bool simple = true;
    size_t start = 0;
    while (idx.size() > 3) {
        size_t m = idx.size();
        bool found = false;
        for (size_t s = 0; s < m && !found; s++) {
            size_t i = (start + s) % m;
            uint32_t a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
            double cr = sgn * cross(q[b] - q[a], q[c] - q[b]);
            if (cr <= 1e-12 * scale) continue;  // reflex or collinear corner
            bool inside = false;
            for (size_t j = 0; j < m && !inside; j++) {
                uint32_t p = idx[j];
                if (p == a || p == b || p == c) continue;
                if (q[p].x == q[a].x && q[p].y == q[a].y) continue;
                if (q[p].x == q[b].x && q[p].y == q[b].y) continue;
                if (q[p].x == q[c].x && q[p].y == q[c].y) continue;
                double w0 = sgn * cross(q[b] - q[a], q[p] - q[a]);
                double w1 = sgn * cross(q[c] - q[b], q[p] - q[b]);
                double w2 = sgn * cross(q[a] - q[c], q[p] - q[c]);
                if (w0 >= 0 && w1 >= 0 && w2 >= 0) inside = true;
            }
            if (inside) continue;
            out.push_back({a, b, c});
            idx.erase(idx.begin() + long(i));
            start = i;  // continue near the cut: gives fans less often
            found = true;
        }
        if (!found) {
            // No ear: drop a collinear corner if there is one (it adds no area), else cut
            // the most convex corner anyway.
            size_t besti = 0;
            double best = -1e300;
            bool dropped = false;
            for (size_t i = 0; i < m; i++) {
                uint32_t a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
                double cr = sgn * cross(q[b] - q[a], q[c] - q[b]);
                if (std::fabs(cr) <= 1e-12 * scale && dot(q[b] - q[a], q[c] - q[b]) >= 0) {
                    idx.erase(idx.begin() + long(i));
                    dropped = true;
                    break;
                }
                if (cr > best) best = cr, besti = i;
            }
            if (dropped) continue;
            simple = false;
            uint32_t a = idx[(besti + m - 1) % m], b = idx[besti], c = idx[(besti + 1) % m];
            out.push_back({a, b, c});
            idx.erase(idx.begin() + long(besti));
            start = besti;
        }
    }
    out.push_back({idx[0], idx[1], idx[2]});
    return simple;
}

// Geometry::corner_normal: vn where the corner has one, smoothing-group normals
// (faces that share a welded vertex and an `s` group) where it has none.
void corner_normals(const Mesh &m, Geometry &g) {
    g.corner_normal.assign(m.corners.size(), Vec3{});
    std::unordered_map<uint64_t, Vec3> group_sum;  // (welded vertex, group) -> sum of area x normal
    auto key = [&](const Face &f, uint32_t c) {
        return (uint64_t(uint32_t(g.weld[size_t(m.corners[c].v)])) << 32) | uint32_t(f.smooth);
    };
    for (size_t fi = 0; fi < m.faces.size(); fi++) {
        const Face &f = m.faces[fi];
        if (g.degenerate[fi] || f.smooth == 0) continue;
        for (uint32_t k = 0; k < f.count; k++) {
            Vec3 &s = group_sum[key(f, f.first + k)];
            s = s + g.face_normal[fi] * g.face_area[fi];
        }
    }
    for (size_t fi = 0; fi < m.faces.size(); fi++) {
        const Face &f = m.faces[fi];
        for (uint32_t k = 0; k < f.count; k++) {
            const Corner &c = m.corners[f.first + k];
            if (c.vn >= 0) g.corner_normal[f.first + k] = normalize(m.normals[size_t(c.vn)]);
            else if (f.smooth != 0 && !g.degenerate[fi]) g.corner_normal[f.first + k] = normalize(group_sum[key(f, f.first + k)]);
        }
    }
}

}  // namespace

void build_geometry(const Mesh &m, double distance_tol, double weld_tol, Geometry &g,
                    std::vector<std::string> &warnings) {
    g = Geometry();
    size_t nf = m.faces.size();
    std::vector<uint8_t> used(m.positions.size(), 0);
    bool any = false;
    for (const Face &f : m.faces)
        for (uint32_t k = 0; k < f.count; k++) used[size_t(m.corners[f.first + k].v)] = 1;
    for (size_t i = 0; i < m.positions.size(); i++) {
        if (!used[i]) continue;
        const Vec3 &p = m.positions[i];
        if (!any) g.bmin = g.bmax = p, any = true;
        for (int a = 0; a < 3; a++) g.bmin[a] = std::min(g.bmin[a], p[a]), g.bmax[a] = std::max(g.bmax[a], p[a]);
    }
    g.diagonal = length(g.bmax - g.bmin);
    g.distance = distance_tol >= 0 ? distance_tol : 1e-4 * g.diagonal;
    // Welding is connectivity, not coplanarity: a wide --distance for curved charts must
    // not merge the corners of small faces (which would make them degenerate).
    g.weld_distance = weld_tol >= 0 ? weld_tol : 1e-5 * g.diagonal;
    weld_positions(m, used, g.weld_distance, g.weld);

    g.face_normal.assign(nf, Vec3{});
    g.face_area.assign(nf, 0);
    g.degenerate.assign(nf, 0);
    g.face_tri_first.assign(nf, 0);
    g.face_tri_count.assign(nf, 0);
    std::vector<uint32_t> ring;
    std::vector<Vec2> q;
    std::vector<std::array<uint32_t, 3>> tris;
    for (size_t fi = 0; fi < nf; fi++) {
        const Face &f = m.faces[fi];
        g.face_tri_first[fi] = uint32_t(g.tris.size());
        // Corners, without repeats of the same welded position in a row.
        ring.clear();
        for (uint32_t k = 0; k < f.count; k++) {
            uint32_t c = f.first + k;
            if (!ring.empty() && g.weld[size_t(m.corners[ring.back()].v)] == g.weld[size_t(m.corners[c].v)]) continue;
            ring.push_back(c);
        }
        while (ring.size() > 1 && g.weld[size_t(m.corners[ring.back()].v)] == g.weld[size_t(m.corners[ring[0]].v)])
            ring.pop_back();
        auto P = [&](uint32_t c) { return m.positions[size_t(m.corners[c].v)]; };
        auto degenerate = [&](const std::string &why) {
            g.degenerate[fi] = 1;
            g.degenerate_count++;
            warnings.push_back(where(m, f) + "degenerate face (" + why + "): skipped");
        };
        if (ring.size() < 3) {
            degenerate("only " + std::to_string(ring.size()) + " distinct corner" + (ring.size() == 1 ? "" : "s"));
            continue;
        }
        Vec3 nn{}, centroid{};
        double max_edge = 0;
        for (size_t k = 0; k < ring.size(); k++) {
            Vec3 a = P(ring[k]), b = P(ring[(k + 1) % ring.size()]);
            nn = nn + cross(a, b);  // Newell: sum of a x b = twice the vector area
            centroid = centroid + a;
            max_edge = std::max(max_edge, length(b - a));
        }
        centroid = centroid * (1.0 / double(ring.size()));
        double area = 0.5 * length(nn);
        if (!(area > g.weld_distance * max_edge) || !std::isfinite(area)) {
            degenerate("area " + fmt_num(area) + ", narrower than the welding distance");
            continue;
        }
        Vec3 n = nn * (1.0 / (2 * area));
        g.face_normal[fi] = n;
        g.face_area[fi] = area;
        double off = 0;
        for (uint32_t c : ring) off = std::max(off, std::fabs(dot(P(c) - centroid, n)));
        if (off > g.distance)
            warnings.push_back(where(m, f) + "face is not planar (a corner is " + fmt_num(off) +
                               " off its plane): it keeps one chart, lit along its triangles");
        // Triangulate in the plane of the dominant axis.
        int ax = 0;
        for (int a = 1; a < 3; a++)
            if (std::fabs(n[a]) > std::fabs(n[ax])) ax = a;
        int a0 = (ax + 1) % 3, a1 = (ax + 2) % 3;
        q.clear();
        for (uint32_t c : ring) q.push_back(Vec2{P(c)[a0], P(c)[a1]});
        tris.clear();
        if (ring.size() == 3) tris.push_back({0, 1, 2});
        else if (!ear_clip(q, tris))
            warnings.push_back(where(m, f) + "polygon is not simple (it crosses itself): triangulated as well as possible");
        for (auto &t : tris) {
            Vec3 a = P(ring[t[0]]), b = P(ring[t[1]]), c = P(ring[t[2]]);
            if (!(length(cross(b - a, c - a)) > 1e-9 * area)) continue;  // collinear leftovers
            g.tris.push_back(Tri{uint32_t(fi), {ring[t[0]], ring[t[1]], ring[t[2]]}});
        }
        g.face_tri_count[fi] = uint32_t(g.tris.size()) - g.face_tri_first[fi];
        if (g.face_tri_count[fi] == 0) {
            g.face_normal[fi] = Vec3{};
            g.face_area[fi] = 0;
            degenerate("no triangle with area");
        }
    }
    corner_normals(m, g);
}

namespace {

// Faces that share an edge (welded endpoints), plus faces whose edges overlap along a
// common line without sharing endpoints (T-junctions, common in level geometry).
void adjacency(const Mesh &m, const Geometry &g, std::vector<std::vector<uint32_t>> &adj) {
    size_t nf = m.faces.size();
    adj.assign(nf, {});
    struct E {
        uint64_t key;
        uint32_t face;
        int32_t a, b;
    };
    std::vector<E> edges;
    for (size_t fi = 0; fi < nf; fi++) {
        if (g.degenerate[fi]) continue;
        const Face &f = m.faces[fi];
        for (uint32_t k = 0; k < f.count; k++) {
            int32_t a = g.weld[size_t(m.corners[f.first + k].v)];
            int32_t b = g.weld[size_t(m.corners[f.first + (k + 1) % f.count].v)];
            if (a == b) continue;
            uint64_t key = (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b));
            edges.push_back(E{key, uint32_t(fi), a, b});
        }
    }
    std::sort(edges.begin(), edges.end(), [](const E &x, const E &y) {
        return x.key != y.key ? x.key < y.key : x.face < y.face;
    });
    std::vector<E> boundary;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) j++;
        bool shared = false;
        for (size_t a = i; a < j; a++)
            for (size_t b = a + 1; b < j; b++)
                if (edges[a].face != edges[b].face) {
                    adj[edges[a].face].push_back(edges[b].face);
                    adj[edges[b].face].push_back(edges[a].face);
                    shared = true;
                }
        if (!shared) boundary.push_back(edges[i]);
        i = j;
    }
    // T-junctions: sweep the boundary edges along a generic direction.
    const double tol = g.weld_distance;
    const Vec3 w = normalize(Vec3{1.0, 0.7548776662, 0.5698402910});
    struct S {
        double lo, hi;
        uint32_t e;
    };
    std::vector<S> sweep;
    sweep.reserve(boundary.size());
    for (size_t i = 0; i < boundary.size(); i++) {
        double pa = dot(m.positions[size_t(boundary[i].a)], w), pb = dot(m.positions[size_t(boundary[i].b)], w);
        sweep.push_back(S{std::min(pa, pb) - tol, std::max(pa, pb) + tol, uint32_t(i)});
    }
    std::sort(sweep.begin(), sweep.end(), [](const S &x, const S &y) {
        return x.lo != y.lo ? x.lo < y.lo : x.e < y.e;
    });
    for (size_t i = 0; i < sweep.size(); i++) {
        const E &ea = boundary[sweep[i].e];
        Vec3 A = m.positions[size_t(ea.a)], B = m.positions[size_t(ea.b)];
        double len = length(B - A);
        Vec3 d = (B - A) * (1.0 / len);
        for (size_t j = i + 1; j < sweep.size() && sweep[j].lo <= sweep[i].hi; j++) {
            const E &eb = boundary[sweep[j].e];
            if (eb.face == ea.face) continue;
            Vec3 C = m.positions[size_t(eb.a)], D = m.positions[size_t(eb.b)];
            double tc = dot(C - A, d), td = dot(D - A, d);
            if (length(C - A - d * tc) > tol || length(D - A - d * td) > tol) continue;
            double overlap = std::min(len, std::max(tc, td)) - std::max(0.0, std::min(tc, td));
            if (overlap <= tol) continue;
            adj[ea.face].push_back(eb.face);
            adj[eb.face].push_back(ea.face);
        }
    }
    for (auto &l : adj) {
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
    }
}

bool fits(const Chart &c, const ChartOptions &o) {
    return (c.w <= o.page_w && c.h <= o.page_h) || (o.allow_rotate && c.h <= o.page_w && c.w <= o.page_h);
}

void size_chart(Chart &c, double scale) {
    c.scale = scale;
    c.w = int(std::ceil((c.umax - c.umin) * scale - 1e-9)) + 2;
    c.h = int(std::ceil((c.vmax - c.vmin) * scale - 1e-9)) + 2;
    if (c.w < 2) c.w = 2;
    if (c.h < 2) c.h = 2;
}

}  // namespace

namespace {

const double kPi = 3.14159265358979323846;

double cos_deg(double deg) { return std::cos(std::min(std::max(deg, 0.0), 90.0) * kPi / 180.0); }

// Grows a chart from `seed` across edges to the faces not yet in a chart that `accept`
// admits, breadth first.  Returns its faces, ascending.
template <class Accept>
std::vector<uint32_t> grow_chart(uint32_t seed, int32_t id, const std::vector<std::vector<uint32_t>> &adj,
                                 std::vector<int32_t> &face_chart, Accept accept) {
    std::vector<uint32_t> faces;
    std::deque<uint32_t> queue;
    face_chart[seed] = id;
    queue.push_back(seed);
    while (!queue.empty()) {
        uint32_t f = queue.front();
        queue.pop_front();
        faces.push_back(f);
        for (uint32_t h : adj[f]) {
            if (face_chart[h] >= 0 || !accept(h)) continue;
            face_chart[h] = id;
            queue.push_back(h);
        }
    }
    std::sort(faces.begin(), faces.end());
    return faces;
}

// The corners of a chart's faces in its (u, v) plane.
std::vector<Vec2> projected_corners(const Mesh &m, const Chart &c) {
    std::vector<Vec2> q;
    for (const ChartTri &t : c.tri) q.insert(q.end(), t.uv, t.uv + 3);
    if (!c.tri.empty()) return q;
    for (uint32_t f : c.faces) {
        const Face &fc = m.faces[f];
        for (uint32_t k = 0; k < fc.count; k++) q.push_back(chart_plane(c, f, m.positions[size_t(m.corners[fc.first + k].v)]));
    }
    return q;
}

// A point, and a plane map, turned by the unit direction d within the plane: u' = d.u,
// v' = d x u.
Vec2 turned(Vec2 q, Vec2 d) { return Vec2{q.x * d.x + q.y * d.y, q.y * d.x - q.x * d.y}; }
PlaneMap turned(const PlaneMap &pm, Vec2 d) {
    Vec2 o = turned(Vec2{pm.u0, pm.v0}, d);
    return PlaneMap{pm.U * d.x + pm.V * d.y, pm.V * d.x - pm.U * d.y, o.x, o.y};
}

// The direction d of the least-area rectangle around points (u along d, v along d x u):
// it has a side along an edge of their convex hull (Freeman and Shapira), so every hull
// edge is tried.  (1, 0) unless another is 1% better, so that an aligned rectangle keeps
// its exact axes.
Vec2 min_area_direction(std::vector<Vec2> q) {
    std::sort(q.begin(), q.end(), [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    // Andrew's monotone chain.
    std::vector<Vec2> hull(2 * q.size());
    size_t k = 0;
    for (size_t i = 0; i < q.size(); i++) {
        while (k >= 2 && cross(hull[k - 1] - hull[k - 2], q[i] - hull[k - 2]) <= 0) k--;
        hull[k++] = q[i];
    }
    for (size_t i = q.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(hull[k - 1] - hull[k - 2], q[i] - hull[k - 2]) <= 0) k--;
        hull[k++] = q[i];
    }
    hull.resize(k > 1 ? k - 1 : k);
    Vec2 best{1, 0};
    if (hull.size() < 3) return best;
    auto box_area = [&](Vec2 d) {
        double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
        for (Vec2 p : hull) {
            double u = dot(p, d), v = cross(d, p);
            lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
        }
        return (hi_u - lo_u) * (hi_v - lo_v);
    };
    double best_area = box_area(best);
    for (size_t i = 0; i < hull.size(); i++) {
        Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
        double l = std::sqrt(dot(e, e));
        if (!(l > 0)) continue;
        Vec2 d = e * (1.0 / l);
        double a = box_area(d);
        if (a < 0.99 * best_area) best_area = a, best = d;
    }
    return best;
}

// Turns a plane-projected or flattened chart's U, V (and its triangles' maps) within its
// plane to the orientation of least AABB area: curved charts are often long diagonal
// strips, whose axis-aligned boxes would be mostly empty.
void orient_min_area(const Mesh &m, Chart &c) {
    Vec2 best = min_area_direction(projected_corners(m, c));
    if (best.x == 1 && best.y == 0) return;
    PlaneMap frame = turned(PlaneMap{c.U, c.V, 0, 0}, best);
    c.U = frame.U, c.V = frame.V;
    for (ChartTri &t : c.tri) {
        t.map = turned(t.map, best);
        for (Vec2 &q : t.uv) q = turned(q, best);
    }
}

void project_chart(const Mesh &m, const Geometry &g, const ChartOptions &o, bool curved, Chart &c) {
    Vec3 n{};
    c.area = 0;
    for (uint32_t f : c.faces) n = n + g.face_normal[f] * g.face_area[f], c.area += g.face_area[f];
    n = normalize(n);
    if (!(length(n) > 0.5)) n = g.face_normal[c.faces[0]];
    c.normal = n;
    c.axis = 0;
    for (int a = 1; a < 3; a++)
        if (std::fabs(n[a]) > std::fabs(n[c.axis])) c.axis = a;
    if (!c.tri.empty()) {
        orient_min_area(m, c);  // U, V and the triangles' maps are the flattening's
    } else if (o.plane_projection || curved) {
        basis(n, c.U, c.V);
        if (curved) orient_min_area(m, c);
    } else {
        c.U = Vec3{}, c.V = Vec3{};
        c.U[(c.axis + 1) % 3] = 1;
        c.V[(c.axis + 2) % 3] = 1;
    }
    bool first = true;
    for (Vec2 p : projected_corners(m, c)) {
        if (first) c.umin = c.umax = p.x, c.vmin = c.vmax = p.y, first = false;
        c.umin = std::min(c.umin, p.x), c.umax = std::max(c.umax, p.x);
        c.vmin = std::min(c.vmin, p.y), c.vmax = std::max(c.vmax, p.y);
    }
}

using Tri2 = std::array<Vec2, 3>;

Vec2 map_point(const PlaneMap &pm, Vec3 p) { return Vec2{dot(p, pm.U) + pm.u0, dot(p, pm.V) + pm.v0}; }

// True when the interiors of two triangles overlap by more than eps along every
// separating axis candidate (their six edge normals).  Triangles sharing an edge or a
// corner touch with zero overlap, so they do not count.
bool interiors_overlap(const Tri2 &a, const Tri2 &b, double eps) {
    for (const Tri2 *t : {&a, &b})
        for (int k = 0; k < 3; k++) {
            Vec2 e = (*t)[(k + 1) % 3] - (*t)[k];
            Vec2 n{-e.y, e.x};
            double l = std::sqrt(dot(n, n));
            if (!(l > 0)) continue;
            n = n * (1.0 / l);
            double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
            for (int j = 0; j < 3; j++) {
                alo = std::min(alo, dot(a[j], n)), ahi = std::max(ahi, dot(a[j], n));
                blo = std::min(blo, dot(b[j], n)), bhi = std::max(bhi, dot(b[j], n));
            }
            if (ahi <= blo + eps || bhi <= alo + eps) return false;
        }
    return true;
}

// Triangles laid in a chart's plane, bucketed in a grid of square cells, to find overlaps.
class LaidTriangles {
public:
    LaidTriangles(double cell, double eps) : cell_(cell), eps_(eps) {}

    // True when none of `ts` overlaps a laid triangle.
    bool free_for(const std::vector<Tri2> &ts) {
        for (const Tri2 &t : ts) {
            bool hit = false;
            for_cells(t, [&](std::vector<uint32_t> &cell) {
                for (uint32_t o : cell)
                    if (!hit && interiors_overlap(t, tris_[o], eps_)) hit = true;
            });
            if (hit) return false;
        }
        return true;
    }
    void add(const std::vector<Tri2> &ts) {
        for (const Tri2 &t : ts) {
            uint32_t id = uint32_t(tris_.size());
            tris_.push_back(t);
            for_cells(t, [&](std::vector<uint32_t> &cell) { cell.push_back(id); });
        }
    }
    bool empty() const { return tris_.empty(); }

private:
    // Calls fn on the list of every cell the triangle's bounding box touches.
    template <class Fn>
    void for_cells(const Tri2 &t, Fn fn) {
        double lx = std::min({t[0].x, t[1].x, t[2].x}), hx = std::max({t[0].x, t[1].x, t[2].x});
        double ly = std::min({t[0].y, t[1].y, t[2].y}), hy = std::max({t[0].y, t[1].y, t[2].y});
        int64_t x0 = int64_t(std::floor(lx / cell_)), x1 = int64_t(std::floor(hx / cell_));
        int64_t y0 = int64_t(std::floor(ly / cell_)), y1 = int64_t(std::floor(hy / cell_));
        for (int64_t y = y0; y <= y1; y++)
            for (int64_t x = x0; x <= x1; x++) fn(grid_[(uint64_t(uint32_t(int32_t(x))) << 32) | uint32_t(int32_t(y))]);
    }

    double cell_, eps_;
    std::vector<Tri2> tris_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid_;
};

// A chart stops growing where a face would leave its bounding box (in the unfolding)
// less than kMinFill covered, once the box holds kMinBox texels: thin strips hanging off a
// cap (a rim, the edge of a spout) would otherwise stretch its rectangle.
const double kMinFill = 0.4;
const double kMinBox = 64;

// One curved chart being unfolded: faces are laid in the chart's plane one at a time,
// each turned about an edge it shares with a face already laid (an isometry: no face is
// stretched), and refused when the chart would outgrow `max_extent` or, when `strict`,
// a triangle of it would overlap one already laid.
class Unfolding {
public:
    Unfolding(const Mesh &m, const Geometry &g, double texel, double max_extent, bool strict)
        : m_(m), g_(g), laid_(4 * texel, 1e-3 * texel), texel_(texel), max_extent_(max_extent), strict_(strict) {}

    // The seed face in its own plane (Frisvad basis of its normal).
    PlaneMap own_plane(uint32_t f) const {
        PlaneMap pm;
        basis(g_.face_normal[f], pm.U, pm.V);
        return pm;
    }

    // The map that lays face f beside the laid face h (map mh) across an edge they share
    // (welded endpoints): f's own plane turned and moved so that the edge lands on h's.
    // False when they share no edge (a T-junction neighbour).
    bool hinge(uint32_t f, uint32_t h, const PlaneMap &mh, PlaneMap &out) const {
        const Face &ff = m_.faces[f], &fh = m_.faces[h];
        for (uint32_t i = 0; i < ff.count; i++) {
            uint32_t fa = ff.first + i, fb = ff.first + (i + 1) % ff.count;
            int32_t wa = weld_of(fa), wb = weld_of(fb);
            if (wa == wb) continue;
            for (uint32_t j = 0; j < fh.count; j++) {
                uint32_t ha = fh.first + j, hb = fh.first + (j + 1) % fh.count;
                int32_t xa = weld_of(ha), xb = weld_of(hb);
                if (!((xa == wa && xb == wb) || (xa == wb && xb == wa))) continue;
                if (xa == wb) std::swap(ha, hb);  // ha is the corner welded to fa
                PlaneMap own = own_plane(f);
                Vec2 a = map_point(own, pos(fa)), b = map_point(own, pos(fb));
                Vec2 A = map_point(mh, pos(ha)), B = map_point(mh, pos(hb));
                Vec2 d1 = b - a, d2 = B - A;
                double l1 = std::sqrt(dot(d1, d1)), l2 = std::sqrt(dot(d2, d2));
                if (!(l1 > 0) || !(l2 > 0)) continue;
                d1 = d1 * (1.0 / l1), d2 = d2 * (1.0 / l2);
                // turned by the rotation that takes d1 to d2 (as a direction: its conjugate)
                out = turned(own, Vec2{dot(d1, d2), -cross(d1, d2)});
                Vec2 a2 = map_point(out, pos(fa));
                out.u0 += A.x - a2.x, out.v0 += A.y - a2.y;
                return true;
            }
        }
        return false;
    }

    // Lays face f under map pm if its triangles face up, the chart's box (in the direction
    // of its least-area box, found again each time the corners double) stays within
    // max_extent and, past kMinBox texels, kMinFill covered, and, when strict, nothing
    // laid overlaps.
    bool place(uint32_t f, const PlaneMap &pm) {
        std::vector<Tri2> mine;
        Box box = box_;
        for (uint32_t ti = g_.face_tri_first[f]; ti < g_.face_tri_first[f] + g_.face_tri_count[f]; ti++) {
            Tri2 t;
            for (int k = 0; k < 3; k++) box.add(t[size_t(k)] = map_point(pm, pos(g_.tris[ti].c[k])), dir_);
            if (!(cross(t[1] - t[0], t[2] - t[0]) > 0))  // turned over
                return false;
            mine.push_back(t);
        }
        const double area = area_ + g_.face_area[f], eu = box.hi_u - box.lo_u, ev = box.hi_v - box.lo_v;
        if (!laid_.empty() && (eu > max_extent_ || ev > max_extent_)) return false;
        if (!laid_.empty() && eu * ev > kMinBox * texel_ * texel_ && area < kMinFill * eu * ev) return false;
        if (strict_ && !laid_.free_for(mine)) return false;
        laid_.add(mine);
        area_ = area;
        box_ = box;
        for (const Tri2 &t : mine) corners_.insert(corners_.end(), t.begin(), t.end());
        if (corners_.size() >= next_orient_) {
            next_orient_ *= 2;
            dir_ = min_area_direction(corners_);
            box_ = Box();
            for (Vec2 q : corners_) box_.add(q, dir_);
        }
        return true;
    }

    Vec3 pos(uint32_t corner) const { return m_.positions[size_t(m_.corners[corner].v)]; }

private:
    int32_t weld_of(uint32_t corner) const { return g_.weld[size_t(m_.corners[corner].v)]; }

    const Mesh &m_;
    const Geometry &g_;
    LaidTriangles laid_;
    double texel_, max_extent_;
    bool strict_;
    double area_ = 0;  // of the faces laid
    // The laid corners' box along dir_ (u = dot(q, dir_), v = dir_ x q).
    struct Box {
        double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
        void add(Vec2 q, Vec2 d) {
            double u = dot(q, d), v = cross(d, q);
            lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
        }
    };
    Box box_;
    Vec2 dir_{1, 0};
    std::vector<Vec2> corners_;
    size_t next_orient_ = 8;
};

// The affine map of a triangle's plane that takes its corners P[k] to uv[k] (U and V in
// the triangle's plane, so any point of the plane maps as barycentric interpolation).
PlaneMap affine_map(const Vec3 P[3], const Vec2 uv[3]) {
    Vec3 e1 = P[1] - P[0], e2 = P[2] - P[0];
    double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
    auto solve = [&](double d1, double d2) {  // the vector of span(e1, e2) with dot e1 = d1, dot e2 = d2
        double a = (d1 * g22 - d2 * g12) / det, b = (d2 * g11 - d1 * g12) / det;
        return e1 * a + e2 * b;
    };
    PlaneMap pm;
    pm.U = solve(uv[1].x - uv[0].x, uv[2].x - uv[0].x);
    pm.V = solve(uv[1].y - uv[0].y, uv[2].y - uv[0].y);
    pm.u0 = uv[0].x - dot(P[0], pm.U);
    pm.v0 = uv[0].y - dot(P[0], pm.V);
    return pm;
}

// Least-squares conformal map (Levy, Petitjean, Ray and Maillot 2002) of an unfolded
// chart: one (u, v) per welded vertex, minimising over the triangles sum A |grad u -
// rot90 grad v|^2 with the two vertices farthest apart along u held where the unfolding
// put them, by conjugate gradients from the unfolding.  The unfolding leaves a crack at
// every vertex where the surface is curved (a 45-degree cap of a sphere opens 105 degrees
// of cracks); the conformal map closes them with no face turned over, shearing none and
// scaling each a little (rescaled so that the chart's area is its faces' area: the mean
// density is --texels-per-unit).  False, changing nothing, when a triangle would turn
// over or two would overlap: the chart keeps its unfolding.
bool conformal_map(const Mesh &m, const Geometry &g, double texel, Chart &c) {
    struct Coef {
        uint32_t v[3];
        Vec2 grad[3];  // gradient of each corner's barycentric weight, x sqrt(area)
    };
    std::unordered_map<int32_t, uint32_t> index;  // welded vertex -> unknown
    std::vector<Vec2> x;                           // the unknowns, from the unfolding
    std::vector<Coef> coef;
    double area3 = 0;
    size_t k = 0;
    for (uint32_t f : c.faces)
        for (uint32_t ti = g.face_tri_first[f]; ti < g.face_tri_first[f] + g.face_tri_count[f]; ti++, k++) {
            Coef cf;
            Vec3 P[3];
            for (int j = 0; j < 3; j++) {
                uint32_t corner = g.tris[ti].c[j];
                P[j] = m.positions[size_t(m.corners[corner].v)];
                auto ins = index.emplace(g.weld[size_t(m.corners[corner].v)], uint32_t(x.size()));
                if (ins.second) x.push_back(c.tri[k].uv[j]);
                cf.v[j] = ins.first->second;
            }
            // the triangle in its own plane
            Vec3 n = cross(P[1] - P[0], P[2] - P[0]), t, b;
            double a2 = length(n);
            basis(n * (1.0 / a2), t, b);
            Vec2 q[3];
            for (int j = 0; j < 3; j++) q[j] = Vec2{dot(P[j] - P[0], t), dot(P[j] - P[0], b)};
            double s = std::sqrt(0.5 * a2) / a2;  // sqrt(area) / (2 area)
            for (int j = 0; j < 3; j++) {
                Vec2 e = q[(j + 2) % 3] - q[(j + 1) % 3];
                cf.grad[j] = Vec2{-e.y, e.x} * s;
            }
            coef.push_back(cf);
            area3 += 0.5 * a2;
        }
    const size_t nv = x.size();
    if (nv < 3) return false;
    size_t pin0 = 0, pin1 = 0;
    for (size_t i = 1; i < nv; i++) {
        if (x[i].x < x[pin0].x) pin0 = i;
        if (x[i].x > x[pin1].x) pin1 = i;
    }
    // y = R^T R x (the energy's gradient / 2), pinned entries zero.  Per triangle the
    // residual is (du/dx - dv/dy, du/dy + dv/dx) x sqrt(area).
    auto apply = [&](const std::vector<Vec2> &in, std::vector<Vec2> &out) {
        out.assign(nv, Vec2{});
        for (const Coef &cf : coef) {
            double r1 = 0, r2 = 0;
            for (int j = 0; j < 3; j++) {
                Vec2 u = in[cf.v[j]], gr = cf.grad[j];
                r1 += gr.x * u.x - gr.y * u.y;
                r2 += gr.y * u.x + gr.x * u.y;
            }
            for (int j = 0; j < 3; j++) {
                Vec2 gr = cf.grad[j];
                out[cf.v[j]] = out[cf.v[j]] + Vec2{gr.x * r1 + gr.y * r2, -gr.y * r1 + gr.x * r2};
            }
        }
        out[pin0] = out[pin1] = Vec2{};
    };
    auto dotv = [](const std::vector<Vec2> &a, const std::vector<Vec2> &b) {
        double s = 0;
        for (size_t i = 0; i < a.size(); i++) s += dot(a[i], b[i]);
        return s;
    };
    std::vector<Vec2> r, p, Ap;
    apply(x, r);
    for (Vec2 &v : r) v = v * -1.0;
    p = r;
    double rr = dotv(r, r), rr0 = rr;
    // Bounded: the chart's conditioning grows with its size; 2 per unknown is ample.
    const size_t max_iter = 4 * nv + 100;
    for (size_t it = 0; it < max_iter && rr > 1e-24 * rr0 && rr > 0; it++) {
        apply(p, Ap);
        double pAp = dotv(p, Ap);
        if (!(pAp > 0)) break;
        double alpha = rr / pAp;
        for (size_t i = 0; i < nv; i++) x[i] = x[i] + p[i] * alpha, r[i] = r[i] - Ap[i] * alpha;
        double rr1 = dotv(r, r);
        for (size_t i = 0; i < nv; i++) p[i] = r[i] + p[i] * (rr1 / rr);
        rr = rr1;
    }
    // Scale to the faces' area, and refuse folds.
    double area2 = 0;
    for (const Coef &cf : coef) {
        double a = cross(x[cf.v[1]] - x[cf.v[0]], x[cf.v[2]] - x[cf.v[0]]);
        if (!(a > 0)) return false;
        area2 += 0.5 * a;
    }
    const double scale = std::sqrt(area3 / area2);
    LaidTriangles laid(4 * texel, 1e-3 * texel);
    std::vector<ChartTri> out(c.tri.size());
    k = 0;
    for (uint32_t f : c.faces)
        for (uint32_t ti = g.face_tri_first[f]; ti < g.face_tri_first[f] + g.face_tri_count[f]; ti++, k++) {
            Vec3 P[3];
            std::vector<Tri2> one(1);
            for (int j = 0; j < 3; j++) {
                P[j] = m.positions[size_t(m.corners[g.tris[ti].c[j]].v)];
                out[k].uv[j] = one[0][size_t(j)] = x[coef[k].v[j]] * scale;
            }
            if (!laid.free_for(one)) return false;
            laid.add(one);
            out[k].map = affine_map(P, out[k].uv);
        }
    c.tri.swap(out);
    c.flattening = Flattening::conformal;
    return true;
}

// Grows and unfolds a curved chart from `seed` across shared edges to the faces not yet
// in a chart that `accept` admits.  Nearest first, by the larger of the u and v distances
// of a face's centroid from the seed's (so charts grow square rather than along the first
// strip they meet); a face that cannot be laid stays free for a later chart.
template <class Accept>
Chart unfold_chart(const Mesh &m, const Geometry &g, const ChartOptions &o, uint32_t seed, int32_t id,
                   const std::vector<std::vector<uint32_t>> &adj, std::vector<int32_t> &face_chart, bool strict,
                   Accept accept) {
    const double texel = 1.0 / o.texels_per_unit;
    // Any turn of the chart by orient_min_area still fits the page: sides of at most
    // (page - border) / sqrt(2).
    const double max_extent = (std::min(o.page_w, o.page_h) - 2) * texel / std::sqrt(2.0);
    Unfolding unf(m, g, texel, max_extent, strict);
    auto centroid = [&](uint32_t f, const PlaneMap &pm) {
        const Face &fc = m.faces[f];
        Vec2 s{};
        for (uint32_t k = 0; k < fc.count; k++) s = s + map_point(pm, unf.pos(fc.first + k));
        return s * (1.0 / fc.count);
    };
    struct Candidate {
        double key;
        uint32_t face;
        PlaneMap map;
    };
    auto later = [](const Candidate &a, const Candidate &b) { return a.key != b.key ? a.key > b.key : a.face > b.face; };
    std::priority_queue<Candidate, std::vector<Candidate>, decltype(later)> queue(later);
    std::vector<std::pair<uint32_t, PlaneMap>> laid;
    const PlaneMap seed_map = unf.own_plane(seed);
    const Vec2 origin = centroid(seed, seed_map);
    queue.push(Candidate{0, seed, seed_map});
    while (!queue.empty()) {
        Candidate cd = queue.top();
        queue.pop();
        if (face_chart[cd.face] >= 0 || !unf.place(cd.face, cd.map)) continue;
        face_chart[cd.face] = id;
        laid.emplace_back(cd.face, cd.map);
        for (uint32_t h : adj[cd.face]) {
            PlaneMap hm;
            if (face_chart[h] >= 0 || !accept(h) || !unf.hinge(h, cd.face, cd.map, hm)) continue;
            Vec2 d = centroid(h, hm) - origin;
            queue.push(Candidate{std::max(std::fabs(d.x), std::fabs(d.y)), h, hm});
        }
    }
    std::sort(laid.begin(), laid.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    Chart c;
    c.U = seed_map.U, c.V = seed_map.V;
    if (!laid.empty()) c.flattening = Flattening::unfolded;
    for (const auto &l : laid) {
        c.faces.push_back(l.first);
        c.face_tri.push_back(uint32_t(c.tri.size()));
        for (uint32_t ti = g.face_tri_first[l.first]; ti < g.face_tri_first[l.first] + g.face_tri_count[l.first]; ti++) {
            ChartTri t;
            t.map = l.second;
            for (int k = 0; k < 3; k++) t.uv[k] = map_point(l.second, unf.pos(g.tris[ti].c[k]));
            c.tri.push_back(t);
        }
    }
    return c;
}
}  // namespace

void build_charts(const Mesh &m, const Geometry &g, const ChartOptions &o, std::vector<Chart> &charts,
                  std::vector<int32_t> &face_chart, std::vector<std::string> &warnings) {
    size_t nf = m.faces.size();
    charts.clear();
    face_chart.assign(nf, -1);
    std::vector<std::vector<uint32_t>> adj;
    adjacency(m, g, adj);
    std::vector<uint32_t> order;
    for (size_t f = 0; f < nf; f++)
        if (!g.degenerate[f]) order.push_back(uint32_t(f));
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return g.face_area[a] > g.face_area[b]; });
    const double cos_tol = std::min(cos_deg(o.angle_deg), 1.0 - 1e-12);
    const double cos_curved = std::min(cos_deg(o.chart_angle_deg), 1.0 - 1e-12);
    const double tol = g.distance;
    const bool curved = o.chart_angle_deg > 0;
    // The seed's test: normal within --angle of the seed face's and every corner within
    // --distance of its plane.  Because it is against the seed face and not the
    // neighbour, gently curved surfaces never creep into one bent chart.
    auto coplanar_with = [&](uint32_t seed) {
        Vec3 n0 = g.face_normal[seed];
        Vec3 p0 = m.positions[size_t(m.corners[m.faces[seed].first].v)];
        return [&, n0, p0](uint32_t h) {
            if (g.degenerate[h] || dot(g.face_normal[h], n0) < cos_tol) return false;
            const Face &fh = m.faces[h];
            for (uint32_t k = 0; k < fh.count; k++)
                if (std::fabs(dot(m.positions[size_t(m.corners[fh.first + k].v)] - p0, n0)) > tol) return false;
            return true;
        };
    };
    for (uint32_t seed : order) {
        if (face_chart[seed] >= 0) continue;
        int32_t id = int32_t(charts.size());
        Chart c;
        if (curved) {
            Vec3 n0 = g.face_normal[seed];
            auto within = [&, n0](uint32_t h) { return !g.degenerate[h] && dot(g.face_normal[h], n0) >= cos_curved; };
            // Every face within the angle, its cracks closed by the conformal map; where
            // that folds, only the faces whose unfolding overlaps nothing, conformal when
            // that does not fold either, else as unfolded (which never overlaps).
            const double texel = 1.0 / o.texels_per_unit;
            c = unfold_chart(m, g, o, seed, id, adj, face_chart, false, within);
            if (c.faces.size() > 1 && !conformal_map(m, g, texel, c)) {
                for (uint32_t f : c.faces) face_chart[f] = -1;
                c = unfold_chart(m, g, o, seed, id, adj, face_chart, true, within);
                if (c.faces.size() > 1) conformal_map(m, g, texel, c);
            }
            // A seed that cannot be laid in its own plane (a self-intersecting polygon
            // with a triangle turned over) gets its coplanar set, projected.
            if (c.faces.empty()) c.faces = grow_chart(seed, id, adj, face_chart, coplanar_with(seed));
        } else {
            c.faces = grow_chart(seed, id, adj, face_chart, coplanar_with(seed));
        }
        charts.push_back(std::move(c));
    }
    // Projection and AABB.
    for (size_t ci = 0; ci < charts.size(); ci++) {
        Chart &c = charts[ci];
        project_chart(m, g, o, curved, c);
        size_chart(c, o.texels_per_unit);
        if (!fits(c, o)) {
            double eu = std::max(c.umax - c.umin, 1e-300), ev = std::max(c.vmax - c.vmin, 1e-300);
            double s = std::min((o.page_w - 2) / eu, (o.page_h - 2) / ev);
            if (o.allow_rotate) s = std::max(s, std::min((o.page_w - 2) / ev, (o.page_h - 2) / eu));
            size_chart(c, s);
            while (!fits(c, o) && s > 0) {
                s *= 0.999;
                size_chart(c, s);
            }
            c.scaled_down = true;
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "chart %zu (%zu face%s, %.6g x %.6g units) does not fit a %dx%d page at %.6g "
                          "texels/unit: baked at %.6g texels/unit",
                          ci, c.faces.size(), c.faces.size() == 1 ? "" : "s", c.umax - c.umin,
                          c.vmax - c.vmin, o.page_w, o.page_h, o.texels_per_unit, s);
            warnings.push_back(where(m, m.faces[c.faces[0]]) + buf);
        }
    }
}

Vec2 chart_plane(const Chart &c, uint32_t face, Vec3 p) {
    auto it = std::lower_bound(c.faces.begin(), c.faces.end(), face);
    if (c.tri.empty() || it == c.faces.end() || *it != face) return Vec2{dot(p, c.U), dot(p, c.V)};
    size_t i = size_t(it - c.faces.begin());
    size_t t0 = c.face_tri[i], t1 = i + 1 < c.faces.size() ? c.face_tri[i + 1] : c.tri.size();
    // A polygon's triangles may be mapped differently: the one whose corners surround the
    // point (largest least barycentric weight) maps it.
    Vec2 best{};
    double best_w = -1e300;
    for (size_t k = t0; k < t1; k++) {
        const ChartTri &t = c.tri[k];
        Vec2 q = map_point(t.map, p);
        double a = cross(t.uv[1] - t.uv[0], t.uv[2] - t.uv[0]);
        if (!(a != 0)) continue;
        double w = std::min({cross(t.uv[1] - q, t.uv[2] - q), cross(t.uv[2] - q, t.uv[0] - q),
                             cross(t.uv[0] - q, t.uv[1] - q)}) / a;
        if (w > best_w) best_w = w, best = q;
    }
    return best_w > -1e300 ? best : map_point(c.tri[t0].map, p);
}

Vec2 chart_local(const Chart &c, uint32_t face, Vec3 p) {
    Vec2 q = chart_plane(c, face, p);
    return Vec2{1.0 + (q.x - c.umin) * c.scale, 1.0 + (q.y - c.vmin) * c.scale};
}

Vec2 chart_to_page(const Chart &c, Vec2 l) {
    if (!c.rotated) return Vec2{c.x + l.x, c.y + l.y};
    // 90 degrees: local x runs down the page, local y runs right-to-left.
    return Vec2{c.x + (c.h - l.y), c.y + l.x};
}

}  // namespace lm
