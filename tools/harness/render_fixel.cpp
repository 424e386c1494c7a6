#include "render_fixel.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "pixels.h"

namespace {

// Band mode's command arena: 64 MiB, enough for every file of the corpus as one frame.
const size_t kArenaBytes = size_t(64) << 20;

#ifdef FX_ACCUM_BUFFER_BIT
const uint32_t kAccumBit = FX_ACCUM_BUFFER_BIT;
#else
const uint32_t kAccumBit = 0x0200u;   // GL's value, until fixel.h defines FX_ACCUM_BUFFER_BIT
#endif

fx_enum fx_of(pf::Sym s) {
    switch (s) {
#define PF_SYM(name, word, fixel, gl) \
    case pf::Sym::name: return static_cast<fx_enum>(fixel);
#include "symbols.def"
    default: return static_cast<fx_enum>(0);   // fixel flags FX_INVALID_ENUM
    }
}

// One argument as a `call(fn)` row hands it to fixel: numbers in S15.16, words as fixel
// enums, integers and booleans as they are.
struct FixelArg {
    const pf::Arg &a;
    template <typename T>
    operator T() const {
        if (a.type == 'f') return static_cast<T>(a.x);
        if (a.type == 'e') return static_cast<T>(fx_of(a.e));
        return static_cast<T>(a.i);
    }
};

fx_format texture_format(pf::Sym s) {
    switch (s) {
    case pf::Sym::Rgb565: return FX_RGB565;
    case pf::Sym::Rgba4444: return FX_RGBA4444;
    case pf::Sym::Rgba5551: return FX_RGBA5551;
    case pf::Sym::L8: return FX_L8;
    case pf::Sym::A8: return FX_A8;
    case pf::Sym::La88: return FX_LA88;
    case pf::Sym::I8: return FX_I8;
    case pf::Sym::P4: return FX_P4;
    case pf::Sym::P8: return FX_P8;
    case pf::Sym::Depth16: return FX_DEPTH16;
    case pf::Sym::Depth24: return FX_DEPTH24;
    default: return FX_RGBA8888;
    }
}

fx_format color_format(pf::Sym s) {
    switch (s) {
    case pf::Sym::Rgb565: return FX_RGB565;
    case pf::Sym::Rgb565be: return FX_RGB565_BE;
    case pf::Sym::Xrgb8888: return FX_XRGB8888;
    default: return FX_RGBA8888;
    }
}

uint8_t to_ub(fx_fixed c) {
    if (c < 0) c = 0;
    if (c > FX_ONE) c = FX_ONE;
    return static_cast<uint8_t>((c * 255 + 32768) >> 16);
}

bool alloc(fx_format fmt, int w, int h, std::vector<uint8_t> &mem, fx_buffer &buf,
           const char *what, std::string &err) {
    uint32_t bytes = fx_buffer_bytes(fmt, static_cast<uint16_t>(w), static_cast<uint16_t>(h));
    if (bytes == 0) {
        err = std::string("fx_buffer_bytes gives 0 for the ") + what + " buffer";
        return false;
    }
    mem.assign(bytes, 0);
    fx_error e = fx_buffer_init(&buf, fmt, static_cast<uint16_t>(w), static_cast<uint16_t>(h),
                                mem.data(), bytes);
    if (e != FX_NO_ERROR) {
        err = std::string("fx_buffer_init of the ") + what + " buffer: " + fx_error_name(e);
        return false;
    }
    return true;
}

}  // namespace

const char *fx_error_name(fx_error e) {
    switch (e) {
    case FX_NO_ERROR: return "FX_NO_ERROR";
    case FX_INVALID_ENUM: return "FX_INVALID_ENUM";
    case FX_INVALID_VALUE: return "FX_INVALID_VALUE";
    case FX_INVALID_OPERATION: return "FX_INVALID_OPERATION";
    case FX_STACK_OVERFLOW: return "FX_STACK_OVERFLOW";
    case FX_STACK_UNDERFLOW: return "FX_STACK_UNDERFLOW";
    case FX_OUT_OF_MEMORY: return "FX_OUT_OF_MEMORY";
    case FX_BAND_ABORTED: return "FX_BAND_ABORTED";
    }
    return "unknown fx_error";
}

