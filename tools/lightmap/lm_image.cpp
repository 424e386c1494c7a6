#include "lm_image.h"

#include <png.h>
// jpeglib.h needs FILE and size_t declared first
#include <cstdio>
#include <jpeglib.h>

#include <cerrno>
#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace lm {

bool encode_png(const std::string &name, int width, int height, const std::vector<uint8_t> &rgba,
                std::vector<uint8_t> &png, std::string &err) {
    if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * size_t(height) * 4) {
        err = name + ": bad image size";
        return false;
    }
    png_image im;
    std::memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    im.width = png_uint_32(width);
    im.height = png_uint_32(height);
    im.format = PNG_FORMAT_RGBA;
    // first call: the size; second: the bytes
    png_alloc_size_t size = 0;
    if (png_image_write_to_memory(&im, nullptr, &size, 0, rgba.data(), 0, nullptr)) {
        png.resize(size);
        if (png_image_write_to_memory(&im, png.data(), &size, 0, rgba.data(), 0, nullptr)) {
            png.resize(size);
            return true;
        }
    }
    err = name + ": PNG encoding failed (" + im.message + ")";
    png_image_free(&im);
    return false;
}

namespace {

bool size_ok(const std::string &path, long w, long h, int max_side, std::string &err) {
    if (w >= 1 && h >= 1 && w <= max_side && h <= max_side) return true;
    err = path + ": " + std::to_string(w) + "x" + std::to_string(h) + ", " +
          (w < 1 || h < 1 ? std::string("no texels") : "larger than " + std::to_string(max_side) + " on a side");
    return false;
}

bool decode_png(const std::string &path, const std::vector<uint8_t> &bytes, int max_side, int &width, int &height,
                std::vector<uint8_t> &rgba, std::string &err) {
    png_image im;
    std::memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&im, bytes.data(), bytes.size())) {
        err = path + ": not a readable PNG (" + im.message + ")";
        return false;
    }
    if (!size_ok(path, long(im.width), long(im.height), max_side, err)) {
        png_image_free(&im);
        return false;
    }
    im.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> out(PNG_IMAGE_SIZE(im));
    if (!png_image_finish_read(&im, nullptr, out.data(), 0, nullptr)) {
        err = path + ": PNG decoding failed (" + im.message + ")";
        png_image_free(&im);
        return false;
    }
    width = int(im.width), height = int(im.height);
    rgba.swap(out);
    return true;
}

