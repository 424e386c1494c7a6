#include "pixels.h"

#include <algorithm>
#include <cstring>

namespace px {

int format_bytes(pf::Sym fmt) {
    switch (fmt) {
    case pf::Sym::Rgb565:
    case pf::Sym::Rgb565be:
        return 2;
    default:
        return 4;
    }
}

void to_rgba8(pf::Sym fmt, const uint8_t *data, int width, int height, size_t stride,
              std::vector<uint8_t> &out) {
    out.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4u, 0);
    for (int y = 0; y < height; y++) {
        const uint8_t *row = data + static_cast<size_t>(y) * stride;
        uint8_t *o = &out[static_cast<size_t>(y) * static_cast<size_t>(width) * 4u];
        for (int x = 0; x < width; x++, o += 4) {
            switch (fmt) {
            case pf::Sym::Rgb565:
            case pf::Sym::Rgb565be: {
                const uint8_t *p = row + 2 * x;
                unsigned v = fmt == pf::Sym::Rgb565 ? (p[0] | (p[1] << 8)) : (p[1] | (p[0] << 8));
                o[0] = expand5((v >> 11) & 31u);
                o[1] = expand6((v >> 5) & 63u);
                o[2] = expand5(v & 31u);
                o[3] = 255;
                break;
            }
            case pf::Sym::Xrgb8888: {
                const uint8_t *p = row + 4 * x;   // bytes B, G, R, X
                o[0] = p[2];
                o[1] = p[1];
                o[2] = p[0];
                o[3] = 255;
                break;
            }
            default: {
                const uint8_t *p = row + 4 * x;
                std::memcpy(o, p, 4);
                break;
            }
            }
        }
    }
}

void quantize_reference(pf::Sym fmt, std::vector<uint8_t> &rgba) {
    for (size_t k = 0; k + 3 < rgba.size(); k += 4) {
        if (fmt == pf::Sym::Rgb565 || fmt == pf::Sym::Rgb565be) {
            rgba[k] = expand5(quant5(rgba[k]));
            rgba[k + 1] = expand6(quant6(rgba[k + 1]));
            rgba[k + 2] = expand5(quant5(rgba[k + 2]));
            rgba[k + 3] = 255;
        } else if (fmt == pf::Sym::Xrgb8888) {
            rgba[k + 3] = 255;
        }
    }
}

void flip_rows(std::vector<uint8_t> &rgba, int width, int height) {
    size_t rb = static_cast<size_t>(width) * 4u;
    for (int y = 0; y < height / 2; y++) {
        uint8_t *a = &rgba[static_cast<size_t>(y) * rb];
        uint8_t *b = &rgba[static_cast<size_t>(height - 1 - y) * rb];
        std::swap_ranges(a, a + rb, b);
    }
}

}  // namespace px
