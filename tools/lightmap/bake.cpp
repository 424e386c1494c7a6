#include "lightmap.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace lm {

namespace {

using Clock = std::chrono::steady_clock;

const double kPi = 3.14159265358979323846;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

int next_pow2(int v) {
    int p = 1;
    while (p < v) p <<= 1;
    return p;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5), as
// barycentric weights of a, b, c.
void closest_on_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c, double w[3]) {
    Vec2 ab = b - a, ac = c - a, ap = p - a;
    double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) { w[0] = 1, w[1] = 0, w[2] = 0; return; }
    Vec2 bp = p - b;
    double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) { w[0] = 0, w[1] = 1, w[2] = 0; return; }
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        double v = d1 / (d1 - d3);
        w[0] = 1 - v, w[1] = v, w[2] = 0;
        return;
    }
    Vec2 cp = p - c;
    double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) { w[0] = 0, w[1] = 0, w[2] = 1; return; }
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        double t = d2 / (d2 - d6);
        w[0] = 1 - t, w[1] = 0, w[2] = t;
        return;
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        w[0] = 0, w[1] = 1 - t, w[2] = t;
        return;
    }
    double den = 1.0 / (va + vb + vc);
    double v = vb * den, t = vc * den;
    w[0] = 1 - v - t, w[1] = v, w[2] = t;
}

// Points of the unit disc for soft shadows and occlusion: the R2 low-discrepancy
// sequence in the square, shifted per texel (Cranley-Patterson), outside points
// rejected.  No trigonometry, so every platform gives the same points.
struct DiscSampler {
    double ox, oy;
    uint64_t k = 0;
    DiscSampler(uint64_t seed) : ox(hash_unit(seed)), oy(hash_unit(seed ^ 0x5851F42D4C957F2Dull)) {}
    Vec2 next() {
        const double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
        for (;;) {
            double x = 0.5 + double(k) * a1 + ox, y = 0.5 + double(k) * a2 + oy;
            k++;
            x = 2 * (x - std::floor(x)) - 1;
            y = 2 * (y - std::floor(y)) - 1;
            if (x * x + y * y <= 1) return Vec2{x, y};
        }
    }
    // The same sequence in the unit square, nothing rejected.
    Vec2 next_square() {
        const double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
        double x = 0.5 + double(k) * a1 + ox, y = 0.5 + double(k) * a2 + oy;
        k++;
        return Vec2{x - std::floor(x), y - std::floor(y)};
    }
};

}  // namespace

// ---- layout ---------------------------------------------------------------------------

namespace {

// The last page holds what the others left: its charts are packed again into the smallest
// power-of-two page that holds them, when that is smaller than the one trimming would give.
void shrink_last_page(const std::vector<PackItem> &items, const PackOptions &o, int pages, std::vector<PackPlace> &place) {
    std::vector<size_t> last;
    std::vector<PackItem> sub;
    int w = 0, h = 0;
    for (size_t i = 0; i < items.size(); i++) {
        if (place[i].page != pages - 1) continue;
        last.push_back(i);
        sub.push_back(items[i]);
        w = std::max(w, place[i].x + (place[i].rotated ? items[i].h : items[i].w));
        h = std::max(h, place[i].y + (place[i].rotated ? items[i].w : items[i].h));
    }
    const long trimmed = long(std::min(next_pow2(w), o.page_w)) * std::min(next_pow2(h), o.page_h);
    std::vector<PackPlace> repacked;
    int sw, sh;
    if (!pack_smallest_page(sub, o, repacked, sw, sh) || long(sw) * sh >= trimmed) return;
    for (size_t k = 0; k < last.size(); k++) {
        place[last[k]] = repacked[k];
        place[last[k]].page = pages - 1;
    }
}

}  // namespace

