// Tests of fixel-lightmap (tools/lightmap): grouping, packing, texel lighting against
// analytic values, shadows, dilation, determinism, the OBJ and lights parsers, the
// command line, a 10k-triangle timing (printed, never asserted) and, under the
// sanitizers, a fuzz run over mutated OBJ files.
//
//   lightmap-test --data tests/lightmap --out DIR [--tool out/fixel-lightmap]
//                 [--fuzz N] [--only NAME]
#include <sys/wait.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <jpeglib.h>

#include <algorithm>

#include "image_io.h"
#include "lm_image.h"
#include "lightmap.h"
#include "meshes.h"
#include "output.h"

using namespace lm;

namespace {

std::string g_data = "tests/lightmap", g_out = "out/lightmap/test", g_tool;
int g_failures = 0, g_checks = 0;

#define CHECK(cond, ...)                                                     \
    do {                                                                     \
        g_checks++;                                                          \
        if (!(cond)) {                                                       \
            g_failures++;                                                    \
            std::printf("  FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);    \
            std::printf(__VA_ARGS__);                                        \
            std::printf("\n");                                               \
        }                                                                    \
    } while (0)

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Mesh load(const std::string &name) {
    Mesh m;
    std::string err;
    if (!read_obj(g_data + "/" + name, m, err)) {
        std::printf("  cannot read %s: %s\n", name.c_str(), err.c_str());
        std::exit(1);
    }
    return m;
}

Mesh parse(const std::string &text) {
    Mesh m;
    std::string err;
    if (!parse_obj("inline.obj", text, m, err)) {
        std::printf("  inline mesh does not parse: %s\n", err.c_str());
        std::exit(1);
    }
    return m;
}

Options small_options() {
    Options o;
    o.chart.texels_per_unit = 8;
    o.pack.page_w = o.pack.page_h = 128;
    o.bake.threads = 2;
    return o;
}

bool layout_ok(const Mesh &m, const Options &o, Result &r) {
    std::string err;
    if (!layout(m, o, r, err)) {
        std::printf("  layout failed: %s\n", err.c_str());
        return false;
    }
    return true;
}

// Every non-degenerate face in exactly one chart, and face_chart agrees with the lists.
void check_one_chart_per_face(const Mesh &m, const Result &r, const char *what) {
    std::vector<int> seen(m.faces.size(), 0);
    for (size_t c = 0; c < r.charts.size(); c++)
        for (uint32_t f : r.charts[c].faces) {
            seen[f]++;
            CHECK(r.face_chart[f] == int32_t(c), "%s: face %u listed in chart %zu but mapped to %d", what, f, c,
                  r.face_chart[f]);
        }
    size_t bad = 0;
    for (size_t f = 0; f < m.faces.size(); f++) {
        int want = r.geo.degenerate[f] ? 0 : 1;
        if (seen[f] != want) bad++;
    }
    CHECK(bad == 0, "%s: %zu faces not in exactly one chart", what, bad);
}

int chart_count(const std::string &file, double angle = 2, double distance = -1) {
    Mesh m = load(file);
    Options o = small_options();
    o.chart.angle_deg = angle;
    o.chart.distance = distance;
    Result r;
    if (!layout_ok(m, o, r)) return -1;
    check_one_chart_per_face(m, r, file.c_str());
    return int(r.charts.size());
}

int chart_count_text(const std::string &text, double angle = 2, double distance = -1, double weld = -1) {
    Mesh m = parse(text);
    Options o = small_options();
    o.chart.angle_deg = angle;
    o.chart.distance = distance;
    o.chart.weld = weld;
    Result r;
    if (!layout_ok(m, o, r)) return -1;
    check_one_chart_per_face(m, r, "inline");
    return int(r.charts.size());
}

// ---- grouping --------------------------------------------------------------------------

void test_grouping() {
    CHECK(chart_count("cube.obj") == 6, "cube: %d charts", chart_count("cube.obj"));
    CHECK(chart_count("plane_split.obj") == 1, "plane of two triangles: %d", chart_count("plane_split.obj"));
    CHECK(chart_count("two_quads.obj") == 2, "two separated quads: %d", chart_count("two_quads.obj"));
    CHECK(chart_count("l_floor.obj") == 1, "L of three quads: %d", chart_count("l_floor.obj"));
    CHECK(chart_count("l_ngon.obj") == 1, "L as one hexagon: %d", chart_count("l_ngon.obj"));

    // The cube as 12 triangles, and with duplicated (unwelded) vertices per face.
    std::string tri_cube =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
        "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\n"
        "f 2 3 7\nf 2 7 6\n";
    CHECK(chart_count_text(tri_cube) == 6, "triangulated cube: %d", chart_count_text(tri_cube));
    std::string soup;
    {
        Mesh c = parse(tri_cube);
        int v = 0;
        for (const Face &f : c.faces) {
            for (uint32_t k = 0; k < f.count; k++) {
                Vec3 p = c.positions[size_t(c.corners[f.first + k].v)];
                soup += "v " + fmt_num(p.x) + " " + fmt_num(p.y) + " " + fmt_num(p.z) + "\n";
            }
            soup += "f " + std::to_string(v + 1) + " " + std::to_string(v + 2) + " " + std::to_string(v + 3) + "\n";
            v += 3;
        }
    }
    CHECK(chart_count_text(soup) == 6, "cube as a triangle soup (welding): %d", chart_count_text(soup));

    // Touching at a corner only: not edge-connected.
    std::string corner = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv 2 0 -1\nv 2 0 -2\nv 1 0 -2\n"
                         "f 1 2 3 4\nf 3 5 6 7\n";
    CHECK(chart_count_text(corner) == 2, "quads touching at a corner: %d", chart_count_text(corner));
    // T-junction: one big quad beside two small ones that split its edge.
    std::string tj = "v 0 0 0\nv 1 0 0\nv 1 0 -2\nv 0 0 -2\nv 2 0 0\nv 2 0 -1\nv 1 0 -1\nv 2 0 -2\n"
                     "f 1 2 3 4\nf 2 5 6 7\nf 7 6 8 3\n";
    CHECK(chart_count_text(tj) == 1, "T-junction: %d", chart_count_text(tj));
    // Opposite sides of one square (a double-sided wall): two charts.
    std::string two_sided = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 4 3 2\n";
    CHECK(chart_count_text(two_sided) == 2, "two-sided square: %d", chart_count_text(two_sided));
    // Angle tolerance: a 1-degree fold.
    double s = std::sin(1.0 * 3.14159265358979 / 180), c = std::cos(1.0 * 3.14159265358979 / 180);
    std::string fold = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv " + fmt_num(1 + c) + " " + fmt_num(s) + " 0\nv " +
                       fmt_num(1 + c) + " " + fmt_num(s) + " -1\nf 1 2 3 4\nf 2 5 6 3\n";
    // (the far edge of the fold leaves the plane by sin 1 = 0.017: distance tolerance 0.1)
    CHECK(chart_count_text(fold, 2, 0.1) == 1, "1-degree fold, 2-degree tolerance: %d", chart_count_text(fold, 2, 0.1));
    CHECK(chart_count_text(fold, 0.5, 0.1) == 2, "1-degree fold, 0.5-degree tolerance: %d",
          chart_count_text(fold, 0.5, 0.1));
    CHECK(chart_count_text(fold, 2, 0.01) == 2, "1-degree fold, distance 0.01: %d", chart_count_text(fold, 2, 0.01));
    // Distance tolerance: a step of 0.0005 along a shared edge.
    std::string step = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv 1 0.0005 0\nv 2 0.0005 0\nv 2 0.0005 -1\n"
                       "v 1 0.0005 -1\nf 1 2 3 4\nf 5 6 7 8\n";
    // The step's edges meet only when welded (0.0005 apart): the distance tolerance alone
    // does not weld them (issue 19: raising --distance must not change the connectivity).
    CHECK(chart_count_text(step, 2, 1e-3, 1e-3) == 1, "0.0005 step, 1e-3 tolerance and welding: %d",
          chart_count_text(step, 2, 1e-3, 1e-3));
    CHECK(chart_count_text(step, 2, 1e-4, 1e-3) == 2, "0.0005 step, 1e-4 tolerance: %d",
          chart_count_text(step, 2, 1e-4, 1e-3));
    CHECK(chart_count_text(step, 2, 1e-3) == 2, "0.0005 step, 1e-3 tolerance, default welding: %d",
          chart_count_text(step, 2, 1e-3));
    // A staircase: parallel but not coplanar treads never merge.
    std::string stairs = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv 1 0.2 -1\nv 0 0.2 -1\nv 1 0.2 -2\nv 0 0.2 -2\n"
                         "f 1 2 3 4\nf 4 3 5 6\nf 6 5 7 8\n";
    CHECK(chart_count_text(stairs) == 3, "two treads and a riser: %d", chart_count_text(stairs));

    // The room: floor, ceiling, 4 walls (the window wall is 4 pieces in T-junctions),
    // pillar 4 sides, block 5 sides.
    CHECK(chart_count("room.obj") == 15, "room: %d charts", chart_count("room.obj"));

    // Ear clipping keeps the area of concave polygons.
    Mesh l = load("l_ngon.obj");
    Result r;
    if (layout_ok(l, small_options(), r)) {
        double area = 0;
        for (const Tri &t : r.geo.tris) {
            Vec3 a = l.positions[size_t(l.corners[t.c[0]].v)], b = l.positions[size_t(l.corners[t.c[1]].v)],
                 cc = l.positions[size_t(l.corners[t.c[2]].v)];
            area += 0.5 * length(cross(b - a, cc - a));
        }
        CHECK(std::fabs(area - 3) < 1e-12 && r.geo.tris.size() == 4, "L hexagon: %zu triangles, area %.17g",
              r.geo.tris.size(), area);
    }
    // A 45-degree ramp, 1 x 1 in plan: the dominant axis plane sees 1 x 1 units (8 + 2
    // texels a side), the ramp's own plane sqrt(2) x 1 (12 + 2 by 8 + 2).
    {
        Mesh ramp = parse("v 0 0 0\nv 1 0 0\nv 1 1 -1\nv 0 1 -1\nf 1 2 3 4\n");
        Options po = small_options();
        Result pr;
        if (layout_ok(ramp, po, pr))
            CHECK(pr.charts[0].w == 10 && pr.charts[0].h == 10, "axis projection %dx%d", pr.charts[0].w, pr.charts[0].h);
        po.chart.plane_projection = true;
        if (layout_ok(ramp, po, pr)) {
            int a = std::min(pr.charts[0].w, pr.charts[0].h), b = std::max(pr.charts[0].w, pr.charts[0].h);
            CHECK(a == 10 && b == 14, "plane projection %dx%d", pr.charts[0].w, pr.charts[0].h);
        }
    }
    // Chart AABB in its plane and the dominant axis.
    Mesh fl = load("l_floor.obj");
    if (layout_ok(fl, small_options(), r) && r.charts.size() == 1) {
        const Chart &ch = r.charts[0];
        CHECK(ch.axis == 1, "floor's dominant axis %d", ch.axis);
        CHECK(ch.umax - ch.umin == 2 || ch.vmax - ch.vmin == 2, "floor AABB %g x %g", ch.umax - ch.umin,
              ch.vmax - ch.vmin);
        CHECK((ch.umax - ch.umin) * (ch.vmax - ch.vmin) == 4, "floor AABB area %g", (ch.umax - ch.umin) * (ch.vmax - ch.vmin));
        CHECK(ch.w == 2 * 8 + 2 && ch.h == 2 * 8 + 2, "chart texels %dx%d (2 units at 8 texels + border)", ch.w, ch.h);
    }
}

// ---- packing ---------------------------------------------------------------------------

struct Placed {
    int page, x, y, w, h;
};

// No two rectangles closer than `pad` (gap measured in texels on the axis that separates
// them), all inside their page.
size_t pack_violations(const std::vector<Placed> &p, int pw, int ph, int pad, std::string &why) {
    size_t bad = 0;
    for (size_t i = 0; i < p.size(); i++) {
        const Placed &a = p[i];
        if (a.x < 0 || a.y < 0 || a.x + a.w > pw || a.y + a.h > ph) {
            if (!bad) why = "rect " + std::to_string(i) + " outside the page";
            bad++;
        }
        for (size_t j = i + 1; j < p.size(); j++) {
            const Placed &b = p[j];
            if (a.page != b.page) continue;
            bool apart = a.x + a.w + pad <= b.x || b.x + b.w + pad <= a.x || a.y + a.h + pad <= b.y ||
                         b.y + b.h + pad <= a.y;
            if (!apart) {
                if (!bad) why = "rects " + std::to_string(i) + " and " + std::to_string(j) + " overlap or are closer than the padding";
                bad++;
            }
        }
    }
    return bad;
}

void test_packer() {
    uint64_t seed = 12345;
    auto rnd = [&](int lo, int hi) {
        seed = hash64(seed);
        return lo + int(seed % uint64_t(hi - lo + 1));
    };
    int trials = 300;
    size_t total_rects = 0, violations = 0;
    double fill_sum = 0;
    int fill_n = 0;
    Clock::time_point t0 = Clock::now();
    for (int t = 0; t < trials; t++) {
        PackOptions o;
        o.page_w = rnd(4, 9) == 4 ? 100 : 1 << rnd(6, 9);
        o.page_h = 1 << rnd(6, 9);
        o.padding = rnd(0, 4);
        o.rotate = rnd(0, 1) == 1;
        o.max_pages = 1000;
        int n = rnd(1, 400);
        int maxside = rnd(2, 80);
        std::vector<PackItem> items;
        for (int i = 0; i < n; i++) {
            PackItem it{rnd(1, std::min(maxside, o.page_w)), rnd(1, std::min(maxside, o.page_h))};
            if (!o.rotate) it.w = std::min(it.w, o.page_w), it.h = std::min(it.h, o.page_h);
            items.push_back(it);
        }
        std::vector<PackPlace> pl;
        int pages;
        std::string err;
        bool ok = pack(items, o, pl, pages, err);
        CHECK(ok, "trial %d: %s", t, err.c_str());
        if (!ok) continue;
        std::vector<Placed> p;
        uint64_t area = 0;
        for (size_t i = 0; i < items.size(); i++) {
            int w = pl[i].rotated ? items[i].h : items[i].w, h = pl[i].rotated ? items[i].w : items[i].h;
            CHECK(o.rotate || !pl[i].rotated, "trial %d: rotated without --rotate", t);
            CHECK(pl[i].page >= 0 && pl[i].page < pages, "trial %d: page %d of %d", t, pl[i].page, pages);
            p.push_back(Placed{pl[i].page, pl[i].x, pl[i].y, w, h});
            area += uint64_t(w) * uint64_t(h);
        }
        std::string why;
        size_t v = pack_violations(p, o.page_w, o.page_h, o.padding, why);
        CHECK(v == 0, "trial %d (%d rects, page %dx%d, padding %d): %zu violations, first: %s", t, n, o.page_w,
              o.page_h, o.padding, v, why.c_str());
        violations += v;
        total_rects += items.size();
        if (pages > 1) {
            fill_sum += double(area) / (double(pages) * o.page_w * o.page_h);
            fill_n++;
        }
    }
    std::printf("  packer: %d random sets, %zu rectangles, %zu violations, mean fill of multi-page sets %.0f%%, "
                "%.2f s\n",
                trials, total_rects, violations, fill_n ? 100 * fill_sum / fill_n : 0.0, since(t0));
    // Errors: an item larger than a page, too many pages.
    PackOptions o;
    o.page_w = o.page_h = 32;
    std::vector<PackPlace> pl;
    int pages;
    std::string err;
    CHECK(!pack({PackItem{33, 4}}, o, pl, pages, err), "33x4 into a 32x32 page");
    o.rotate = true;
    CHECK(!pack({PackItem{40, 40}}, o, pl, pages, err), "40x40 into a 32x32 page");
    o.max_pages = 2;
    CHECK(!pack(std::vector<PackItem>(3, PackItem{32, 32}), o, pl, pages, err) && err.find("pages") != std::string::npos,
          "three full pages with max_pages 2: %s", err.c_str());
    // Rotation is used when it is the only way in.
    o.max_pages = 4;
    CHECK(pack({PackItem{8, 30}, PackItem{30, 20}}, o, pl, pages, err), "%s", err.c_str());

    // The smallest page: 100 random sets, each into the smallest power-of-two page that
    // holds it; no overlaps there, and no smaller power-of-two page holds it.
    size_t smallest_ok = 0;
    double smallest_fill = 0;
    const int sets = 100;
    for (int t = 0; t < sets; t++) {
        PackOptions so;
        so.page_w = so.page_h = 1024;
        so.padding = rnd(0, 2);
        so.rotate = rnd(0, 1) == 1;
        std::vector<PackItem> items;
        long need = 0;
        for (int i = rnd(1, 60); i > 0; i--) {
            items.push_back(PackItem{rnd(1, 40), rnd(1, 40)});
            need += long(items.back().w) * items.back().h;
        }
        int w = 0, h = 0;
        if (!pack_smallest_page(items, so, pl, w, h)) {
            CHECK(false, "smallest page, set %d: none", t);
            continue;
        }
        std::vector<Placed> p;
        for (size_t i = 0; i < items.size(); i++)
            p.push_back(Placed{pl[i].page, pl[i].x, pl[i].y, pl[i].rotated ? items[i].h : items[i].w,
                               pl[i].rotated ? items[i].w : items[i].h});
        std::string why;
        bool pow2 = (w & (w - 1)) == 0 && (h & (h - 1)) == 0;
        bool smaller_fits = false;
        for (int sw = 1; sw <= 1024; sw *= 2)
            for (int sh = 1; sh <= 1024; sh *= 2) {
                if (long(sw) * sh >= long(w) * h) continue;
                PackOptions one = so;
                one.page_w = sw, one.page_h = sh, one.max_pages = 1;
                int pages1;
                std::vector<PackPlace> pl1;
                smaller_fits = smaller_fits || pack(items, one, pl1, pages1, err);
            }
        bool ok = pow2 && long(w) * h >= need && pack_violations(p, w, h, so.padding, why) == 0 && !smaller_fits;
        CHECK(ok, "smallest page, set %d: %dx%d for %ld texels, %s, smaller fits %d", t, w, h, need, why.c_str(),
              smaller_fits);
        smallest_ok += ok;
        smallest_fill += double(need) / (double(w) * h);
    }
    std::printf("  packer: smallest pages of %d random sets: %zu right, mean fill %.0f%%\n", sets, smallest_ok,
                100 * smallest_fill / sets);
}

// The charts of a real layout: inside their pages, apart by the padding, and bilinear
// footprints of every polygon corner inside the corner's chart.
void check_layout_geometry(const Mesh &m, const Result &r, int padding, const char *what) {
    std::vector<Placed> p;
    for (const Chart &c : r.charts) p.push_back(Placed{c.page, c.x, c.y, placed_w(c), placed_h(c)});
    for (size_t pg = 0; pg < r.page_w.size(); pg++) {
        std::vector<Placed> on;
        for (const Placed &q : p)
            if (q.page == int(pg)) on.push_back(q);
        std::string why;
        size_t v = pack_violations(on, r.page_w[pg], r.page_h[pg], padding, why);
        CHECK(v == 0, "%s page %zu: %zu packing violations: %s", what, pg, v, why.c_str());
    }
    size_t outside = 0;
    for (size_t f = 0; f < m.faces.size(); f++) {
        if (r.face_chart[f] < 0) continue;
        const Chart &c = r.charts[size_t(r.face_chart[f])];
        for (uint32_t k = 0; k < m.faces[f].count; k++) {
            LmUv uv = corner_uv(m, r, uint32_t(f), m.faces[f].first + k);
            double px = uv.s * r.page_w[size_t(c.page)], py = (1 - uv.t) * r.page_h[size_t(c.page)];
            int x0 = int(std::floor(px - 0.5)), y0 = int(std::floor(py - 0.5));
            if (x0 < c.x || y0 < c.y || x0 + 1 >= c.x + placed_w(c) || y0 + 1 >= c.y + placed_h(c)) outside++;
        }
    }
    CHECK(outside == 0, "%s: %zu corners whose bilinear footprint leaves their chart", what, outside);
}

void test_layout_geometry() {
    for (const char *f : {"room.obj", "cube.obj", "l_floor.obj", "two_quads.obj"}) {
        Mesh m = load(f);
        for (int rot = 0; rot < 2; rot++)
            for (int pad : {0, 1, 3}) {
                Options o = small_options();
                o.pack.padding = pad;
                o.pack.rotate = rot != 0;
                o.pack.page_w = 64;
                o.pack.page_h = 64;
                Result r;
                if (!layout_ok(m, o, r)) continue;
                check_layout_geometry(m, r, pad, f);
            }
    }
}

// ---- lighting --------------------------------------------------------------------------

// A floor quad (normal +y), optionally with an occluder square above it.
std::string floor_scene(double half, bool occluder, double occ_y, double occ_half) {
    std::string s = "v " + fmt_num(-half) + " 0 " + fmt_num(-half) + "\nv " + fmt_num(half) + " 0 " + fmt_num(-half) +
                    "\nv " + fmt_num(half) + " 0 " + fmt_num(half) + "\nv " + fmt_num(-half) + " 0 " + fmt_num(half) +
                    "\ng floor\nf 1 4 3 2\n";
    if (occluder) {
        std::string y = fmt_num(occ_y), a = fmt_num(occ_half), b = fmt_num(-occ_half);
        s += "v " + b + " " + y + " " + b + "\nv " + a + " " + y + " " + b + "\nv " + a + " " + y + " " + a + "\nv " + b +
             " " + y + " " + a + "\ng occluder\nf 5 6 7 8\n";
    }
    return s;
}

// World point of a texel centre of a chart (inverse of chart_local / chart_to_page).
Vec3 texel_world(const Chart &c, double px, double py, const Mesh &m) {
    Vec2 l;
    if (!c.rotated) l = Vec2{px - c.x, py - c.y};
    else l = Vec2{py - c.y, c.h - (px - c.x)};
    double u = c.umin + (l.x - 1) / c.scale, v = c.vmin + (l.y - 1) / c.scale;
    Vec3 p0 = m.positions[size_t(m.corners[m.faces[c.faces[0]].first].v)];
    Vec3 A{};
    A[c.axis] = 1;
    Vec3 q = c.U * u + c.V * v;
    double k = (dot(c.normal, p0) - dot(c.normal, q)) / c.normal[c.axis];
    return q + A * k;
}

void test_lambert() {
    // Point light over a 8 x 8 floor, no occluder: every sampled texel against
    // E = I cos(theta) / (c + l d + q d^2).
    Mesh m = parse(floor_scene(4, false, 0, 0));
    Scene sc;
    std::string err;
    CHECK(parse_lights("inline.lights", "point 0.3 2 -0.7 intensity=3 attenuation=1,0.5,0.25 color=1,0.5,0.25\n", sc, err),
          "%s", err.c_str());
    Options o = small_options();
    o.chart.texels_per_unit = 4;
    Result r;
    if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err)) return;
    CHECK(r.charts.size() == 1, "floor charts %zu", r.charts.size());
    const Chart &c = r.charts[0];
    const Page &pg = r.pages[size_t(c.page)];
    std::vector<uint8_t> bytes = encode_lightmap(pg, 1);
    double max_rel = 0;
    int max_lsb = 0;
    size_t n = 0;
    const Light &L = sc.lights[0];
    for (int y = c.y; y < c.y + placed_h(c); y++)
        for (int x = c.x; x < c.x + placed_w(c); x++) {
            size_t i = size_t(y) * size_t(pg.w) + size_t(x);
            Vec3 p = texel_world(c, x + 0.5, y + 0.5, m);
            if (pg.state[i] != 1 || std::fabs(p.x) > 4 || std::fabs(p.z) > 4) continue;  // centre on the floor
            Vec3 lv = L.position - p;
            double d = length(lv);
            double e = L.intensity * (lv.y / d) / (L.att_c + L.att_l * d + L.att_q * d * d);
            Vec3 want = L.color * e;
            for (int k = 0; k < 3; k++) {
                double got = pg.texel[i * 4 + size_t(k)];
                max_rel = std::max(max_rel, std::fabs(got - want[k]) / want[k]);
                int b = int(std::lround(std::min(1.0, want[k]) * 255));
                max_lsb = std::max(max_lsb, std::abs(int(bytes[i * 4 + size_t(k)]) - b));
            }
            n++;
        }
    std::printf("  lambert: %zu texels, largest relative error %.2e, largest 8-bit error %d LSB\n", n, max_rel, max_lsb);
    CHECK(n > 900, "only %zu floor texels checked", n);
    CHECK(max_rel < 1e-5, "relative error %.3g (float storage allows 1e-5)", max_rel);
    CHECK(max_lsb <= 1, "8-bit error %d LSB", max_lsb);

    // A chart that only fits rotated: the same formula through the rotated mapping.
    {
        Mesh strip = parse("v -4 0 -1\nv 4 0 -1\nv 4 0 1\nv -4 0 1\nf 1 4 3 2\n");
        Options so = small_options();
        so.chart.texels_per_unit = 4;
        so.pack.page_w = 128;  // the chart is 10 x 34 (u = z, v = x): only fits rotated
        so.pack.page_h = 32;
        Result sr;
        if (layout_ok(strip, so, sr) && bake(strip, sc, so, sr, err)) {
            const Chart &ch = sr.charts[0];
            CHECK(ch.rotated && placed_w(ch) == 34 && placed_h(ch) == 10, "strip chart rotated %d, %dx%d", ch.rotated,
                  placed_w(ch), placed_h(ch));
            const Page &sp = sr.pages[0];
            double worst = 0;
            size_t count = 0;
            for (int y = ch.y; y < ch.y + placed_h(ch); y++)
                for (int x = ch.x; x < ch.x + placed_w(ch); x++) {
                    size_t i = size_t(y) * size_t(sp.w) + size_t(x);
                    Vec3 p = texel_world(ch, x + 0.5, y + 0.5, strip);
                    if (sp.state[i] != 1 || std::fabs(p.x) > 4 || std::fabs(p.z) > 1) continue;
                    int pg2, tx, ty;
                    texel_of(strip, sr, 0, p, pg2, tx, ty);
                    CHECK(tx == x && ty == y, "texel_of(texel_world(%d, %d)) = %d, %d", x, y, tx, ty);
                    Vec3 lv = L.position - p;
                    double d = length(lv);
                    double e = L.intensity * (lv.y / d) / (L.att_c + L.att_l * d + L.att_q * d * d);
                    worst = std::max(worst, std::fabs(sp.texel[i * 4] - e) / e);
                    count++;
                }
            CHECK(count == 32 * 8 && worst < 1e-5, "rotated chart: %zu texels, relative error %g", count, worst);
        }
    }

    // The texel under the light, through texel_of, and a directional light at 60 degrees.
    int page, x, y;
    CHECK(texel_of(m, r, 0, Vec3{0.3, 0, -0.7}, page, x, y), "texel_of");
    {
        size_t i = size_t(y) * size_t(pg.w) + size_t(x);
        Vec3 p = texel_world(c, x + 0.5, y + 0.5, m);
        double d = length(L.position - p);
        double e = 3 * (2 / d) / (1 + 0.5 * d + 0.25 * d * d);
        CHECK(std::fabs(pg.texel[i * 4] - e) < 1e-5 * e, "texel under the light: %g, want %g", pg.texel[i * 4], e);
    }
    CHECK(parse_lights("inline.lights", "ambient 0.125 0.25 0.5\ndirectional 0 -1 1.7320508075688772 intensity=0.5\n", sc, err),
          "%s", err.c_str());
    if (!bake(m, sc, o, r, err)) return;
    double worst = 0;
    for (size_t i = 0; i < r.pages[0].state.size(); i++) {
        if (r.pages[0].state[i] != 1) continue;
        // cos 60 = 0.5: E = ambient + 0.5 * 0.5
        worst = std::max(worst, std::fabs(r.pages[0].texel[i * 4 + 0] - (0.125 + 0.25)));
        worst = std::max(worst, std::fabs(r.pages[0].texel[i * 4 + 2] - (0.5 + 0.25)));
    }
    CHECK(worst < 1e-6, "directional light at 60 degrees plus ambient: error %g", worst);
}

void test_shadow() {
    // Light at height 3 over the centre, a 2 x 2 occluder at height 1.5: its shadow on
    // the floor is the 4 x 4 square |x|, |z| <= 2.
    Mesh m = parse(floor_scene(5, true, 1.5, 1));
    Scene sc;
    std::string err;
    CHECK(parse_lights("inline.lights", "ambient 0.05 0.05 0.05\npoint 0 3 0 intensity=9 attenuation=0,0,1\n", sc, err),
          "%s", err.c_str());
    Options o = small_options();
    o.chart.texels_per_unit = 4;
    Result r;
    if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err)) return;
    const Chart &c = r.charts[size_t(r.face_chart[0])];
    const Page &pg = r.pages[size_t(c.page)];
    size_t dark = 0, dark_bad = 0, lit = 0, lit_bad = 0;
    for (int y = c.y; y < c.y + placed_h(c); y++)
        for (int x = c.x; x < c.x + placed_w(c); x++) {
            size_t i = size_t(y) * size_t(pg.w) + size_t(x);
            if (pg.state[i] != 1) continue;
            Vec3 p = texel_world(c, x + 0.5, y + 0.5, m);
            double v = pg.texel[i * 4];
            double ext = std::max(std::fabs(p.x), std::fabs(p.z));
            if (ext < 1.9) {
                dark++;
                if (std::fabs(v - 0.05) > 1e-6) dark_bad++;
            } else if (ext > 2.1 && ext < 5) {
                lit++;
                double d = length(Vec3{0, 3, 0} - p);
                double want = 0.05 + 9 * (3 / d) / (d * d);
                if (std::fabs(v - want) > 1e-5 * want) {
                    if (lit_bad < 3) std::printf("  lit texel at %g %g: %g, want %g\n", p.x, p.z, v, want);
                    lit_bad++;
                }
            }
        }
    std::printf("  shadow: %zu texels in the umbra (%zu wrong), %zu lit (%zu wrong)\n", dark, dark_bad, lit, lit_bad);
    CHECK(dark > 150 && dark_bad == 0, "%zu of %zu shadowed texels are not at the ambient level", dark_bad, dark);
    CHECK(lit > 800 && lit_bad == 0, "%zu of %zu lit texels differ from Lambert", lit_bad, lit);