FixelRenderer::FixelRenderer(const pf::File &file) : f_(file) {}
FixelRenderer::~FixelRenderer() = default;

bool FixelRenderer::check(const pf::Command *c, const char *what, std::string &err) {
    fx_error e = fx_get_error(ctx_.get());
    if (e == FX_NO_ERROR) return true;
    if (c)
        err = f_.path + ":" + std::to_string(c->line) + ": fixel set " + fx_error_name(e) +
              " in '" + c->name + "'";
    else
        err = f_.path + ": fixel set " + fx_error_name(e) + " in " + what;
    return false;
}

bool FixelRenderer::setup(std::string &err) {
    ctx_.reset(new fx_context);
    normal_array_ = false;
    fx_context *ctx = ctx_.get();
    fx_init(ctx);
    int w = f_.width, h = f_.height;
    std::string e;
    fx_format cf = color_format(f_.color_format);
    if (!alloc(cf, w, h, mem_back_, back_, "back colour", e) ||
        !alloc(cf, w, h, mem_front_, front_, "front colour", e)) {
        err = f_.path + ": " + e;
        return false;
    }
    fx_attach(ctx, FX_COLOR_BACK, &back_);
    fx_attach(ctx, FX_COLOR_FRONT, &front_);
    if (!check(nullptr, "fx_attach (colour)", err)) return false;
    if (f_.depth_bits) {
        if (!alloc(f_.depth_bits == 16 ? FX_DEPTH16 : FX_DEPTH24, w, h, mem_depth_, depth_, "depth",
                   e)) {
            err = f_.path + ": " + e;
            return false;
        }
        fx_attach(ctx, FX_DEPTH, &depth_);
        if (!check(nullptr, "fx_attach (depth)", err)) return false;
        if (f_.peel_buffer) {
            if (!alloc(depth_.format, w, h, mem_peel_, peel_, "peel", e)) {
                err = f_.path + ": " + e;
                return false;
            }
            fx_attach(ctx, FX_DEPTH_PEEL, &peel_);
            if (!check(nullptr, "fx_attach (peel)", err)) return false;
        }
    }
    if (f_.stencil_bits) {
        fx_format sf = static_cast<fx_format>(FX_STENCIL1 + (f_.stencil_bits - 1));
        if (!alloc(sf, w, h, mem_stencil_, stencil_, "stencil", e)) {
            err = f_.path + ": " + e;
            return false;
        }
        fx_attach(ctx, FX_STENCIL, &stencil_);
        if (!check(nullptr, "fx_attach (stencil)", err)) return false;
    }
    if (f_.accum_bits) {
        if (!alloc(FX_ACCUM16, w, h, mem_accum_, accum_, "accum", e)) {
            err = f_.path + ": " + e;
            return false;
        }
        fx_attach(ctx, FX_ACCUM, &accum_);
        if (!check(nullptr, "fx_attach (accum)", err)) return false;
    }
    if (band_rows_ > 0) {
        // The band buffers replace the frame-size ones as attachments (all of a
        // context's attachments have one size: detach first).
        const fx_buffer *full[kBuffers] = {&back_, &front_, &depth_, &stencil_, &accum_, &peel_};
        const fx_enum slot[kBuffers] = {FX_COLOR_BACK, FX_COLOR_FRONT, FX_DEPTH, FX_STENCIL,
                                        FX_ACCUM, FX_DEPTH_PEEL};
        for (int k = 0; k < kBuffers; k++)
            if (full[k]->data) fx_attach(ctx, slot[k], nullptr);
        for (int k = 0; k < kBuffers; k++) {
            if (!full[k]->data) continue;
            if (!alloc(full[k]->format, w, band_rows_, band_mem_[k], band_[k], "band", e)) {
                err = f_.path + ": " + e;
                return false;
            }
            fx_attach(ctx, slot[k], &band_[k]);
        }
        if (!check(nullptr, "fx_attach (band buffers)", err)) return false;
        if (!arena_) arena_.reset(new uint64_t[kArenaBytes / sizeof(uint64_t)]);
    }
    if (force_general_) fx_force_general_spans(ctx, 1);
    fx_draw_buffer(ctx, FX_BACK);
    fx_viewport(ctx, 0, 0, w, h);
    fx_scissor(ctx, 0, 0, w, h);
    if (!check(nullptr, "the initial viewport/scissor", err)) return false;

    tex_.assign(f_.textures.size(), Tex());
    for (size_t k = 0; k < f_.textures.size(); k++) {
        const pf::Texture &t = f_.textures[k];
        Tex &x = tex_[k];
        fx_format fmt = texture_format(t.format);
        std::string where = f_.path + ":" + std::to_string(t.line) + ": texture '" + t.name + "': ";
        for (size_t l = 0; l < t.levels.size(); l++)
            x.levels.push_back(pf::pack_level(t.format, t.levels[l], pf::level_size(t.width, static_cast<int>(l)),
                                          pf::level_size(t.height, static_cast<int>(l))));
        uint16_t tw = static_cast<uint16_t>(t.width), th = static_cast<uint16_t>(t.height);
        fx_error fe = fx_texture_init(&x.tex, fmt, tw, th, x.levels[0].data(),
                                      static_cast<uint32_t>(x.levels[0].size()));
        for (size_t l = 1; l < x.levels.size() && fe == FX_NO_ERROR; l++)
            fe = fx_texture_level(&x.tex, static_cast<uint8_t>(l), x.levels[l].data(),
                                  static_cast<uint32_t>(x.levels[l].size()));
        if (fe == FX_NO_ERROR && t.palette_format != pf::Sym::None) {
            for (uint32_t v : t.palette) {
                if (t.palette_format == pf::Sym::Rgb565) {
                    x.palette.push_back(static_cast<uint8_t>(v));
                    x.palette.push_back(static_cast<uint8_t>(v >> 8));
                } else {
                    for (int s = 24; s >= 0; s -= 8) x.palette.push_back(static_cast<uint8_t>(v >> s));
                }
            }
            fe = fx_texture_palette(&x.tex, t.palette_format == pf::Sym::Rgb565 ? FX_RGB565 : FX_RGBA8888,
                                    static_cast<uint16_t>(t.palette.size()), x.palette.data());
        }
        if (fe != FX_NO_ERROR) {
            err = where + "fixel returned " + fx_error_name(fe);
            return false;
        }
    }

    window_.assign(f_.arrays.size(), {});
    for (size_t k = 0; k < f_.arrays.size(); k++) {
        const pf::Array &a = f_.arrays[k];
        if (!a.window) continue;
        std::vector<fx_window_vertex> &wv = window_[k];
        wv.resize(a.count);
        for (uint32_t i = 0; i < a.count; i++) {
            const int32_t *p = &a.fx_pos[static_cast<size_t>(i) * static_cast<size_t>(a.size)];
            fx_window_vertex &v = wv[i];
            v.x = p[0];
            v.y = p[1];
            v.z = a.size > 2 ? p[2] : 0;
            v.w = a.size > 3 ? p[3] : FX_ONE;
            for (int c = 0; c < 4; c++) v.rgba[c] = 0;   // filled at draw time without colours
            if (a.has_color) {
                for (int c = 0; c < 4; c++) {
                    size_t o = static_cast<size_t>(i) * 4 + static_cast<size_t>(c);
                    v.rgba[c] = a.color_ub ? a.ub_rgba[o] : to_ub(a.fx_rgba[o]);
                }
            }
            for (int u = 0; u < FX_TEXTURE_UNITS; u++)   // current coordinates at draw time without
                for (int c = 0; c < 4; c++)
                    v.tex[u][c] = a.has_tc[u] ? a.fx_tc[u][static_cast<size_t>(i) * 4 + static_cast<size_t>(c)]
                                              : (c == 3 ? FX_ONE : 0);
            v.fog = a.has_fog ? a.fx_fog[i] : 0;
        }
    }
    return true;
}