bool layout(const Mesh &mesh, const Options &opt, Result &res, std::string &err) {
    Clock::time_point t0 = Clock::now();
    res = Result();
    if (opt.pack.page_w < 4 || opt.pack.page_h < 4 || opt.pack.page_w > 8192 || opt.pack.page_h > 8192) {
        err = "atlas pages must be 4..8192 texels on a side";
        return false;
    }
    if (!(opt.chart.texels_per_unit > 0) || !std::isfinite(opt.chart.texels_per_unit)) {
        err = "texels per unit must be positive";
        return false;
    }
    build_geometry(mesh, opt.chart.distance, opt.chart.weld, res.geo, res.warnings);
    if (mesh.faces.empty()) {
        err = mesh.path + ": no faces";
        return false;
    }
    if (res.geo.degenerate_count == mesh.faces.size()) {
        err = mesh.path + ": every face is degenerate";
        return false;
    }
    ChartOptions co = opt.chart;
    co.page_w = opt.pack.page_w;
    co.page_h = opt.pack.page_h;
    co.allow_rotate = opt.pack.rotate;
    build_charts(mesh, res.geo, co, res.charts, res.face_chart, res.warnings);
    uint64_t texels = 0;
    std::vector<PackItem> items;
    for (const Chart &c : res.charts) {
        texels += uint64_t(c.w) * uint64_t(c.h);
        items.push_back(PackItem{c.w, c.h});
    }
    if (texels > (uint64_t(1) << 26)) {
        err = "charts need " + std::to_string(texels) + " texels (limit 2^26 = 67M): lower --texels-per-unit";
        return false;
    }
    std::vector<PackPlace> place;
    int pages = 0;
    if (!pack(items, opt.pack, place, pages, err)) return false;
    if (opt.trim) shrink_last_page(items, opt.pack, pages, place);
    res.page_w.assign(size_t(pages), 0);
    res.page_h.assign(size_t(pages), 0);
    for (size_t i = 0; i < res.charts.size(); i++) {
        Chart &c = res.charts[i];
        c.page = place[i].page;
        c.x = place[i].x;
        c.y = place[i].y;
        c.rotated = place[i].rotated;
        size_t p = size_t(c.page);
        res.page_w[p] = std::max(res.page_w[p], c.x + placed_w(c));
        res.page_h[p] = std::max(res.page_h[p], c.y + placed_h(c));
    }
    for (size_t p = 0; p < size_t(pages); p++) {
        if (opt.trim) {
            res.page_w[p] = std::min(next_pow2(res.page_w[p]), opt.pack.page_w);
            res.page_h[p] = std::min(next_pow2(res.page_h[p]), opt.pack.page_h);
        } else {
            res.page_w[p] = opt.pack.page_w;
            res.page_h[p] = opt.pack.page_h;
        }
    }
    res.stats.texels = texels;
    for (size_t p = 0; p < size_t(pages); p++) res.stats.page_texels += uint64_t(res.page_w[p]) * uint64_t(res.page_h[p]);
    res.stats.seconds_layout = seconds_since(t0);
    return true;
}

// ---- lighting -------------------------------------------------------------------------

namespace {
double brightest(Vec3 c) { return std::max({c.x, c.y, c.z}); }
}  // namespace

Shader::Shader(const Scene &scene, const Bvh &bvh, double bias, double scene_size, int samples_override,
               const std::vector<Emitter> &emitters)
    : scene_(scene), bvh_(bvh), bias_(bias), far_(4 * scene_size + 1), samples_override_(samples_override),
      emitters_(emitters) {
    for (const Light &l : scene.lights) {
        tan_half_.push_back(std::tan(l.angle * 0.5 * kPi / 180.0));
        cos_cutoff_.push_back(l.kind == Light::Spot ? std::cos(l.cutoff * kPi / 180.0) : -1.0);
    }
    // Emitters are chosen in proportion to area x brightness (their share of the light).
    for (const Emitter &e : emitters_) {
        emitter_weight_ += e.area * brightest(e.radiance);
        emitter_cdf_.push_back(emitter_weight_);
    }
    for (double &c : emitter_cdf_) c /= emitter_weight_;
    if (!emitter_cdf_.empty()) emitter_cdf_.back() = 1;
}

// Irradiance from the emissive triangles: E = integral of L cos(theta) cos(theta') / r^2
// over their area, estimated with N points chosen by area x brightness (a triangle by a
// stratified number, the point in it by the R2 sequence), each with its shadow ray.
Vec3 Shader::from_emitters(Vec3 o, Vec3 n, Vec3 ng, uint64_t seed, uint64_t &rays) const {
    const int ns = samples_override_ > 0 ? samples_override_ : scene_.emissive_samples;
    const double shift = hash_unit(seed ^ 0xE3E3E3E3ull);
    DiscSampler pts(hash64(seed ^ 0x5EEDull));
    Vec3 e{};
    for (int i = 0; i < ns; i++) {
        double u = (double(i) + shift) / ns;
        size_t k = size_t(std::lower_bound(emitter_cdf_.begin(), emitter_cdf_.end(), u) - emitter_cdf_.begin());
        if (k >= emitters_.size()) k = emitters_.size() - 1;
        const Emitter &em = emitters_[k];
        Vec2 q = pts.next_square();
        if (q.x + q.y > 1) q = Vec2{1 - q.x, 1 - q.y};  // the square folded onto the triangle
        Vec3 x = em.a + em.e1 * q.x + em.e2 * q.y;
        Vec3 r = x - o;
        double d2 = dot(r, r), d = std::sqrt(d2);
        if (!(d > 2 * bias_)) continue;
        Vec3 dir = r * (1.0 / d);
        double cr = dot(n, dir), ce = -dot(em.normal, dir);
        if (cr <= 0 || ce <= 0 || dot(ng, dir) <= 0) continue;
        rays++;
        if (bvh_.occluded(o, r, 1.0 - bias_ / d)) continue;
        // 1 / pdf = total weight x area / (area x brightness of this triangle)
        e = e + em.radiance * (cr * ce / d2 * emitter_weight_ / brightest(em.radiance));
    }
    return e * (1.0 / ns);
}