// libjpeg reports errors through error_exit, which must not return: it jumps back here.
struct JpegError {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void jpeg_fail(j_common_ptr cinfo) {
    JpegError *e = reinterpret_cast<JpegError *>(cinfo->err);
    e->mgr.format_message(cinfo, e->message);
    std::longjmp(e->jump, 1);
}

// Its warnings (level -1: corrupt or truncated data, which it would fill with grey) fail
// too; trace messages (level >= 0) are dropped.
void jpeg_message(j_common_ptr cinfo, int level) {
    if (level < 0) jpeg_fail(cinfo);
}

bool decode_jpeg(const std::string &path, const std::vector<uint8_t> &bytes, int max_side, int &width, int &height,
                 std::vector<uint8_t> &rgba, std::string &err) {
    jpeg_decompress_struct cinfo;
    JpegError jerr;
    std::vector<uint8_t> out, row;  // before setjmp: a jump back leaves them intact
    cinfo.err = jpeg_std_error(&jerr.mgr);
    jerr.mgr.error_exit = jpeg_fail;
    jerr.mgr.emit_message = jpeg_message;
    jerr.message[0] = 0;
    if (setjmp(jerr.jump)) {
        jpeg_destroy_decompress(&cinfo);
        err = path + ": JPEG decoding failed (" + jerr.message + ")";
        return false;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&cinfo, TRUE);
    if (!size_ok(path, long(cinfo.image_width), long(cinfo.image_height), max_side, err)) {
        jpeg_destroy_decompress(&cinfo);
        return false;
    }
    cinfo.out_color_space = JCS_RGB;  // grey and YCbCr alike; CMYK is refused by libjpeg
    jpeg_start_decompress(&cinfo);
    const size_t w = cinfo.output_width, h = cinfo.output_height;
    out.resize(w * h * 4);
    row.resize(w * 3);
    while (cinfo.output_scanline < cinfo.output_height) {
        size_t y = cinfo.output_scanline;
        JSAMPROW rows[1] = {row.data()};
        jpeg_read_scanlines(&cinfo, rows, 1);
        for (size_t x = 0; x < w; x++) {
            for (int c = 0; c < 3; c++) out[(y * w + x) * 4 + size_t(c)] = row[x * 3 + size_t(c)];
            out[(y * w + x) * 4 + 3] = 255;
        }
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    width = int(w), height = int(h);
    rgba.swap(out);
    return true;
}

// Truevision TGA (the format's 1991 specification, 2.0).
enum TgaType : uint8_t { kTgaMapped = 1, kTgaTrue = 2, kTgaGrey = 3, kTgaRle = 8 };
const size_t kTgaHeader = 18;
const uint8_t kTgaTop = 0x20, kTgaRight = 0x10, kTgaAlphaBits = 0x0F;

uint32_t le16(const uint8_t *p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8; }

// One colour of `bits` bits (15/16: 5-5-5 with an attribute bit, 24: BGR, 32: BGRA).
void tga_colour(const uint8_t *p, int bits, bool alpha, uint8_t out[4]) {
    if (bits == 15 || bits == 16) {
        uint32_t v = le16(p);
        auto five = [](uint32_t x) { return uint8_t((x * 255 + 15) / 31); };
        out[0] = five((v >> 10) & 31), out[1] = five((v >> 5) & 31), out[2] = five(v & 31);
        out[3] = (bits == 16 && alpha) ? ((v & 0x8000) ? 255 : 0) : 255;
        return;
    }
    out[0] = p[2], out[1] = p[1], out[2] = p[0];
    out[3] = (bits == 32 && alpha) ? p[3] : 255;
}

bool decode_tga(const std::string &path, const std::vector<uint8_t> &b, int max_side, int &width, int &height,
                std::vector<uint8_t> &rgba, std::string &err) {
    auto fail = [&](const std::string &why) {
        err = path + ": " + why;
        return false;
    };
    if (b.size() < kTgaHeader) return fail("not a PNG, JPEG or TGA image (too short)");
    const uint8_t id_len = b[0], map_type = b[1], type = b[2], bpp = b[16], desc = b[17];
    const uint32_t map_first = le16(&b[3]), map_len = le16(&b[5]), map_bits = b[7];
    const long w = long(le16(&b[12])), h = long(le16(&b[14]));
    const uint8_t base = type & uint8_t(~kTgaRle);
    const bool rle = (type & kTgaRle) != 0;
    const bool alpha = (desc & kTgaAlphaBits) != 0;
    bool known = (base == kTgaMapped && map_type == 1 && bpp == 8 &&
                  (map_bits == 15 || map_bits == 16 || map_bits == 24 || map_bits == 32)) ||
                 (base == kTgaTrue && (bpp == 15 || bpp == 16 || bpp == 24 || bpp == 32)) ||
                 (base == kTgaGrey && bpp == 8);
    if ((type & ~(kTgaRle | 3)) != 0 || base == 0 || map_type > 1 || !known)
        return fail("not a PNG, JPEG or TGA image (or a TGA of type " + std::to_string(type) + " with " +
                    std::to_string(bpp) + " bits a pixel, which is not read)");
    if (!size_ok(path, w, h, max_side, err)) return false;
    size_t at = kTgaHeader + id_len;
    std::vector<uint8_t> map;  // RGBA per entry
    if (map_type == 1) {
        size_t entry = (map_bits + 7) / 8;
        if (at + map_len * entry > b.size()) return fail("TGA truncated in its colour map");
        map.resize(size_t(map_len) * 4);
        for (size_t i = 0; i < map_len; i++) tga_colour(&b[at + i * entry], int(map_bits), alpha, &map[i * 4]);
        at += map_len * entry;
    }
    const size_t px = (bpp + 7) / 8, n = size_t(w) * size_t(h);
    std::vector<uint8_t> out(n * 4);
    // One pixel's bytes to RGBA; false for a colour-map index outside the map.
    auto pixel = [&](const uint8_t *p, uint8_t *o) {
        if (base == kTgaGrey) {
            o[0] = o[1] = o[2] = p[0], o[3] = 255;
        } else if (base == kTgaMapped) {
            if (p[0] < map_first || p[0] - map_first >= map_len) return false;
            std::memcpy(o, &map[size_t(p[0] - map_first) * 4], 4);
        } else {
            tga_colour(p, bpp, alpha, o);
        }
        return true;
    };
    // Pixels in file order (rows from the bottom unless kTgaTop, left to right unless
    // kTgaRight), each stored where it belongs in a top-row-first image.
    auto store = [&](size_t i) {
        size_t fy = i / size_t(w), fx = i % size_t(w);
        size_t y = (desc & kTgaTop) ? fy : size_t(h) - 1 - fy, x = (desc & kTgaRight) ? size_t(w) - 1 - fx : fx;
        return &out[(y * size_t(w) + x) * 4];
    };
    for (size_t i = 0; i < n;) {
        size_t count = 1;
        bool run = false;
        if (rle) {
            if (at >= b.size()) return fail("TGA truncated at pixel " + std::to_string(i));
            run = (b[at] & 0x80) != 0;
            count = size_t(b[at] & 0x7F) + 1;
            at++;
            if (i + count > n) return fail("TGA run past the last pixel");
        }
        for (size_t k = 0; k < count; k++, i++) {
            size_t src = run ? at : at + k * px;
            if (src + px > b.size()) return fail("TGA truncated at pixel " + std::to_string(i));
            if (!pixel(&b[src], store(i))) return fail("TGA colour index outside its colour map");
        }
        at += run ? px : count * px;
    }
    width = int(w), height = int(h);
    rgba.swap(out);
    return true;
}

}  // namespace

bool decode_image(const std::string &path, const std::vector<uint8_t> &bytes, int max_side, int &width, int &height,
                  std::vector<uint8_t> &rgba, std::string &err) {
    static const uint8_t kPng[4] = {0x89, 'P', 'N', 'G'}, kJpeg[3] = {0xFF, 0xD8, 0xFF};
    if (bytes.size() >= 4 && std::memcmp(bytes.data(), kPng, 4) == 0)
        return decode_png(path, bytes, max_side, width, height, rgba, err);
    if (bytes.size() >= 3 && std::memcmp(bytes.data(), kJpeg, 3) == 0)
        return decode_jpeg(path, bytes, max_side, width, height, rgba, err);
    return decode_tga(path, bytes, max_side, width, height, rgba, err);
}

bool read_image(const std::string &path, int max_side, int &width, int &height, std::vector<uint8_t> &rgba,
                std::string &err) {
    if (std::filesystem::is_directory(path)) {
        err = path + ": is a directory";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = path + ": cannot be opened (" + std::strerror(errno) + ")";
        return false;
    }
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        err = path + ": read error";
        return false;
    }
    return decode_image(path, bytes, max_side, width, height, rgba, err);
}

}  // namespace lm