bool FixelRenderer::over_limit(const pf::Command &c, std::string &err) {
    if (max_seconds_ <= 0) return false;
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (t <= max_seconds_) return false;
    err = f_.path + ":" + std::to_string(c.line) + ": work limit: rendering took more than " +
          std::to_string(static_cast<long>(max_seconds_)) + " s, stopped at '" + c.name +
          "' (raise it with --max-seconds)";
    return true;
}

// A draw of a triangle list or strip in parts of kDrawChunk triangles, the work limit
// checked between them; strips restart at even triangles, so every part keeps the
// winding and the provoking vertex the whole draw gives each triangle.  wv: the
// window vertices of a window array's draw (drawn from, not the arrays).
bool FixelRenderer::draw_parts(const pf::Command &c, fx_enum mode, const fx_window_vertex *wv,
                               std::string &err) {
    fx_context *ctx = ctx_.get();
    bool strip = mode == FX_TRIANGLE_STRIP;
    uint32_t tris = strip ? (c.count >= 3 ? c.count - 2 : 0) : c.count / 3;
    for (uint32_t t0 = 0; t0 < tris; t0 += kDrawChunk) {
        uint32_t n = std::min<uint32_t>(kDrawChunk, tris - t0);
        uint32_t at = strip ? t0 : 3 * t0, verts = strip ? n + 2 : 3 * n;
        if (wv)
            fx_draw_window(ctx, mode, wv + at, verts);
        else if (c.op == pf::Op::DrawArrays)
            fx_draw_arrays(ctx, mode, c.first + at, verts);
        else if (c.itype == pf::Sym::Ubyte)
            fx_draw_elements(ctx, mode, verts, FX_UNSIGNED_BYTE, c.idx8.data() + at);
        else
            fx_draw_elements(ctx, mode, verts, FX_UNSIGNED_SHORT, c.idx16.data() + at);
        if (!check(&c, "", err) || over_limit(c, err)) return false;
    }
    return true;
}

