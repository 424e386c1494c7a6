// PNG through OpenImageIO (image_io.h); the checked file outputs are output_file.cpp.
#include "image_io.h"
#include "output_file.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <filesystem>
#include <memory>

namespace img {

bool encode_png_rgba8(const std::string &path, int width, int height,
                      const std::vector<uint8_t> &rgba, std::vector<unsigned char> &png,
                      std::string &err) {
    png.clear();
    if (width <= 0 || height <= 0 ||
        rgba.size() < static_cast<size_t>(width) * static_cast<size_t>(height) * 4u) {
        err = path + ": no image to write";
        errno = EINVAL;
        return false;
    }
    auto out = OIIO::ImageOutput::create("png");
    if (!out) {
        err = path + ": " + OIIO::geterror();
        errno = EINVAL;
        return false;
    }
    OIIO::Filesystem::IOVecOutput mem(png);
    OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("png:compressionLevel", 1);
    if (!out->set_ioproxy(&mem) || !out->open(path, spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, rgba.data()) || !out->close() || png.empty()) {
        err = path + ": cannot encode PNG: " + out->geterror();
        errno = EIO;
        return false;
    }
    return true;
}

bool write_rgba8(const std::string &path, int width, int height, const std::vector<uint8_t> &rgba,
                 std::string &err) {
    std::vector<unsigned char> png;
    return encode_png_rgba8(path, width, height, rgba, png, err) &&
           outf::write_atomic(path, png.data(), png.size(), err);
}

bool stage_rgba8(outf::Staged &set, const std::string &path, int width, int height,
                 const std::vector<uint8_t> &rgba, std::string &err) {
    std::vector<unsigned char> png;
    return encode_png_rgba8(path, width, height, rgba, png, err) &&
           set.stage(path, png.data(), png.size(), err);
}

bool read_rgba8(const std::string &path, int &width, int &height, std::vector<uint8_t> &rgba,
                std::string &err) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf buf(path, 0, 0, nullptr, &config);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) {
        err = path + ": " + buf.geterror();
        return false;
    }
    const OIIO::ImageSpec &spec = buf.spec();
    width = spec.width;
    height = spec.height;
    int nc = spec.nchannels;
    std::vector<uint8_t> raw(static_cast<size_t>(width) * static_cast<size_t>(height) *
                             static_cast<size_t>(nc));
    if (!buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, raw.data())) {
        err = path + ": " + buf.geterror();
        return false;
    }
    size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
    rgba.assign(n * 4, 255);
    for (size_t k = 0; k < n; k++) {
        const uint8_t *p = &raw[k * static_cast<size_t>(nc)];
        uint8_t *o = &rgba[k * 4];
        if (nc >= 3) {
            o[0] = p[0];
            o[1] = p[1];
            o[2] = p[2];
            if (nc >= 4) o[3] = p[3];
        } else {
            o[0] = o[1] = o[2] = p[0];
            if (nc == 2) o[3] = p[1];
        }
    }
    return true;
}

std::string join(const std::string &dir, const std::string &name) {
    if (dir.empty()) return name;
    if (dir.back() == '/') return dir + name;
    return dir + "/" + name;
}

bool make_dirs(const std::string &dir, std::string &err) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        err = dir + ": " + ec.message();
        return false;
    }
    return true;
}

}  // namespace img
