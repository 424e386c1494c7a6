// Reads a PNG back through OpenImageIO for test_port: the port's own PNG writer
// (port/png.c) is checked against an independent decoder.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "image_io.h"

extern "C" int test_read_png(const char *path, int *w, int *h, uint8_t **rgba)
{
    std::vector<uint8_t> px;
    std::string err;
    if (!img::read_rgba8(path, *w, *h, px, err)) return -1;
    *rgba = static_cast<uint8_t *>(std::malloc(px.size()));
    if (*rgba == nullptr) return -1;
    std::memcpy(*rgba, px.data(), px.size());
    return 0;
}