bool FixelRenderer::draw(const pf::Command &c, std::string &err) {
    fx_context *ctx = ctx_.get();
    const pf::Array &a = f_.arrays[static_cast<size_t>(c.array)];
    fx_enum mode = fx_of(c.mode);
    if (a.window) {
        std::vector<fx_window_vertex> &wv = window_[static_cast<size_t>(c.array)];
        if (!a.has_color) {
            uint8_t cur[4];
            for (int k = 0; k < 4; k++) cur[k] = to_ub(current_[k]);
            for (fx_window_vertex &v : wv)
                for (int k = 0; k < 4; k++) v.rgba[k] = cur[k];
        }
        for (int u = 0; u < FX_TEXTURE_UNITS; u++) {
            if (a.has_tc[u]) continue;   // filled at setup
            for (fx_window_vertex &v : wv)
                for (int k = 0; k < 4; k++) v.tex[u][k] = current_tc_[u][k];
        }
        bool parts = max_seconds_ > 0 && c.count > 3 * kDrawChunk &&
                     (mode == FX_TRIANGLES || mode == FX_TRIANGLE_STRIP);
        if (c.op == pf::Op::DrawArrays) {
            if (parts) return draw_parts(c, mode, wv.data() + c.first, err);
            fx_draw_window(ctx, mode, wv.data() + c.first, c.count);
        } else {
            scratch_.clear();
            for (uint32_t i : c.idx) scratch_.push_back(wv[i]);
            if (parts) return draw_parts(c, mode, scratch_.data(), err);
            fx_draw_window(ctx, mode, scratch_.data(), static_cast<uint32_t>(scratch_.size()));
        }
        return check(&c, "", err);
    }
    uint8_t size = static_cast<uint8_t>(a.size);
    if (a.is_short)
        fx_vertex_array(ctx, size, FX_SHORT, 0, a.count, a.scale_x, a.fx_spos.data());
    else
        fx_vertex_array(ctx, size, FX_FIXED_TYPE, 0, a.count, FX_ONE, a.fx_pos.data());
    if (!a.has_color)
        fx_color_array(ctx, 4, FX_FIXED_TYPE, 0, 0, nullptr);
    else if (a.color_ub)
        fx_color_array(ctx, 4, FX_UNSIGNED_BYTE, 0, a.count, a.ub_rgba.data());
    else
        fx_color_array(ctx, 4, FX_FIXED_TYPE, 0, a.count, a.fx_rgba.data());
    for (uint8_t u = 0; u < FX_TEXTURE_UNITS; u++) {
        if (a.has_tc[u])
            fx_texcoord_array(ctx, u, 4, FX_FIXED_TYPE, 0, a.count, FX_ONE, a.fx_tc[u].data());
        else
            fx_texcoord_array(ctx, u, 4, FX_FIXED_TYPE, 0, 0, FX_ONE, nullptr);
    }
    if (a.has_normal || normal_array_)
        fx_normal_array(ctx, FX_FIXED_TYPE, 0, a.has_normal ? a.count : 0, 0,
                        a.has_normal ? a.fx_normal.data() : nullptr);
    normal_array_ = a.has_normal;
    if (!check(&c, "", err)) return false;
    if (max_seconds_ > 0 && c.count > 3 * kDrawChunk &&
        (mode == FX_TRIANGLES || mode == FX_TRIANGLE_STRIP))
        return draw_parts(c, mode, nullptr, err);
    if (c.op == pf::Op::DrawArrays) {
        fx_draw_arrays(ctx, mode, c.first, c.count);
    } else if (c.itype == pf::Sym::Ubyte) {
        fx_draw_elements(ctx, mode, c.count, FX_UNSIGNED_BYTE, c.idx8.data());
    } else {
        fx_draw_elements(ctx, mode, c.count, FX_UNSIGNED_SHORT, c.idx16.data());
    }
    return check(&c, "", err);
}

