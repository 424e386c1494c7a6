// PNG reading and writing through OpenImageIO: 8-bit RGBA, top row first, alpha kept
// unassociated (OpenImageIO would otherwise premultiply on read and divide on write).
#ifndef FIXEL_TOOLS_IMAGE_IO_H
#define FIXEL_TOOLS_IMAGE_IO_H

#include <cstdint>
#include <string>
#include <vector>

namespace outf {
class Staged;
}

namespace img {

// Writes an 8-bit RGBA image as PNG, atomically and checked (tools/harness/output_file.h): false
// with "path: reason" in err (errno set) when encoding, any write, the sync or the
// close fails; the file at path is then as it was.
bool write_rgba8(const std::string &path, int width, int height, const std::vector<uint8_t> &rgba,
                 std::string &err);
// The same into a staged set of outputs, renamed into place by its commit().
bool stage_rgba8(outf::Staged &set, const std::string &path, int width, int height,
                 const std::vector<uint8_t> &rgba, std::string &err);
// The PNG file's bytes in memory (path only names it in messages).
bool encode_png_rgba8(const std::string &path, int width, int height,
                      const std::vector<uint8_t> &rgba, std::vector<unsigned char> &png,
                      std::string &err);
// Reads any image OpenImageIO knows; 1-3 channel images get alpha 255 (and grey is copied
// to r, g, b).
bool read_rgba8(const std::string &path, int &width, int &height, std::vector<uint8_t> &rgba,
                std::string &err);

// Joins a directory and a file name.
std::string join(const std::string &dir, const std::string &name);
// Creates a directory and its parents (like mkdir -p).
bool make_dirs(const std::string &dir, std::string &err);

}  // namespace img

#endif
