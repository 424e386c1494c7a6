// The lights file of the light-map builder (docs/lightmap.md, "Lights file").
//
//   ambient R G B [occlusion=DIST] [samples=N]
//   point X Y Z [color=R,G,B] [intensity=I] [attenuation=C,L,Q] [radius=R] [samples=N] [range=D]
//   spot X Y Z DX DY DZ [cutoff=DEG] [exponent=E] and the options of point
//   directional DX DY DZ [color=R,G,B] [intensity=I] [angle=DEG] [samples=N]
//   emissive [intensity=I] [samples=N]   (faces whose material has Ke are area lights)
//   fog height=Y0,Y1 [density=D] [color=R,G,B]
#ifndef FIXEL_LIGHTMAP_LIGHTS_H
#define FIXEL_LIGHTMAP_LIGHTS_H

#include <string>
#include <vector>

#include "lm_math.h"

namespace lm {

struct Light {
    enum Kind { Point, Spot, Directional } kind = Point;
    Vec3 position;         // point, spot
    Vec3 direction;        // directional, spot: the direction the light travels (unit)
    double cutoff = 180;   // spot: half-angle of the cone in degrees, as GL_SPOT_CUTOFF
    double exponent = 0;   // spot: cos(angle to the axis)^exponent, as GL_SPOT_EXPONENT
    Vec3 color{1, 1, 1};
    double intensity = 1;
    double att_c = 1, att_l = 0, att_q = 0;  // 1 / (c + l d + q d^2), as glLight
    double radius = 0;     // point, spot: sphere radius for soft shadows
    double angle = 0;      // directional: apparent diameter in degrees (soft shadows)
    double range = 0;      // point, spot: no light beyond (0 = unlimited)
    int samples = 1;       // shadow rays per texel
    int line = 0;
};

struct Fog {
    bool enabled = false;
    double y0 = 0, y1 = 1;  // fully fogged at and below y0, clear at and above y1
    double density = 1;     // alpha at y0
    Vec3 color{0.5, 0.5, 0.5};
};

struct Scene {
    Vec3 ambient;              // added to every texel
    double ao_distance = 0;    // > 0: ambient scaled by the unoccluded fraction within it
    int ao_samples = 16;
    std::vector<Light> lights;
    double emissive_intensity = 1;  // emissive faces shine with radiance Ke x this / pi
    int emissive_samples = 16;      // shadow rays per texel to the emissive faces
    Fog fog;
};

bool parse_lights(const std::string &name, const std::string &text, Scene &scene, std::string &err);
bool read_lights(const std::string &path, Scene &scene, std::string &err);

}  // namespace lm

#endif