void FixelRenderer::set_bands(int rows, bool frame_per_pass) {
    band_rows_ = rows;
    frame_per_pass_ = frame_per_pass;
}

void FixelRenderer::frame_bytes(
    std::vector<std::pair<const char *, const std::vector<uint8_t> *>> &out) const {
    out = {{"back colour", &mem_back_}, {"front colour", &mem_front_}, {"depth", &mem_depth_},
           {"stencil", &mem_stencil_}, {"accum", &mem_accum_}, {"peel", &mem_peel_}};
}

// Rows first_row.. of the frame-size buffers to the band buffers (store: back).  Stencil
// planes are stored one after another, each as high as its buffer (fixel.h).
void FixelRenderer::copy_band(uint16_t first_row, uint16_t rows, bool store) {
    const fx_buffer *full[kBuffers] = {&back_, &front_, &depth_, &stencil_, &accum_, &peel_};
    for (int k = 0; k < kBuffers; k++) {
        const fx_buffer &fb = *full[k], &bb = band_[k];
        if (!fb.data) continue;
        int planes = k == 3 ? f_.stencil_bits : 1;
        for (int p = 0; p < planes; p++) {
            uint8_t *f = static_cast<uint8_t *>(fb.data) +
                         (static_cast<size_t>(p) * fb.height + first_row) * fb.stride;
            uint8_t *b = static_cast<uint8_t *>(bb.data) + static_cast<size_t>(p) * bb.height * bb.stride;
            for (uint16_t r = 0; r < rows; r++, f += fb.stride, b += bb.stride)
                std::memcpy(store ? f : b, store ? b : f, fb.stride);
        }
    }
}

int FixelRenderer::band_done(void *user, const fx_context *, uint16_t first_row, uint16_t rows) {
    FixelRenderer *self = static_cast<FixelRenderer *>(user);
    if (first_row != self->next_row_) return 1;   // bands out of order: fx_frame_end fails
    self->copy_band(first_row, rows, true);
    self->next_row_ = first_row + rows;
    int left = self->f_.height - self->next_row_;
    if (left > 0)
        self->copy_band(static_cast<uint16_t>(self->next_row_),
                        static_cast<uint16_t>(std::min(left, self->band_rows_)), false);
    return 0;
}

bool FixelRenderer::begin_frame(std::string &err) {
    fx_frame_begin(ctx_.get(), arena_.get(), static_cast<uint32_t>(kArenaBytes),
                   static_cast<uint16_t>(f_.height), static_cast<uint16_t>(band_rows_));
    return check(nullptr, "fx_frame_begin", err);
}

bool FixelRenderer::end_frame(std::string &err) {
    next_row_ = 0;
    copy_band(0, static_cast<uint16_t>(std::min(band_rows_, f_.height)), false);
    fx_error e = fx_frame_end(ctx_.get(), &FixelRenderer::band_done, this);
    if (e == FX_NO_ERROR && next_row_ != f_.height) e = FX_BAND_ABORTED;
    if (e == FX_NO_ERROR) return true;
    err = f_.path + ": fx_frame_end returned " + fx_error_name(e) +
          (e == FX_OUT_OF_MEMORY ? " (the frame does not fit the tool's command arena)" : "");
    return false;
}