    // Soft shadow: a sphere light of radius 0.5 gives a penumbra between the two.
    CHECK(parse_lights("inline.lights", "point 0 3 0 intensity=9 attenuation=0,0,1 radius=0.5 samples=64\n", sc, err),
          "%s", err.c_str());
    if (!bake(m, sc, o, r, err)) return;
    size_t pen = 0, umbra_ok = 0, umbra = 0;
    for (int y = c.y; y < c.y + placed_h(c); y++)
        for (int x = c.x; x < c.x + placed_w(c); x++) {
            size_t i = size_t(y) * size_t(r.pages[0].w) + size_t(x);
            if (r.pages[0].state[i] != 1) continue;
            Vec3 p = texel_world(c, x + 0.5, y + 0.5, m);
            double ext = std::max(std::fabs(p.x), std::fabs(p.z));
            double v = r.pages[0].texel[i * 4];
            double d = length(Vec3{0, 3, 0} - p);
            double full = 9 * (3 / d) / (d * d);
            // Umbra of a radius-0.5 sphere through a 2 x 2 occluder at half height:
            // |x| < 2 - 2 * 0.5 = 1.  Penumbra: 1 .. 3.
            if (ext < 0.9) {
                umbra++;
                if (v == 0) umbra_ok++;
            } else if (ext > 1.6 && ext < 2.4 && v > 0.05 * full && v < 0.95 * full) {
                pen++;
            }
        }
    CHECK(umbra > 20 && umbra_ok == umbra, "umbra: %zu of %zu black", umbra_ok, umbra);
    CHECK(pen > 100, "penumbra texels: %zu", pen);

