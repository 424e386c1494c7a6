// Pixel conversions shared by the host tools (no library dependencies).
//
// Every image the tools write or compare is 8-bit RGBA, top row first.
//  - fixel buffers are converted from their colour format (layouts per fixel.h):
//    565 expands r5 -> (r5 << 3) | (r5 >> 2), g6 -> (g6 << 2) | (g6 >> 4), alpha 255;
//    xrgb8888 gets alpha 255.
//  - the OSMesa image (always RGBA8) is brought to the same format: for rgb565 and
//    rgb565be every channel is quantized as GL does when it writes an 8-bit value to
//    a 565 buffer, r5 = round(r8 * 31 / 255), g6 = round(g8 * 63 / 255), and expanded
//    back the same way; alpha 255.  For xrgb8888 alpha becomes 255.
#ifndef FIXEL_TOOLS_PIXELS_H
#define FIXEL_TOOLS_PIXELS_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "passfile.h"

namespace px {

// Bytes per pixel of a colour buffer format.
int format_bytes(pf::Sym fmt);

// Converts a colour buffer in `fmt` (rows of `stride` bytes, top row first) to RGBA8.
void to_rgba8(pf::Sym fmt, const uint8_t *data, int width, int height, size_t stride,
              std::vector<uint8_t> &out);

// Brings an RGBA8 reference image to what a buffer of `fmt` can hold (see above).
void quantize_reference(pf::Sym fmt, std::vector<uint8_t> &rgba);

// Reverses the row order of an RGBA8 image in place (bottom-first <-> top-first).
void flip_rows(std::vector<uint8_t> &rgba, int width, int height);

inline uint8_t expand5(unsigned v) { return static_cast<uint8_t>((v << 3) | (v >> 2)); }
inline uint8_t expand6(unsigned v) { return static_cast<uint8_t>((v << 2) | (v >> 4)); }
// round(c * 31 / 255) and round(c * 63 / 255): no ties occur for 8-bit c.
inline unsigned quant5(unsigned c) { return (c * 62u + 255u) / 510u; }
inline unsigned quant6(unsigned c) { return (c * 126u + 255u) / 510u; }

}  // namespace px

#endif