Vec3 Shader::irradiance(Vec3 p, Vec3 n, Vec3 ng, uint64_t seed, uint64_t &rays) const {
    Vec3 o = p + ng * bias_;
    Vec3 e = scene_.ambient;
    if (scene_.ao_distance > 0 && (e.x > 0 || e.y > 0 || e.z > 0)) {
        int ns = samples_override_ > 0 ? samples_override_ : scene_.ao_samples;
        Vec3 t, b;
        basis(ng, t, b);
        DiscSampler ds(hash64(seed ^ 0xA0A0A0A0ull));
        int hit = 0;
        for (int i = 0; i < ns; i++) {
            Vec2 d = ds.next();
            double z = std::sqrt(std::max(0.0, 1 - d.x * d.x - d.y * d.y));
            Vec3 dir = (t * d.x + b * d.y + ng * z) * scene_.ao_distance;
            rays++;
            if (bvh_.occluded(o, dir, 1.0)) hit++;
        }
        e = e * (1.0 - double(hit) / ns);
    }
    for (size_t li = 0; li < scene_.lights.size(); li++) {
        const Light &L = scene_.lights[li];
        uint64_t lseed = hash64(seed + 0x1000193ull * (li + 1));
        if (L.kind == Light::Point || L.kind == Light::Spot) {
            Vec3 lv = L.position - p;
            double d = length(lv);
            if (!(d > 0) || (L.range > 0 && d > L.range)) continue;
            Vec3 dir = lv * (1.0 / d);
            double ndl = dot(n, dir);
            if (ndl <= 0 || dot(ng, dir) <= 0) continue;
            double att = 1.0 / (L.att_c + L.att_l * d + L.att_q * d * d);
            if (L.kind == Light::Spot) {
                // GL's spot: nothing outside the cut-off cone, cos^exponent inside it
                double c = -dot(dir, L.direction);
                if (c < cos_cutoff_[li]) continue;
                if (L.exponent > 0) att *= std::pow(c, L.exponent);
            }
            int ns = L.radius > 0 ? (samples_override_ > 0 ? samples_override_ : L.samples) : 1;
            Vec3 t, b;
            if (ns > 1) basis(dir, t, b);
            DiscSampler ds(lseed);
            int vis = 0;
            for (int i = 0; i < ns; i++) {
                Vec3 s = L.position;
                if (ns > 1) {
                    Vec2 q = ds.next();
                    s = s + (t * q.x + b * q.y) * L.radius;
                }
                Vec3 r = s - o;
                double rl = length(r);
                rays++;
                if (rl <= bias_ || !bvh_.occluded(o, r, 1.0 - bias_ / rl)) vis++;
            }
            e = e + L.color * (L.intensity * ndl * att * double(vis) / ns);
        } else {
            Vec3 dir = -L.direction;
            double ndl = dot(n, dir);
            if (ndl <= 0 || dot(ng, dir) <= 0) continue;
            int ns = L.angle > 0 ? (samples_override_ > 0 ? samples_override_ : L.samples) : 1;
            Vec3 t, b;
            if (ns > 1) basis(dir, t, b);
            DiscSampler ds(lseed);
            int vis = 0;
            for (int i = 0; i < ns; i++) {
                Vec3 r = dir;
                if (ns > 1) {
                    Vec2 q = ds.next();
                    r = normalize(dir + (t * q.x + b * q.y) * tan_half_[li]);
                }
                rays++;
                if (!bvh_.occluded(o, r * far_, 1.0)) vis++;
            }
            e = e + L.color * (L.intensity * ndl * double(vis) / ns);
        }
    }
    if (!emitters_.empty()) e = e + from_emitters(o, n, ng, seed, rays);
    return e;
}

// ---- bake -----------------------------------------------------------------------------

namespace {

// Fills the texels of a chart's rectangle that no polygon reaches from their neighbours,
// in rings, using the chart's own texels only: bilinear filtering reads one texel beyond
// the polygons, never beyond the rectangle.  `buf` holds `ch` floats a texel of the page;
// the texels known at the start are the sampled ones (state 1).  Returns the texels filled.
std::vector<size_t> dilate_in_chart(const Chart &c, const Page &pg, float *buf, int ch) {
    const int X = c.x, Y = c.y, PW = placed_w(c), PH = placed_h(c);
    std::vector<uint8_t> known(size_t(PW) * size_t(PH));
    for (int y = 0; y < PH; y++)
        for (int x = 0; x < PW; x++)
            known[size_t(y) * size_t(PW) + size_t(x)] = pg.state[size_t(Y + y) * size_t(pg.w) + size_t(X + x)] == 1;
    std::vector<size_t> filled, ring;
    std::vector<float> val;
    for (;;) {
        ring.clear();
        val.clear();
        for (int y = 0; y < PH; y++)
            for (int x = 0; x < PW; x++) {
                if (known[size_t(y) * size_t(PW) + size_t(x)]) continue;
                float sum[4] = {0, 0, 0, 0};
                int cnt = 0;
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx, yy = y + dy;
                        if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= PW || yy >= PH) continue;
                        if (!known[size_t(yy) * size_t(PW) + size_t(xx)]) continue;
                        size_t q = size_t(Y + yy) * size_t(pg.w) + size_t(X + xx);
                        for (int k = 0; k < ch; k++) sum[k] += buf[q * size_t(ch) + size_t(k)];
                        cnt++;
                    }
                if (!cnt) continue;
                ring.push_back(size_t(y) * size_t(PW) + size_t(x));
                for (int k = 0; k < ch; k++) val.push_back(sum[k] / float(cnt));
            }
        if (ring.empty()) break;
        for (size_t i = 0; i < ring.size(); i++) {
            known[ring[i]] = 1;
            size_t pix = size_t(Y + int(ring[i] / size_t(PW))) * size_t(pg.w) + size_t(X + int(ring[i] % size_t(PW)));
            for (int k = 0; k < ch; k++) buf[pix * size_t(ch) + size_t(k)] = val[i * size_t(ch) + size_t(k)];
            filled.push_back(pix);
        }
    }
    return filled;
}

