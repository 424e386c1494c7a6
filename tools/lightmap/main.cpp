// fixel-lightmap: bakes light maps for an OBJ level (docs/lightmap.md).
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "lightmap.h"
#include "output.h"

namespace {

const char *kUsage =
    "usage: fixel-lightmap MESH.obj [-l LIGHTS] [-o DIR] [options]\n"
    "  -l, --lights FILE          static lights, ambient and fog (docs/lightmap.md)\n"
    "  -o, --out DIR              output directory (default .)\n"
    "  -n, --name NAME            output file prefix (default: the OBJ's base name)\n"
    "  -t, --texels-per-unit T    light-map density (default 8)\n"
    "  -a, --atlas W[xH]          atlas page size in texels (default 256)\n"
    "  -p, --padding N            empty texels between charts (default 2)\n"
    "      --no-rotate            do not rotate charts when packing\n"
    "      --max-pages N          fail rather than write more pages (default 64)\n"
    "      --no-trim              keep every page at the full atlas size\n"
    "      --angle DEG            coplanar: normals within DEG degrees (default 2)\n"
    "      --distance D           coplanar: corners within D of the plane (default 1e-4 x diagonal)\n"
    "      --weld D               positions within D are one vertex (default 1e-5 x diagonal)\n"
    "      --chart-angle DEG      curved charts: grow across faces within DEG of the seed face\n"
    "                             (0..90, unfolded and flattened; default 0: coplanar sets)\n"
    "      --projection axis|plane  dominant axis plane (the seed's, default) or the chart's plane\n"
    "      --overbright 1|2|4     store irradiance / K; the pass draws with COMBINE scale K\n"
    "      --gamma srgb|G         8-bit pages through the sRGB curve or a power 1/G (default linear)\n"
    "      --bounces N            diffuse interreflection: N bounces (0..16, default 0)\n"
    "      --bounce-samples N     gather rays per texel and bounce (default 64)\n"
    "      --samples N            shadow/occlusion rays per texel for every soft light\n"
    "      --bias B               shadow ray offset (default 1e-4 x diagonal)\n"
    "      --flat-normals         light with face normals even where the OBJ has vn\n"
    "      --dilate N             dilation passes into the padding (default: the padding)\n"
    "  -j, --threads N            bake threads (default: all hardware threads)\n"
    "      --pass-size WxH        size of the generated pass file (default 160x120)\n"
    "      --camera EX,EY,EZ,TX,TY,TZ[,FOV]  camera of the pass file (default: above a corner)\n"
    "      --no-pass              do not write the pass file\n"
    "      --pass-textures inline       pass file textures as texels lines (the only form the pass\n"
    "                             format has: `file`, image lines, is refused)\n"
    "      --checker              pass file: a checker texture for materials without map_Kd\n"
    "      --pass-tolerance T     pass file: its tolerance line (default \"max=2 over=<0.1% of pixels>\")\n"
    "  -q, --quiet                errors only\n"
    "      --progress             progress line even when stderr is not a terminal\n"
    "  -h, --help\n";

int usage_error(const std::string &m) {
    std::fprintf(stderr, "fixel-lightmap: %s\n%s", m.c_str(), kUsage);
    return 2;
}

bool parse_num(const char *s, double &v) {
    char *end = nullptr;
    v = std::strtod(s, &end);
    return end && *end == 0 && end != s && std::isfinite(v);
}

bool parse_int(const char *s, int &v, int lo, int hi) {
    double d;
    if (!parse_num(s, d) || d != std::floor(d) || d < lo || d > hi) return false;
    v = int(d);
    return true;
}

bool parse_size(const char *s, int &w, int &h, int lo, int hi) {
    std::string a = s;
    size_t x = a.find('x');
    if (x == std::string::npos) {
        if (!parse_int(s, w, lo, hi)) return false;
        h = w;
        return true;
    }
    return parse_int(a.substr(0, x).c_str(), w, lo, hi) && parse_int(a.substr(x + 1).c_str(), h, lo, hi);
}

bool parse_list(const char *s, double *v, int min, int max, int &n) {
    std::string a = s;
    n = 0;
    size_t start = 0;
    while (n < max) {
        size_t c = a.find(',', start);
        std::string part = a.substr(start, c == std::string::npos ? std::string::npos : c - start);
        if (!parse_num(part.c_str(), v[n])) return false;
        n++;
        if (c == std::string::npos) break;
        start = c + 1;
        if (n == max) return false;
    }
    return n >= min;
}

// The atlas in figures, last line of every run: how much of what it allocates the
// polygons use, and how the charts are made.
void print_summary(const lm::Result &res) {
    size_t single = 0, faces = 0, largest = 0;
    for (const lm::Chart &c : res.charts) {
        faces += c.faces.size();
        single += c.faces.size() == 1;
        largest = std::max(largest, c.faces.size());
    }
    const lm::BakeStats &s = res.stats;
    std::printf("atlas: %zu charts (%zu of one face, %.1f faces a chart, the largest %zu) on %zu page%s, "
                "utilisation %.1f%% (%llu texels inside polygons / %llu in charts), pages %.1f%% full%s\n",
                res.charts.size(), single, res.charts.empty() ? 0.0 : double(faces) / double(res.charts.size()),
                largest, res.page_w.size(), res.page_w.size() == 1 ? "" : "s", 100 * lm::utilisation(s),
                (unsigned long long)s.inside, (unsigned long long)s.texels,
                s.page_texels ? 100.0 * double(s.texels) / double(s.page_texels) : 0.0,
                s.emissive_faces ? (", " + std::to_string(s.emissive_faces) + " emissive faces").c_str() : "");
}

}  // namespace

