// What fixel-lightmap writes (docs/lightmap.md, "Outputs").
#ifndef FIXEL_LIGHTMAP_OUTPUT_H
#define FIXEL_LIGHTMAP_OUTPUT_H

#include <string>
#include <vector>

#include "lightmap.h"

namespace lm {

struct Camera {
    bool set = false;
    Vec3 eye, target;
    double fov = 60;  // vertical, degrees
};

struct OutputOptions {
    std::string dir;            // output directory
    std::string name;           // file prefix
    std::string source;         // the OBJ as given (for comments and MTL lookup)
    double overbright = 1;
    ToneCurve curve;            // how the 8-bit pages encode irradiance
    bool write_pass = true;
    int pass_w = 160, pass_h = 120;
    Camera camera;
    std::string command_line;   // recorded in the files' headers
    const Options *options = nullptr;  // recorded in the chart list
    bool inline_textures = true;  // pass file: texels inline (false: `image FILE` lines)
    bool checker = false;         // pass file: a checker for materials without map_Kd
    std::string tolerance;        // the pass file's tolerance line; empty: max=2 over=0.1%
};

// <name>.lm<k>.png, <name>.fog<k>.png (with fog), <name>.lm.obj (the mesh with its second
// UV set), <name>.lmview.obj/.mtl (light-map UVs as the only UVs, for any OBJ viewer),
// <name>.charts.json, <name>.pass.  `files` gets every path written.
bool write_outputs(const Mesh &mesh, const Result &res, const Scene &scene, const OutputOptions &opt,
                   std::vector<std::string> &files, std::vector<std::string> &warnings, std::string &err);

// The pieces, for the tests.
std::string obj_with_lightmap_uvs(const Mesh &mesh, const Result &res, const std::vector<std::string> &page_files,
                                  const std::string &header);
std::string charts_json(const Mesh &mesh, const Result &res, const std::vector<std::string> &page_files,
                        const std::vector<std::string> &fog_files, const Options *opt);

}  // namespace lm

#endif
