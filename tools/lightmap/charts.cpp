#include "charts.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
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
    for (uint32_t f : c.faces) {
        const Face &fc = m.faces[f];
        for (uint32_t k = 0; k < fc.count; k++) {
            Vec3 p = m.positions[size_t(m.corners[fc.first + k].v)];
            q.push_back(Vec2{dot(p, c.U), dot(p, c.V)});
        }
    }
    return q;
}

// Turns a plane-projected chart's U, V within its plane to the orientation of least AABB
// area: the best rectangle has a side along an edge of the convex hull of the corners
// (Freeman and Shapira), so every hull edge is tried.  Curved charts are often long
// diagonal strips, whose axis-aligned boxes would be mostly empty.
void orient_min_area(const Mesh &m, Chart &c) {
    std::vector<Vec2> q = projected_corners(m, c);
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
    if (hull.size() < 3) return;
    auto box_area = [&](Vec2 d) {
        double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
        for (Vec2 p : hull) {
            double u = dot(p, d), v = cross(d, p);
            lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
        }
        return (hi_u - lo_u) * (hi_v - lo_v);
    };
    Vec2 best{1, 0};
    double best_area = box_area(best);
    for (size_t i = 0; i < hull.size(); i++) {
        Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
        double l = std::sqrt(dot(e, e));
        if (!(l > 0)) continue;
        Vec2 d = e * (1.0 / l);
        double a = box_area(d);
        // 1% better at least: an already aligned rectangle keeps its exact axes
        if (a < 0.99 * best_area) best_area = a, best = d;
    }
    if (best.x == 1 && best.y == 0) return;
    Vec3 U = c.U * best.x + c.V * best.y, V = c.V * best.x - c.U * best.y;
    c.U = U, c.V = V;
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
    if (o.plane_projection || curved) {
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

// True when two triangles of a curved chart cover the same point of its plane (the
// surface folds over itself in the projection: a spiral ramp, a cap wider than a
// hemisphere).  Tested at a grid of 64 x 64 points over the chart's rectangle, or finer
// for large charts: one point per texel at most 512 on a side.
bool projection_folds(const Mesh &m, const Geometry &g, const Chart &c) {
    const double eu = c.umax - c.umin, ev = c.vmax - c.vmin;
    if (!(eu > 0) || !(ev > 0)) return false;
    const int nu = std::min(512, std::max(64, c.w)), nv = std::min(512, std::max(64, c.h));
    std::vector<uint32_t> owner(size_t(nu) * size_t(nv), UINT32_MAX);
    for (uint32_t f : c.faces) {
        for (uint32_t ti = g.face_tri_first[f]; ti < g.face_tri_first[f] + g.face_tri_count[f]; ti++) {
            Vec2 q[3];
            for (int k = 0; k < 3; k++) {
                Vec3 p = m.positions[size_t(m.corners[g.tris[ti].c[k]].v)];
                q[k] = Vec2{(dot(p, c.U) - c.umin) / eu * nu, (dot(p, c.V) - c.vmin) / ev * nv};
            }
            double area2 = cross(q[1] - q[0], q[2] - q[0]);
            if (area2 == 0) continue;
            double sg = area2 > 0 ? 1 : -1;
            int x0 = std::max(0, int(std::floor(std::min({q[0].x, q[1].x, q[2].x}))));
            int x1 = std::min(nu - 1, int(std::floor(std::max({q[0].x, q[1].x, q[2].x}))));
            int y0 = std::max(0, int(std::floor(std::min({q[0].y, q[1].y, q[2].y}))));
            int y1 = std::min(nv - 1, int(std::floor(std::max({q[0].y, q[1].y, q[2].y}))));
            for (int y = y0; y <= y1; y++)
                for (int x = x0; x <= x1; x++) {
                    Vec2 p{x + 0.5, y + 0.5};
                    // strictly inside: points on a shared edge belong to neither
                    if (sg * cross(q[1] - q[0], p - q[0]) <= 0 || sg * cross(q[2] - q[1], p - q[1]) <= 0 ||
                        sg * cross(q[0] - q[2], p - q[2]) <= 0)
                        continue;
                    uint32_t &o = owner[size_t(y) * size_t(nu) + size_t(x)];
                    if (o != UINT32_MAX && o != f) return true;
                    o = f;
                }
        }
    }
    return false;
}

// Curved charts leave faces caught between charts whose seeds turned too far from them,
// as charts of one or two faces (a texel border for a sliver).  Each such face joins the
// neighbouring chart whose mean normal is nearest to its own, when that is within 45
// degrees (the projection then shrinks it by at most cos 45) and the chart does not fold.
void absorb_leftovers(const Mesh &m, const Geometry &g, const ChartOptions &o,
                      const std::vector<std::vector<uint32_t>> &adj, std::vector<Chart> &charts,
                      std::vector<int32_t> &face_chart) {
    const size_t kLeftover = 2;
    const double cos_join = std::cos(45.0 * kPi / 180.0);
    auto mean_normal = [&](const Chart &c) {
        Vec3 n{};
        for (uint32_t f : c.faces) n = n + g.face_normal[f] * g.face_area[f];
        return normalize(n);
    };
    for (size_t ci = 0; ci < charts.size(); ci++) {
        if (charts[ci].faces.empty() || charts[ci].faces.size() > kLeftover) continue;
        std::vector<uint32_t> faces = charts[ci].faces;
        for (uint32_t f : faces) {
            int32_t best = -1;
            double best_dot = cos_join;
            for (uint32_t h : adj[f]) {
                int32_t hc = face_chart[h];
                if (hc < 0 || size_t(hc) == ci || charts[size_t(hc)].faces.size() <= kLeftover) continue;
                double d = dot(g.face_normal[f], mean_normal(charts[size_t(hc)]));
                if (d > best_dot || (d == best_dot && best >= 0 && hc < best)) best_dot = d, best = hc;
            }
            if (best < 0) continue;
            Chart grown = charts[size_t(best)];
            grown.faces.insert(std::lower_bound(grown.faces.begin(), grown.faces.end(), f), f);
            project_chart(m, g, o, true, grown);
            size_chart(grown, o.texels_per_unit);
            if (projection_folds(m, g, grown)) continue;
            charts[size_t(best)].faces = grown.faces;
            auto &own = charts[ci].faces;
            own.erase(std::find(own.begin(), own.end(), f));
            face_chart[f] = best;
        }
    }
    // Emptied charts removed, the rest renumbered in order.
    std::vector<Chart> kept;
    for (Chart &c : charts) {
        if (c.faces.empty()) continue;
        for (uint32_t f : c.faces) face_chart[f] = int32_t(kept.size());
        kept.push_back(std::move(c));
    }
    charts.swap(kept);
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
            c.faces = grow_chart(seed, id, adj, face_chart, [&, n0](uint32_t h) {
                return !g.degenerate[h] && dot(g.face_normal[h], n0) >= cos_curved;
            });
            project_chart(m, g, o, true, c);
            size_chart(c, o.texels_per_unit);
            if (c.faces.size() > 1 && projection_folds(m, g, c)) {
                // Folds over itself: this seed's coplanar set instead (never folds).
                for (uint32_t f : c.faces) face_chart[f] = -1;
                c = Chart();
                c.faces = grow_chart(seed, id, adj, face_chart, coplanar_with(seed));
            }
        } else {
            c.faces = grow_chart(seed, id, adj, face_chart, coplanar_with(seed));
        }
        charts.push_back(std::move(c));
    }
    if (curved) absorb_leftovers(m, g, o, adj, charts, face_chart);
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

Vec2 chart_local(const Chart &c, Vec3 p) {
    return Vec2{1.0 + (dot(p, c.U) - c.umin) * c.scale, 1.0 + (dot(p, c.V) - c.vmin) * c.scale};
}

Vec2 chart_to_page(const Chart &c, Vec2 l) {
    if (!c.rotated) return Vec2{c.x + l.x, c.y + l.y};
    // 90 degrees: local x runs down the page, local y runs right-to-left.
    return Vec2{c.x + (c.h - l.y), c.y + l.x};
}

}  // namespace lm