    // Occlusion term: the floor next to a wall gets less ambient than in the open.
    Mesh w = parse(floor_scene(5, false, 0, 0) + "v -5 0 0\nv 5 0 0\nv 5 3 0\nv -5 3 0\ng wall\nf 5 6 7 8\n");
    CHECK(parse_lights("inline.lights", "ambient 1 1 1 occlusion=2 samples=64\n", sc, err), "%s", err.c_str());
    if (!layout_ok(w, o, r) || !bake(w, sc, o, r, err)) return;
    int page, x, y;
    texel_of(w, r, 0, Vec3{0, 0, 0.1}, page, x, y);
    double near_wall = r.pages[size_t(page)].texel[(size_t(y) * size_t(r.pages[size_t(page)].w) + size_t(x)) * 4];
    texel_of(w, r, 0, Vec3{0, 0, 4}, page, x, y);
    double open = r.pages[size_t(page)].texel[(size_t(y) * size_t(r.pages[size_t(page)].w) + size_t(x)) * 4];
    CHECK(near_wall < 0.75 && open > 0.95, "occlusion: %g next to the wall, %g in the open", near_wall, open);
}

// ---- bake properties -------------------------------------------------------------------

void test_bake_properties() {
    Mesh m = load("room.obj");
    Scene sc;
    std::string err;
    CHECK(read_lights(g_data + "/room.lights", sc, err), "%s", err.c_str());
    Options o = small_options();
    o.pack.page_w = o.pack.page_h = 256;
    o.chart.texels_per_unit = 6;
    o.bake.threads = 1;
    Result a, b;
    if (!layout_ok(m, o, a) || !bake(m, sc, o, a, err)) return;
    o.bake.threads = 2;
    if (!layout_ok(m, o, b) || !bake(m, sc, o, b, err)) return;
    bool same = a.pages.size() == b.pages.size();
    for (size_t p = 0; same && p < a.pages.size(); p++)
        same = encode_lightmap(a.pages[p], 2) == encode_lightmap(b.pages[p], 2) &&
               encode_fog(a.pages[p], sc.fog) == encode_fog(b.pages[p], sc.fog);
    CHECK(same, "1 and 2 threads give different pages");
    // No texel of a chart rectangle is left undefined: bilinear reads only chart texels.
    size_t holes = 0;
    for (const Chart &c : a.charts)
        for (int y = c.y; y < c.y + placed_h(c); y++)
            for (int x = c.x; x < c.x + placed_w(c); x++) {
                uint8_t s = a.pages[size_t(c.page)].state[size_t(y) * size_t(a.pages[size_t(c.page)].w) + size_t(x)];
                if (s != 1 && s != 2) holes++;
            }
    CHECK(holes == 0, "%zu chart texels neither sampled nor dilated", holes);
    // Padding dilated: every empty texel next to a chart got a value.
    size_t undilated = 0;
    for (const Page &pg : a.pages)
        for (int y = 0; y < pg.h; y++)
            for (int x = 0; x < pg.w; x++) {
                if (pg.state[size_t(y) * size_t(pg.w) + size_t(x)]) continue;
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx, yy = y + dy;
                        if (xx < 0 || yy < 0 || xx >= pg.w || yy >= pg.h) continue;
                        uint8_t s = pg.state[size_t(yy) * size_t(pg.w) + size_t(xx)];
                        if (s == 1 || s == 2) undilated++;
                    }
            }
    CHECK(undilated == 0, "%zu empty texels touch a chart after dilation", undilated);
    check_layout_geometry(m, a, o.pack.padding, "room");
    // Fog map: alpha 0.8 at the floor, 0 at and above height 1.
    int page, x, y;
    texel_of(m, a, 0, Vec3{3, 0, 2}, page, x, y);
    std::vector<uint8_t> fog = encode_fog(a.pages[size_t(page)], sc.fog);
    CHECK(fog[(size_t(y) * size_t(a.pages[size_t(page)].w) + size_t(x)) * 4 + 3] == 204, "fog alpha on the floor %d",
          fog[(size_t(y) * size_t(a.pages[size_t(page)].w) + size_t(x)) * 4 + 3]);
    texel_of(m, a, 1, Vec3{3, 3, 2}, page, x, y);
    fog = encode_fog(a.pages[size_t(page)], sc.fog);
    CHECK(fog[(size_t(y) * size_t(a.pages[size_t(page)].w) + size_t(x)) * 4 + 3] == 0, "fog alpha on the ceiling");
}

// ---- files: OBJ, lights, outputs -------------------------------------------------------

bool obj_error(const std::string &text, const std::string &want) {
    Mesh m;
    std::string err;
    bool ok = parse_obj("bad.obj", text, m, err);
    if (ok || err.find(want) == std::string::npos) {
        std::printf("  OBJ %s: got %s '%s', want '%s'\n", text.substr(0, 40).c_str(), ok ? "success" : "error",
                    err.c_str(), want.c_str());
        return false;
    }
    return true;
}

void test_obj() {
    CHECK(obj_error("v 1 2\n", "bad.obj:1: v takes"), "short v");
    CHECK(obj_error("v 1 2 3\nv 1 nan 3\n", "bad.obj:2: 'nan' is not a number"), "nan");
    CHECK(obj_error("v 1 2 3\nv 1 1e300 3\n", "bad.obj:2:"), "huge coordinate");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 4\n", "bad.obj:5: vertex index 4 out of range"), "range");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 -4\n", "bad.obj:4: vertex index -4 refers before"), "relative");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 0\n", "bad.obj:4: vertex index 0"), "zero index");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/1/1/1 2 3\n", "bad.obj:4: bad face corner"), "four slashes");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1// 2 3\n", "bad.obj:4: bad face corner"), "empty normal");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/5 2 3\n", "bad.obj:4: texture vertex index 5 out of range"), "vt range");
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf a b c\n", "bad.obj:4: bad vertex index 'a'"), "letters");
    CHECK(obj_error("# x\nv 0 \\\n 0\n", "bad.obj:2: v takes"), "continued line names its first line");
    CHECK(obj_error("s maybe\n", "bad.obj:1: bad smoothing group"), "smoothing");
    CHECK(obj_error(std::string("v 0 0 0\n\0\n", 10), "NUL byte"), "binary");

    // Accepted forms: v/vt/vn, v//vn, negative indices, forward references, n-gons,
    // continuation lines, CRLF, degenerate faces reported and skipped.
    std::string good =
        "mtllib a.mtl\r\nf 1/1/1 2/2/1 3/3/1\r\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
        "o thing\ng grp one\nusemtl red\ns 1\nf -4//1 -3//1 \\\n -2//1 -1//1\nf 1 2\nf 1 2 1\nl 1 2\nf 1 1 1 1\n";
    Mesh m;
    std::string err;
    CHECK(parse_obj("good.obj", good, m, err), "%s", err.c_str());
    CHECK(m.faces.size() == 4 && m.faces[1].count == 4 && m.faces[1].line == 15, "faces %zu", m.faces.size());
    CHECK(m.groups.size() == 1 && m.groups[0] == "grp one" && m.materials[0] == "red" && m.objects[0] == "thing" &&
              m.faces[1].smooth == 1 && m.mtllibs[0] == "a.mtl",
          "names kept");
    CHECK(m.warnings.size() == 1 && m.warnings[0].find("good.obj:17: degenerate face with 2 corners") == 0,
          "2-corner face: %s", m.warnings.empty() ? "no warning" : m.warnings[0].c_str());
    Options o = small_options();
    Result r;
    if (layout_ok(m, o, r)) {
        CHECK(r.geo.degenerate_count == 2 && r.face_chart[2] == -1 && r.face_chart[3] == -1 && r.charts.size() == 1,
              "degenerate faces: %u", r.geo.degenerate_count);
        size_t reported = 0;
        for (const std::string &w : r.warnings)
            if (w.find("good.obj:18: degenerate") == 0 || w.find("good.obj:20: degenerate") == 0) reported++;
        CHECK(reported == 2, "degenerate faces reported with their lines: %zu", reported);
    }
    // A mesh of degenerate faces only is an error, not a crash.
    Mesh d = parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    CHECK(!layout(d, o, r, err) && err.find("degenerate") != std::string::npos, "all degenerate: %s", err.c_str());
    // Non-simple polygon (a bow tie): triangulated with a warning.
    Mesh bow = parse("v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 1 0\nf 1 2 3 4\n");
    CHECK(layout_ok(bow, o, r), "bow tie");

    // Round trip of the output OBJ: the second UV set reads back as written.
    Mesh room = load("room.obj");
    Scene sc;
    if (!layout_ok(room, o, r)) return;
    std::string text = obj_with_lightmap_uvs(room, r, {"room.lm0.png"}, "# test\n");
    Mesh back;
    CHECK(parse_obj("back.obj", text, back, err), "%s", err.c_str());
    CHECK(back.faces.size() == room.faces.size() && back.positions.size() == room.positions.size() &&
              back.uvs.size() == room.uvs.size() && back.groups == room.groups && back.materials == room.materials,
          "round trip keeps the mesh");
    size_t wrong = 0;
    for (size_t f = 0; f < back.faces.size() && f < room.faces.size(); f++) {
        int page = r.charts[size_t(r.face_chart[f])].page;
        if (back.faces[f].lm_page != page) wrong++;
        for (uint32_t k = 0; k < back.faces[f].count; k++) {
            LmUv uv = corner_uv(room, r, uint32_t(f), room.faces[f].first + k);
            const Corner &c = back.corners[back.faces[f].first + k];
            const Corner &c0 = room.corners[room.faces[f].first + k];
            if (c.vl < 0 || back.lm_uvs[size_t(c.vl)].x != uv.s || back.lm_uvs[size_t(c.vl)].y != uv.t) wrong++;
            if (c.v != c0.v || c.vt != c0.vt || c.vn != c0.vn) wrong++;
        }
    }
    CHECK(wrong == 0, "%zu corners differ after the round trip", wrong);
    CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nvl 0 0\nf 1 2 3\nfl 0 1 1\n", "bad.obj:6: 'fl' takes a page and 3"),
          "fl count");
    CHECK(obj_error("v 0 0 0\nvl 0 0\nfl 0 1 1 1\n", "bad.obj:3: 'fl' must follow"), "fl alone");
}

