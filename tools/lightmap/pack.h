// Rectangle packer for light-map charts: MaxRects with the best-short-side-fit rule,
// optional 90-degree rotation, a padding gap between rectangles, and as many pages as
// needed (first page that fits wins, so early pages fill up).  Deterministic.
#ifndef FIXEL_LIGHTMAP_PACK_H
#define FIXEL_LIGHTMAP_PACK_H

#include <string>
#include <vector>

namespace lm {

struct PackItem {
    int w = 0, h = 0;
};

struct PackPlace {
    int page = -1, x = 0, y = 0;  // top-left corner
    bool rotated = false;         // occupies h x w
};

struct PackOptions {
    int page_w = 256, page_h = 256;
    int padding = 2;        // empty texels between any two rectangles (not at page edges)
    bool rotate = true;
    int max_pages = 64;
};

// Places every item.  False with `err` when an item cannot fit an empty page or more than
// max_pages pages would be needed.
bool pack(const std::vector<PackItem> &items, const PackOptions &opt, std::vector<PackPlace> &out,
          int &pages, std::string &err);

// The smallest power-of-two page, at most opt.page_w x opt.page_h, that holds every item
// by itself (least area first, then the squarer, then the wider): its size in w, h and the
// places in `out` (all on page 0).  False when none holds them.
bool pack_smallest_page(const std::vector<PackItem> &items, const PackOptions &opt, std::vector<PackPlace> &out, int &w,
                        int &h);

}  // namespace lm

#endif
