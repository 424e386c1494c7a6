// PNG for the light-map builder through libpng's simplified API: 8-bit RGBA, top row
// first, alpha straight.  Not OpenImageIO: linking it costs every run about 0.6 s and
// 130 MB of start-up (its 260 shared libraries are mapped and relocated before main).
#ifndef FIXEL_LIGHTMAP_PNG_IO_H
#define FIXEL_LIGHTMAP_PNG_IO_H

#include <cstdint>
#include <string>
#include <vector>

namespace lm {

// The PNG file of an image (`name` only names it in messages).
bool encode_png(const std::string &name, int width, int height, const std::vector<uint8_t> &rgba,
                std::vector<uint8_t> &png, std::string &err);
// Reads a PNG of at most max_side texels a side; grey and RGB images get alpha 255.
bool read_png(const std::string &path, int max_side, int &width, int &height, std::vector<uint8_t> &rgba,
              std::string &err);

}  // namespace lm

#endif