bool lights_error(const std::string &text, const std::string &want) {
    Scene s;
    std::string err;
    bool ok = parse_lights("bad.lights", text, s, err);
    if (ok || err.find(want) == std::string::npos) {
        std::printf("  lights '%s': got %s '%s', want '%s'\n", text.c_str(), ok ? "success" : "error", err.c_str(),
                    want.c_str());
        return false;
    }
    return true;
}

void test_lights() {
    Scene s;
    std::string err;
    CHECK(parse_lights("ok.lights",
                       "# c\nambient 0.1 0.2 0.3 occlusion=2\npoint 1 2 3 color=1,0.5,0 intensity=4 attenuation=1,0.1,0.01 "
                       "radius=0.2 samples=8 range=20\ndirectional 0 -2 0 angle=0.5\nfog height=-1,2 density=0.5\n",
                       s, err),
          "%s", err.c_str());
    CHECK(s.lights.size() == 2 && s.lights[0].samples == 8 && s.lights[0].att_l == 0.1 && s.lights[1].direction.y == -1 &&
              s.ao_distance == 2 && s.fog.enabled && s.fog.y0 == -1,
          "parsed values");
    CHECK(lights_error("\npoint 1 2\n", "bad.lights:2: usage: point"), "point args");
    CHECK(lights_error("point 1 2 3 color=1,2\n", "bad.lights:1: color= takes 3"), "colour");
    CHECK(lights_error("point 1 2 3 attenuation=0,0,0\n", "bad.lights:1: attenuation: all three are zero"), "att");
    CHECK(lights_error("point 1 2 3 angle=3\n", "bad.lights:1: point: unknown option angle="), "option");
    CHECK(lights_error("directional 0 0 0\n", "bad.lights:1: directional: the direction is zero"), "dir");
    CHECK(lights_error("lamp 0 0 0\n", "bad.lights:1: unknown statement 'lamp'"), "unknown");
    CHECK(lights_error("spot 0 0 0\n", "bad.lights:1: usage: spot X Y Z DX DY DZ"), "spot without a direction");
    CHECK(lights_error("spot 0 0 0 0 0 0\n", "spot: the direction is zero"), "spot direction");
    CHECK(lights_error("spot 0 0 0 0 -1 0 cutoff=91\n", "cutoff= takes 0..90"), "spot cutoff");
    CHECK(lights_error("spot 0 0 0 0 -1 0 exponent=-1\n", "exponent= takes 0..128"), "spot exponent");
    CHECK(lights_error("point 0 0 0 cutoff=10\n", "point: unknown option cutoff="), "cutoff on a point");
    CHECK(lights_error("emissive 2\n", "usage: emissive"), "emissive positional");
    CHECK(lights_error("emissive samples=0\n", "samples= takes an integer"), "emissive samples");
    CHECK(lights_error("point 1 2 3 samples=0\n", "samples= takes an integer"), "samples");
    CHECK(lights_error("fog density=0.5\n", "fog needs height"), "fog");
    CHECK(lights_error("point 1 2 3 intensity=-1\n", "intensity must not be negative"), "negative");
}

// ---- the command line ------------------------------------------------------------------

int run(const std::string &cmd, std::string &out) {
    std::string full = cmd + " > " + g_out + "/cmd.out 2>&1";
    int rc = std::system(full.c_str());
    std::ifstream in(g_out + "/cmd.out");
    std::stringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

void test_cli() {
    if (g_tool.empty()) return;
    std::string out, err;
    std::string dir = g_out + "/cli";
    int rc = run(g_tool + " " + g_data + "/room.obj -l " + g_data + "/room.lights -o " + dir +
                     " -t 8 --atlas 128 --overbright 2 --samples 4 -j 3",
                 out);
    CHECK(rc == 0, "room bake exit %d: %s", rc, out.c_str());
    std::printf("  cli: %s", out.substr(0, out.find('\n', out.find('\n') + 1) + 1).c_str());
    int w, h;
    std::vector<uint8_t> px;
    CHECK(img::read_rgba8(dir + "/room.lm0.png", w, h, px, err) && w <= 128 && h <= 128, "light map PNG: %s", err.c_str());
    CHECK(img::read_rgba8(dir + "/room.fog0.png", w, h, px, err), "fog PNG: %s", err.c_str());
    Mesh m;
    CHECK(read_obj(dir + "/room.lm.obj", m, err) && m.faces.size() == 18 && m.lm_uvs.size() > 0, "room.lm.obj: %s",
          err.c_str());
    Mesh v;
    CHECK(read_obj(dir + "/room.lmview.obj", v, err) && v.faces.size() == 18 && v.materials[0] == "lightmap0",
          "room.lmview.obj: %s", err.c_str());
    std::ifstream js(dir + "/room.charts.json");
    std::stringstream jss;
    jss << js.rdbuf();
    CHECK(jss.str().find("\"charts\": 15") != std::string::npos, "charts.json stats");
    std::ifstream ps(dir + "/room.pass");
    std::stringstream pss;
    pss << ps.rdbuf();
    for (const char *want : {"pass lightmap", "pass texture", "pass fog", "pass final", "texture lm0 rgba8888 ",
                             "texture fog0 rgba8888 ", "\ntexels ", "texture_wrap lm0 clamp_to_edge clamp_to_edge",
                             "tex_env combine_rgb modulate", "tex_env rgb_scale 2", " tc 1 ", "depth_func equal"})
        CHECK(pss.str().find(want) != std::string::npos, "room.pass lacks '%s'", want);

    // Deterministic: another thread count gives the same bytes in every output (the
    // command line, recorded in the OBJ and pass headers, aside).
    rc = run(g_tool + " " + g_data + "/room.obj -l " + g_data + "/room.lights -o " + dir +
                 "-j1 -t 8 --atlas 128 --overbright 2 --samples 4 -j 1 -q",
             out);
    CHECK(rc == 0, "room bake -j 1: %s", out.c_str());
    for (const char *f : {"room.lm0.png", "room.fog0.png", "room.charts.json", "room.lmview.obj", "room.lmview.mtl"}) {
        std::ifstream a(dir + "/" + f, std::ios::binary), b(dir + "-j1/" + f, std::ios::binary);
        std::stringstream sa, sb;
        sa << a.rdbuf();
        sb << b.rdbuf();
        CHECK(!sa.str().empty() && sa.str() == sb.str(), "%s differs between -j 3 and -j 1", f);
    }

    // Errors: file:line and exit 1; usage errors exit 2.
    std::ofstream(g_out + "/bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
    rc = run(g_tool + " " + g_out + "/bad.obj -o " + dir + " -q", out);
    CHECK(rc == 1 && out.find("bad.obj:3: vertex index 9 out of range") != std::string::npos, "bad OBJ: %d %s", rc,
          out.c_str());
    std::ofstream(g_out + "/bad.lights") << "point 0 0 0\nlamp\n";
    rc = run(g_tool + " " + g_data + "/cube.obj -l " + g_out + "/bad.lights -o " + dir + " -q", out);
    CHECK(rc == 1 && out.find("bad.lights:2: unknown statement") != std::string::npos, "bad lights: %d %s", rc,
          out.c_str());
    rc = run(g_tool + " " + g_data + "/cube.obj -o " + dir + "-usage --atlas 3", out);
    CHECK(rc == 2, "bad atlas exit %d", rc);
    rc = run(g_tool + " " + g_out + "/missing.obj -q", out);
    CHECK(rc == 1 && out.find("missing.obj: cannot open") != std::string::npos, "missing file: %s", out.c_str());
    // A chart larger than the page is scaled down, with a warning.
    rc = run(g_tool + " " + g_data + "/plane_split.obj -o " + dir + " -t 100 --atlas 64 --no-pass", out);
    CHECK(rc == 0 && out.find("does not fit a 64x64 page") != std::string::npos, "big chart: %s", out.c_str());

    // Issue 19.  A directory as the mesh or the lights file says so.
    rc = run(g_tool + " " + g_data + " -q", out);
    CHECK(rc == 1 && out.find(g_data + ": is a directory") != std::string::npos, "directory mesh: %d %s", rc,
          out.c_str());
    rc = run(g_tool + " " + g_data + "/cube.obj -l " + g_data + " -o " + dir + " -q", out);
    CHECK(rc == 1 && out.find("is a directory, not a lights file") != std::string::npos, "directory lights: %s",
          out.c_str());
    // Every run ends with the atlas summary.
    rc = run(g_tool + " " + g_data + "/room.obj -l " + g_data + "/room.lights -o " + dir + " --no-pass", out);
    CHECK(rc == 0 && out.find("atlas: 15 charts") != std::string::npos && out.find("utilisation ") != std::string::npos,
          "summary: %s", out.c_str());
    // The new options' bad values are usage errors.
    for (const char *bad : {"--chart-angle 91", "--bounces 17", "--bounce-samples 0", "--gamma 0", "--gamma rgb",
                            "--weld -1"}) {
        // (into the test's directory, should one ever be accepted)
        rc = run(g_tool + " " + g_data + "/cube.obj -o " + dir + "-usage " + bad, out);
        CHECK(rc == 2, "%s: exit %d", bad, rc);
    }
    // NAME.lm.obj loads in assimp (Debian's assimp-utils): the light-map UVs ride in
    // comments, which it skips (the bare `fl` lines were read as faces: "OBJ: Invalid
    // face index").
    rc = run("assimp info " + dir + "/room.lm.obj", out);
    CHECK(rc == 0 && out.find("Faces:              36") != std::string::npos, "assimp info room.lm.obj: %d %s", rc,
          out.c_str());
    rc = run("assimp export " + dir + "/room.lm.obj " + dir + "/room.assimp.obj", out);
    CHECK(rc == 0, "assimp export room.lm.obj: %d %s", rc, out.c_str());
    // Start-up: the builder links no OpenImageIO (its 260 libraries cost every run about
    // 0.6 s and 130 MB before main); the figure is printed, not asserted.
    rc = run("ldd " + g_tool, out);
    CHECK(rc == 0 && out.find("libOpenImageIO") == std::string::npos && out.find("libpng") != std::string::npos,
          "fixel-lightmap links: %s", out.c_str());
    Clock::time_point t0 = Clock::now();
    rc = run(g_tool + " --help", out);
    std::printf("  cli: --help in %.3f s\n", since(t0));
    CHECK(rc == 0 && out.find("--bounces N") != std::string::npos, "--help: %s", out.c_str());
}

// ---- spot lights, emissive faces, bounces, tone curves, smoothing groups (issue 19) ----

// Every floor texel whose centre is on the 8 x 8 floor of floor_scene: fn(world point,
// irradiance).
void each_floor_texel(const Mesh &m, const Result &r, const std::function<void(Vec3, Vec3)> &fn) {
    const Chart &c = r.charts[size_t(r.face_chart[0])];
    const Page &pg = r.pages[size_t(c.page)];
    for (int y = c.y; y < c.y + placed_h(c); y++)
        for (int x = c.x; x < c.x + placed_w(c); x++) {
            size_t i = size_t(y) * size_t(pg.w) + size_t(x);
            Vec3 p = texel_world(c, x + 0.5, y + 0.5, m);
            if (pg.state[i] != 1 || std::fabs(p.x) > 4 || std::fabs(p.z) > 4) continue;
            fn(p, Vec3{pg.texel[i * 4], pg.texel[i * 4 + 1], pg.texel[i * 4 + 2]});
        }
}

void test_spot() {
    // GL's spot over the floor: I cos(theta) cos(angle)^e inside the 30-degree cone, 0 outside.
    Mesh m = parse(floor_scene(4, false, 0, 0));
    Scene sc;
    std::string err;
    CHECK(parse_lights("spot.lights", "spot 0.5 2 0.25 0.2 -1 0.1 cutoff=30 exponent=3 intensity=2\n", sc, err), "%s",
          err.c_str());
    CHECK(sc.lights.size() == 1 && sc.lights[0].kind == Light::Spot && sc.lights[0].cutoff == 30 &&
              sc.lights[0].exponent == 3,
          "spot parsed");
    Options o = small_options();
    o.chart.texels_per_unit = 4;
    Result r;
    if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err)) return;
    const Light &L = sc.lights[0];
    double max_rel = 0;
    size_t inside = 0, outside = 0, wrong = 0;
    each_floor_texel(m, r, [&](Vec3 p, Vec3 e) {
        Vec3 lv = L.position - p;
        double d = length(lv), c = -dot(lv * (1 / d), L.direction);
        double angle = std::acos(std::min(1.0, c)) * 180 / 3.14159265358979;
        if (std::fabs(angle - 30) < 0.01) return;  // on the cone's edge: either
        if (angle > 30) {
            outside++;
            if (e.x != 0) wrong++;
            return;
        }
        inside++;
        double want = L.intensity * (lv.y / d) * std::pow(c, L.exponent);
        max_rel = std::max(max_rel, std::fabs(e.x - want) / want);
    });
    std::printf("  spot: %zu texels in the cone (relative error %.2g), %zu outside (%zu lit)\n", inside, max_rel,
                outside, wrong);
    CHECK(inside > 50 && outside > 500 && wrong == 0 && max_rel < 1e-5, "spot: %zu in, %zu out, %zu wrong, %g", inside,
          outside, wrong, max_rel);
}