bool FixelRenderer::run(const SnapFn *snap, std::string &err) {
    fx_context *ctx = ctx_.get();
    using pf::Op;
    snap_ = snap;
    start_ = std::chrono::steady_clock::now();
    if (band_rows_ > 0 && !begin_frame(err)) return false;
    for (const pf::Command &c : f_.cmds) {
        if (over_limit(c, err)) return false;
        switch (c.op) {
#define FX_RUN_call(fn) \
    if (!pf::call_command<FixelArg>(fn, ctx, c, err)) return false; \
    PF_SKIP
#define FX_RUN_own(op) \
    if (!op_##op(c, err)) return false;
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) \
    case Op::op: PF_COLUMN(FX_RUN_, fixel, op) break;
#define PF_INTERNAL(op, fixel, gl) \
    case Op::op: PF_COLUMN(FX_RUN_, fixel, op) break;
#include "commands.def"
#undef FX_RUN_call
#undef FX_RUN_own
        }
        if (!check(&c, "", err)) return false;
    }
    return band_rows_ == 0 || end_frame(err);
}

// ---- the commands a call(fn) does not do (commands.def's `own` rows) --------------------
bool FixelRenderer::op_Clear(const pf::Command &c, std::string &) {
    uint32_t mask = 0;
    for (const pf::Arg &b : c.a) {
        switch (b.e) {
        case pf::Sym::Color: mask |= FX_COLOR_BUFFER_BIT; break;
        case pf::Sym::Depth: mask |= FX_DEPTH_BUFFER_BIT; break;
        case pf::Sym::Stencil: mask |= FX_STENCIL_BUFFER_BIT; break;
        default: mask |= kAccumBit; break;
        }
    }
    fx_clear(ctx_.get(), mask);
    return true;
}

bool FixelRenderer::op_ActiveTexture(const pf::Command &c, std::string &) {
    active_ = static_cast<uint8_t>(c.a[0].i);
    fx_active_texture(ctx_.get(), active_);
    return true;
}

void FixelRenderer::matrix_of(const pf::Command &c, fx_fixed m[16]) {
    for (int k = 0; k < 16; k++) m[k] = c.a[static_cast<size_t>(k)].x;
}

bool FixelRenderer::op_LoadMatrix(const pf::Command &c, std::string &) {
    fx_fixed m[16];
    matrix_of(c, m);
    fx_load_matrix(ctx_.get(), m);
    return true;
}

bool FixelRenderer::op_MultMatrix(const pf::Command &c, std::string &) {
    fx_fixed m[16];
    matrix_of(c, m);
    fx_mult_matrix(ctx_.get(), m);
    return true;
}

bool FixelRenderer::op_Color(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    for (int k = 0; k < 4; k++) current_[k] = a[static_cast<size_t>(k)].x;
    fx_color(ctx_.get(), a[0].x, a[1].x, a[2].x, a[3].x);
    return true;
}

bool FixelRenderer::op_BindTexture(const pf::Command &c, std::string &) {
    bound_[active_] = c.texture;
    fx_bind_texture(ctx_.get(), c.texture < 0 ? nullptr : &tex_[static_cast<size_t>(c.texture)].tex);
    return true;
}

// texture_filter and texture_wrap: fixel's units hold a copy of a texture, so the change
// is followed by a rebind on every unit that has it bound (GL's texture objects).
bool FixelRenderer::texture_changed(const pf::Command &c, fx_error fe, std::string &err) {
    if (fe != FX_NO_ERROR) {
        err = f_.path + ":" + std::to_string(c.line) + ": fixel returned " + fx_error_name(fe) +
              " in '" + c.name + "'";
        return false;
    }
    fx_context *ctx = ctx_.get();
    for (uint8_t u = 0; u < FX_TEXTURE_UNITS; u++) {
        if (bound_[u] != c.texture) continue;
        fx_active_texture(ctx, u);
        fx_bind_texture(ctx, &tex_[static_cast<size_t>(c.texture)].tex);
    }
    fx_active_texture(ctx, active_);
    return true;
}