// A lit point of the surface, from a texel's sample point.
struct SurfacePoint {
    Vec3 p, n, ng;  // position, shading normal, geometric normal
    uint32_t face;
};

// What a face reflects at a point: Kd (clamped to 0..1, white without a material) times its
// material's map_Kd texture at the point's texture coordinates (bilinear, repeating, t = 0
// the image's bottom row as in OBJ), where it has one and the triangle's corners have vt.
// A texture's bytes / 255 are the albedo, as the pass file's texture x light map draws it.
// Each gather ray reads the texture where it lands, so a texel's bounce light averages the
// texture over what it sees.
struct Albedo {
    std::vector<Vec3> kd;                   // per face
    std::vector<const Material *> texture;  // per face: its material when that has a texture

    Vec3 at(const Mesh &m, const Tri &t, Vec3 p) const {
        Vec3 a = kd[t.face];
        const Material *mt = texture[t.face];
        if (!mt) return a;
        Vec3 P[3];
        for (int k = 0; k < 3; k++) {
            if (m.corners[t.c[k]].vt < 0) return a;
            P[k] = m.positions[size_t(m.corners[t.c[k]].v)];
        }
        double w[3];
        barycentric(p, P, w);
        double s = 0, tt = 0;
        for (int k = 0; k < 3; k++) {
            const Vec3 &uv = m.uvs[size_t(m.corners[t.c[k]].vt)];
            s += uv.x * w[k], tt += uv.y * w[k];
        }
        return mul(a, texel(*mt, s, tt));
    }

private:
    // Barycentric weights of p (on the triangle's plane) in triangle P.
    static void barycentric(Vec3 p, const Vec3 P[3], double w[3]) {
        Vec3 e1 = P[1] - P[0], e2 = P[2] - P[0], d = p - P[0];
        double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), det = d11 * d22 - d12 * d12;
        double a = dot(d, e1), b = dot(d, e2);
        w[1] = det != 0 ? (a * d22 - b * d12) / det : 0;
        w[2] = det != 0 ? (b * d11 - a * d12) / det : 0;
        w[0] = 1 - w[1] - w[2];
    }
    static Vec3 texel(const Material &mt, double s, double t) {
        double fx = s * mt.tex_w - 0.5, fy = (1 - t) * mt.tex_h - 0.5;
        double x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
        auto wrap = [](double v, int n) {
            double r = std::fmod(v, double(n));
            return size_t(r < 0 ? r + n : r);
        };
        Vec3 out{};
        for (int k = 0; k < 4; k++) {
            size_t x = wrap(x0 + (k & 1), mt.tex_w), y = wrap(y0 + (k >> 1), mt.tex_h);
            double wk = ((k & 1) ? ax : 1 - ax) * ((k >> 1) ? ay : 1 - ay);
            const uint8_t *px = &mt.tex[(y * size_t(mt.tex_w) + x) * 4];
            out = out + Vec3{double(px[0]), double(px[1]), double(px[2])} * (wk / 255.0);
        }
        return out;
    }
};

struct ChartBaker {
    const Mesh &m;
    const Result &res;
    const Shader &sh;
    const Scene &scene;
    const std::vector<Vec3> &emission;  // per face: what its texels add (Ke x intensity)
    bool flat;
    double bias;

    SurfacePoint surface(const SamplePoint &s) const {
        const Tri &t = res.geo.tris[size_t(s.tri)];
        Vec3 p{}, ns{}, centroid{};
        bool have_n = !flat;
        for (int k = 0; k < 3; k++) {
            p = p + m.positions[size_t(m.corners[t.c[k]].v)] * double(s.w[k]);
            centroid = centroid + m.positions[size_t(m.corners[t.c[k]].v)] * (1.0 / 3);
            Vec3 cn = res.geo.corner_normal[t.c[k]];
            if (!(length(cn) > 0)) have_n = false;
            ns = ns + cn * double(s.w[k]);
        }
        if (s.off_surface) {
            // The texel's centre is off the surface and p lies on an edge: move it into
            // the triangle a little, so that rays leaving it see the neighbouring surfaces
            // (a wall's bottom row would otherwise look under the floor).
            Vec3 in = centroid - p;
            double l = length(in);
            if (l > 0) p = p + in * (std::min(2 * bias, 0.5 * l) / l);
        }
        SurfacePoint sp;
        sp.face = t.face;
        sp.p = p;
        sp.ng = res.geo.face_normal[t.face];
        sp.n = have_n ? normalize(ns) : sp.ng;
        if (!(length(sp.n) > 0.5)) sp.n = sp.ng;
        return sp;
    }

    static uint64_t texel_seed(int page, int x, int y) {
        return hash64((uint64_t(uint32_t(page)) << 40) ^ (uint64_t(uint32_t(y)) << 20) ^ uint64_t(uint32_t(x)));
    }