void test_emissive() {
    // A 0.2 x 0.2 emissive square 2 above the floor, facing down: E = L A cos cos / r^2
    // for a source this small (within (0.1 / 2)^2 of the exact integral), with L = Ke x
    // intensity / pi; its own texels hold Ke x intensity.
    std::string text = floor_scene(4, false, 0, 0) +
                       "v -0.1 2 -0.1\nv -0.1 2 0.1\nv 0.1 2 0.1\nv 0.1 2 -0.1\ng lamp\nusemtl lamp\nf 5 8 7 6\n";
    Mesh m = parse(text);
    Scene sc;
    std::string err;
    CHECK(parse_lights("e.lights", "emissive intensity=3 samples=64\n", sc, err), "%s", err.c_str());
    std::vector<Material> mats(1);
    mats[0].name = "lamp";
    mats[0].ke = Vec3{1, 0.5, 0.25};
    Options o = small_options();
    o.chart.texels_per_unit = 4;
    Result r;
    if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err, &mats)) return;
    CHECK(r.stats.emissive_faces == 1, "emissive faces %llu", (unsigned long long)r.stats.emissive_faces);
    double max_rel = 0;
    size_t n = 0;
    const double A = 0.04, Lr = 3 * 1 / 3.14159265358979;
    each_floor_texel(m, r, [&](Vec3 p, Vec3 e) {
        Vec3 to = Vec3{0, 2, 0} - p;
        double d = length(to), c = to.y / d;
        if (d > 3) return;  // far texels: the relative error of the small-source formula
        double want = Lr * A * c * c / (d * d);
        max_rel = std::max(max_rel, std::fabs(e.x - want) / want);
        CHECK(std::fabs(e.y / e.x - 0.5) < 1e-5, "emission colour %g", e.y / e.x);
        n++;
    });
    std::printf("  emissive: %zu floor texels against L A cos^2 / r^2: relative error %.2g\n", n, max_rel);
    CHECK(n > 100 && max_rel < 0.01, "emissive square: %zu texels, relative error %g", n, max_rel);
    // The lamp's own texels: its emission (it receives nothing: the floor is black).
    const Chart &lc = r.charts[size_t(r.face_chart[1])];
    const Page &lp = r.pages[size_t(lc.page)];
    size_t i = size_t(lc.y + 1) * size_t(lp.w) + size_t(lc.x + 1);
    CHECK(std::fabs(lp.texel[i * 4] - 3) < 1e-6 && std::fabs(lp.texel[i * 4 + 2] - 0.75) < 1e-6, "lamp texel %g %g",
          lp.texel[i * 4], lp.texel[i * 4 + 2]);
}

// A closed box of albedo rho, faces inward, lit by an ambient term a alone: every gather
// ray meets a wall holding what the previous bounce left, so bounce k adds rho^k a exactly.
void test_bounce() {
    const double a = 0.2, rho = 0.5;
    std::string box = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nusemtl grey\n"
                      "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\nf 2 6 7 3\n";
    Mesh m = parse(box);
    Scene sc;
    std::string err;
    CHECK(parse_lights("b.lights", "ambient 0.2 0.2 0.2\n", sc, err), "%s", err.c_str());
    std::vector<Material> mats(1);
    mats[0].name = "grey";
    mats[0].kd = Vec3{rho, rho, rho};
    for (int bounces : {0, 1, 2}) {
        Options o = small_options();
        o.chart.texels_per_unit = 8;
        o.bake.bounces = bounces;
        o.bake.bounce_samples = 16;
        Result r;
        if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err, &mats)) return;
        double want = a * (bounces == 0 ? 1 : bounces == 1 ? 1 + rho : 1 + rho + rho * rho), worst = 0;
        size_t n = 0;
        for (const Page &pg : r.pages)
            for (size_t i = 0; i < pg.state.size(); i++)
                if (pg.state[i] == 1) worst = std::max(worst, std::fabs(pg.texel[i * 4] - want)), n++;
        std::printf("  bounce: %d bounce%s in a closed box: %zu texels at %.6g, largest error %.2g\n", bounces,
                    bounces == 1 ? "" : "s", n, want, worst);
        CHECK(n > 0 && worst < 1e-4, "%d bounces: error %g", bounces, worst);
    }
    // The Cornell box: the ceiling faces away from the light and is black without
    // bounces; with one, the walls' colours bleed onto the white floor beside them (the
    // light the bounce adds there is red by the red wall, green by the green one).
    Mesh cb = load("cornell.obj");
    std::vector<Material> cm;
    std::vector<std::string> warnings;
    read_materials(cb, cm, warnings);
    CHECK(warnings.empty() && cm.size() == 4, "cornell.mtl: %zu materials", cm.size());
    CHECK(read_lights(g_data + "/cornell.lights", sc, err), "%s", err.c_str());
    Options o = small_options();
    o.chart.texels_per_unit = 0.05;
    o.bake.bounce_samples = 256;
    o.bake.samples = 8;
    Result direct, bounced;
    if (!layout_ok(cb, o, direct) || !bake(cb, sc, o, direct, err, &cm)) return;
    o.bake.bounces = 1;
    if (!layout_ok(cb, o, bounced) || !bake(cb, sc, o, bounced, err, &cm)) return;
    auto at = [&](const Result &r, uint32_t face, Vec3 p) {
        int page, x, y;
        texel_of(cb, r, face, p, page, x, y);
        const Page &pg = r.pages[size_t(page)];
        const float *t = &pg.texel[(size_t(y) * size_t(pg.w) + size_t(x)) * 4];
        return Vec3{t[0], t[1], t[2]};
    };
    // faces: 0 floor, 2 ceiling, 4 right (green, x = 0), 5 left (red, x = 556)
    Vec3 ceiling0 = at(direct, 2, {278, 548.8, 100}), ceiling1 = at(bounced, 2, {278, 548.8, 100});
    Vec3 red_side{520, 0, 100}, green_side{30, 0, 450};
    Vec3 by_red = at(bounced, 0, red_side) - at(direct, 0, red_side);
    Vec3 by_green = at(bounced, 0, green_side) - at(direct, 0, green_side);
    std::printf("  bounce: Cornell box ceiling %.3f without bounces, %.3f with one; bounced light on the floor "
                "by the red wall r/g %.2f, by the green wall g/r %.2f\n",
                ceiling0.x, ceiling1.x, by_red.x / by_red.y, by_green.y / by_green.x);
    CHECK(ceiling0.x == 0 && ceiling1.x > 0.02, "ceiling %g -> %g", ceiling0.x, ceiling1.x);
    // 256 gather rays: the noise of one texel is a few percent, under the margins (measured
    // r/g 3.98, g/r 1.21: the green wall's reflectance is the less saturated, and the white
    // walls bounce grey light too; with 32 rays g/r read 1.14 to 1.34 as the texel moved).
    CHECK(by_red.x > 2 * by_red.y && by_green.y > 1.1 * by_green.x, "colour bleeding: %g %g / %g %g", by_red.x,
          by_red.y, by_green.y, by_green.x);
}

void test_tone() {
    Page p;
    p.w = 3;
    p.h = 1;
    p.texel = {0.5f, 0.5f, 0.5f, 0, 0.001f, 0.001f, 0.001f, 0, 2, 2, 2, 0};
    ToneCurve srgb, g22;
    srgb.srgb = true;
    g22.gamma = 2.2;
    std::vector<uint8_t> lin = encode_lightmap(p, 1), s = encode_lightmap(p, 1, srgb), g = encode_lightmap(p, 1, g22);
    // 0.5: linear 128, sRGB 1.055 0.5^(1/2.4) - 0.055 = 0.7354 -> 188, 0.5^(1/2.2) = 0.7297 -> 186;
    // 0.001 on the sRGB curve's linear toe: 12.92 x 0.001 -> 3; 2 clamps to 255
    CHECK(lin[0] == 128 && s[0] == 188 && g[0] == 186, "0.5: %d %d %d", lin[0], s[0], g[0]);
    CHECK(s[4] == 3 && lin[4] == 0 && s[8] == 255 && g[8] == 255, "toe %d, clamp %d %d", s[4], s[8], g[8]);
    std::vector<uint8_t> over = encode_lightmap(p, 2, srgb);
    CHECK(over[8] == 255 && over[0] == s[4 * 0] - (s[0] - over[0]) && over[0] < s[0], "overbright then curve");
}

void test_smoothing() {
    // Two quads folded by 90 degrees along x = 1: in smoothing group 1 the corners on the
    // fold share the mean normal (45 degrees); with s off they have none (flat).
    std::string fold = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv 1 -1 0\nv 1 -1 -1\n";
    for (bool smooth : {true, false}) {
        Mesh m = parse(fold + (smooth ? "s 1\n" : "s off\n") + "f 1 2 3 4\nf 2 5 6 3\n");
        Result r;
        if (!layout_ok(m, small_options(), r)) return;
        Vec3 on_fold = r.geo.corner_normal[1], off_fold = r.geo.corner_normal[0];
        if (smooth) {
            CHECK(std::fabs(on_fold.x - std::sqrt(0.5)) < 1e-12 && std::fabs(on_fold.y - std::sqrt(0.5)) < 1e-12 &&
                      std::fabs(off_fold.y - 1) < 1e-12,
                  "smoothing group normals (%g %g %g), (%g %g %g)", on_fold.x, on_fold.y, on_fold.z, off_fold.x,
                  off_fold.y, off_fold.z);
        } else {
            CHECK(length(on_fold) == 0 && length(off_fold) == 0, "s off: no corner normals");
        }
    }
}

// ---- base textures: PNG, JPEG, TGA, and the albedo of the bounces (issue 19) ----------

// A JPEG of an RGBA image (alpha dropped), through libjpeg at the given quality.
std::vector<uint8_t> encode_jpeg(int w, int h, const std::vector<uint8_t> &rgba, int quality) {
    jpeg_compress_struct ci;
    jpeg_error_mgr je;
    ci.err = jpeg_std_error(&je);
    jpeg_create_compress(&ci);
    unsigned char *buf = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&ci, &buf, &size);
    ci.image_width = JDIMENSION(w), ci.image_height = JDIMENSION(h), ci.input_components = 3;
    ci.in_color_space = JCS_RGB;
    jpeg_set_defaults(&ci);
    jpeg_set_quality(&ci, quality, TRUE);
    for (int c = 0; c < 3; c++) ci.comp_info[c].h_samp_factor = ci.comp_info[c].v_samp_factor = 1;  // no chroma subsampling
    jpeg_start_compress(&ci, TRUE);
    std::vector<uint8_t> row(size_t(w) * 3);
    while (ci.next_scanline < ci.image_height) {
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) row[size_t(x) * 3 + size_t(c)] = rgba[(size_t(ci.next_scanline) * size_t(w) + size_t(x)) * 4 + size_t(c)];
        JSAMPROW r[1] = {row.data()};
        jpeg_write_scanlines(&ci, r, 1);
    }
    jpeg_finish_compress(&ci);
    std::vector<uint8_t> out(buf, buf + size);
    jpeg_destroy_compress(&ci);
    std::free(buf);
    return out;
}

// A TGA of an RGBA image written as the format says, independently of the reader: type
// 2/3/10/11 or 1 (with a colour map of the image's distinct colours), `bits` a pixel,
// rows from the top or the bottom; runs of equal pixels for the RLE types.
std::vector<uint8_t> encode_tga(int w, int h, const std::vector<uint8_t> &rgba, int type, int bits, bool top) {
    std::vector<uint8_t> out(18, 0), map;
    std::vector<uint32_t> colours;
    auto px = [&](size_t i) { return uint32_t(rgba[i * 4]) | uint32_t(rgba[i * 4 + 1]) << 8 | uint32_t(rgba[i * 4 + 2]) << 16 | uint32_t(rgba[i * 4 + 3]) << 24; };
    out[0] = 3;  // an image id, skipped by readers
    out[2] = uint8_t(type);
    out[12] = uint8_t(w), out[13] = uint8_t(w >> 8), out[14] = uint8_t(h), out[15] = uint8_t(h >> 8);
    out[16] = uint8_t((type & 7) == 1 ? 8 : bits);
    out[17] = uint8_t((top ? 0x20 : 0) | (bits == 32 ? 8 : bits == 16 ? 1 : 0));
    if ((type & 7) == 1) {
        for (size_t i = 0; i < size_t(w) * size_t(h); i++)
            if (std::find(colours.begin(), colours.end(), px(i)) == colours.end()) colours.push_back(px(i));
        out[1] = 1, out[5] = uint8_t(colours.size()), out[7] = uint8_t(bits);
    }
    out.insert(out.end(), {'i', 'd', '!'});
    auto put = [&](std::vector<uint8_t> &o, uint32_t c, int b) {
        uint8_t r = uint8_t(c), g = uint8_t(c >> 8), bl = uint8_t(c >> 16), a = uint8_t(c >> 24);
        if (b == 8) o.push_back(r);
        else if (b == 16) {
            uint32_t v = uint32_t(r >> 3) << 10 | uint32_t(g >> 3) << 5 | uint32_t(bl >> 3) | (a >= 128 ? 0x8000u : 0);
            o.push_back(uint8_t(v)), o.push_back(uint8_t(v >> 8));
        } else {
            o.push_back(bl), o.push_back(g), o.push_back(r);
            if (b == 32) o.push_back(a);
        }
    };
    for (uint32_t c : colours) put(out, c, bits);
    std::vector<uint32_t> seq;
    for (int fy = 0; fy < h; fy++) {
        int y = top ? fy : h - 1 - fy;
        for (int x = 0; x < w; x++) {
            uint32_t c = px(size_t(y) * size_t(w) + size_t(x));
            if ((type & 7) == 1) c = uint32_t(std::find(colours.begin(), colours.end(), c) - colours.begin());
            seq.push_back(c);
        }
    }
    int pb = (type & 7) == 1 ? 8 : bits;
    for (size_t i = 0; i < seq.size();) {
        if (!(type & 8)) {
            put(out, seq[i++], pb);
            continue;
        }
        size_t n = 1;
        while (i + n < seq.size() && n < 128 && seq[i + n] == seq[i]) n++;
        if (n > 1) {
            out.push_back(uint8_t(0x80 | (n - 1)));
            put(out, seq[i], pb);
        } else {
            n = 1;
            while (i + n < seq.size() && n < 128 && seq[i + n] != seq[i + n - 1]) n++;
            out.push_back(uint8_t(n - 1));
            for (size_t k = 0; k < n; k++) put(out, seq[i + k], pb);
        }
        i += n;
    }
    return out;
}

