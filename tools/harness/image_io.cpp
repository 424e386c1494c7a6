// Also the atomic, checked file outputs of tools/harness/output_file.h: every program that
// writes PNGs links this object (the tools, the lightmap builder, fixel-panel through
// port/emu_png.cpp), so they live here rather than in an object of their own.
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

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace outf {

namespace {

std::string failed(const std::string &path, int e) {
    errno = e;
    return path + ": " + std::strerror(e);
}

// Every byte of data to fd (short writes and EINTR retried).
bool write_all(int fd, const void *data, size_t n) {
    const char *p = static_cast<const char *>(data);
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (w == 0) {
            errno = EIO;
            return false;
        }
        p += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

// The destination exists and is not a regular file (a device such as /dev/full, a
// FIFO): it cannot be replaced by a rename, so it is written in place, still checked.
bool is_special(const std::string &path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

bool write_in_place(const std::string &path, const void *data, size_t n, std::string &err) {
    int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) {
        err = failed(path, errno);
        return false;
    }
    if (!write_all(fd, data, n)) {
        int e = errno;
        ::close(fd);
        err = failed(path, e);
        return false;
    }
    if (::close(fd) != 0) {
        err = failed(path, errno);
        return false;
    }
    return true;
}

unsigned counter = 0;

// Writes the temporary file for dest; its name in tmp.
bool write_temp(const std::string &dest, const void *data, size_t n, std::string &tmp,
                std::string &err) {
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
        tmp = dest + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        err = failed(dest, errno);
        return false;
    }
    bool ok = write_all(fd, data, n) && ::fsync(fd) == 0;
    int e = errno;
    if (::close(fd) != 0 && ok) {
        ok = false;
        e = errno;
    }
    if (!ok) {
        ::unlink(tmp.c_str());
        err = failed(dest, e);
        return false;
    }
    return true;
}

}  // namespace

bool write_atomic(const std::string &path, const void *data, size_t n, std::string &err) {
    Staged s;
    return s.stage(path, data, n, err) && s.commit(err);
}

bool Staged::stage(const std::string &path, const void *data, size_t n, std::string &err) {
    if (is_special(path)) {
        // nothing to rename: the device gets the bytes now (and reports its errors now)
        return write_in_place(path, data, n, err);
    }
    std::string tmp;
    if (!write_temp(path, data, n, tmp, err)) return false;
    for (Entry &e : files_) {
        if (e.dest == path) {
            ::unlink(e.tmp.c_str());
            e.tmp = tmp;
            return true;
        }
    }
    files_.push_back({tmp, path});
    return true;
}

bool Staged::commit(std::string &err) {
    bool ok = true;
    for (Entry &e : files_) {
        if (!ok) break;
        if (::rename(e.tmp.c_str(), e.dest.c_str()) != 0) {
            err = failed(e.dest, errno);
            ok = false;
            continue;
        }
        e.tmp.clear();
    }
    int saved = errno;
    discard();
    errno = saved;
    return ok;
}

void Staged::discard() {
    int saved = errno;
    for (const Entry &e : files_)
        if (!e.tmp.empty()) ::unlink(e.tmp.c_str());
    files_.clear();
    errno = saved;
}

}  // namespace outf