    // Samples and dilates one chart into its page: the irradiance plus the faces' own
    // emission in pg.texel, and (when `source` is given, 3 floats a texel) the irradiance
    // alone, which the first bounce reflects.
    void run(const Chart &c, Page &pg, float *source, uint64_t &rays, uint64_t &sampled, uint64_t &inside,
             std::atomic<uint64_t> &progress) const {
        const int X = c.x, Y = c.y, PW = placed_w(c), PH = placed_h(c);
        const size_t n = size_t(PW) * size_t(PH);
        // Per texel: distance to the nearest triangle of the chart, which one, and the
        // barycentric weights of the nearest point (20 bytes a texel).
        std::vector<float> dist(n, 1e30f);
        std::vector<int32_t> tri(n, -1);
        std::vector<std::array<float, 3>> bw(n);
        for (uint32_t f : c.faces) {
            uint32_t t0 = res.geo.face_tri_first[f], tn = res.geo.face_tri_count[f];
            for (uint32_t ti = t0; ti < t0 + tn; ti++) {
                const Tri &t = res.geo.tris[ti];
                Vec2 q[3];
                for (int k = 0; k < 3; k++)
                    q[k] = chart_to_page(c, chart_local(c, f, m.positions[size_t(m.corners[t.c[k]].v)]));
                double lx = std::min({q[0].x, q[1].x, q[2].x}), hx = std::max({q[0].x, q[1].x, q[2].x});
                double ly = std::min({q[0].y, q[1].y, q[2].y}), hy = std::max({q[0].y, q[1].y, q[2].y});
                int x0 = std::max(X, int(std::floor(lx)) - 1), x1 = std::min(X + PW - 1, int(std::floor(hx)) + 1);
                int y0 = std::max(Y, int(std::floor(ly)) - 1), y1 = std::min(Y + PH - 1, int(std::floor(hy)) + 1);
                for (int y = y0; y <= y1; y++)
                    for (int x = x0; x <= x1; x++) {
                        Vec2 p{x + 0.5, y + 0.5};
                        double w[3];
                        closest_on_triangle(p, q[0], q[1], q[2], w);
                        Vec2 cp = q[0] * w[0] + q[1] * w[1] + q[2] * w[2];
                        double d = std::sqrt(dot(p - cp, p - cp));
                        size_t i = size_t(y - Y) * size_t(PW) + size_t(x - X);
                        if (float(d) < dist[i]) {
                            dist[i] = float(d);
                            tri[i] = int32_t(ti);
                            bw[i] = {float(w[0]), float(w[1]), float(w[2])};
                        }
                    }
            }
        }
        const Fog &fog = scene.fog;
        auto shade = [&](size_t i, int32_t ti, const float *wf, int x, int y) {
            SamplePoint s;
            s.tri = ti;
            for (int k = 0; k < 3; k++) s.w[k] = wf[k];
            s.off_surface = dist[i] > 1e-6f;
            SurfacePoint sp = surface(s);
            Vec3 e = sh.irradiance(sp.p, sp.n, sp.ng, texel_seed(c.page, x, y), rays);
            size_t pix = size_t(y) * size_t(pg.w) + size_t(x);
            if (source) {
                source[pix * 3 + 0] = float(e.x);
                source[pix * 3 + 1] = float(e.y);
                source[pix * 3 + 2] = float(e.z);
            }
            e = e + emission[sp.face];
            pg.texel[pix * 4 + 0] = float(e.x);
            pg.texel[pix * 4 + 1] = float(e.y);
            pg.texel[pix * 4 + 2] = float(e.z);
            double a = 0;
            if (fog.enabled) a = fog.density * std::min(1.0, std::max(0.0, (fog.y1 - sp.p.y) / (fog.y1 - fog.y0)));
            pg.texel[pix * 4 + 3] = float(a);
            pg.state[pix] = 1;
            pg.sample[pix] = s;
            if (!s.off_surface) inside++;
        };
        size_t filled = 0;
        for (int y = Y; y < Y + PH; y++) {
            for (int x = X; x < X + PW; x++) {
                size_t i = size_t(y - Y) * size_t(PW) + size_t(x - X);
                // Texels whose square touches the surface: lit at the surface point
                // nearest to their centre (half a diagonal is 0.707).
                if (tri[i] >= 0 && dist[i] <= 0.75f) {
                    shade(i, tri[i], bw[i].data(), x, y);
                    filled++;
                }
            }
            progress += uint64_t(PW);
        }
        if (filled == 0) {
            // Cannot happen for a chart with an area, but never leave a chart unlit.
            uint32_t ti = res.geo.face_tri_first[c.faces[0]];
            float w[3] = {1.0f / 3, 1.0f / 3, 1.0f / 3};
            dist[0] = 0;
            shade(0, int32_t(ti), w, X, Y);
            filled = 1;
        }
        sampled += filled;
        for (size_t pix : dilate_in_chart(c, pg, pg.texel.data(), 4)) pg.state[pix] = 2;
        if (source) dilate_in_chart(c, pg, source, 3);
    }