void test_textures() {
    // 5 x 3 with runs and a distinct colour a column, alpha 255 (grey variants: r = g = b).
    const int W = 5, H = 3;
    std::vector<uint8_t> img, grey;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t r = uint8_t(y == 1 ? 200 : 40 * x), g = uint8_t(255 - 50 * y), b = uint8_t(x < 3 ? 16 : 248);
            img.insert(img.end(), {r, g, b, 255});
            grey.insert(grey.end(), {r, r, r, 255});
        }
    auto decoded = [&](const std::string &name, const std::vector<uint8_t> &bytes, const std::vector<uint8_t> &want,
                       int tol) {
        int w = 0, h = 0;
        std::vector<uint8_t> got;
        std::string err;
        if (!decode_image(name, bytes, 2048, w, h, got, err)) {
            CHECK(false, "%s: %s", name.c_str(), err.c_str());
            return;
        }
        int worst = 0;
        for (size_t i = 0; i < want.size() && got.size() == want.size(); i++) worst = std::max(worst, std::abs(int(got[i]) - int(want[i])));
        CHECK(w == W && h == H && got.size() == want.size() && worst <= tol, "%s: %dx%d, largest difference %d", name.c_str(),
              w, h, worst);
    };
    std::vector<uint8_t> png;
    std::string err;
    CHECK(encode_png("t.png", W, H, img, png, err), "%s", err.c_str());
    decoded("t.png", png, img, 0);
    // JPEG at quality 100 without chroma subsampling: within a few steps.
    decoded("t.jpg", encode_jpeg(W, H, img, 100), img, 4);
    for (bool top : {false, true}) {
        decoded("t2-24.tga", encode_tga(W, H, img, 2, 24, top), img, 0);
        decoded("t2-32.tga", encode_tga(W, H, img, 2, 32, top), img, 0);
        decoded("t10-24.tga", encode_tga(W, H, img, 10, 24, top), img, 0);
        decoded("t10-32.tga", encode_tga(W, H, img, 10, 32, top), img, 0);
        decoded("t3.tga", encode_tga(W, H, grey, 3, 8, top), grey, 0);
        decoded("t11.tga", encode_tga(W, H, grey, 11, 8, top), grey, 0);
        decoded("t1.tga", encode_tga(W, H, img, 1, 24, top), img, 0);
        decoded("t9.tga", encode_tga(W, H, img, 9, 32, top), img, 0);
        // 5 bits a channel (the writer truncates): within a step of 255/31
        decoded("t2-16.tga", encode_tga(W, H, img, 2, 16, top), img, 8);
    }
    // A JPEG of a large smooth image is close, not exact.
    {
        std::vector<uint8_t> big;
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) big.insert(big.end(), {uint8_t(x * 4), uint8_t(y * 4), 128, 255});
        int w, h;
        std::vector<uint8_t> got;
        CHECK(decode_image("big.jpg", encode_jpeg(64, 64, big, 95), 2048, w, h, got, err) && w == 64 && h == 64, "%s",
              err.c_str());
        double sum = 0;
        for (size_t i = 0; i < got.size() && got.size() == big.size(); i++) sum += std::abs(int(got[i]) - int(big[i]));
        CHECK(got.size() == big.size() && sum / double(big.size()) < 2, "big.jpg: mean difference %g", sum / double(big.size()));
    }
    // Errors: named, and the outputs left as they were.
    auto refused = [&](const std::string &name, const std::vector<uint8_t> &bytes, int max_side, const char *want) {
        int w = 7, h = 9;
        std::vector<uint8_t> got(3, 1);
        std::string e;
        bool ok = decode_image(name, bytes, max_side, w, h, got, e);
        CHECK(!ok && e.find(name + ": ") == 0 && e.find(want) != std::string::npos && w == 7 && h == 9 && got.size() == 3,
              "%s: ok %d, \"%s\" (want \"%s\")", name.c_str(), ok, e.c_str(), want);
    };
    std::vector<uint8_t> tga = encode_tga(W, H, img, 2, 24, false), rle = encode_tga(W, H, img, 10, 32, true);
    refused("cut.tga", std::vector<uint8_t>(tga.begin(), tga.end() - 1), 2048, "truncated");
    refused("cutrle.tga", std::vector<uint8_t>(rle.begin(), rle.end() - 3), 2048, "truncated");
    refused("short.tga", std::vector<uint8_t>(tga.begin(), tga.begin() + 10), 2048, "not a PNG, JPEG or TGA");
    std::vector<uint8_t> odd = tga;
    odd[16] = 12;  // 12 bits a pixel
    refused("odd.tga", odd, 2048, "type 2 with 12 bits");
    refused("big.tga", tga, 4, "larger than 4 on a side");
    std::vector<uint8_t> mapped = encode_tga(W, H, img, 1, 24, false);
    mapped[mapped.size() - 1] = 200;  // an index past the map
    refused("index.tga", mapped, 2048, "outside its colour map");
    std::vector<uint8_t> jpg = encode_jpeg(W, H, img, 90);
    refused("cut.jpg", std::vector<uint8_t>(jpg.begin(), jpg.begin() + 20), 2048, "JPEG decoding failed");
    refused("cut.png", std::vector<uint8_t>(png.begin(), png.begin() + 30), 2048, "PNG");
    refused("text.txt", std::vector<uint8_t>{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n', 0, 0, 0, 0, 0, 0, 0}, 2048,
            "not a PNG, JPEG or TGA");
    {
        int w = 7, h = 9;
        std::vector<uint8_t> got;
        std::string e;
        CHECK(!read_image(g_out + "/no-such.tga", 2048, w, h, got, e) && e.find("cannot be opened") != std::string::npos,
              "missing file: %s", e.c_str());
        CHECK(!read_image(g_out, 2048, w, h, got, e) && e.find("is a directory") != std::string::npos && w == 7,
              "directory: %s", e.c_str());
    }

    // read_materials loads map_Kd from every format, relative to the .mtl.
    std::string dir = g_out + "/textures";
    std::string mk = "mkdir -p " + dir + "/tex";
    CHECK(std::system(mk.c_str()) == 0, "%s", mk.c_str());
    auto write = [&](const std::string &path, const std::vector<uint8_t> &bytes) {
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
    };
    write(dir + "/tex/a.png", png);
    write(dir + "/tex/b.jpg", encode_jpeg(W, H, img, 100));
    write(dir + "/tex/c.tga", encode_tga(W, H, img, 10, 24, false));
    write(dir + "/tex/bad.tga", std::vector<uint8_t>(tga.begin(), tga.end() - 1));
    std::ofstream(dir + "/t.mtl") << "newmtl a\nmap_Kd tex/a.png\nnewmtl b\nmap_Kd -s 1 1 1 tex/b.jpg\nnewmtl c\n"
                                     "map_Kd tex/c.tga\nnewmtl bad\nKd 0.5 0.5 0.5\nmap_Kd tex/bad.tga\n";
    Mesh mm;
    mm.path = dir + "/t.obj";
    mm.mtllibs = {"t.mtl"};
    std::vector<Material> mats;
    std::vector<std::string> warnings;
    read_materials(mm, mats, warnings);
    CHECK(mats.size() == 4 && mats[0].tex_w == W && mats[1].tex_h == H && mats[2].tex == img && mats[3].tex.empty(),
          "materials %zu, textures %d wide, %d high", mats.size(), mats.empty() ? 0 : mats[0].tex_w,
          mats.size() > 1 ? mats[1].tex_h : 0);
    CHECK(warnings.size() == 1 && warnings[0].find("bad.tga: TGA truncated") != std::string::npos &&
              warnings[0].find("reflects its Kd alone") != std::string::npos,
          "warnings: %s", warnings.empty() ? "none" : warnings[0].c_str());
    std::printf("  textures: PNG, JPEG, TGA types 1 2 3 9 10 11 both origins read; %zu materials, warning: %s\n",
                mats.size(), warnings.empty() ? "none" : warnings[0].c_str());

    // The bounces reflect Kd x the texture: a closed box of Kd (0.5, 1, 1) and a texture
    // of (255, 128, 0), lit by ambient 0.2, reflects (0.5, 128/255, 0) of what it receives.
    std::string box = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl tex\n"
                      "f 1/1 2/2 3/3 4/4\nf 5/1 8/2 7/3 6/4\nf 1/1 5/2 6/3 2/4\nf 4/1 3/2 7/3 8/4\nf 1/1 4/2 8/3 5/4\n"
                      "f 2/1 6/2 7/3 3/4\n";
    Mesh m = parse(box);
    Scene sc;
    CHECK(parse_lights("b.lights", "ambient 0.2 0.2 0.2\n", sc, err), "%s", err.c_str());
    std::vector<Material> tm(1);
    tm[0].name = "tex";
    tm[0].kd = Vec3{0.5, 1, 1};
    tm[0].tex_w = 3, tm[0].tex_h = 2;
    for (int i = 0; i < 6; i++) tm[0].tex.insert(tm[0].tex.end(), {255, 128, 0, 255});
    const Vec3 rho{0.5, 128.0 / 255.0, 0};
    for (int bounces : {1, 2}) {
        Options o = small_options();
        o.chart.texels_per_unit = 8;
        o.bake.bounces = bounces;
        o.bake.bounce_samples = 16;
        Result r;
        if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err, &tm)) return;
        double worst = 0;
        size_t n = 0;
        for (const Page &pg : r.pages)
            for (size_t i = 0; i < pg.state.size(); i++) {
                if (pg.state[i] != 1) continue;
                for (int k = 0; k < 3; k++) {
                    double want = 0.2 * (1 + rho[k] + (bounces == 2 ? rho[k] * rho[k] : 0));
                    worst = std::max(worst, std::fabs(pg.texel[i * 4 + size_t(k)] - want));
                }
                n++;
            }
        std::printf("  textures: %d bounce%s in a textured box: %zu texels, largest error %.2g\n", bounces,
                    bounces == 1 ? "" : "s", n, worst);
        CHECK(n > 0 && worst < 1e-4, "textured box, %d bounces: error %g", bounces, worst);
    }

    // Through the command line: the box with its texture as a TGA (and a JPEG of the same
    // colour for the pass file's second material), baked with a bounce: the pass file
    // inlines both textures, nothing is drawn untextured, and the box's texels are less blue
    // than green (Kd alone would add as much blue as green; the triangle outside the box,
    // lit by the ambient alone, is grey).
    if (g_tool.empty()) return;
    std::vector<uint8_t> orange;
    for (int i = 0; i < 6; i++) orange.insert(orange.end(), {255, 128, 0, 255});
    write(dir + "/tex/orange.tga", encode_tga(3, 2, orange, 2, 24, false));
    write(dir + "/tex/orange.jpg", encode_jpeg(3, 2, orange, 100));
    std::ofstream(dir + "/box.mtl") << "newmtl tex\nKd 0.5 1 1\nmap_Kd tex/orange.tga\nnewmtl jpeg\nmap_Kd tex/orange.jpg\n";
    std::ofstream(dir + "/box.obj") << "mtllib box.mtl\n" << box << "usemtl jpeg\nv 2 0 0\nv 3 0 0\nv 3 1 0\nf 9/1 10/2 11/3\n";
    std::ofstream(dir + "/box.lights") << "ambient 0.2 0.2 0.2\n";
    std::string out;
    int rc = run(g_tool + " " + dir + "/box.obj -l " + dir + "/box.lights -o " + dir + "/box -t 8 --bounces 1 "
                 "--bounce-samples 16",
                 out);
    CHECK(rc == 0 && out.find("untextured") == std::string::npos && out.find("warning") == std::string::npos,
          "textured box bake exit %d: %s", rc, out.c_str());
    std::ifstream ps(dir + "/box/box.pass");
    std::stringstream pss;
    pss << ps.rdbuf();
    for (const char *want : {"texture mat0 rgba8888 3 2\ntexels ff8000ff ff8000ff", "texture mat1 rgba8888 3 2\ntexels ",
                             "bind_texture mat0", "bind_texture mat1"})
        CHECK(pss.str().find(want) != std::string::npos, "box.pass lacks '%s'", want);
    int w = 0, h = 0;
    std::vector<uint8_t> lm;
    CHECK(img::read_rgba8(dir + "/box/box.lm0.png", w, h, lm, err), "box light map: %s", err.c_str());
    size_t bluer = 0, lit = 0;
    for (size_t i = 0; i + 3 < lm.size(); i += 4) {
        if (lm[i] == 0) continue;  // empty page area
        lit++;
        if (lm[i + 2] >= lm[i + 1]) bluer++;
    }
    std::printf("  textures: the textured box through the command line: %zu lit texels, %zu with blue >= green\n", lit,
                bluer);
    CHECK(lit > 0 && bluer * 4 < lit, "textured box: %zu of %zu texels no less blue than green", bluer, lit);
}

