#include "png_io.h"

#include <png.h>

#include <cstring>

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

bool read_png(const std::string &path, int max_side, int &width, int &height, std::vector<uint8_t> &rgba,
              std::string &err) {
    png_image im;
    std::memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path.c_str())) {
        err = path + ": not a readable PNG (" + im.message + ")";
        return false;
    }
    if (im.width < 1 || im.height < 1 || im.width > png_uint_32(max_side) || im.height > png_uint_32(max_side)) {
        err = path + ": " + std::to_string(im.width) + "x" + std::to_string(im.height) + ", larger than " +
              std::to_string(max_side) + " on a side";
        png_image_free(&im);
        return false;
    }
    im.format = PNG_FORMAT_RGBA;
    rgba.resize(PNG_IMAGE_SIZE(im));
    if (!png_image_finish_read(&im, nullptr, rgba.data(), 0, nullptr)) {
        err = path + ": PNG decoding failed (" + im.message + ")";
        png_image_free(&im);
        return false;
    }
    width = int(im.width);
    height = int(im.height);
    return true;
}

}  // namespace lm