bool FixelRenderer::op_TextureFilter(const pf::Command &c, std::string &err) {
    fx_texture *t = &tex_[static_cast<size_t>(c.texture)].tex;
    return texture_changed(c, fx_texture_filter(t, fx_of(c.a[1].e), fx_of(c.a[2].e)), err);
}

bool FixelRenderer::op_TextureWrap(const pf::Command &c, std::string &err) {
    fx_texture *t = &tex_[static_cast<size_t>(c.texture)].tex;
    return texture_changed(c, fx_texture_wrap(t, fx_of(c.a[1].e), fx_of(c.a[2].e)), err);
}

bool FixelRenderer::op_TextureCompare(const pf::Command &c, std::string &err) {
    fx_texture *t = &tex_[static_cast<size_t>(c.texture)].tex;
    return texture_changed(c, fx_texture_compare(t, fx_of(c.a[1].e), fx_of(c.a[2].e)), err);
}

bool FixelRenderer::op_DepthTextureMode(const pf::Command &c, std::string &err) {
    fx_texture *t = &tex_[static_cast<size_t>(c.texture)].tex;
    return texture_changed(c, fx_texture_depth_mode(t, fx_of(c.a[1].e)), err);
}

// The copy reads the whole frame's depth: in band mode the frame so far is ended first
// (its bands stored to the frame-size buffers, as swap_buffers does) and the copy is made
// from the frame-size depth buffer, attached for it alone.
bool FixelRenderer::op_CopyTexDepth(const pf::Command &c, std::string &err) {
    fx_context *ctx = ctx_.get();
    Tex &x = tex_[static_cast<size_t>(c.texture)];
    int32_t cx = static_cast<int32_t>(c.a[1].i), cy = static_cast<int32_t>(c.a[2].i);
    if (band_rows_ > 0) {
        if (!end_frame(err)) return false;
        fx_context copy;
        fx_init(&copy);
        fx_attach(&copy, FX_DEPTH, &depth_);
        fx_copy_depth(&copy, cx, cy, x.tex.width, x.tex.height, static_cast<fx_format>(x.tex.format),
                      x.levels[0].data());
        fx_error e = fx_get_error(&copy);
        if (e != FX_NO_ERROR) {
            err = f_.path + ":" + std::to_string(c.line) + ": fixel set " + fx_error_name(e) +
                  " in '" + c.name + "'";
            return false;
        }
        return begin_frame(err);
    }
    fx_copy_depth(ctx, cx, cy, x.tex.width, x.tex.height, static_cast<fx_format>(x.tex.format),
                  x.levels[0].data());
    return check(&c, "", err);
}

bool FixelRenderer::op_PeelTest(const pf::Command &c, std::string &) {
    if (c.a[0].i)
        fx_enable(ctx_.get(), FX_DEPTH_PEEL_TEST);
    else
        fx_disable(ctx_.get(), FX_DEPTH_PEEL_TEST);
    return true;
}

bool FixelRenderer::op_PeelCopy(const pf::Command &, std::string &) {
    fx_peel_copy(ctx_.get());
    return true;
}

bool FixelRenderer::op_TexEnv(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    if (a[0].e == pf::Sym::RgbScale || a[0].e == pf::Sym::AlphaScale)
        fx_tex_env(ctx_.get(), fx_of(a[0].e), static_cast<int32_t>(a[1].i));
    else
        fx_tex_env(ctx_.get(), fx_of(a[0].e), static_cast<int32_t>(fx_of(a[1].e)));
    return true;
}

bool FixelRenderer::op_TexCoord(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    uint8_t u = static_cast<uint8_t>(a[0].i);
    for (int k = 0; k < 4; k++) current_tc_[u][k] = a[static_cast<size_t>(k) + 1].x;
    fx_texcoord(ctx_.get(), u, a[1].x, a[2].x, a[3].x, a[4].x);
    return true;
}

bool FixelRenderer::op_TexGenPlane(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    fx_fixed pl[4] = {a[2].x, a[3].x, a[4].x, a[5].x};
    fx_texgen_plane(ctx_.get(), fx_of(a[0].e), fx_of(a[1].e), pl);
    return true;
}

