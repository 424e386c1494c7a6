// Wavefront OBJ (and the few MTL statements the builder needs) for the light-map builder.
//
// Read: v (w and vertex colours ignored), vt, vn, f with any number of corners and the
// v, v/vt, v//vn, v/vt/vn forms (negative = relative), o, g, usemtl, mtllib, s, `\` line
// continuation; l, p and the free-form statements are counted and ignored.  The builder's
// own extension statements (`#lm vl`, `#lm fl`, see docs/lightmap.md: comments to every
// other reader) are read back too, as are the bare `vl`, `fl` of earlier versions.
// Errors are `file:line: message`; faces with fewer than 3 corners are reported as
// degenerate and skipped.
#ifndef FIXEL_LIGHTMAP_OBJ_H
#define FIXEL_LIGHTMAP_OBJ_H

#include <cstdint>
#include <string>
#include <vector>

#include "lm_math.h"

namespace lm {

struct Corner {
    int32_t v = -1, vt = -1, vn = -1;  // 0-based, -1 when absent
    int32_t vl = -1;                   // light-map texture vertex (extension), -1 absent
};

struct Face {
    uint32_t first = 0, count = 0;  // corners[first .. first + count)
    int32_t object = -1, group = -1, material = -1;  // indices into Mesh name tables
    int32_t smooth = 0;                              // `s` value, 0 = off
    int32_t lm_page = -1;                            // from `fl` (extension)
    uint32_t line = 0;                               // source line of the `f`
};

struct Mesh {
    std::string path;  // as given to read_obj, for messages
    std::vector<Vec3> positions;
    std::vector<Vec3> uvs;  // vt u v [w]
    std::vector<uint8_t> uv_dims;
    std::vector<Vec3> normals;
    std::vector<Vec2> lm_uvs;  // vl
    std::vector<Corner> corners;
    std::vector<Face> faces;
    std::vector<std::string> objects, groups, materials, mtllibs;
    std::vector<std::string> warnings;  // file:line: message
    uint32_t ignored_statements = 0;    // l, p, curves, unknown keywords
};

// Reads `path`.  Returns false with `err` = "file:line: message" on malformed input.
bool read_obj(const std::string &path, Mesh &mesh, std::string &err);
// The same from memory (`name` is used in messages).
bool parse_obj(const std::string &name, const std::string &text, Mesh &mesh, std::string &err);

struct Material {
    std::string name;
    Vec3 kd{1, 1, 1};
    Vec3 ke{0, 0, 0};    // emission: faces of this material are area lights
    std::string map_kd;  // as written, resolved against the .mtl's directory by the caller
    // map_Kd as read_materials read it (PNG, JPEG or TGA; none when absent or unreadable):
    // RGBA, top row first
    int tex_w = 0, tex_h = 0;
    std::vector<uint8_t> tex;
};
// Reads the newmtl / Kd / Ke / map_Kd statements of an MTL file (missing file: false, err set).
bool read_mtl(const std::string &path, std::vector<Material> &out, std::string &err);

// The materials of every `mtllib` of the mesh (paths relative to the OBJ), with their
// map_Kd textures (relative to the .mtl); a library that cannot be read is a warning (its
// materials are white, not emissive), as is a texture (its material reflects Kd alone).
void read_materials(const Mesh &mesh, std::vector<Material> &out, std::vector<std::string> &warnings);

// Formats a double so that it reads back exactly (shortest of %.9g/%.17g that round-trips).
std::string fmt_num(double v);

}  // namespace lm

#endif