    // One bounce of diffuse interreflection into `next` (3 floats a texel of this chart's
    // page): each sampled texel gathers N cosine-weighted rays; a ray that meets the front
    // of a face brings that face's albedo x what `prev` holds at the point it meets (the
    // light the previous bounce left there), so E = mean(albedo x prev).
    void gather(const Chart &c, const Page &pg, const Bvh &bvh, const std::vector<std::vector<float>> &prev,
                const Albedo &albedo, int samples, int bounce, float *next, uint64_t &rays,
                std::atomic<uint64_t> &progress) const {
        const int X = c.x, Y = c.y, PW = placed_w(c), PH = placed_h(c);
        const double far = 4 * res.geo.diagonal + 1;
        for (int y = Y; y < Y + PH; y++) {
            for (int x = X; x < X + PW; x++) {
                size_t pix = size_t(y) * size_t(pg.w) + size_t(x);
                if (pg.state[pix] != 1) continue;
                SurfacePoint sp = surface(pg.sample[pix]);
                Vec3 o = sp.p + sp.ng * bias, t, b;
                basis(sp.n, t, b);
                DiscSampler ds(hash64(texel_seed(c.page, x, y) ^ (0xB0B0ull * uint64_t(bounce + 1))));
                Vec3 sum{};
                for (int i = 0; i < samples; i++) {
                    Vec2 d = ds.next();
                    double z = std::sqrt(std::max(0.0, 1 - d.x * d.x - d.y * d.y));
                    Vec3 dir = t * d.x + b * d.y + sp.n * z;
                    if (dot(dir, sp.ng) <= 0) continue;  // below the surface: it sees itself
                    rays++;
                    double th;
                    uint32_t hit;
                    if (!bvh.nearest(o, dir * far, 1.0, th, hit)) continue;  // no sky
                    uint32_t f = res.geo.tris[hit].face;
                    if (dot(dir, res.geo.face_normal[f]) >= 0) continue;  // the back of a face
                    const Chart &hc = res.charts[size_t(res.face_chart[f])];
                    int hp, hx, hy;
                    const Vec3 at = o + dir * (far * th);
                    texel_of(m, res, f, at, hp, hx, hy);
                    hx = std::min(std::max(hx, hc.x), hc.x + placed_w(hc) - 1);
                    hy = std::min(std::max(hy, hc.y), hc.y + placed_h(hc) - 1);
                    const float *v = &prev[size_t(hp)][(size_t(hy) * size_t(res.pages[size_t(hp)].w) + size_t(hx)) * 3];
                    sum = sum + mul(albedo.at(m, res.geo.tris[hit], at), Vec3{v[0], v[1], v[2]});
                }
                Vec3 e = sum * (1.0 / samples);
                next[pix * 3 + 0] = float(e.x);
                next[pix * 3 + 1] = float(e.y);
                next[pix * 3 + 2] = float(e.z);
            }
            progress += uint64_t(PW);
        }
        dilate_in_chart(c, pg, next, 3);
    }
};

void dilate_page(Page &pg, int passes) {
    std::vector<size_t> todo;
    std::vector<float> val;
    for (int it = 0; it < passes; it++) {
        todo.clear();
        val.clear();
        for (int y = 0; y < pg.h; y++)
            for (int x = 0; x < pg.w; x++) {
                size_t pix = size_t(y) * size_t(pg.w) + size_t(x);
                if (pg.state[pix]) continue;
                float s[4] = {0, 0, 0, 0};
                int cnt = 0;
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx, yy = y + dy;
                        if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= pg.w || yy >= pg.h) continue;
                        size_t q = size_t(yy) * size_t(pg.w) + size_t(xx);
                        if (!pg.state[q]) continue;
                        for (int k = 0; k < 4; k++) s[k] += pg.texel[q * 4 + size_t(k)];
                        cnt++;
                    }
                if (!cnt) continue;
                todo.push_back(pix);
                for (int k = 0; k < 4; k++) val.push_back(s[k] / float(cnt));
            }
        if (todo.empty()) break;
        for (size_t k = 0; k < todo.size(); k++) {
            for (int j = 0; j < 4; j++) pg.texel[todo[k] * 4 + size_t(j)] = val[k * 4 + size_t(j)];
            pg.state[todo[k]] = 3;
        }
    }
}

std::string human(uint64_t n) {
    char b[32];
    if (n >= 10000000) std::snprintf(b, sizeof b, "%.1fM", double(n) / 1e6);
    else if (n >= 10000) std::snprintf(b, sizeof b, "%.1fk", double(n) / 1e3);
    else std::snprintf(b, sizeof b, "%llu", (unsigned long long)n);
    return b;
}


// Per face: albedo and emission (Ke x the emissive intensity), from the materials of the
// same name.
void face_materials(const Mesh &m, const Scene &scene, const std::vector<Material> *materials, Albedo &albedo,
                    std::vector<Vec3> &emission) {
    std::vector<int> mat_of(m.materials.size(), -1);
    if (materials)
        for (size_t i = 0; i < m.materials.size(); i++)
            for (size_t k = 0; k < materials->size(); k++)
                if ((*materials)[k].name == m.materials[i]) mat_of[i] = int(k);
    albedo.kd.assign(m.faces.size(), Vec3{1, 1, 1});
    albedo.texture.assign(m.faces.size(), nullptr);
    emission.assign(m.faces.size(), Vec3{});
    for (size_t f = 0; f < m.faces.size(); f++) {
        int32_t mi = m.faces[f].material;
        if (mi < 0 || mat_of[size_t(mi)] < 0) continue;
        const Material &mt = (*materials)[size_t(mat_of[size_t(mi)])];
        for (int a = 0; a < 3; a++) albedo.kd[f][a] = std::min(1.0, std::max(0.0, mt.kd[a]));
        if (mt.tex_w > 0 && mt.tex_h > 0) albedo.texture[f] = &mt;
        emission[f] = mt.ke * scene.emissive_intensity;
    }
}

