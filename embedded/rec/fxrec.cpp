// The host recorder (see fxrec.h and docs/embedded.md).
#include "fxrec.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

extern "C" {
#include "fxp_hash.h"
#include "fxp_scene.h"
fx_error __real_fx_get_error(fx_context *ctx);
}

namespace fxrec {

int depth = 0;

namespace {

struct Blob {
    std::string ctype, init;
    uint32_t elems;
    size_t bytes;   // flash bytes (host element sizes: the same on the 32-bit targets)
};

struct Slot {
    fx_buffer buf;
};

struct Scene {
    std::string name;
    std::vector<uint32_t> code;
    std::vector<size_t> blob_refs;     // positions in code holding a blob index
    std::vector<Slot> slots;
    std::map<const void *, uint32_t> slot_of;
    std::map<const void *, uint32_t> obj_of[FXP_MAX_OBJ_TYPES];
    std::vector<std::string> names;
    const fx_context *ctx = nullptr;
    uint32_t ram = 0;
    bool kept = false;
};

std::vector<Blob> g_blobs;
std::map<std::pair<std::string, std::string>, uint32_t> g_blob_index;
std::vector<Scene> g_scenes;
Scene *g_cur = nullptr;

[[noreturn]] void fail(const std::string &msg) {
    std::fprintf(stderr, "fxrec: %s%s%s\n", g_cur ? "scene " : "", g_cur ? (g_cur->name + ": ").c_str() : "",
                 msg.c_str());
    std::exit(3);
}

const size_t kObjSizes[] = FXP_OBJ_SIZES;

uint32_t align4(uint32_t v) { return (v + 3u) & ~3u; }

uint32_t scene_ram(const Scene &s) {
    uint32_t r = align4(static_cast<uint32_t>(s.slots.size() * sizeof(fx_buffer)));
    for (const Slot &sl : s.slots)
        r += align4(fx_buffer_bytes(sl.buf.format, sl.buf.width, sl.buf.height));
    for (int t = 0; t < FXP_OBJ_TYPES; t++)
        r += align4(static_cast<uint32_t>(s.obj_of[t].size() * kObjSizes[t]));
    return r;
}

uint32_t elem_size(uint32_t type, const char **ctype) {
    switch (type) {
    case FX_FIXED_TYPE: *ctype = "int32_t"; return 4;
    case FX_SHORT: *ctype = "int16_t"; return 2;
    case FX_UNSIGNED_BYTE: *ctype = "uint8_t"; return 1;
    case FX_UNSIGNED_SHORT: *ctype = "uint16_t"; return 2;
    default: return 0;
    }
}

std::string c_string(const std::string &s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o + "\"";
}

}  // namespace

void unsupported(const char *fn, const char *params) {
    if (depth == 0 && g_cur)
        fail(std::string(fn) + " takes a pointer (" + params +
             ") that embedded/scripts/gen_api.py has no rule for: add one");
}

Call::Call(uint32_t op, const char *name) : name_(name), active_(g_cur != nullptr) {
    if (active_) g_cur->code.push_back(op);
}

void Call::ctx(const fx_context *c) {
    if (!active_) return;
    if (!g_cur->ctx) g_cur->ctx = c;
    if (g_cur->ctx != c) fail(std::string(name_) + ": a second context (the player has one)");
}

void Call::word(uint32_t w) {
    if (active_) g_cur->code.push_back(w);
}

void Call::obj(int type, const void *p) {
    if (!active_) return;
    if (!p) {
        word(FXP_NONE);
        return;
    }
    auto &m = g_cur->obj_of[type];
    auto it = m.find(p);
    uint32_t i;
    if (it != m.end()) {
        i = it->second;
    } else {
        i = static_cast<uint32_t>(m.size());
        m[p] = i;
    }
    word(i);
}

void Call::target(const fx_buffer *b) {
    if (!active_) return;
    if (!b) {
        word(FXP_NONE);
        return;
    }
    auto it = g_cur->slot_of.find(b->data);
    if (it != g_cur->slot_of.end()) {
        const fx_buffer &s = g_cur->slots[it->second].buf;
        if (s.format != b->format || s.width != b->width || s.height != b->height)
            fail("fx_attach: the same memory attached with another format or size");
        word(it->second);
        return;
    }
    uint32_t bytes = fx_buffer_bytes(b->format, b->width, b->height);
    if (bytes == 0 || b->data == nullptr) {
        // An invalid buffer: the core rejects it; replay it as NULL would differ, so stop.
        fail("fx_attach of an invalid buffer cannot be recorded");
    }
    if (fx_buffer_bytes(b->format, b->width, 1) != b->stride &&
        !(b->format >= FX_STENCIL1 && b->format <= FX_STENCIL8 && b->stride == (b->width + 7u) / 8u))
        fail("fx_attach: only tightly packed buffers (fx_buffer_init's stride) are recorded");
    const uint8_t *p = static_cast<const uint8_t *>(b->data);
    for (uint32_t k = 0; k < bytes; k++)
        if (p[k]) fail("fx_attach: the buffer's memory is not zero (the player starts from zero)");
    uint32_t i = static_cast<uint32_t>(g_cur->slots.size());
    g_cur->slots.push_back(Slot{*b});
    g_cur->slot_of[b->data] = i;
    word(i);
}

size_t ctype_size(const std::string &ctype) {
    if (ctype == "int32_t" || ctype == "uint32_t") return 4;
    if (ctype == "int16_t" || ctype == "uint16_t") return 2;
    if (ctype == "uint8_t") return 1;
    return 0;
}

void Call::blob(const std::string &ctype, const std::string &init, uint32_t elems, size_t esize) {
    auto key = std::make_pair(ctype, init);
    auto it = g_blob_index.find(key);
    uint32_t i;
    if (it != g_blob_index.end()) {
        i = it->second;
    } else {
        i = static_cast<uint32_t>(g_blobs.size());
        g_blobs.push_back(Blob{ctype, init, elems, elems * (esize ? esize : ctype_size(ctype))});
        g_blob_index[key] = i;
    }
    g_cur->blob_refs.push_back(g_cur->code.size());
    word(i);
}

void Call::array(const void *p, uint32_t size, uint32_t type, int32_t stride, uint32_t count) {
    if (!active_) return;
    if (!p) {
        word(FXP_NONE);
        return;
    }
    const char *ctype = nullptr;
    uint32_t es = elem_size(type, &ctype);
    if (es == 0 || size == 0 || size > 4 || stride < 0 || (stride % static_cast<int32_t>(es)) != 0) {
        // The core rejects these arguments and keeps the pointer out of use: a dummy will do.
        blob("uint32_t", "{0}", 1);
        return;
    }
    uint32_t step = stride ? static_cast<uint32_t>(stride) / es : size;
    uint32_t elems = count ? (count - 1) * step + size : 1;
    std::string o = "{";
    for (uint32_t k = 0; k < elems; k++) {
        if (k) o += ',';
        long long v = 0;
        if (count) switch (es) {
            case 4: { int32_t x; std::memcpy(&x, static_cast<const char *>(p) + 4 * k, 4); v = x; break; }
            case 2:
                if (type == FX_SHORT) { int16_t x; std::memcpy(&x, static_cast<const char *>(p) + 2 * k, 2); v = x; }
                else { uint16_t x; std::memcpy(&x, static_cast<const char *>(p) + 2 * k, 2); v = x; }
                break;
            default: v = static_cast<const uint8_t *>(p)[k]; break;
        }
        o += std::to_string(v);
    }
    o += '}';
    blob(ctype, o, elems);
}

void Call::indices(const void *p, uint32_t type, uint32_t count) {
    if (!active_) return;
    if (!p) {
        word(FXP_NONE);
        return;
    }
    const char *ctype = nullptr;
    uint32_t es = elem_size(type, &ctype);
    if (es == 0 || es == 4) {
        blob("uint32_t", "{0}", 1);
        return;
    }
    array(p, 1, type, 0, count);
}

void Call::bytes(const void *p, uint32_t n) {
    if (!active_) return;
    if (!p) {
        word(FXP_NONE);
        return;
    }
    std::string o = "{";
    for (uint32_t k = 0; k < (n ? n : 1); k++) {
        if (k) o += ',';
        o += std::to_string(n ? static_cast<const uint8_t *>(p)[k] : 0);
    }
    o += '}';
    blob("uint8_t", o, n ? n : 1);
}

void Call::structs(const char *ctype, const void *p, size_t elem, uint32_t count,
                   void (*emit)(std::string &, const void *)) {
    if (!active_) return;
    if (!p) {
        word(FXP_NONE);
        return;
    }
    std::string o = "{";
    if (count == 0) {
        o += "{0}";
    }
    for (uint32_t k = 0; k < count; k++) {
        if (k) o += ",\n ";
        emit(o, static_cast<const char *>(p) + elem * k);
    }
    o += '}';
    blob(ctype, o, count ? count : 1, elem);
}

void Call::end() {}

void begin_scene(const std::string &name) {
    g_scenes.emplace_back();
    g_cur = &g_scenes.back();
    g_cur->name = name;
}

uint32_t checkpoint(const std::string &pass) {
    if (!g_cur) fail("checkpoint outside a scene");
    fx_error e = FX_NO_ERROR;
    if (g_cur->ctx) {
        Guard g;   // not recorded as a call: the checkpoint carries it
        e = __real_fx_get_error(const_cast<fx_context *>(g_cur->ctx));
    }
    uint32_t h = FXP_FNV_BASIS;
    for (const Slot &s : g_cur->slots) h = fxp_hash_buffer(h, &s.buf);
    g_cur->code.push_back(FXP_OP_CHECKPOINT);
    g_cur->code.push_back(static_cast<uint32_t>(g_cur->names.size()));
    g_cur->code.push_back(static_cast<uint32_t>(e));
    g_cur->code.push_back(h);
    g_cur->names.push_back(pass);
    return h;
}

uint32_t end_scene(bool keep) {
    if (!g_cur) fail("end_scene outside a scene");
    g_cur->kept = keep;
    g_cur->ram = scene_ram(*g_cur);
    uint32_t r = g_cur->ram;
    g_cur = nullptr;
    return r;
}

int drop_over(uint32_t max_ram, uint32_t max_flash) {
    int n = 0;
    std::vector<bool> counted(g_blobs.size(), false);
    size_t flash = 0;
    for (Scene &s : g_scenes) {
        if (!s.kept) continue;
        if (max_ram && s.ram > max_ram) {
            s.kept = false;
            n++;
            continue;
        }
        size_t add = s.code.size() * 4;
        std::vector<uint32_t> fresh;
        for (size_t pos : s.blob_refs) {
            uint32_t b = s.code[pos];
            if (b != FXP_NONE && !counted[b]) {
                counted[b] = true;
                fresh.push_back(b);
                add += g_blobs[b].bytes;
            }
        }
        if (max_flash && flash + add > max_flash) {
            for (uint32_t b : fresh) counted[b] = false;
            s.kept = false;
            n++;
            continue;
        }
        flash += add;
    }
    return n;
}

std::string summary() {
    std::ostringstream o;
    for (const Scene &s : g_scenes)
        if (s.kept)
            o << "  " << s.name << ": " << s.names.size() << " checkpoints, " << s.code.size()
              << " words, " << s.slots.size() << " buffers, " << s.ram << " bytes of RAM\n";
    return o.str();
}

bool write_c(const std::string &path, std::string &err) {
    // Only the blobs the kept scenes use, renumbered in order of first use.
    std::vector<uint32_t> remap(g_blobs.size(), FXP_NONE);
    std::vector<uint32_t> order;
    for (Scene &s : g_scenes) {
        if (!s.kept) continue;
        for (size_t pos : s.blob_refs) {
            uint32_t &b = s.code[pos];
            if (b == FXP_NONE) continue;
            if (remap[b] == FXP_NONE) {
                remap[b] = static_cast<uint32_t>(order.size());
                order.push_back(b);
            }
        }
    }
    std::ostringstream o;
    o << "/* Generated by tools/util/pass2c (embedded/rec): recorded fx_* calls; do not edit. */\n"
         "#include \"fxp_scene.h\"\n\n";
    for (size_t k = 0; k < order.size(); k++) {
        const Blob &b = g_blobs[order[k]];
        o << "static const " << b.ctype << " FXP_ALIGNED fxp_b" << k << "[" << b.elems << "] = "
          << b.init << ";\n";
    }
    o << "\nstatic const void *const fxp_blobs[" << (order.empty() ? 1 : order.size()) << "] = {";
    for (size_t k = 0; k < order.size(); k++) o << (k ? ", " : "") << "fxp_b" << k;
    if (order.empty()) o << "0";
    o << "};\n\n";
    int n = 0;
    std::ostringstream sc;
    for (Scene &s : g_scenes) {
        if (!s.kept) continue;
        std::vector<uint32_t> code = s.code;
        for (size_t pos : s.blob_refs)
            if (code[pos] != FXP_NONE) code[pos] = remap[code[pos]];
        o << "/* scene " << s.name << " */\nstatic const uint32_t fxp_c" << n << "[" << code.size()
          << "] = {";
        for (size_t k = 0; k < code.size(); k++)
            o << (k % 12 ? " " : "\n ") << code[k] << "u" << (k + 1 < code.size() ? "," : "");
        o << "};\n";
        o << "static const fxp_slot fxp_s" << n << "[" << (s.slots.empty() ? 1 : s.slots.size())
          << "] = {";
        for (size_t k = 0; k < s.slots.size(); k++)
            o << (k ? ", " : "") << "{" << s.slots[k].buf.format << ", " << s.slots[k].buf.width << ", "
              << s.slots[k].buf.height << "}";
        if (s.slots.empty()) o << "{0, 0, 0}";
        o << "};\n";
        o << "static const char *const fxp_n" << n << "[" << (s.names.empty() ? 1 : s.names.size())
          << "] = {";
        for (size_t k = 0; k < s.names.size(); k++) o << (k ? ", " : "") << c_string(s.names[k]);
        if (s.names.empty()) o << "0";
        o << "};\n\n";
        sc << "    {" << c_string(s.name) << ", fxp_c" << n << ", " << code.size() << "u, fxp_s" << n
           << ", " << s.slots.size() << ", {";
        for (int t = 0; t < FXP_MAX_OBJ_TYPES; t++)
            sc << (t ? ", " : "") << (t < FXP_OBJ_TYPES ? s.obj_of[t].size() : 0);
        sc << "}, fxp_n" << n << ", " << s.names.size() << ", " << s.ram << "u},\n";
        n++;
    }
    o << "static const fxp_scene fxp_scenes[" << (n ? n : 1) << "] = {\n"
      << (n ? sc.str() : "    {0, 0, 0, 0, 0, {0}, 0, 0, 0}\n") << "};\n\n";
    o << "const fxp_scene_set fxp_set = {FXP_API_FINGERPRINT, fxp_blobs, " << order.size()
      << "u, fxp_scenes, " << n << "u};\n";
    std::ofstream f(path);
    f << o.str();
    if (!f) {
        err = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace fxrec