int main(int argc, char **argv) {
    using Clock = std::chrono::steady_clock;
    Clock::time_point t0 = Clock::now();
    lm::Options opt;
    lm::OutputOptions out;
    out.dir = ".";
    std::string mesh_path, lights_path;
    bool quiet = false, force_progress = false;
    std::string cmd = "fixel-lightmap";
    for (int i = 1; i < argc; i++) cmd += std::string(" ") + argv[i];
    out.command_line = cmd;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto value = [&](const char *&v) {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        const char *v = nullptr;
        if (a == "-h" || a == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "-l" || a == "--lights") {
            if (!value(v)) return usage_error(a + " needs a file");
            lights_path = v;
        } else if (a == "-o" || a == "--out") {
            if (!value(v)) return usage_error(a + " needs a directory");
            out.dir = v;
        } else if (a == "-n" || a == "--name") {
            if (!value(v) || !*v || std::strchr(v, '/')) return usage_error(a + " needs a file prefix");
            out.name = v;
        } else if (a == "-t" || a == "--texels-per-unit") {
            if (!value(v) || !parse_num(v, opt.chart.texels_per_unit) || !(opt.chart.texels_per_unit > 0))
                return usage_error(a + " needs a positive number");
        } else if (a == "-a" || a == "--atlas") {
            if (!value(v) || !parse_size(v, opt.pack.page_w, opt.pack.page_h, 4, 8192))
                return usage_error(a + " needs W or WxH, 4..8192");
        } else if (a == "-p" || a == "--padding") {
            if (!value(v) || !parse_int(v, opt.pack.padding, 0, 64)) return usage_error(a + " needs 0..64");
        } else if (a == "--no-rotate") {
            opt.pack.rotate = false;
        } else if (a == "--max-pages") {
            if (!value(v) || !parse_int(v, opt.pack.max_pages, 1, 4096)) return usage_error(a + " needs 1..4096");
        } else if (a == "--no-trim") {
            opt.trim = false;
        } else if (a == "--angle") {
            if (!value(v) || !parse_num(v, opt.chart.angle_deg) || opt.chart.angle_deg < 0 || opt.chart.angle_deg > 90)
                return usage_error(a + " needs 0..90 degrees");
        } else if (a == "--distance") {
            if (!value(v) || !parse_num(v, opt.chart.distance) || opt.chart.distance < 0)
                return usage_error(a + " needs a distance >= 0");
        } else if (a == "--weld") {
            if (!value(v) || !parse_num(v, opt.chart.weld) || opt.chart.weld < 0)
                return usage_error(a + " needs a distance >= 0");
        } else if (a == "--chart-angle") {
            // up to 90: faces are unfolded, not projected, so no face is seen edge-on
            if (!value(v) || !parse_num(v, opt.chart.chart_angle_deg) || opt.chart.chart_angle_deg < 0 ||
                opt.chart.chart_angle_deg > 90)
                return usage_error(a + " needs 0..90 degrees");
        } else if (a == "--bounces") {
            if (!value(v) || !parse_int(v, opt.bake.bounces, 0, 16)) return usage_error(a + " needs 0..16");
        } else if (a == "--bounce-samples") {
            if (!value(v) || !parse_int(v, opt.bake.bounce_samples, 1, 4096)) return usage_error(a + " needs 1..4096");
        } else if (a == "--gamma") {
            if (!value(v)) return usage_error(a + " needs srgb or a gamma 0.1..10");
            if (!std::strcmp(v, "srgb")) {
                out.curve.srgb = true;
            } else if (!parse_num(v, out.curve.gamma) || out.curve.gamma < 0.1 || out.curve.gamma > 10) {
                return usage_error(a + " needs srgb or a gamma 0.1..10");
            }
        } else if (a == "--projection") {
            if (!value(v)) return usage_error(a + " needs axis or plane");
            if (!std::strcmp(v, "axis")) opt.chart.plane_projection = false;
            else if (!std::strcmp(v, "plane")) opt.chart.plane_projection = true;
            else return usage_error(a + " needs axis or plane");
        } else if (a == "--overbright") {
            int k;
            if (!value(v) || !parse_int(v, k, 1, 4) || k == 3) return usage_error(a + " needs 1, 2 or 4");
            opt.bake.overbright = k;
        } else if (a == "--samples") {
            if (!value(v) || !parse_int(v, opt.bake.samples, 1, 1024)) return usage_error(a + " needs 1..1024");
        } else if (a == "--bias") {
            if (!value(v) || !parse_num(v, opt.bake.bias) || opt.bake.bias < 0) return usage_error(a + " needs >= 0");
        } else if (a == "--flat-normals") {
            opt.bake.flat_normals = true;
        } else if (a == "--dilate") {
            if (!value(v) || !parse_int(v, opt.bake.dilate, 0, 1024)) return usage_error(a + " needs 0..1024");
        } else if (a == "-j" || a == "--threads") {
            if (!value(v) || !parse_int(v, opt.bake.threads, 1, 256)) return usage_error(a + " needs 1..256");
        } else if (a == "--pass-size") {
            if (!value(v) || !parse_size(v, out.pass_w, out.pass_h, 1, 2048)) return usage_error(a + " needs WxH, 1..2048");
        } else if (a == "--camera") {
            double c[7];
            int n;
            if (!value(v) || !parse_list(v, c, 6, 7, n)) return usage_error(a + " needs EX,EY,EZ,TX,TY,TZ[,FOV]");
            out.camera.set = true;
            out.camera.eye = lm::Vec3{c[0], c[1], c[2]};
            out.camera.target = lm::Vec3{c[3], c[4], c[5]};
            if (n == 7) out.camera.fov = c[6];
            if (!(out.camera.fov > 1 && out.camera.fov < 170)) return usage_error("camera field of view: 1..170 degrees");
            if (lm::length(out.camera.eye - out.camera.target) <= 0) return usage_error("camera eye equals target");
        } else if (a == "--no-pass") {
            out.write_pass = false;
        } else if (a == "--pass-textures") {
            // Issue 17, L1: `file` wrote `image FILE` lines, which no tool reading pass
            // files accepts (docs/passes.md has no such command): refused until it has.
            if (!value(v) || std::strcmp(v, "inline")) {
                if (v && !std::strcmp(v, "file"))
                    return usage_error(a + " file: the pass format has no image command "
                                           "(fixel-sim and fixel-ref reject image lines); use inline");
                return usage_error(a + " needs inline");
            }
            out.inline_textures = true;
        } else if (a == "--checker") {
            out.checker = true;
        } else if (a == "--pass-tolerance") {
            if (!value(v) || !*v || std::strchr(v, '\n')) return usage_error(a + " needs a tolerance (max=M over=N ...)");
            out.tolerance = v;
        } else if (a == "-q" || a == "--quiet") {
            quiet = true;
        } else if (a == "--progress") {
            force_progress = true;
        } else if (!a.empty() && a[0] == '-') {
            return usage_error("unknown option " + a);
        } else if (mesh_path.empty()) {
            mesh_path = a;
        } else {
            return usage_error("more than one mesh given");
        }
    }
    if (mesh_path.empty()) return usage_error("no mesh given");
    if (out.name.empty()) out.name = std::filesystem::path(mesh_path).stem().string();
    if (out.name.empty()) out.name = "level";
    out.source = mesh_path;
    out.overbright = opt.bake.overbright;
    out.options = &opt;
    opt.bake.progress = !quiet && (force_progress || isatty(2));

    std::string err;
    lm::Mesh mesh;
    if (!lm::read_obj(mesh_path, mesh, err)) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
    }
    lm::Scene scene;
    if (!lights_path.empty()) {
        if (!lm::read_lights(lights_path, scene, err)) {
            std::fprintf(stderr, "%s\n", err.c_str());
            return 1;
        }
    }
    std::vector<std::string> warnings = mesh.warnings;
    std::vector<lm::Material> materials;
    lm::read_materials(mesh, materials, warnings);
    bool emissive = false;
    for (const lm::Material &mt : materials) emissive = emissive || mt.ke.x > 0 || mt.ke.y > 0 || mt.ke.z > 0;
    if (lights_path.empty() && !emissive) warnings.push_back("no lights file (-l): the light maps are black");
    else if (!lights_path.empty() && !emissive && scene.lights.empty() && scene.ambient.x == 0 &&
             scene.ambient.y == 0 && scene.ambient.z == 0)
        warnings.push_back(lights_path + ": no lights, no ambient and no emissive material: the light maps are black");
    if (mesh.ignored_statements)
        warnings.push_back(mesh_path + ": " + std::to_string(mesh.ignored_statements) +
                           " statement(s) ignored (lines, points, curves or unknown keywords)");
    if (opt.pack.page_w > 2048 || opt.pack.page_h > 2048)
        warnings.push_back("atlas pages larger than 2048 do not fit fixel textures (FX_MAX_SIZE)");

    auto print_warnings = [&]() {
        if (quiet) return;
        const size_t kShow = 20;
        for (size_t i = 0; i < warnings.size() && i < kShow; i++) std::fprintf(stderr, "warning: %s\n", warnings[i].c_str());
        if (warnings.size() > kShow) std::fprintf(stderr, "warning: ... and %zu more\n", warnings.size() - kShow);
    };
    lm::Result res;
    if (!lm::layout(mesh, opt, res, err)) {
        warnings.insert(warnings.end(), res.warnings.begin(), res.warnings.end());
        print_warnings();
        std::fprintf(stderr, "fixel-lightmap: %s\n", err.c_str());
        return 1;
    }
    if (!lm::bake(mesh, scene, opt, res, err, &materials)) {
        std::fprintf(stderr, "fixel-lightmap: %s\n", err.c_str());
        return 1;
    }
    warnings.insert(warnings.end(), res.warnings.begin(), res.warnings.end());
    std::vector<std::string> files;
    if (!lm::write_outputs(mesh, res, scene, out, files, warnings, err)) {
        std::fprintf(stderr, "fixel-lightmap: %s\n", err.c_str());
        return 1;
    }
    print_warnings();
    if (!quiet) {
        std::string sizes;
        for (size_t p = 0; p < res.page_w.size(); p++)
            sizes += (p ? ", " : "") + std::to_string(res.page_w[p]) + "x" + std::to_string(res.page_h[p]);
        double total = std::chrono::duration<double>(Clock::now() - t0).count();
        std::printf("%s: %zu faces (%u degenerate), %zu triangles -> %zu charts on %zu page%s (%s), "
                    "%llu texels\n",
                    mesh_path.c_str(), mesh.faces.size(), res.geo.degenerate_count, res.geo.tris.size(),
                    res.charts.size(), res.page_w.size(), res.page_w.size() == 1 ? "" : "s", sizes.c_str(),
                    (unsigned long long)res.stats.texels);
        std::printf("layout %.3f s, bvh %.3f s, bake %.3f s (%llu rays), total %.3f s\n", res.stats.seconds_layout,
                    res.stats.seconds_bvh, res.stats.seconds_bake, (unsigned long long)res.stats.rays, total);
        for (const std::string &f : files) std::printf("wrote %s\n", f.c_str());
        print_summary(res);
    }
    // stdout on a full disk or a closed pipe: the run is not reported as a success
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::fprintf(stderr, "fixel-lightmap: stdout: %s\n", std::strerror(errno));
        return 1;
    }
    return 0;
}