// fixel sets density, start and end at once: a command that sets one keeps the others.
bool FixelRenderer::set_fog(int first, const pf::Command &c) {
    for (size_t k = 0; k < c.a.size(); k++) fog_[static_cast<size_t>(first) + k] = c.a[k].x;
    fx_fog_params(ctx_.get(), fog_[0], fog_[1], fog_[2]);
    return true;
}

bool FixelRenderer::op_FogParams(const pf::Command &c, std::string &) { return set_fog(0, c); }
bool FixelRenderer::op_FogDensity(const pf::Command &c, std::string &) { return set_fog(0, c); }
bool FixelRenderer::op_FogStart(const pf::Command &c, std::string &) { return set_fog(1, c); }
bool FixelRenderer::op_FogEnd(const pf::Command &c, std::string &) { return set_fog(2, c); }

bool FixelRenderer::op_ForceGeneralSpans(const pf::Command &c, std::string &) {
    if (!force_general_) fx_force_general_spans(ctx_.get(), static_cast<int>(c.a[0].i));
    return true;
}

bool FixelRenderer::op_ClipPlane(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    fx_fixed eq[4] = {a[1].x, a[2].x, a[3].x, a[4].x};
    fx_clip_plane(ctx_.get(), a[0].i ? FX_CLIP_PLANE1 : FX_CLIP_PLANE0, eq);
    return true;
}

// The images are taken of back_: it follows the exchange.  Band mode cannot swap inside a
// frame (FX_INVALID_OPERATION): the frame so far is finished, and the next one's bands
// load from and store to the exchanged frame buffers.
bool FixelRenderer::op_SwapBuffers(const pf::Command &, std::string &err) {
    if (band_rows_ > 0) {
        if (!end_frame(err)) return false;
        std::swap(back_, front_);
        return begin_frame(err);
    }
    fx_swap_buffers(ctx_.get());
    std::swap(back_, front_);
    return true;
}

bool FixelRenderer::draw_and_note(const pf::Command &c, std::string &err) {
    if (!draw(c, err)) return false;
    const fx_raster &r = ctx_->work.raster;
    spans_.insert(std::make_tuple(int(r.span_kind), int(r.fast_case), int(r.color_format)));
    return true;
}

bool FixelRenderer::op_DrawArrays(const pf::Command &c, std::string &err) { return draw_and_note(c, err); }
bool FixelRenderer::op_DrawElements(const pf::Command &c, std::string &err) { return draw_and_note(c, err); }

bool FixelRenderer::op_Snapshot(const pf::Command &c, std::string &err) {
    if (band_rows_ > 0 && !frame_per_pass_) return true;   // one frame: no images
    if (band_rows_ > 0 && (!end_frame(err) || !begin_frame(err))) return false;
    if (!snap_) return true;
    std::vector<uint8_t> rgba;
    px::to_rgba8(f_.color_format, static_cast<const uint8_t *>(back_.data), back_.width,
                 back_.height, back_.stride, rgba);
    return (*snap_)(f_.passes[static_cast<size_t>(c.pass)], rgba, err);
}

// ---- lighting: the values in S15.16 (the parser checked their count) -------------------
namespace {

void fixed_values(const pf::Command &c, size_t first, fx_fixed v[4]) {
    for (size_t k = 0; k < 4; k++) v[k] = first + k < c.a.size() ? c.a[first + k].x : 0;
}

}  // namespace

bool FixelRenderer::op_Light(const pf::Command &c, std::string &) {
    fx_fixed v[4];
    fixed_values(c, 2, v);
    fx_light(ctx_.get(), static_cast<fx_enum>(FX_LIGHT0 + c.a[0].i), fx_of(c.a[1].e), v);
    return true;
}

bool FixelRenderer::op_Material(const pf::Command &c, std::string &) {
    fx_fixed v[4];
    fixed_values(c, 2, v);
    fx_material(ctx_.get(), fx_of(c.a[0].e), fx_of(c.a[1].e), v);
    return true;
}

bool FixelRenderer::op_LightModel(const pf::Command &c, std::string &) {
    fx_fixed v[4];
    fixed_values(c, 1, v);
    fx_light_model(ctx_.get(), c.a[0].e == pf::Sym::Ambient ? FX_LIGHT_MODEL_AMBIENT : fx_of(c.a[0].e), v);
    return true;
}
