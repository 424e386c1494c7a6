#include "pack.h"

#include <algorithm>
#include <climits>
#include <numeric>

namespace lm {

namespace {

struct Rect {
    int x, y, w, h;
};

bool contains(const Rect &a, const Rect &b) {  // a contains b
    return b.x >= a.x && b.y >= a.y && b.x + b.w <= a.x + a.w && b.y + b.h <= a.y + a.h;
}

struct Bin {
    std::vector<Rect> free;

    Bin(int w, int h) { free.push_back(Rect{0, 0, w, h}); }

    // Best short side fit; ties by the long side, then top-most, then left-most.
    bool find(int w, int h, bool rotate, Rect &best, bool &rot) const {
        long s1 = LONG_MAX, s2 = LONG_MAX;
        bool found = false;
        for (const Rect &f : free) {
            for (int r = 0; r < (rotate && w != h ? 2 : 1); r++) {
                int rw = r ? h : w, rh = r ? w : h;
                if (rw > f.w || rh > f.h) continue;
                long a = std::min(f.w - rw, f.h - rh), b = std::max(f.w - rw, f.h - rh);
                bool better = !found || a < s1 || (a == s1 && b < s2) ||
                              (a == s1 && b == s2 && (f.y < best.y || (f.y == best.y && f.x < best.x)));
                if (better) {
                    found = true;
                    s1 = a, s2 = b;
                    best = Rect{f.x, f.y, rw, rh};
                    rot = r != 0;
                }
            }
        }
        return found;
    }

    void place(const Rect &u) {
        std::vector<Rect> fresh;
        size_t keep = 0;
        for (size_t i = 0; i < free.size(); i++) {
            const Rect f = free[i];
            bool hit = u.x < f.x + f.w && u.x + u.w > f.x && u.y < f.y + f.h && u.y + u.h > f.y;
            if (!hit) {
                free[keep++] = f;
                continue;
            }
            if (u.x > f.x) fresh.push_back(Rect{f.x, f.y, u.x - f.x, f.h});
            if (u.x + u.w < f.x + f.w) fresh.push_back(Rect{u.x + u.w, f.y, f.x + f.w - (u.x + u.w), f.h});
            if (u.y > f.y) fresh.push_back(Rect{f.x, f.y, f.w, u.y - f.y});
            if (u.y + u.h < f.y + f.h) fresh.push_back(Rect{f.x, u.y + u.h, f.w, f.y + f.h - (u.y + u.h)});
        }
        free.resize(keep);
        // New rectangles lie inside removed ones, and the free list held no rectangle
        // inside another, so only the new ones can be redundant.
        std::vector<Rect> kept;
        for (size_t i = 0; i < fresh.size(); i++) {
            bool redundant = false;
            for (size_t j = 0; j < keep && !redundant; j++) redundant = contains(free[j], fresh[i]);
            for (size_t j = 0; j < fresh.size() && !redundant; j++) {
                if (j == i || !contains(fresh[j], fresh[i])) continue;
                // identical rectangles: keep the first of them
                bool same = contains(fresh[i], fresh[j]);
                redundant = !same || j < i;
            }
            if (!redundant) kept.push_back(fresh[i]);
        }
        free.insert(free.end(), kept.begin(), kept.end());
    }
};

}  // namespace

bool pack(const std::vector<PackItem> &items, const PackOptions &o, std::vector<PackPlace> &out,
          int &pages, std::string &err) {
    out.assign(items.size(), PackPlace());
    pages = 0;
    if (o.page_w < 1 || o.page_h < 1 || o.padding < 0) {
        err = "pack: bad page size or padding";
        return false;
    }
    const int pad = o.padding;
    const int bw = o.page_w + pad, bh = o.page_h + pad;
    std::vector<size_t> order(items.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        int ma = std::max(items[a].w, items[a].h), mb = std::max(items[b].w, items[b].h);
        if (ma != mb) return ma > mb;
        long aa = long(items[a].w) * items[a].h, ab = long(items[b].w) * items[b].h;
        return aa > ab;
    });
    std::vector<Bin> bins;
    for (size_t i : order) {
        const PackItem &it = items[i];
        if (it.w < 1 || it.h < 1) {
            err = "pack: item " + std::to_string(i) + " has no area";
            return false;
        }
        bool fits_empty = (it.w <= o.page_w && it.h <= o.page_h) ||
                          (o.rotate && it.h <= o.page_w && it.w <= o.page_h);
        if (!fits_empty) {
            err = "pack: item " + std::to_string(i) + " (" + std::to_string(it.w) + "x" +
                  std::to_string(it.h) + ") is larger than a page";
            return false;
        }
        int w = it.w + pad, h = it.h + pad;
        bool done = false;
        for (size_t b = 0; b <= bins.size() && !done; b++) {
            if (b == bins.size()) {
                if (int(bins.size()) >= o.max_pages) {
                    err = "pack: more than " + std::to_string(o.max_pages) +
                          " pages needed (lower the texel density or raise --atlas/--max-pages)";
                    return false;
                }
                bins.emplace_back(bw, bh);
            }
            Rect r{0, 0, 0, 0};
            bool rot = false;
            if (!bins[b].find(w, h, o.rotate, r, rot)) continue;
            bins[b].place(r);
            out[i] = PackPlace{int(b), r.x, r.y, rot};
            done = true;
        }
    }
    pages = int(bins.size());
    return true;
}

bool pack_smallest_page(const std::vector<PackItem> &items, const PackOptions &opt, std::vector<PackPlace> &out, int &w,
                        int &h) {
    long need = 0;
    for (const PackItem &it : items) need += long(it.w) * it.h;
    struct Size {
        int w, h;
    };
    std::vector<Size> sizes;
    for (int sw = 1; sw <= opt.page_w; sw *= 2)
        for (int sh = 1; sh <= opt.page_h; sh *= 2)
            if (long(sw) * sh >= need) sizes.push_back(Size{sw, sh});
    std::sort(sizes.begin(), sizes.end(), [](Size a, Size b) {
        long aa = long(a.w) * a.h, ab = long(b.w) * b.h;
        if (aa != ab) return aa < ab;
        int da = std::abs(a.w - a.h), db = std::abs(b.w - b.h);
        return da != db ? da < db : a.w > b.w;
    });
    for (Size sz : sizes) {
        PackOptions one = opt;
        one.page_w = sz.w, one.page_h = sz.h, one.max_pages = 1;
        int pages = 0;
        std::string err;
        if (!pack(items, one, out, pages, err)) continue;
        w = sz.w, h = sz.h;
        return true;
    }
    return false;
}

}  // namespace lm
