// Images of the light-map builder: its pages written as PNG through libpng's simplified
// API, and base textures (map_Kd) read as PNG, JPEG (libjpeg) or TGA (read here): 8-bit
// RGBA, top row first, alpha straight.  Not OpenImageIO: linking it costs every run about
// 0.6 s and 130 MB of start-up (its 260 shared libraries are mapped and relocated before
// main).
#ifndef FIXEL_LIGHTMAP_LM_IMAGE_H
#define FIXEL_LIGHTMAP_LM_IMAGE_H

#include <cstdint>
#include <string>
#include <vector>

namespace lm {

// The PNG file of an image (`name` only names it in messages).
bool encode_png(const std::string &name, int width, int height, const std::vector<uint8_t> &rgba,
                std::vector<uint8_t> &png, std::string &err);

// Reads a PNG, JPEG or TGA file (told apart by their first bytes, not the name) of at most
// max_side texels a side; grey and RGB images get alpha 255.  TGA: types 1, 2, 3 and their
// run-length forms 9, 10, 11, 8-bit colour maps, 8-bit grey, 15/16, 24 and 32-bit colour,
// either origin.  False with `err` as "path: reason", leaving the outputs as they were.
bool read_image(const std::string &path, int max_side, int &width, int &height, std::vector<uint8_t> &rgba,
                std::string &err);
// The same from bytes in memory (`path` only names them in messages).
bool decode_image(const std::string &path, const std::vector<uint8_t> &bytes, int max_side, int &width, int &height,
                  std::vector<uint8_t> &rgba, std::string &err);

}  // namespace lm

#endif
