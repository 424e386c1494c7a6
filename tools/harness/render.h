// The interface both renderers (fixel and OSMesa) offer the host tools.
#ifndef FIXEL_TOOLS_RENDER_H
#define FIXEL_TOOLS_RENDER_H

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "passfile.h"

// Called at the end of every pass with its image: 8-bit RGBA, top row first, already
// in the form the comparison sees (565 quantized, alpha 255 where the format has none).
using SnapFn = std::function<bool(const pf::Pass &pass, const std::vector<uint8_t> &rgba,
                                  std::string &err)>;

#endif
