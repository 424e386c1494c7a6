// fixel-lightmap: the builder's pipeline as a library (the command line is main.cpp, the
// tests link the same objects).
//
//   layout(): geometry -> coplanar edge-connected charts (or curved ones, unfolded and
//             flattened) -> packed into atlas pages
//   bake():   per-texel lighting (Lambert, attenuation, spot cones, BVH shadow rays,
//             ambient and optional occlusion, soft shadows from area lights, emissive
//             faces as area lights), diffuse bounces gathered from the previous bounce's
//             texels, dilation, fog map
//   encode_*(): the 8-bit pages written as PNG
#ifndef FIXEL_LIGHTMAP_LIGHTMAP_H
#define FIXEL_LIGHTMAP_LIGHTMAP_H

#include <cstdint>
#include <string>
#include <vector>

#include "bvh.h"
#include "charts.h"
#include "lights.h"
#include "obj.h"
#include "pack.h"

namespace lm {

struct BakeOptions {
    double bias = -1;        // ray origin offset along the face normal; < 0: 1e-4 x diagonal
    int threads = 0;         // 0: one per hardware thread
    double overbright = 1;   // texel = irradiance / overbright (draw with COMBINE scale)
    bool flat_normals = false;  // ignore the OBJ's vn for shading
    int dilate = -1;         // dilation passes into the padding; < 0: the padding
    int samples = 0;         // > 0: overrides every light's and the occlusion's sample count
    bool progress = false;   // progress line on stderr while baking
    int bounces = 0;         // diffuse interreflection: bounces gathered after the direct light
    int bounce_samples = 64; // gather rays per texel and bounce
};

struct Options {
    ChartOptions chart;
    PackOptions pack;
    BakeOptions bake;
    bool trim = true;  // shrink each page to the smallest power of two that holds its charts
};

// Where a sampled texel was lit: a triangle of the mesh (Geometry::tris), the barycentric
// weights of the point and whether the texel's centre was off the surface (an edge texel).
struct SamplePoint {
    int32_t tri = -1;
    float w[3] = {0, 0, 0};
    bool off_surface = false;
};

struct Page {
    int w = 0, h = 0;
    std::vector<float> texel;    // 4 floats per texel: irradiance r g b, fog alpha
    std::vector<uint8_t> state;  // 0 empty, 1 sampled, 2 dilated in its chart, 3 padding
    std::vector<SamplePoint> sample;  // per texel, for state 1 (the bounces gather from it)
};

struct BakeStats {
    uint64_t texels = 0;          // texels in chart rectangles
    uint64_t sampled = 0;         // of them lit from a point of the surface
    uint64_t inside = 0;          // of them with their centre inside a polygon
    uint64_t page_texels = 0;     // texels of the (trimmed) pages: what the atlas allocates
    uint64_t emissive_faces = 0;  // faces with an emissive material (area lights)
    uint64_t rays = 0;            // shadow and occlusion rays
    double seconds_layout = 0, seconds_bvh = 0, seconds_bake = 0;
};

struct Result {
    Geometry geo;
    std::vector<Chart> charts;
    std::vector<int32_t> face_chart;  // -1 for degenerate faces
    std::vector<int> page_w, page_h;  // final (trimmed) page sizes
    std::vector<Page> pages;          // after bake()
    std::vector<std::string> warnings;
    BakeStats stats;
};

// Geometry, charts and packing.  False only for hard errors (nothing to bake, too many
// pages); problems with single faces are warnings.
bool layout(const Mesh &mesh, const Options &opt, Result &res, std::string &err);

// Lights every chart of a laid-out result into res.pages.  `materials` (the OBJ's, by
// name) give each face its albedo (Kd, for the bounces) and emission (Ke, area lights);
// faces without one reflect white and emit nothing.
bool bake(const Mesh &mesh, const Scene &scene, const Options &opt, Result &res, std::string &err,
          const std::vector<Material> *materials = nullptr);

// Atlas utilisation: texels whose centre is inside a polygon / texels the charts
// allocate (their rectangles, borders included).  How full the pages are is
// texels / page_texels.
inline double utilisation(const BakeStats &s) { return s.texels ? double(s.inside) / double(s.texels) : 0.0; }

// How irradiance / overbright in 0..1 becomes a byte: linear (the default), the sRGB
// curve, or a power 1 / gamma.
struct ToneCurve {
    bool srgb = false;
    double gamma = 1;
};

// 8-bit RGBA: light map (alpha 255) and fog map (fog colour, alpha = fog).
std::vector<uint8_t> encode_lightmap(const Page &p, double overbright, ToneCurve curve = ToneCurve());
std::vector<uint8_t> encode_fog(const Page &p, const Fog &fog);

// The light-map coordinates of a corner: page and (s, t) in OBJ's convention (t = 0 at
// the bottom row of the PNG).
struct LmUv {
    int page;
    double s, t;
};
LmUv corner_uv(const Mesh &mesh, const Result &res, uint32_t face, uint32_t corner);
// The texel (page, column, row from the top) a point of a face falls in; false if the face
// has no chart.
bool texel_of(const Mesh &mesh, const Result &res, uint32_t face, Vec3 p, int &page, int &x, int &y);

// A triangle of an emissive face: an area light of radiance `radiance` on its front side.
struct Emitter {
    Vec3 a, e1, e2;   // corner and edges
    Vec3 normal;      // unit, the side it shines to
    double area = 0;
    Vec3 radiance;    // Ke x the lights file's emissive intensity / pi
};

// Irradiance at one surface point (what a texel holds before dilation and encoding):
// N is the shading normal, Ng the geometric one (both unit), seed varies the sample
// pattern.  Exposed for the tests.
class Shader {
public:
    Shader(const Scene &scene, const Bvh &bvh, double bias, double scene_size, int samples_override,
           const std::vector<Emitter> &emitters = {});
    Vec3 irradiance(Vec3 p, Vec3 n, Vec3 ng, uint64_t seed, uint64_t &rays) const;

private:
    Vec3 from_emitters(Vec3 o, Vec3 n, Vec3 ng, uint64_t seed, uint64_t &rays) const;
    const Scene &scene_;
    const Bvh &bvh_;
    double bias_, far_;
    int samples_override_;
    std::vector<double> tan_half_;  // per light: tan of half the apparent angle
    std::vector<double> cos_cutoff_;  // per light: cos of the spot cut-off (-1: no cone)
    std::vector<Emitter> emitters_;
    std::vector<double> emitter_cdf_;  // by area x brightest channel, last = 1
    double emitter_weight_ = 0;        // sum of area x brightest channel
};

}  // namespace lm

#endif
