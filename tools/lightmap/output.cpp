#include "output.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "output_file.h"
#include "lm_image.h"

namespace lm {

namespace fs = std::filesystem;

namespace {

std::string json_str(const std::string &s) {
    std::string o = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') o += '\\', o += char(c);
        else if (c == '\n') o += "\\n";
        else if (c == '\t') o += "\\t";
        else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else o += char(c);
    }
    return o + "\"";
}

std::string num6(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string num8(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.8g", v);
    return b;
}

std::string vec_json(Vec3 v) { return "[" + fmt_num(v.x) + ", " + fmt_num(v.y) + ", " + fmt_num(v.z) + "]"; }

// Every output goes into one staged set (tools/harness/output_file.h): checked writes to
// temporary files, renamed into place by write_outputs only when all of them were
// written, so a full disk neither passes for success nor leaves a half-replaced set
// (issue 17, T1 and T4).
bool write_text(outf::Staged &set, const std::string &path, const std::string &text, std::string &err) {
    return set.stage(path, text, err);
}

// A page or fog map as PNG, staged with the other outputs.
bool stage_png(outf::Staged &set, const std::string &path, int w, int h, const std::vector<uint8_t> &rgba,
               std::string &err) {
    std::vector<uint8_t> png;
    return encode_png(path, w, h, rgba, png, err) && set.stage(path, png.data(), png.size(), err);
}

std::string join(const std::string &dir, const std::string &name) { return (fs::path(dir) / name).string(); }

const char *axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

}  // namespace

std::string obj_with_lightmap_uvs(const Mesh &m, const Result &res, const std::vector<std::string> &page_files,
                                  const std::string &header) {
    std::ostringstream o;
    o << header;
    o << "# Second UV set (fixel-lightmap extension, docs/lightmap.md), in comments that other\n"
         "# OBJ readers skip: `#lm vl S T` are light-map texture vertices (1-based, like vt;\n"
         "# t = 0 is the bottom row of the page), and the `#lm fl PAGE L1 .. Ln` after each face\n"
         "# gives its page and the vl index of each corner.\n";
    for (size_t p = 0; p < page_files.size(); p++)
        o << "# page " << p << ": " << page_files[p] << " " << res.page_w[p] << "x" << res.page_h[p] << "\n";
    for (const std::string &l : m.mtllibs) o << "mtllib " << l << "\n";
    for (const Vec3 &p : m.positions) o << "v " << fmt_num(p.x) << " " << fmt_num(p.y) << " " << fmt_num(p.z) << "\n";
    for (size_t i = 0; i < m.uvs.size(); i++) {
        o << "vt " << fmt_num(m.uvs[i].x);
        if (m.uv_dims[i] > 1) o << " " << fmt_num(m.uvs[i].y);
        if (m.uv_dims[i] > 2) o << " " << fmt_num(m.uvs[i].z);
        o << "\n";
    }
    for (const Vec3 &n : m.normals) o << "vn " << fmt_num(n.x) << " " << fmt_num(n.y) << " " << fmt_num(n.z) << "\n";
    // Light-map texture vertices, shared where equal.
    std::map<std::pair<double, double>, size_t> vl_index;
    std::vector<Vec2> vl;
    std::vector<size_t> corner_vl(m.corners.size(), 0);
    for (size_t f = 0; f < m.faces.size(); f++) {
        if (res.face_chart[f] < 0) continue;
        const Face &fc = m.faces[f];
        for (uint32_t k = 0; k < fc.count; k++) {
            LmUv uv = corner_uv(m, res, uint32_t(f), fc.first + k);
            auto key = std::make_pair(uv.s, uv.t);
            auto it = vl_index.find(key);
            if (it == vl_index.end()) {
                it = vl_index.emplace(key, vl.size()).first;
                vl.push_back(Vec2{uv.s, uv.t});
            }
            corner_vl[fc.first + k] = it->second;
        }
    }
    for (const Vec2 &t : vl) o << "#lm vl " << fmt_num(t.x) << " " << fmt_num(t.y) << "\n";
    int32_t obj = -2, grp = -2, mat = -2, smooth = -1;
    for (size_t f = 0; f < m.faces.size(); f++) {
        const Face &fc = m.faces[f];
        if (res.face_chart[f] < 0) {
            o << "# degenerate face of line " << fc.line << " skipped\n";
            continue;
        }
        if (fc.object != obj && fc.object >= 0) o << "o " << m.objects[size_t(fc.object)] << "\n";
        obj = fc.object;
        if (fc.group != grp) o << "g " << (fc.group >= 0 ? m.groups[size_t(fc.group)] : std::string("default")) << "\n";
        grp = fc.group;
        if (fc.material != mat && fc.material >= 0) o << "usemtl " << m.materials[size_t(fc.material)] << "\n";
        mat = fc.material;
        if (fc.smooth != smooth) {
            if (fc.smooth) o << "s " << fc.smooth << "\n";
            else o << "s off\n";
        }
        smooth = fc.smooth;
        o << "f";
        for (uint32_t k = 0; k < fc.count; k++) {
            const Corner &c = m.corners[fc.first + k];
            o << " " << c.v + 1;
            if (c.vt >= 0 || c.vn >= 0) o << "/";
            if (c.vt >= 0) o << c.vt + 1;
            if (c.vn >= 0) o << "/" << c.vn + 1;
        }
        o << "\n#lm fl " << res.charts[size_t(res.face_chart[f])].page;
        for (uint32_t k = 0; k < fc.count; k++) o << " " << corner_vl[fc.first + k] + 1;
        o << "\n";
    }
    return o.str();
}

std::string charts_json(const Mesh &m, const Result &res, const std::vector<std::string> &page_files,
                        const std::vector<std::string> &fog_files, const Options *opt) {
    std::ostringstream o;
    o << "{\n  \"generator\": \"fixel-lightmap\",\n  \"source\": " << json_str(m.path) << ",\n";
    if (opt) {
        o << "  \"options\": {\"texels_per_unit\": " << fmt_num(opt->chart.texels_per_unit)
          << ", \"atlas\": [" << opt->pack.page_w << ", " << opt->pack.page_h << "], \"padding\": " << opt->pack.padding
          << ", \"rotate\": " << (opt->pack.rotate ? "true" : "false")
          << ", \"angle_tolerance\": " << fmt_num(opt->chart.angle_deg)
          << ", \"distance_tolerance\": " << fmt_num(res.geo.distance)
          << ", \"weld_distance\": " << fmt_num(res.geo.weld_distance)
          << ", \"chart_angle\": " << fmt_num(opt->chart.chart_angle_deg)
          << ", \"bounces\": " << opt->bake.bounces << ", \"bounce_samples\": " << opt->bake.bounce_samples
          << ", \"projection\": " << (opt->chart.plane_projection ? "\"plane\"" : "\"axis\"")
          << ", \"overbright\": " << fmt_num(opt->bake.overbright) << "},\n";
    }
    o << "  \"pages\": [";
    for (size_t p = 0; p < res.page_w.size(); p++) {
        o << (p ? ",\n    " : "\n    ") << "{\"index\": " << p << ", \"width\": " << res.page_w[p]
          << ", \"height\": " << res.page_h[p];
        if (p < page_files.size()) o << ", \"lightmap\": " << json_str(page_files[p]);
        if (p < fog_files.size()) o << ", \"fog\": " << json_str(fog_files[p]);
        o << "}";
    }
    o << "\n  ],\n  \"charts\": [";
    for (size_t i = 0; i < res.charts.size(); i++) {
        const Chart &c = res.charts[i];
        o << (i ? ",\n    " : "\n    ") << "{\"id\": " << i << ", \"page\": " << c.page << ", \"x\": " << c.x
          << ", \"y\": " << c.y << ", \"w\": " << c.w << ", \"h\": " << c.h
          << ", \"rotated\": " << (c.rotated ? "true" : "false") << ", \"flattening\": \""
          << (c.flattening == Flattening::projected ? "projected" : c.flattening == Flattening::unfolded ? "unfolded" : "conformal")
          << "\", \"axis\": \"" << axis_name(c.axis)
          << "\", \"normal\": " << vec_json(c.normal) << ", \"u_axis\": " << vec_json(c.U)
          << ", \"v_axis\": " << vec_json(c.V) << ", \"aabb\": [" << fmt_num(c.umin) << ", " << fmt_num(c.vmin)
          << ", " << fmt_num(c.umax) << ", " << fmt_num(c.vmax) << "], \"texels_per_unit\": " << fmt_num(c.scale)
          << ", \"scaled_down\": " << (c.scaled_down ? "true" : "false") << ", \"area\": " << fmt_num(c.area)
          << ", \"faces\": [";
        for (size_t k = 0; k < c.faces.size(); k++) o << (k ? ", " : "") << c.faces[k];
        o << "]}";
    }
    o << "\n  ],\n  \"faces\": [";
    for (size_t f = 0; f < m.faces.size(); f++) {
        const Face &fc = m.faces[f];
        o << (f ? ",\n    " : "\n    ") << "{\"face\": " << f << ", \"line\": " << fc.line
          << ", \"chart\": " << res.face_chart[f];
        if (fc.group >= 0) o << ", \"group\": " << json_str(m.groups[size_t(fc.group)]);
        if (fc.material >= 0) o << ", \"material\": " << json_str(m.materials[size_t(fc.material)]);
        o << "}";
    }
    o << "\n  ],\n  \"stats\": {\"faces\": " << m.faces.size() << ", \"degenerate\": " << res.geo.degenerate_count
      << ", \"triangles\": " << res.geo.tris.size() << ", \"charts\": " << res.charts.size()
      << ", \"pages\": " << res.page_w.size() << ", \"texels\": " << res.stats.texels
      << ", \"sampled\": " << res.stats.sampled << ", \"inside\": " << res.stats.inside
      << ", \"page_texels\": " << res.stats.page_texels << ", \"utilisation\": " << fmt_num(utilisation(res.stats))
      << ", \"emissive_faces\": " << res.stats.emissive_faces << ", \"rays\": " << res.stats.rays << "}\n}\n";
    return o.str();
}

namespace {

// The scene as a pass file (docs/lightmap.md, "Pass file"): light map, texture map, fog map
// and the final image, in the pass format's texture syntax (docs/passes.md).
std::string rel(const std::string &path, const std::string &dir);

struct PassTexture {
    std::string name;
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;  // top row first (PNG order); empty: generated (checker)
    std::string file;           // for `image FILE` (file mode)
    std::string checker[2];     // generated: two rgba8888 hex values
    bool repeat = false;
};

std::string hex8(const uint8_t *p) {
    char b[12];
    std::snprintf(b, sizeof b, "%02x%02x%02x%02x", p[0], p[1], p[2], p[3]);
    return b;
}

std::string texture_block(const PassTexture &t, bool inline_texels) {
    std::string s = "texture " + t.name + " rgba8888 " + std::to_string(t.w) + " " + std::to_string(t.h) + "\n";
    if (!t.checker[0].empty()) {
        s += "checker " + t.checker[0] + " " + t.checker[1] + " size=8\n";
    } else if (!inline_texels && !t.file.empty()) {
        s += "image " + t.file + "\n";
    } else {
        // Rows t = 0 first: the PNG's bottom row first.
        for (int y = t.h - 1; y >= 0; y--) {
            s += "texels";
            for (int x = 0; x < t.w; x++) s += " " + hex8(&t.rgba[(size_t(y) * size_t(t.w) + size_t(x)) * 4]);
            s += "\n";
        }
    }
    s += "end\ntexture_filter " + t.name + " linear linear\ntexture_wrap " + t.name +
         (t.repeat ? " repeat repeat\n" : " clamp_to_edge clamp_to_edge\n");
    return s;
}

std::string pass_file(const Mesh &m, const Result &res, const Scene &scene, const OutputOptions &o,
                      const std::vector<PassTexture> &pages, const std::vector<PassTexture> &fogs,
                      const std::vector<Material> &mats, const std::vector<PassTexture> &mat_tex,
                      std::vector<std::string> &warnings) {
    std::ostringstream s;
    const Geometry &g = res.geo;
    Vec3 centre = (g.bmin + g.bmax) * 0.5;
    Camera cam = o.camera;
    if (!cam.set) {
        cam.target = centre;
        cam.eye = centre + normalize(Vec3{0.55, 0.8, 0.95}) * (g.diagonal * 0.95);
    }
    Vec3 f = normalize(cam.target - cam.eye);
    Vec3 up{0, 1, 0};
    if (std::fabs(dot(f, up)) > 0.999) up = Vec3{0, 0, 1};
    Vec3 sx = normalize(cross(f, up)), ux = cross(sx, f);
    double mv[16] = {sx.x, ux.x, -f.x, 0, sx.y, ux.y, -f.y, 0, sx.z, ux.z, -f.z, 0,
                     -dot(sx, cam.eye), -dot(ux, cam.eye), dot(f, cam.eye), 1};
    // Near plane just before the mesh's bounding box (S15.16 keeps ~5 digits of a small
    // frustum: a near plane of 0.01 would move fixel's image against GL's).
    double dist = length(cam.eye - centre);
    Vec3 out{};
    for (int a = 0; a < 3; a++) out[a] = std::max({g.bmin[a] - cam.eye[a], 0.0, cam.eye[a] - g.bmax[a]});
    double zn = 0.9 * length(out), zf = dist + g.diagonal;
    if (zn < 0.05 * zf) zn = 0.05 * zf;
    double th = std::tan(cam.fov * 0.5 * 3.14159265358979323846 / 180.0) * zn;
    double tw = th * double(o.pass_w) / double(o.pass_h);
    for (int a = 0; a < 3; a++)
        if (std::fabs(g.bmin[a]) > 30000 || std::fabs(g.bmax[a]) > 30000) {
            warnings.push_back("pass file: coordinates beyond 30000 do not fit S15.16");
            break;
        }
    // The small end (issue 17, L2): S15.16 steps are 1/65536, so a mesh a few thousand
    // steps across has its vertices on a coarse grid, and a frustum of less than 64 steps
    // (a 1e-5 scale of a room makes it 0) draws nothing or the wrong image.
    if (g.diagonal < 4096.0 / 65536.0 || std::min({th, tw, zn}) < 64.0 / 65536.0)
        warnings.push_back("pass file: the mesh is too small for S15.16 (bounding box diagonal " +
                           num8(g.diagonal) + ", frustum half-height " + num8(th) +
                           "): its vertices and frustum lose their precision (under 1/16 across or "
                           "a frustum under 64/65536); scale the mesh up");

    s << "# " << o.name << ".pass: generated by fixel-lightmap from " << o.source << "\n";
    s << "# " << o.command_line << "\n";
    s << "# The seed's sequence: light map, texture map, fog map, final (base texture on unit 0,\n";
    s << "# light map on unit 1).  docs/lightmap.md, section 6.\n";
    s << "size " << o.pass_w << " " << o.pass_h << "\ncolor_buffer rgba8888\ndepth_buffer 24\n";
    s << "note Light-mapped scene baked by fixel-lightmap from " << fs::path(o.source).filename().string() << "\n";
    // Measured on the room: fixel within 1 LSB of softpipe, 3 of llvmpipe on 2 pixels,
    // the two drivers 2 apart.
    s << "tolerance " << (o.tolerance.empty() ? "max=2 over=" + std::to_string(o.pass_w * o.pass_h / 1000) : o.tolerance)
      << "\n\n";
    for (const PassTexture &t : pages) s << texture_block(t, o.inline_textures);
    for (const PassTexture &t : fogs) s << texture_block(t, o.inline_textures);
    for (const PassTexture &t : mat_tex)
        if (!t.name.empty()) s << texture_block(t, o.inline_textures);
    s << "\nmatrix_mode projection\nfrustum " << num8(-tw) << " " << num8(tw) << " " << num8(-th) << " " << num8(th)
      << " " << num8(zn) << " " << num8(zf) << "\nmatrix_mode modelview\nload_matrix";
    for (double v : mv) s << " " << num8(v);
    s << "\nenable depth_test\nenable cull_face\n\n";

    // One array per (material, page), triangles, at most 65535 vertices each.
    struct Group {
        int32_t mat;
        int page;
        std::vector<std::string> verts;
    };
    std::map<std::pair<int32_t, int>, size_t> gi;
    std::vector<Group> groups;
    for (const Tri &t : g.tris) {
        int32_t ci = res.face_chart[t.face];
        if (ci < 0) continue;
        const Face &fc = m.faces[t.face];
        int page = res.charts[size_t(ci)].page;
        auto key = std::make_pair(fc.material, page);
        auto it = gi.find(key);
        if (it == gi.end() || groups[it->second].verts.size() >= 65535 - 2) {
            groups.push_back(Group{fc.material, page, {}});
            gi[key] = groups.size() - 1;
            it = gi.find(key);
        }
        Group &gr = groups[it->second];
        for (int k = 0; k < 3; k++) {
            const Corner &c = m.corners[t.c[k]];
            Vec3 p = m.positions[size_t(c.v)];
            Vec3 uv = c.vt >= 0 ? m.uvs[size_t(c.vt)] : Vec3{};
            LmUv l = corner_uv(m, res, t.face, t.c[k]);
            gr.verts.push_back("v " + num6(p.x) + " " + num6(p.y) + " " + num6(p.z) + " tc 0 " + num8(uv.x) + " " +
                               num8(uv.y) + " tc 1 " + num8(l.s) + " " + num8(l.t));
        }
    }
    for (size_t i = 0; i < groups.size(); i++) {
        s << "array g" << i << "\n";
        for (const std::string &v : groups[i].verts) s << "  " << v << "\n";
        s << "end\n";
    }
    auto material = [&](int32_t mat) -> int {
        if (mat < 0) return -1;
        for (size_t i = 0; i < mats.size(); i++)
            if (mats[i].name == m.materials[size_t(mat)]) return int(i);
        return -1;
    };
    auto mat_color = [&](int32_t mat) {
        int i = material(mat);
        Vec3 kd = i >= 0 ? mats[size_t(i)].kd : Vec3{1, 1, 1};
        // k/255 values, so that fixel's S15.16 and GL's double give the same byte
        auto c = [](double v) {
            char b[24];
            std::snprintf(b, sizeof b, "%.12g", std::lround(std::min(1.0, std::max(0.0, v)) * 255) / 255.0);
            return std::string(b);
        };
        return "color " + c(kd.x) + " " + c(kd.y) + " " + c(kd.z) + " 1\n";
    };
    const int K = o.overbright >= 4 ? 4 : o.overbright >= 2 ? 2 : 1;
    auto unit1 = [&](const std::string &tex, bool lightmap) {
        std::string out = "active_texture 1\nbind_texture " + tex + "\nenable texture_2d\n";
        if (!lightmap) return out + "tex_env texture_env_mode replace\n";
        if (K == 1) return out + "tex_env texture_env_mode modulate\n";
        return out + "tex_env texture_env_mode combine\ntex_env combine_rgb modulate\ntex_env src0_rgb previous\n"
                     "tex_env src1_rgb texture\ntex_env rgb_scale " + std::to_string(K) + "\n";
    };
    enum Show { LightMap, TextureMap, FogMap, Final };
    auto draw_all = [&](Show what) {
        std::string out;
        for (size_t i = 0; i < groups.size(); i++) {
            const Group &gr = groups[i];
            int mi = material(gr.mat);
            bool base = what == TextureMap || what == Final;
            bool tex = base && mi >= 0 && !mat_tex[size_t(mi)].name.empty();
            out += base ? mat_color(gr.mat) : std::string("color 1 1 1 1\n");
            out += "active_texture 0\n";
            if (tex) out += "bind_texture " + mat_tex[size_t(mi)].name + "\nenable texture_2d\ntex_env texture_env_mode modulate\n";
            else out += "disable texture_2d\n";
            if (what == LightMap || what == Final) out += unit1(pages[size_t(gr.page)].name, true);
            else if (what == FogMap) out += unit1(fogs[size_t(gr.page)].name, false);
            else out += "active_texture 1\ndisable texture_2d\n";
            out += "draw_arrays g" + std::to_string(i) + " triangles 0 " + std::to_string(gr.verts.size()) + "\n";
        }
        return out;
    };
    const bool fog = scene.fog.enabled && !fogs.empty();
    s << "\npass lightmap\nnote The light map alone (unit 1 over white).\nclear_color 0 0 0 1\nclear color depth\n"
      << draw_all(LightMap);
    s << "\npass texture\nnote The texture map alone (unit 0).\nclear color depth\n" << draw_all(TextureMap);
    if (fog) {
        s << "\npass fog\nnote The fog map alone, blended over black.\nclear color depth\nenable blend\n"
             "blend_func src_alpha one_minus_src_alpha\n"
          << draw_all(FogMap) << "disable blend\n";
    }
    s << "\npass final\nnote Texture map x light map in one pass (two units)"
      << (fog ? ", then the fog map blended over it with depth_func equal" : "") << ".\nclear color depth\n"
      << draw_all(Final);
    if (fog) {
        s << "depth_func equal\ndepth_mask 0\nenable blend\nblend_func src_alpha one_minus_src_alpha\n"
          << draw_all(FogMap) << "disable blend\ndepth_mask 1\ndepth_func less\n";
    }
    return s.str();
}

std::string rel(const std::string &path, const std::string &dir) {
    std::error_code ec;
    fs::path r = fs::relative(fs::absolute(path, ec), fs::absolute(dir, ec), ec);
    if (ec || r.empty()) return path;
    return r.generic_string();
}

}  // namespace

bool write_outputs(const Mesh &m, const Result &res, const Scene &scene, const OutputOptions &o,
                   std::vector<std::string> &files, std::vector<std::string> &warnings, std::string &err) {
    std::error_code ec;
    fs::create_directories(o.dir, ec);
    if (ec) {
        err = o.dir + ": " + ec.message();
        return false;
    }
    outf::Staged set;
    std::vector<std::string> lm_files, fog_files;
    for (size_t p = 0; p < res.pages.size(); p++) {
        std::string name = o.name + ".lm" + std::to_string(p) + ".png";
        if (!stage_png(set, join(o.dir, name), res.pages[p].w, res.pages[p].h,
                              encode_lightmap(res.pages[p], o.overbright, o.curve), err))
            return false;
        files.push_back(join(o.dir, name));
        lm_files.push_back(name);
        if (scene.fog.enabled) {
            std::string fname = o.name + ".fog" + std::to_string(p) + ".png";
            if (!stage_png(set, join(o.dir, fname), res.pages[p].w, res.pages[p].h,
                                  encode_fog(res.pages[p], scene.fog), err))
                return false;
            files.push_back(join(o.dir, fname));
            fog_files.push_back(fname);
        }
    }
    std::string header = "# " + o.name + ".lm.obj: " + o.source + " with light-map UVs, by fixel-lightmap\n# " +
                         o.command_line + "\n";
    std::string path = join(o.dir, o.name + ".lm.obj");
    if (!write_text(set, path, obj_with_lightmap_uvs(m, res, lm_files, header), err)) return false;
    files.push_back(path);

    // The viewer copy: light-map UVs as the only texture coordinates, one material a page.
    {
        std::ostringstream v, mtl;
        v << "# " << o.name << ".lmview.obj: light-map UVs as vt, for viewing the bake in any OBJ viewer\n";
        v << "mtllib " << o.name << ".lmview.mtl\n";
        for (const Vec3 &p : m.positions) v << "v " << fmt_num(p.x) << " " << fmt_num(p.y) << " " << fmt_num(p.z) << "\n";
        for (const Vec3 &n : m.normals) v << "vn " << fmt_num(n.x) << " " << fmt_num(n.y) << " " << fmt_num(n.z) << "\n";
        size_t vt = 0;
        for (size_t f = 0; f < m.faces.size(); f++) {
            if (res.face_chart[f] < 0) continue;
            const Face &fc = m.faces[f];
            for (uint32_t k = 0; k < fc.count; k++) {
                LmUv uv = corner_uv(m, res, uint32_t(f), fc.first + k);
                v << "vt " << fmt_num(uv.s) << " " << fmt_num(uv.t) << "\n";
            }
        }
        int page = -1;
        for (size_t f = 0; f < m.faces.size(); f++) {
            if (res.face_chart[f] < 0) continue;
            const Face &fc = m.faces[f];
            int pg = res.charts[size_t(res.face_chart[f])].page;
            if (pg != page) v << "usemtl lightmap" << pg << "\n";
            page = pg;
            v << "f";
            for (uint32_t k = 0; k < fc.count; k++) {
                const Corner &c = m.corners[fc.first + k];
                v << " " << c.v + 1 << "/" << ++vt;
                if (c.vn >= 0) v << "/" << c.vn + 1;
            }
            v << "\n";
        }
        for (size_t p = 0; p < lm_files.size(); p++)
            mtl << "newmtl lightmap" << p << "\nKa 1 1 1\nKd 1 1 1\nillum 0\nmap_Ka " << lm_files[p] << "\nmap_Kd "
                << lm_files[p] << "\n\n";
        std::string vp = join(o.dir, o.name + ".lmview.obj"), mp = join(o.dir, o.name + ".lmview.mtl");
        if (!write_text(set, vp, v.str(), err) || !write_text(set, mp, mtl.str(), err)) return false;
        files.push_back(vp);
        files.push_back(mp);
    }
    path = join(o.dir, o.name + ".charts.json");
    if (!write_text(set, path, charts_json(m, res, lm_files, fog_files, o.options), err)) return false;
    files.push_back(path);

    if (o.write_pass) {
        std::vector<PassTexture> pages, fogs;
        for (size_t p = 0; p < res.pages.size(); p++) {
            PassTexture t;
            t.name = "lm" + std::to_string(p);
            t.w = res.pages[p].w;
            t.h = res.pages[p].h;
            t.rgba = encode_lightmap(res.pages[p], o.overbright, o.curve);
            t.file = lm_files[p];
            pages.push_back(t);
            if (scene.fog.enabled) {
                t.name = "fog" + std::to_string(p);
                t.rgba = encode_fog(res.pages[p], scene.fog);
                t.file = fog_files[p];
                fogs.push_back(t);
            }
        }
        // Base textures from the OBJ's material libraries (map_Kd), or a checker of the
        // material's colour with --checker.
        std::vector<Material> mats;
        std::vector<fs::path> mat_dir;  // map_Kd is relative to its .mtl
        std::vector<PassTexture> mat_tex;
        fs::path objdir = fs::path(o.source).parent_path();
        for (const std::string &lib : m.mtllibs) {
            std::string e;
            fs::path lp = objdir / lib;
            read_mtl(lp.string(), mats, e);  // a library that cannot be read: read_materials warned
            mat_dir.resize(mats.size(), lp.parent_path());
        }
        for (size_t i = 0; i < mats.size(); i++) {
            PassTexture t;
            if (!mats[i].map_kd.empty()) {
                fs::path tp = mat_dir[i] / mats[i].map_kd;
                std::string e;
                // fixel textures stop at 2048 (FX_MAX_SIZE)
                if (read_image(tp.string(), 2048, t.w, t.h, t.rgba, e)) {
                    t.name = "mat" + std::to_string(i);
                    t.file = rel(tp.string(), o.dir);
                } else {
                    warnings.push_back(e + " (material " + mats[i].name + " drawn untextured)");
                }
            } else if (o.checker) {
                t.name = "mat" + std::to_string(i);
                t.w = t.h = 64;
                uint8_t c0[4] = {255, 255, 255, 255}, c1[4] = {200, 200, 200, 255};
                t.checker[0] = hex8(c0);
                t.checker[1] = hex8(c1);
            }
            t.repeat = true;
            mat_tex.push_back(t);
        }
        path = join(o.dir, o.name + ".pass");
        if (!write_text(set, path, pass_file(m, res, scene, o, pages, fogs, mats, mat_tex, warnings), err))
            return false;
        files.push_back(path);
    }
    return set.commit(err);
}

}  // namespace lm