// Runs fn(chart index) for every chart on `threads` threads, largest charts first (load
// balance); with `progress`, the calling thread prints a progress line meanwhile.
template <class Fn>
void for_charts(const Result &res, int threads, bool progress, const char *what, std::atomic<uint64_t> &done_texels,
                Fn fn) {
    Clock::time_point t1 = Clock::now();
    std::vector<size_t> order(res.charts.size());
    for (size_t i = 0; i < order.size(); i++) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return uint64_t(res.charts[a].w) * uint64_t(res.charts[a].h) > uint64_t(res.charts[b].w) * uint64_t(res.charts[b].h);
    });
    std::atomic<size_t> next{0};
    std::atomic<uint64_t> done_charts{0};
    done_texels = 0;
    auto worker = [&]() {
        for (;;) {
            size_t k = next.fetch_add(1);
            if (k >= order.size()) break;
            fn(order[k]);
            done_charts++;
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; i++) pool.emplace_back(worker);
    if (progress) {
        // The calling thread reports; the pool does the work.
        std::thread last(worker);
        Clock::time_point shown = Clock::now() - std::chrono::seconds(1);
        while (done_charts.load() < order.size()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            if (seconds_since(shown) < 0.25) continue;
            shown = Clock::now();
            double el = seconds_since(t1);
            uint64_t dt = done_texels.load();
            char left[32] = "?";
            if (dt) std::snprintf(left, sizeof left, "%.1f", el * double(res.stats.texels - dt) / double(dt));
            std::fprintf(stderr, "\r%s: charts %llu/%zu  texels %s/%s  %.1f s, ~%s s left   ", what,
                         (unsigned long long)done_charts.load(), order.size(), human(dt).c_str(),
                         human(res.stats.texels).c_str(), el, left);
        }
        last.join();
        std::fprintf(stderr, "\r%*s\r", 78, "");
    } else {
        worker();
    }
    for (auto &t : pool) t.join();
}

}  // namespace

bool bake(const Mesh &m, const Scene &scene, const Options &opt, Result &res, std::string &err,
          const std::vector<Material> *materials) {
    Clock::time_point t0 = Clock::now();
    const double bias = opt.bake.bias >= 0 ? opt.bake.bias : 1e-4 * res.geo.diagonal;
    std::vector<std::array<Vec3, 3>> tris;
    tris.reserve(res.geo.tris.size());
    for (const Tri &t : res.geo.tris)
        tris.push_back({m.positions[size_t(m.corners[t.c[0]].v)], m.positions[size_t(m.corners[t.c[1]].v)],
                        m.positions[size_t(m.corners[t.c[2]].v)]});
    Bvh bvh;
    bvh.build(tris);
    res.stats.seconds_bvh = seconds_since(t0);
    Clock::time_point t1 = Clock::now();
    Albedo albedo;
    std::vector<Vec3> emission;
    face_materials(m, scene, materials, albedo, emission);
    std::vector<Emitter> emitters;
    res.stats.emissive_faces = 0;
    for (size_t f = 0; f < m.faces.size(); f++) {
        if (res.face_chart[f] < 0 || !(brightest(emission[f]) > 0)) continue;
        res.stats.emissive_faces++;
        for (uint32_t ti = res.geo.face_tri_first[f]; ti < res.geo.face_tri_first[f] + res.geo.face_tri_count[f]; ti++) {
            const std::array<Vec3, 3> &t = tris[ti];
            Emitter e;
            e.a = t[0];
            e.e1 = t[1] - t[0];
            e.e2 = t[2] - t[0];
            e.area = 0.5 * length(cross(e.e1, e.e2));
            e.normal = res.geo.face_normal[f];
            e.radiance = emission[f] * (1.0 / kPi);
            if (e.area > 0) emitters.push_back(e);
        }
    }
    Shader sh(scene, bvh, bias, res.geo.diagonal, opt.bake.samples, emitters);
    res.pages.assign(res.page_w.size(), Page());
    const int bounces = std::max(0, opt.bake.bounces);
    std::vector<std::vector<float>> prev(bounces ? res.pages.size() : 0), next(prev.size());
    for (size_t p = 0; p < res.pages.size(); p++) {
        Page &pg = res.pages[p];
        pg.w = res.page_w[p];
        pg.h = res.page_h[p];
        pg.texel.assign(size_t(pg.w) * size_t(pg.h) * 4, 0.0f);
        pg.state.assign(size_t(pg.w) * size_t(pg.h), 0);
        pg.sample.assign(size_t(pg.w) * size_t(pg.h), SamplePoint());
        if (bounces) {
            prev[p].assign(size_t(pg.w) * size_t(pg.h) * 3, 0.0f);
            next[p].assign(size_t(pg.w) * size_t(pg.h) * 3, 0.0f);
        }
    }
    int nt = opt.bake.threads > 0 ? opt.bake.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    nt = std::min(nt, 256);
    std::atomic<uint64_t> done_texels{0}, rays{0}, sampled{0}, inside{0};
    ChartBaker cb{m, res, sh, scene, emission, opt.bake.flat_normals, bias};
    // Each chart writes only its own rectangle, so the charts run in parallel and the
    // bytes do not depend on the thread count.
    for_charts(res, nt, opt.bake.progress, "bake", done_texels, [&](size_t ci) {
        const Chart &c = res.charts[ci];
        uint64_t r = 0, s = 0, in = 0;
        cb.run(c, res.pages[size_t(c.page)], bounces ? prev[size_t(c.page)].data() : nullptr, r, s, in, done_texels);
        rays += r;
        sampled += s;
        inside += in;
    });
    // Bounce k gathers the light bounce k - 1 left (the direct light for the first) and
    // is added to the texels; only the previous bounce is reflected, so none is counted
    // twice.
    const int gather_samples = std::max(1, opt.bake.bounce_samples);
    for (int k = 0; k < bounces; k++) {
        char label[32];
        std::snprintf(label, sizeof label, "bounce %d/%d", k + 1, bounces);
        for_charts(res, nt, opt.bake.progress, label, done_texels, [&](size_t ci) {
            const Chart &c = res.charts[ci];
            uint64_t r = 0;
            cb.gather(c, res.pages[size_t(c.page)], bvh, prev, albedo, gather_samples, k,
                      next[size_t(c.page)].data(), r, done_texels);
            rays += r;
        });
        for (size_t p = 0; p < res.pages.size(); p++) {
            Page &pg = res.pages[p];
            for (size_t i = 0; i < pg.state.size(); i++)
                if (pg.state[i])
                    for (int a = 0; a < 3; a++) pg.texel[i * 4 + size_t(a)] += next[p][i * 3 + size_t(a)];
        }
        std::swap(prev, next);
    }
    int passes = opt.bake.dilate >= 0 ? opt.bake.dilate : opt.pack.padding;
    for (Page &pg : res.pages) dilate_page(pg, passes);
    res.stats.rays = rays.load();
    res.stats.sampled = sampled.load();
    res.stats.inside = inside.load();
    res.stats.seconds_bake = seconds_since(t1);
    (void)err;
    return true;
}