// ---- curved meshes (issue 19) ----------------------------------------------------------

// Bilinear sample of a page's irradiance at page coordinates (texel centres at +0.5), as
// GL_LINEAR reads it: the four texels around, clamped to the page.
Vec3 bilinear(const Page &pg, Vec2 q) {
    double fx = q.x - 0.5, fy = q.y - 0.5;
    int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    double ax = fx - x0, ay = fy - y0;
    Vec3 out{};
    for (int k = 0; k < 4; k++) {
        int x = std::min(std::max(x0 + (k & 1), 0), pg.w - 1), y = std::min(std::max(y0 + (k >> 1), 0), pg.h - 1);
        double w = ((k & 1) ? ax : 1 - ax) * ((k >> 1) ? ay : 1 - ay);
        const float *t = &pg.texel[(size_t(y) * size_t(pg.w) + size_t(x)) * 4];
        out = out + Vec3{t[0], t[1], t[2]} * w;
    }
    return out;
}

struct Seams {
    size_t edges = 0;   // edges between faces of different charts
    double max = 0, mean = 0, p99 = 0;  // in 8-bit steps of the light map (overbright 1)
};

// Facet seams: along every edge where two charts meet, the light map as each side's
// bilinear filter reads it at 1/4, 1/2 and 3/4 of the edge.  What a render shows there.
Seams seams(const Mesh &m, const Result &r) {
    std::map<std::pair<int32_t, int32_t>, std::vector<uint32_t>> edge_faces;
    for (size_t f = 0; f < m.faces.size(); f++) {
        if (r.face_chart[f] < 0) continue;
        const Face &fc = m.faces[f];
        for (uint32_t k = 0; k < fc.count; k++) {
            int32_t a = r.geo.weld[size_t(m.corners[fc.first + k].v)];
            int32_t b = r.geo.weld[size_t(m.corners[fc.first + (k + 1) % fc.count].v)];
            edge_faces[{std::min(a, b), std::max(a, b)}].push_back(uint32_t(f));
        }
    }
    Seams s;
    double sum = 0;
    size_t samples = 0;
    std::vector<double> all;
    for (const auto &e : edge_faces) {
        if (e.second.size() != 2) continue;
        uint32_t f1 = e.second[0], f2 = e.second[1];
        const Chart &c1 = r.charts[size_t(r.face_chart[f1])], &c2 = r.charts[size_t(r.face_chart[f2])];
        if (&c1 == &c2) continue;
        s.edges++;
        Vec3 A = m.positions[size_t(e.first.first)], B = m.positions[size_t(e.first.second)];
        for (double t : {0.25, 0.5, 0.75}) {
            Vec3 P = A + (B - A) * t;
            Vec3 e1 = bilinear(r.pages[size_t(c1.page)], chart_to_page(c1, chart_local(c1, f1, P)));
            Vec3 e2 = bilinear(r.pages[size_t(c2.page)], chart_to_page(c2, chart_local(c2, f2, P)));
            double d = 255 * std::max({std::fabs(e1.x - e2.x), std::fabs(e1.y - e2.y), std::fabs(e1.z - e2.z)});
            s.max = std::max(s.max, d);
            all.push_back(d);
            sum += d;
            samples++;
        }
    }
    s.mean = samples ? sum / double(samples) : 0;
    std::sort(all.begin(), all.end());
    if (!all.empty()) s.p99 = all[all.size() * 99 / 100];
    return s;
}

// Two triangles of one chart covering the same point of its rectangle (a fold): tested at
// 4 x 4 points a texel.
size_t chart_overlaps(const Mesh &m, const Result &r) {
    size_t bad = 0;
    for (const Chart &c : r.charts) {
        const int W = placed_w(c) * 4, H = placed_h(c) * 4;
        std::vector<int32_t> owner(size_t(W) * size_t(H), -1);
        for (uint32_t f : c.faces)
            for (uint32_t ti = r.geo.face_tri_first[f]; ti < r.geo.face_tri_first[f] + r.geo.face_tri_count[f]; ti++) {
                Vec2 q[3];
                for (int k = 0; k < 3; k++) {
                    Vec2 p = chart_to_page(c, chart_local(c, f, m.positions[size_t(m.corners[r.geo.tris[ti].c[k]].v)]));
                    q[k] = Vec2{(p.x - c.x) * 4, (p.y - c.y) * 4};
                }
                double a2 = cross(q[1] - q[0], q[2] - q[0]), sg = a2 > 0 ? 1 : -1;
                for (int y = 0; y < H; y++)
                    for (int x = 0; x < W; x++) {
                        Vec2 p{x + 0.5, y + 0.5};
                        if (sg * cross(q[1] - q[0], p - q[0]) <= 1e-9 || sg * cross(q[2] - q[1], p - q[1]) <= 1e-9 ||
                            sg * cross(q[0] - q[2], p - q[2]) <= 1e-9)
                            continue;
                        int32_t &o = owner[size_t(y) * size_t(W) + size_t(x)];
                        if (o >= 0 && o != int32_t(f)) bad++;
                        o = int32_t(f);
                    }
            }
    }
    return bad;
}

void test_curved() {
    Mesh m = parse(meshes::teapot());
    Scene sc;
    std::string err;
    CHECK(read_lights(g_data + "/teapot.lights", sc, err), "%s", err.c_str());
    // Welding is not the coplanarity distance (the issue: at 0.02 most faces went).
    for (double d : {0.005, 0.02}) {
        Options o = small_options();
        o.chart.distance = d;
        Result r;
        if (layout_ok(m, o, r))
            CHECK(r.geo.degenerate_count == 0, "teapot, --distance %g: %u of %zu faces degenerate", d,
                  r.geo.degenerate_count, m.faces.size());
    }
    // The seed's charts against curved (unfolded, conformal) ones at the issue's density,
    // 16 texels a unit: a texel or two a face side.
    Options o = small_options();
    o.chart.texels_per_unit = 16;
    o.pack.page_w = o.pack.page_h = 2048;
    o.pack.padding = 1;
    Result seed, curved;
    if (!layout_ok(m, o, seed) || !bake(m, sc, o, seed, err)) return;
    o.chart.chart_angle_deg = 75;
    if (!layout_ok(m, o, curved) || !bake(m, sc, o, curved, err)) return;
    check_one_chart_per_face(m, curved, "curved teapot");
    check_layout_geometry(m, curved, o.pack.padding, "curved teapot");
    Seams ss = seams(m, seed), cs = seams(m, curved);
    size_t folds = chart_overlaps(m, curved);
    // The conformal maps scale faces: the texel density over the whole mesh must stay
    // --texels-per-unit (utilisation is not bought by shrinking), and its spread is printed.
    std::vector<std::pair<double, double>> density;  // (texels per unit^2 / T^2, area)
    double texels = 0, area = 0;
    for (uint32_t f = 0; f < m.faces.size(); f++) {
        const Face &fc = m.faces[f];
        const Page &pg = curved.pages[size_t(curved.charts[size_t(curved.face_chart[f])].page)];
        LmUv a = corner_uv(m, curved, f, fc.first), b = corner_uv(m, curved, f, fc.first + 1),
             c = corner_uv(m, curved, f, fc.first + 2);
        double ta = 0.5 * std::fabs((b.s - a.s) * (c.t - a.t) - (c.s - a.s) * (b.t - a.t)) * pg.w * pg.h;
        double fa = curved.geo.face_area[f];
        texels += ta, area += fa;
        density.emplace_back(ta / (fa * o.chart.texels_per_unit * o.chart.texels_per_unit), fa);
    }
    std::sort(density.begin(), density.end());
    auto quantile = [&](double q) {
        double acc = 0;
        for (const auto &d : density)
            if ((acc += d.second) >= q * area) return d.first;
        return density.back().first;
    };
    const double mean_density = texels / (area * o.chart.texels_per_unit * o.chart.texels_per_unit);
    std::printf("  curved: texel density / T^2: mean %.3f, area quantiles 5%% %.2f, 50%% %.2f, 95%% %.2f\n", mean_density,
                quantile(0.05), quantile(0.5), quantile(0.95));
    CHECK(std::fabs(mean_density - 1) < 0.02, "curved teapot: mean texel density %.3f T^2", mean_density);
    size_t conformal = 0;
    for (const Chart &c : curved.charts)
        if (c.flattening == Flattening::conformal) conformal += c.faces.size();
    // One page, packed again into the smallest power-of-two page that holds its charts.
    const double full = double(curved.stats.texels) / double(curved.stats.page_texels);
    std::printf("  curved: %zu of %zu faces in conformally flattened charts; %zu page(s), %dx%d, %.0f%% full\n", conformal,
                m.faces.size(), curved.pages.size(), curved.page_w[0], curved.page_h[0], 100 * full);
    CHECK(curved.pages.size() == 1 && full >= 0.5, "curved teapot: %zu pages, %.2f full", curved.pages.size(), full);
    CHECK(conformal * 10 >= m.faces.size() * 9, "curved teapot: %zu faces flattened", conformal);
    std::printf("  curved: teapot %zu faces; seed charts %zu, utilisation %.1f%%, seams max %.1f p99 %.1f mean %.2f LSB "
                "on %zu edges; 75-degree charts %zu, utilisation %.1f%%, seams max %.1f p99 %.1f mean %.2f LSB on %zu edges, "
                "%zu folds\n",
                m.faces.size(), seed.charts.size(), 100 * utilisation(seed.stats), ss.max, ss.p99, ss.mean, ss.edges,
                curved.charts.size(), 100 * utilisation(curved.stats), cs.max, cs.p99, cs.mean, cs.edges, folds);
    CHECK(utilisation(curved.stats) >= 0.60, "curved teapot utilisation %.3f", utilisation(curved.stats));
    CHECK(curved.charts.size() * 10 < seed.charts.size(), "curved charts %zu vs %zu", curved.charts.size(),
          seed.charts.size());
    CHECK(folds == 0, "%zu texel points covered twice in a chart", folds);
    // Where charts meet, both sides' bilinear filters read the same light within a few
    // steps on average (the largest differences are shadow edges crossing a seam).
    CHECK(cs.mean < 4, "curved teapot seams: mean %.2f LSB", cs.mean);
}

// A spiral ramp of two turns (radii 1 to 2, rising 0.3 a turn, 48 x 2 quads a turn, as
// triangles): its normals stay within 6 degrees of vertical, so a chart would take it
// all, but flattened it overlaps itself after a turn.  The conformal map of the whole ramp
// folds; the chart is grown again refusing overlapping faces.
void test_flatten() {
    std::ostringstream o;
    const int seg = 96, rings = 3;
    for (int i = 0; i <= seg; i++)
        for (int j = 0; j < rings; j++) {
            double a = 2 * 3.14159265358979 * 2 * i / seg, r = 1 + double(j) / (rings - 1);
            o << "v " << fmt_num(r * std::cos(a)) << " " << fmt_num(0.3 * 2 * i / seg) << " " << fmt_num(-r * std::sin(a)) << "\n";
        }
    for (int i = 0; i < seg; i++)
        for (int j = 0; j + 1 < rings; j++) {
            int a = i * rings + j + 1, b = a + 1, c = a + rings + 1, d = a + rings;
            o << "f " << a << " " << b << " " << c << "\nf " << a << " " << c << " " << d << "\n";
        }
    Mesh m = parse(o.str());
    Options opt = small_options();
    opt.chart.texels_per_unit = 16;
    opt.chart.chart_angle_deg = 30;
    opt.pack.page_w = opt.pack.page_h = 1024;
    Result r;
    if (!layout_ok(m, opt, r)) return;
    Scene sc;
    std::string err;
    CHECK(parse_lights("f.lights", "ambient 0.5 0.5 0.5\n", sc, err) && bake(m, sc, opt, r, err), "%s", err.c_str());
    check_one_chart_per_face(m, r, "spiral ramp");
    check_layout_geometry(m, r, opt.pack.padding, "spiral ramp");
    size_t folds = chart_overlaps(m, r), conformal = 0, several = 0;
    for (const Chart &c : r.charts) {
        several += c.faces.size() > 1;
        conformal += c.faces.size() > 1 && c.flattening == Flattening::conformal;
    }
    std::printf("  flatten: spiral ramp of %zu faces -> %zu charts (%zu of several faces, all conformal: %s), "
                "utilisation %.1f%%, %zu folds\n",
                m.faces.size(), r.charts.size(), several, conformal == several ? "yes" : "no", 100 * utilisation(r.stats),
                folds);
    // two turns need two charts at least; not shattered into slivers either
    CHECK(r.charts.size() >= 2 && r.charts.size() <= 8 && folds == 0, "spiral ramp: %zu charts, %zu folds",
          r.charts.size(), folds);
    CHECK(conformal == several, "spiral ramp: %zu of %zu charts conformal", conformal, several);
}

// ---- timing ----------------------------------------------------------------------------

// A level of about 10k triangles: a subdivided floor, rows of pillars and crates, walls
// and a ceiling, four lamps and a sun.
std::string generated_level(size_t &tris) {
    std::ostringstream o;
    int nv = 0;
    tris = 0;
    auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
        for (Vec3 p : {a, b, c, d}) o << "v " << fmt_num(p.x) << " " << fmt_num(p.y) << " " << fmt_num(p.z) << "\n";
        o << "f " << nv + 1 << " " << nv + 2 << " " << nv + 3 << "\nf " << nv + 1 << " " << nv + 3 << " " << nv + 4 << "\n";
        nv += 4;
        tris += 2;
    };
    // inward box of size s at origin o: floor, ceiling, walls
    const double S = 40, H = 6;
    const int G = 40;  // floor grid
    o << "g floor\n";
    for (int i = 0; i < G; i++)
        for (int j = 0; j < G; j++) {
            double x0 = S * i / G, x1 = S * (i + 1) / G, z0 = S * j / G, z1 = S * (j + 1) / G;
            quad({x0, 0, z0}, {x0, 0, z1}, {x1, 0, z1}, {x1, 0, z0});
        }
    o << "g shell\n";
    quad({0, H, 0}, {S, H, 0}, {S, H, S}, {0, H, S});
    quad({0, 0, 0}, {S, 0, 0}, {S, H, 0}, {0, H, 0});
    quad({0, 0, S}, {0, H, S}, {S, H, S}, {S, 0, S});
    quad({0, 0, 0}, {0, H, 0}, {0, H, S}, {0, 0, S});
    quad({S, 0, 0}, {S, 0, S}, {S, H, S}, {S, H, 0});
    // boxes: 5 visible sides each (10 triangles)
    o << "g props\n";
    auto box = [&](double x0, double z0, double x1, double z1, double h) {
        quad({x0, 0, z0}, {x0, h, z0}, {x1, h, z0}, {x1, 0, z0});
        quad({x0, 0, z1}, {x1, 0, z1}, {x1, h, z1}, {x0, h, z1});
        quad({x0, 0, z0}, {x0, 0, z1}, {x0, h, z1}, {x0, h, z0});
        quad({x1, 0, z0}, {x1, h, z0}, {x1, h, z1}, {x1, 0, z1});
        quad({x0, h, z0}, {x0, h, z1}, {x1, h, z1}, {x1, h, z0});
    };
    uint64_t seed = 7;
    for (int i = 0; tris < 10000; i++) {
        seed = hash64(seed);
        double x = 1 + double(seed % 3700) / 100.0, z = 1 + double((seed >> 20) % 3700) / 100.0;
        double w = 0.3 + double((seed >> 40) % 100) / 100.0, h = 0.5 + double((seed >> 50) % 500) / 100.0;
        box(x, z, x + w, z + w, h);
    }
    return o.str();
}

void test_timing() {
    size_t tris;
    std::string text = generated_level(tris);
    Mesh m = parse(text);
    Scene sc;
    std::string err;
    parse_lights("level.lights",
                 "ambient 0.05 0.05 0.05\npoint 10 5 10 intensity=20 attenuation=1,0,0.05\n"
                 "point 30 5 10 intensity=20 attenuation=1,0,0.05\npoint 10 5 30 intensity=20 attenuation=1,0,0.05\n"
                 "point 30 5 30 intensity=20 attenuation=1,0,0.05 radius=0.3 samples=4\n"
                 "directional -0.3 -1 -0.2 intensity=0.5\n",
                 sc, err);
    Options o;
    o.chart.texels_per_unit = 8;
    o.pack.page_w = o.pack.page_h = 1024;
    Result r;
    Clock::time_point t0 = Clock::now();
    if (!layout_ok(m, o, r) || !bake(m, sc, o, r, err)) return;
    double total = since(t0);
    check_one_chart_per_face(m, r, "10k level");
    check_layout_geometry(m, r, o.pack.padding, "10k level");
    std::printf("  timing: %zu triangles, %zu faces -> %zu charts on %zu pages, %llu texels (%llu sampled), %llu rays; "
                "layout %.2f s, bvh %.3f s, bake %.2f s (%.1f Mrays/s), total %.2f s, %u threads\n",
                r.geo.tris.size(), m.faces.size(), r.charts.size(), r.pages.size(), (unsigned long long)r.stats.texels,
                (unsigned long long)r.stats.sampled, (unsigned long long)r.stats.rays, r.stats.seconds_layout,
                r.stats.seconds_bvh, r.stats.seconds_bake, double(r.stats.rays) / r.stats.seconds_bake / 1e6, total,
                std::thread::hardware_concurrency());

    // The 16k-quad statue (tests/lightmap/meshes.h) in its room with one bounce, curved
    // charts, 8 texels a unit: issue 19 asks for under 10 s on 2 cores.
    Mesh st = parse(meshes::statue());
    parse_lights("statue.lights",
                 "ambient 0.05 0.05 0.05\npoint 3 6.5 2 intensity=30 attenuation=1,0,1 radius=0.2 samples=4\n"
                 "directional -0.3 -1 -0.2 intensity=0.4\n",
                 sc, err);
    Options so;
    so.chart.texels_per_unit = 8;
    so.chart.chart_angle_deg = 45;
    so.pack.page_w = so.pack.page_h = 1024;
    so.pack.padding = 1;
    so.bake.bounces = 1;
    Result sr;
    t0 = Clock::now();
    std::clock_t cpu0 = std::clock();  // all threads: what an unshared machine would take
    if (!layout_ok(st, so, sr) || !bake(st, sc, so, sr, err)) return;
    total = since(t0);
    double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    check_one_chart_per_face(st, sr, "statue");
    std::printf("  timing: statue %zu faces -> %zu charts, %llu texels, %llu rays, one bounce: layout %.2f s, "
                "bake %.2f s, total %.2f s (%.2f s of CPU), %u threads\n",
                st.faces.size(), sr.charts.size(), (unsigned long long)sr.stats.texels,
                (unsigned long long)sr.stats.rays, sr.stats.seconds_layout, sr.stats.seconds_bake, total, cpu,
                std::thread::hardware_concurrency());
}

// ---- fuzzing ---------------------------------------------------------------------------

void test_fuzz(int iterations) {
    if (iterations <= 0) return;
    std::vector<std::string> seeds;
    for (const char *f : {"room.obj", "cube.obj", "l_floor.obj", "l_ngon.obj", "two_quads.obj"}) {
        std::ifstream in(g_data + "/" + f);
        std::stringstream ss;
        ss << in.rdbuf();
        seeds.push_back(ss.str());
    }
    const char *tokens[] = {"f", "v", "vt", "vn", "/", "//", "-1", "0", "1e7", "-1e7", "1e-300", "g", "usemtl",
                            "\\\n", "\n", " ", "9999999999", "fl 0 1 1 1", "vl 0 0", "s off", "3", "-2147483648", "#"};
    const char *numbers[] = {"0", "-0", "1", "-1", "0.5", "1e-7", "1e-30", "1e7", "-1e7", "3.25", "1e-4", "2.0000001"};
    uint64_t seed = 99;
    auto rnd = [&](uint64_t n) {
        seed = hash64(seed);
        return n ? seed % n : 0;
    };
    int parsed = 0, baked = 0;
    Clock::time_point t0 = Clock::now();
    for (int it = 0; it < iterations; it++) {
        // Line-level edits keep most meshes readable, so that the bake runs on broken
        // geometry; byte-level edits exercise the parser's errors.
        std::vector<std::string> lines;
        {
            std::stringstream ss(seeds[rnd(seeds.size())]);
            std::string l;
            while (std::getline(ss, l)) lines.push_back(l);
        }
        int edits = 1 + int(rnd(6));
        bool bytes = rnd(4) == 0;
        for (int e = 0; e < edits && !lines.empty(); e++) {
            size_t at = rnd(lines.size());
            std::vector<std::string> tok;
            {
                std::stringstream ls(lines[at]);
                std::string w;
                while (ls >> w) tok.push_back(w);
            }
            switch (rnd(6)) {
            case 0: lines.erase(lines.begin() + long(at)); break;
            case 1: lines.insert(lines.begin() + long(at), lines[rnd(lines.size())]); break;
            case 2:  // a coordinate or an index replaced
                if (tok.size() > 1) {
                    size_t k = 1 + rnd(tok.size() - 1);
                    tok[k] = tok[0] == "f" ? std::to_string(int64_t(rnd(40)) - 8) : numbers[rnd(sizeof numbers / sizeof numbers[0])];
                    std::string l = tok[0];
                    for (size_t i = 1; i < tok.size(); i++) l += " " + tok[i];
                    lines[at] = l;
                }
                break;
            case 3: {  // a random face
                std::string f = "f";
                for (uint64_t k = 0; k < 3 + rnd(6); k++) f += " " + std::to_string(1 + rnd(34));
                lines.insert(lines.begin() + long(at), f);
                break;
            }
            case 4:  // a vertex moved onto another (collapses faces)
                if (tok.size() == 4 && tok[0] == "v") lines[at] = lines[rnd(lines.size())];
                break;
            default: lines.insert(lines.begin() + long(at), tokens[rnd(sizeof tokens / sizeof tokens[0])]);
            }
        }
        std::string s;
        for (const std::string &l : lines) s += l + "\n";
        if (bytes)
            for (int e = 0; e < 3 && !s.empty(); e++) s[rnd(s.size())] = char(rnd(256));
        Mesh m;
        std::string err;
        if (!parse_obj("fuzz.obj", s, m, err)) {
            // Errors name the file and a line.
            CHECK(err.rfind("fuzz.obj:", 0) == 0, "fuzz error without file:line: %s", err.c_str());
            continue;
        }
        parsed++;
        Options o;
        o.chart.texels_per_unit = 2 + double(rnd(6));
        o.pack.page_w = o.pack.page_h = 32 << rnd(3);
        o.pack.padding = int(rnd(4));
        o.pack.rotate = rnd(2) == 0;
        o.pack.max_pages = 16;
        o.bake.threads = 1;
        // curved charts and a bounce on a share of them (issue 19's paths)
        o.chart.chart_angle_deg = rnd(3) == 0 ? 30 : 0;
        o.bake.bounces = rnd(4) == 0 ? 1 : 0;
        o.bake.bounce_samples = 4;
        Result r;
        if (!layout(m, o, r, err)) continue;
        Scene sc;
        parse_lights("f.lights", "ambient 0.1 0.1 0.1 occlusion=1 samples=2\npoint 1 2 1 radius=0.1 samples=2\n", sc, err);
        if (!bake(m, sc, o, r, err)) continue;
        check_one_chart_per_face(m, r, "fuzz");
        (void)obj_with_lightmap_uvs(m, r, {}, "");
        baked++;
    }
    std::printf("  fuzz: %d mutated meshes, %d parsed, %d baked, %.1f s\n", iterations, parsed, baked, since(t0));
}

}  // namespace

int main(int argc, char **argv) {
    int fuzz = 0;
    std::string only, write_meshes;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (a == "--data" && i + 1 < argc) g_data = argv[++i];
        else if (a == "--out" && i + 1 < argc) g_out = argv[++i];
        else if (a == "--tool" && i + 1 < argc) g_tool = argv[++i];
        else if (a == "--fuzz" && i + 1 < argc) fuzz = std::atoi(argv[++i]);
        else if (a == "--only" && i + 1 < argc) only = argv[++i];
        else if (a == "--write-meshes" && i + 1 < argc) write_meshes = argv[++i];
        else {
            std::fprintf(stderr, "usage: lightmap-test --data DIR --out DIR [--tool BIN] [--fuzz N] [--only NAME]\n"
                                 "       lightmap-test --write-meshes DIR\n");
            return 2;
        }
    }
    std::string err;
    if (!write_meshes.empty()) {
        // the generated meshes as OBJ files, for the gallery and command-line runs
        if (!img::make_dirs(write_meshes, err)) {
            std::fprintf(stderr, "%s\n", err.c_str());
            return 1;
        }
        for (auto &mesh : {std::make_pair("teapot.obj", meshes::teapot()), std::make_pair("statue.obj", meshes::statue())}) {
            std::string path = img::join(write_meshes, mesh.first);
            std::ofstream(path) << mesh.second;
            if (!std::ifstream(path)) {
                std::fprintf(stderr, "%s: cannot write\n", path.c_str());
                return 1;
            }
        }
        return 0;
    }
    if (!img::make_dirs(g_out, err)) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    struct T {
        const char *name;
        std::function<void()> fn;
    };
    std::vector<T> tests = {
        {"grouping", test_grouping}, {"packer", test_packer},   {"layout", test_layout_geometry},
        {"lambert", test_lambert},   {"shadow", test_shadow},   {"bake", test_bake_properties},
        {"obj", test_obj},           {"lights", test_lights},   {"cli", test_cli},
        {"spot", test_spot},         {"emissive", test_emissive}, {"bounce", test_bounce},
        {"tone", test_tone},         {"smoothing", test_smoothing}, {"curved", test_curved}, {"textures", test_textures}, {"flatten", test_flatten},
        {"timing", test_timing},     {"fuzz", [&] { test_fuzz(fuzz); }},
    };
    if (fuzz > 0 && only.empty()) only = "fuzz";  // the sanitizer run: fuzz plus the quick tests
    for (const T &t : tests) {
        // the sanitizer run: the fuzz and the quick tests
        static const std::set<std::string> kQuick = {"grouping", "obj",    "lambert", "shadow",   "spot",
                                                     "emissive", "bounce", "tone",    "smoothing"};
        if (!only.empty() && only != t.name && !(only == "fuzz" && kQuick.count(t.name))) continue;
        Clock::time_point t0 = Clock::now();
        int before = g_failures;
        t.fn();
        std::printf("%s %s (%.2f s)\n", g_failures == before ? "ok  " : "FAIL", t.name, since(t0));
    }
    std::printf("%d checks, %d failed\n", g_checks, g_failures);
    return g_failures ? 1 : 0;
}