// ---- encoding and coordinates -----------------------------------------------------------

namespace {
uint8_t to_byte(double v) {
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    return uint8_t(std::lround(v * 255.0));
}

// The sRGB transfer function (IEC 61966-2-1) of a linear value in 0..1.
double srgb_encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

double apply_curve(double v, ToneCurve curve) {
    if (!(v > 0)) return 0;
    v = std::min(v, 1.0);
    if (curve.srgb) return srgb_encode(v);
    return curve.gamma == 1 ? v : std::pow(v, 1 / curve.gamma);
}
}  // namespace

std::vector<uint8_t> encode_lightmap(const Page &p, double overbright, ToneCurve curve) {
    std::vector<uint8_t> out(size_t(p.w) * size_t(p.h) * 4);
    double k = overbright > 0 ? 1.0 / overbright : 1.0;
    for (size_t i = 0; i < size_t(p.w) * size_t(p.h); i++) {
        for (int c = 0; c < 3; c++) out[i * 4 + size_t(c)] = to_byte(apply_curve(p.texel[i * 4 + size_t(c)] * k, curve));
        out[i * 4 + 3] = 255;
    }
    return out;
}

std::vector<uint8_t> encode_fog(const Page &p, const Fog &fog) {
    std::vector<uint8_t> out(size_t(p.w) * size_t(p.h) * 4);
    for (size_t i = 0; i < size_t(p.w) * size_t(p.h); i++) {
        out[i * 4 + 0] = to_byte(fog.color.x);
        out[i * 4 + 1] = to_byte(fog.color.y);
        out[i * 4 + 2] = to_byte(fog.color.z);
        out[i * 4 + 3] = to_byte(p.texel[i * 4 + 3]);
    }
    return out;
}

LmUv corner_uv(const Mesh &m, const Result &res, uint32_t face, uint32_t corner) {
    int32_t ci = res.face_chart[face];
    if (ci < 0) return LmUv{-1, 0, 0};
    const Chart &c = res.charts[size_t(ci)];
    Vec2 q = chart_to_page(c, chart_local(c, face, m.positions[size_t(m.corners[corner].v)]));
    double w = res.page_w[size_t(c.page)], h = res.page_h[size_t(c.page)];
    return LmUv{c.page, q.x / w, 1.0 - q.y / h};
}

bool texel_of(const Mesh &m, const Result &res, uint32_t face, Vec3 p, int &page, int &x, int &y) {
    (void)m;
    if (face >= res.face_chart.size() || res.face_chart[face] < 0) return false;
    const Chart &c = res.charts[size_t(res.face_chart[face])];
    Vec2 q = chart_to_page(c, chart_local(c, face, p));
    page = c.page;
    x = int(std::floor(q.x));
    y = int(std::floor(q.y));
    return true;
}

}  // namespace lm
