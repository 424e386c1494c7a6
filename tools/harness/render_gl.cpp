#include "render_gl.h"

#define GL_GLEXT_PROTOTYPES   // glBlendFuncSeparate, glStencilFuncSeparate, ... (GL 1.4, 2.0)
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "pixels.h"

namespace {

GLenum gl_of(pf::Sym s) {
    switch (s) {
#define PF_SYM(name, word, fixel, gl) \
    case pf::Sym::name: return static_cast<GLenum>(gl);
#include "symbols.def"
    default: return GL_NONE;
    }
}

// One argument as a `call(fn)` row hands it to GL: numbers as written, words as GL enums,
// integers and booleans as they are.
struct GLArg {
    const pf::Arg &a;
    template <typename T>
    operator T() const {
        if (a.type == 'f') return static_cast<T>(a.f);
        if (a.type == 'e') return static_cast<T>(gl_of(a.e));
        return static_cast<T>(a.i);
    }
};

// Uploads level l of a texture in the GL format and type matching fixel's: the same
// bits, so GL converts them to its colours as it does for any such image.  Palette
// textures are expanded on the host into the palette's format: RGB 5_6_5 texels or RGBA
// bytes.  Rows go t = 0 first, as fixel stores them.
void upload_level(const pf::Texture &t, int l) {
    using pf::Sym;
    int w = pf::level_size(t.width, l), h = pf::level_size(t.height, l);
    const std::vector<uint32_t> &v = t.levels[static_cast<size_t>(l)];
    size_t n = v.size();
    std::vector<uint8_t> b;
    std::vector<uint16_t> s;
    std::vector<uint32_t> d;
    GLenum internal = GL_RGBA, format = GL_RGBA, type = GL_UNSIGNED_BYTE;
    auto rgba_bytes = [&](uint32_t x) {
        for (int k = 24; k >= 0; k -= 8) b.push_back(static_cast<uint8_t>(x >> k));
    };
    switch (t.format) {
    case Sym::Rgba8888:
        for (uint32_t x : v) rgba_bytes(x);
        break;
    case Sym::Rgb565:
        internal = format = GL_RGB;
        type = GL_UNSIGNED_SHORT_5_6_5;
        s.assign(v.begin(), v.end());
        break;
    case Sym::Rgba4444:
        type = GL_UNSIGNED_SHORT_4_4_4_4;
        s.assign(v.begin(), v.end());
        break;
    case Sym::Rgba5551:
        type = GL_UNSIGNED_SHORT_5_5_5_1;
        s.assign(v.begin(), v.end());
        break;
    case Sym::L8:
        internal = format = GL_LUMINANCE;
        for (uint32_t x : v) b.push_back(static_cast<uint8_t>(x));
        break;
    case Sym::A8:
        internal = format = GL_ALPHA;
        for (uint32_t x : v) b.push_back(static_cast<uint8_t>(x));
        break;
    case Sym::I8:   // luminance source, intensity storage: I = L
        internal = GL_INTENSITY8;
        format = GL_LUMINANCE;
        for (uint32_t x : v) b.push_back(static_cast<uint8_t>(x));
        break;
    case Sym::La88:
        internal = format = GL_LUMINANCE_ALPHA;
        for (uint32_t x : v) {
            b.push_back(static_cast<uint8_t>(x >> 8));
            b.push_back(static_cast<uint8_t>(x));
        }
        break;
    case Sym::Depth16:
        internal = GL_DEPTH_COMPONENT16;
        format = GL_DEPTH_COMPONENT;
        type = GL_UNSIGNED_SHORT;
        s.assign(v.begin(), v.end());
        break;
    case Sym::Depth24:
        // d / (2^24 - 1) as a 32-bit fraction: d replicated into the low byte
        internal = GL_DEPTH_COMPONENT24;
        format = GL_DEPTH_COMPONENT;
        type = GL_UNSIGNED_INT;
        for (uint32_t x : v) d.push_back((x & 0xFFFFFFu) << 8 | (x & 0xFFFFFFu) >> 16);
        break;
    default:   // P4, P8
        if (t.palette_format == Sym::Rgb565) {
            internal = format = GL_RGB;
            type = GL_UNSIGNED_SHORT_5_6_5;
            for (uint32_t x : v) s.push_back(static_cast<uint16_t>(t.palette[x]));
        } else {
            for (uint32_t x : v) rgba_bytes(t.palette[x]);
        }
        break;
    }
    (void)n;
    const void *data = !d.empty() ? static_cast<const void *>(d.data())
                       : !s.empty() ? static_cast<const void *>(s.data())
                                    : static_cast<const void *>(b.data());
    glTexImage2D(GL_TEXTURE_2D, l, static_cast<GLint>(internal), w, h, 0, format, type, data);
}

const char *gl_error_name(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
    }
}

bool is565(pf::Sym f) { return f == pf::Sym::Rgb565 || f == pf::Sym::Rgb565be; }

}  // namespace

GLRenderer::GLRenderer(const pf::File &file) : f_(file) {}

GLRenderer::~GLRenderer() {
    if (ctx_) OSMesaDestroyContext(ctx_);
}

bool GLRenderer::check(const pf::Command *c, const char *what, std::string &err) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return true;
    if (c)
        err = f_.path + ":" + std::to_string(c->line) + ": OSMesa set " + gl_error_name(e) +
              " in '" + c->name + "'";
    else
        err = f_.path + ": OSMesa set " + gl_error_name(e) + " in " + what;
    return false;
}

bool GLRenderer::setup(bool native565, std::string &err) {
    native565_ = native565 && is565(f_.color_format);
    GLenum fmt = native565_ ? OSMESA_RGB_565 : OSMESA_RGBA;
    GLint stencil = f_.stencil_bits ? 8 : 0;
    ctx_ = OSMesaCreateContextExt(fmt, f_.depth_bits, stencil, f_.accum_bits, nullptr);
    if (!ctx_) {
        err = f_.path + ": OSMesaCreateContextExt failed";
        return false;
    }
    size_t w = static_cast<size_t>(f_.width), h = static_cast<size_t>(f_.height);
    mem_.assign(w * h * (native565_ ? 2 : 4), 0);
    if (!OSMesaMakeCurrent(ctx_, mem_.data(), native565_ ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE,
                           f_.width, f_.height)) {
        err = f_.path + ": OSMesaMakeCurrent failed";
        return false;
    }
    const char *r = reinterpret_cast<const char *>(glGetString(GL_RENDERER));
    const char *v = reinterpret_cast<const char *>(glGetString(GL_VERSION));
    renderer_ = r ? r : "?";
    GLint bits[6] = {0, 0, 0, 0, 0, 0};
    glGetIntegerv(GL_RED_BITS, &bits[0]);
    glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_ALPHA_BITS, &bits[2]);
    glGetIntegerv(GL_DEPTH_BITS, &bits[3]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[4]);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits[5]);
    GLint sub = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &sub);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s, GL %s, colour r%d g%d a%d, depth %d, stencil %d, accum %d, "
                  "subpixel bits %d", renderer_.c_str(), v ? v : "?", bits[0], bits[1], bits[2],
                  bits[3], bits[4], bits[5], sub);
    info_ = buf;
    if (bits[3] != f_.depth_bits)
        warnings_.push_back("OSMesa gives a " + std::to_string(bits[3]) + "-bit depth buffer for "
                            "depth_buffer " + std::to_string(f_.depth_bits) +
                            (f_.stencil_bits ? " with a stencil buffer" : ""));
    if (f_.stencil_bits && f_.stencil_bits != bits[4])
        warnings_.push_back("OSMesa gives " + std::to_string(bits[4]) + " stencil bits for "
                            "stencil_buffer " + std::to_string(f_.stencil_bits));
    glDisable(GL_DITHER);
    glViewport(0, 0, f_.width, f_.height);
    glScissor(0, 0, f_.width, f_.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!check(nullptr, "setup", err)) return false;
    // Texture objects with GL's initial parameters (fixel's fx_texture_init gives the same).
    tex_ids_.assign(f_.textures.size(), 0);
    if (!tex_ids_.empty()) glGenTextures(static_cast<GLsizei>(tex_ids_.size()), tex_ids_.data());
    for (size_t k = 0; k < f_.textures.size(); k++) {
        const pf::Texture &t = f_.textures[k];
        glBindTexture(GL_TEXTURE_2D, tex_ids_[k]);
        for (size_t l = 0; l < t.levels.size(); l++) upload_level(t, static_cast<int>(l));
        std::string what = "uploading texture '" + t.name + "'";
        if (!check(nullptr, what.c_str(), err)) return false;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    if (f_.peel_buffer && f_.depth_bits) {
        glGenTextures(1, &peel_tex_);
        glActiveTexture(GL_TEXTURE0 + kPeelUnit);
        glBindTexture(GL_TEXTURE_2D, peel_tex_);
        glTexImage2D(GL_TEXTURE_2D, 0, f_.depth_bits == 16 ? GL_DEPTH_COMPONENT16 : GL_DEPTH_COMPONENT24,
                     f_.width, f_.height, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
        // the compared result multiplies the fragment's alpha; colour passes through
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_PREVIOUS);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, GL_PREVIOUS);
        glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_TEXTURE);
        glActiveTexture(GL_TEXTURE0);
        if (!check(nullptr, "the peel buffer's depth texture", err)) return false;
    }
    return check(nullptr, "setup", err);
}

// Before a draw with the peel test: unit kPeelUnit maps each fragment to its window
// position, s = x / W, t = y / H, r = its window depth, from its eye position (texgen
// EYE_LINEAR under the identity) through the projection, the viewport and the depth
// range as they are now.  fixel compares the depth-buffer values exactly; GL's r is a
// float interpolation of the same depth, within about 1 LSB of the stored value, so r
// is moved 2 LSB towards failing for the strict functions (the layer just peeled must
// fail) and towards passing for the others; surfaces closer than that differ, which
// the pass files' tolerances count.
void GLRenderer::peel_begin() {
    GLdouble proj[16], vp_d[4], range[2];
    GLint vp[4];
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    glGetIntegerv(GL_VIEWPORT, vp);
    glGetDoublev(GL_DEPTH_RANGE, range);
    for (int k = 0; k < 4; k++) vp_d[k] = vp[k];
    double lsb = f_.depth_bits == 16 ? 1.0 / 65535.0 : 32.0 / 16777215.0, eps = 0;
    switch (peel_func_) {
    case GL_GREATER: eps = -2 * lsb; break;
    case GL_LESS: eps = 2 * lsb; break;
    case GL_GEQUAL: eps = 2 * lsb; break;
    case GL_LEQUAL: eps = -2 * lsb; break;
    default: break;
    }
    // window-normalised coordinates from clip coordinates (row-major rows s, t, r, q)
    double wm[4][4] = {
        {vp_d[2] / (2.0 * f_.width), 0, 0, (vp_d[0] + vp_d[2] / 2.0) / f_.width},
        {0, vp_d[3] / (2.0 * f_.height), 0, (vp_d[1] + vp_d[3] / 2.0) / f_.height},
        {0, 0, (range[1] - range[0]) / 2.0, (range[1] + range[0]) / 2.0 + eps},
        {0, 0, 0, 1}};
    GLdouble tm[16];   // column-major wm * proj
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++) {
            double v = 0;
            for (int k = 0; k < 4; k++) v += wm[row][k] * proj[col * 4 + k];
            tm[col * 4 + row] = v;
        }
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TEXTURE_BIT | GL_TRANSFORM_BIT);
    glActiveTexture(GL_TEXTURE0 + kPeelUnit);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(peel_func_));
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    static const GLdouble planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coord[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum gen[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                  GL_TEXTURE_GEN_Q};
    for (int k = 0; k < 4; k++) {
        glTexGeni(coord[k], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGendv(coord[k], GL_EYE_PLANE, planes[k]);
        glEnable(gen[k]);
    }
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixd(tm);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + active_));
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.0f);
}

void GLRenderer::peel_end() {
    glPopAttrib();
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + active_));
}

bool GLRenderer::op_PeelTest(const pf::Command &c, std::string &err) {
    peel_on_ = c.a[0].i != 0 && peel_tex_ != 0;
    if (peel_on_ && glIsEnabled(GL_ALPHA_TEST)) {
        err = f_.path + ":" + std::to_string(c.line) +
              ": peel_test with the alpha test on: OSMesa's emulation needs the alpha test";
        return false;
    }
    return true;
}

bool GLRenderer::op_PeelFunc(const pf::Command &c, std::string &) {
    peel_func_ = gl_of(c.a[0].e);
    return true;
}

// fixel copies inside the scissor box when the scissor test is on
bool GLRenderer::op_PeelCopy(const pf::Command &c, std::string &err) {
    if (peel_tex_ == 0) {
        err = f_.path + ":" + std::to_string(c.line) + ": peel_copy needs peel_buffer 1";
        return false;
    }
    GLint box[4] = {0, 0, f_.width, f_.height};
    if (glIsEnabled(GL_SCISSOR_TEST)) {
        GLint sc[4];
        glGetIntegerv(GL_SCISSOR_BOX, sc);
        box[0] = std::max(0, sc[0]);
        box[1] = std::max(0, sc[1]);
        box[2] = std::min(f_.width, sc[0] + sc[2]) - box[0];
        box[3] = std::min(f_.height, sc[1] + sc[3]) - box[1];
    }
    glActiveTexture(GL_TEXTURE0 + kPeelUnit);
    if (box[2] > 0 && box[3] > 0)
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, box[0], box[1], box[0], box[1], box[2], box[3]);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + active_));
    return check(&c, "", err);
}

void GLRenderer::finish() { glFinish(); }

void GLRenderer::draw(const pf::Command &c) {
    const pf::Array &a = f_.arrays[static_cast<size_t>(c.array)];
    GLbitfield saved = 0;
    // fixel's current colour, texture coordinates and normal are not changed by arrays
    if (a.has_color || a.has_tc[0] || a.has_tc[1] || a.has_normal) saved |= GL_CURRENT_BIT;
    if (a.window) saved |= GL_VIEWPORT_BIT | GL_TRANSFORM_BIT | GL_ENABLE_BIT | GL_FOG_BIT;
    if (saved) glPushAttrib(saved);
    GLdouble texmat[2][16];
    if (a.window) {
        // Window x, y, z map to themselves: glOrtho(0, W, 0, H, 0, -1) gives z_ndc = 2z - 1,
        // so depth = z with depth range [0, 1].  Vertices go in as (x w, y w, z w, w).
        glViewport(0, 0, f_.width, f_.height);
        glDepthRange(0.0, 1.0);
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        glOrtho(0.0, f_.width, 0.0, f_.height, 0.0, -1.0);
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glLoadIdentity();
        // fx_draw_window takes texture coordinates and the fog coordinate as given: no
        // texture matrix, no texgen, fog from the vertices' fog coordinates
        for (int u = 0; u < 2; u++) {
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
            glGetDoublev(GL_TEXTURE_MATRIX, texmat[u]);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glDisable(GL_TEXTURE_GEN_S);
            glDisable(GL_TEXTURE_GEN_T);
            glDisable(GL_TEXTURE_GEN_R);
            glDisable(GL_TEXTURE_GEN_Q);
        }
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + active_));
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
        glMatrixMode(GL_MODELVIEW);
        // fx_draw_window does not clip: nor do the user planes here (GL_ENABLE_BIT restores them)
        glDisable(GL_CLIP_PLANE0);
        glDisable(GL_CLIP_PLANE1);
    }
    if (edge_check_) feedback(c);
    if (peel_on_) peel_begin();
    draw_vertices(c);
    if (peel_on_) peel_end();
    if (a.window) {
        for (int u = 0; u < 2; u++) {
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
            glMatrixMode(GL_TEXTURE);
            glLoadMatrixd(texmat[u]);
        }
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + active_));
        glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);   // transformed draws fog by depth again
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
        glPopMatrix();
    }
    if (saved) glPopAttrib();
}

void GLRenderer::draw_vertices(const pf::Command &c) {
    const pf::Array &a = f_.arrays[static_cast<size_t>(c.array)];
    glBegin(gl_of(c.mode));
    auto emit = [&](uint32_t i) {
        size_t o = static_cast<size_t>(i) * 4;
        for (int u = 0; u < 2; u++)
            if (a.has_tc[u]) {
                const double *t = &a.gl_tc[u][o];
                glMultiTexCoord4d(static_cast<GLenum>(GL_TEXTURE0 + u), t[0], t[1], t[2], t[3]);
            }
        if (a.window) glFogCoordd(a.has_fog ? a.gl_fog[i] : 0.0);
        if (a.has_normal) {
            const double *n = &a.gl_normal[static_cast<size_t>(i) * 3];
            glNormal3d(n[0], n[1], n[2]);
        }
        if (a.has_color) {
            const double *k = &a.gl_rgba[o];
            if (a.color_ub)
                glColor4ub(static_cast<GLubyte>(k[0]), static_cast<GLubyte>(k[1]),
                           static_cast<GLubyte>(k[2]), static_cast<GLubyte>(k[3]));
            else
                glColor4d(k[0], k[1], k[2], k[3]);
        }
        const double *p = &a.gl_pos[o];
        if (a.window)
            glVertex4d(p[0] * p[3], p[1] * p[3], p[2] * p[3], p[3]);
        else
            glVertex4d(p[0], p[1], p[2], p[3]);
    };
    if (c.op == pf::Op::DrawArrays) {
        for (uint32_t i = 0; i < c.count; i++) emit(c.first + i);
    } else {
        for (uint32_t i : c.idx) emit(i);
    }
    glEnd();
}

namespace {

// Pixel centres on the segment a-b (coordinates in 1/256 pixel), inside the buffer.
long centres_on_edge(int64_t ax, int64_t ay, int64_t bx, int64_t by, int w, int h) {
    long n = 0;
    if (ay > by) {
        std::swap(ax, bx);
        std::swap(ay, by);
    }
    int64_t j0 = std::max<int64_t>(0, (ay - 128 + 255) >> 8);   // first centre row >= ay
    int64_t j1 = std::min<int64_t>(h - 1, (by - 128) >> 8);      // last centre row <= by
    for (int64_t j = j0; j <= j1; j++) {
        int64_t cy = j * 256 + 128;
        if (ay == by) {   // horizontal: every centre between the ends
            int64_t x0 = std::min(ax, bx), x1 = std::max(ax, bx);
            int64_t i0 = std::max<int64_t>(0, (x0 - 128 + 255) >> 8);
            int64_t i1 = std::min<int64_t>(w - 1, (x1 - 128) >> 8);
            if (i1 >= i0) n += static_cast<long>(i1 - i0 + 1);
            continue;
        }
        // x at cy: ax + (cy - ay) * (bx - ax) / (by - ay), a centre when == i*256 + 128
        int64_t num = ax * (by - ay) + (cy - ay) * (bx - ax);
        int64_t den = by - ay;
        if (num % den != 0) continue;
        int64_t x = num / den;
        if (((x - 128) & 255) != 0) continue;
        int64_t i = (x - 128) >> 8;
        if (i >= 0 && i < w) n++;
    }
    return n;
}

}  // namespace

void GLRenderer::feedback(const pf::Command &c) {
    size_t n = static_cast<size_t>(c.op == pf::Op::DrawArrays ? c.count : c.idx.size());
    fb_.assign(n * 40 + 64, 0.0f);
    glFeedbackBuffer(static_cast<GLsizei>(fb_.size()), GL_3D, fb_.data());
    glRenderMode(GL_FEEDBACK);
    draw_vertices(c);
    GLint used = glRenderMode(GL_RENDER);
    if (used < 0) used = static_cast<GLint>(fb_.size());   // overflow: count what fits
    size_t k = 0, end = static_cast<size_t>(used);
    while (k < end) {
        GLint token = static_cast<GLint>(fb_[k++]);
        if (token == GL_POLYGON_TOKEN && k < end) {
            size_t nv = static_cast<size_t>(fb_[k++]);
            if (k + nv * 3 > end) break;
            for (size_t v = 0; v < nv; v++) {
                const float *p = &fb_[k + v * 3];
                const float *q = &fb_[k + ((v + 1) % nv) * 3];
                edge_count_ += centres_on_edge(std::llround(p[0] * 256.0), std::llround(p[1] * 256.0),
                                               std::llround(q[0] * 256.0), std::llround(q[1] * 256.0),
                                               f_.width, f_.height);
            }
            k += nv * 3;
        } else if (token == GL_POINT_TOKEN || token == GL_BITMAP_TOKEN ||
                   token == GL_DRAW_PIXEL_TOKEN || token == GL_COPY_PIXEL_TOKEN) {
            k += 3;
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            k += 6;
        } else if (token == GL_PASS_THROUGH_TOKEN) {
            k += 1;
        } else {
            break;
        }
    }
}

// OSMesa has one colour buffer (its visual is single-buffered: glDrawBuffer(GL_BACK) is
// an error).  The back/front pair is emulated: GL's buffer holds the draw buffer and
// other_ the other one (RGBA bytes, bottom row first).  Exchanging them copies GL's
// colour out with glReadPixels and other_ in with glDrawPixels with every fragment
// operation off; depth, stencil and accumulation buffers are shared, as in fixel.
void GLRenderer::exchange_color() {
    int w = f_.width, h = f_.height;
    size_t n = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
    if (other_.size() != n) other_.assign(n, 0);   // a colour buffer starts all zero
    std::vector<uint8_t> cur(n);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, cur.data());
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    const GLenum off[] = {GL_SCISSOR_TEST, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_DEPTH_TEST,
                          GL_BLEND, GL_COLOR_LOGIC_OP, GL_FOG, GL_DITHER};
    for (GLenum cap : off) glDisable(cap);
    for (int u = 0; u < 2; u++) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
        glDisable(GL_TEXTURE_2D);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glWindowPos2i(0, 0);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, other_.data());
    glPopAttrib();
    other_.swap(cur);
}

bool GLRenderer::snapshot(const pf::Command &c, const SnapFn &snap, std::string &err) {
    glFinish();
    int w = f_.width, h = f_.height;
    std::vector<uint8_t> rgba(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    if (drawing_front_) {   // the back buffer is the emulated one
        rgba = other_;
        if (!native565_) px::quantize_reference(f_.color_format, rgba);
    } else if (native565_) {
        std::vector<uint8_t> raw(static_cast<size_t>(w) * static_cast<size_t>(h) * 2);
        glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, raw.data());
        // native-endian 16-bit words; to_rgba8 wants fixel's little-endian layout
        for (size_t k = 0; k + 1 < raw.size(); k += 2) {
            uint16_t v;
            std::memcpy(&v, &raw[k], 2);
            raw[k] = static_cast<uint8_t>(v & 0xff);
            raw[k + 1] = static_cast<uint8_t>(v >> 8);
        }
        px::to_rgba8(pf::Sym::Rgb565, raw.data(), w, h, static_cast<size_t>(w) * 2, rgba);
    } else {
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        px::quantize_reference(f_.color_format, rgba);
    }
    if (!check(&c, "", err)) return false;
    edge_hits_.push_back(edge_count_);
    edge_count_ = 0;
    px::flip_rows(rgba, w, h);   // GL rows are bottom first; images are top first
    return snap(f_.passes[static_cast<size_t>(c.pass)], rgba, err);
}

bool GLRenderer::run(const SnapFn *snap, std::string &err) {
    using pf::Op;
    snap_ = snap;
    for (const pf::Command &c : f_.cmds) {
        switch (c.op) {
#define GL_RUN_call(fn) \
    if (!pf::call_command<GLArg>(fn, c, err)) return false; \
    PF_SKIP
#define GL_RUN_own(op) \
    if (!op_##op(c, err)) return false;
#define GL_RUN_none(op)
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) \
    case Op::op: PF_COLUMN(GL_RUN_, gl, op) break;
#define PF_INTERNAL(op, fixel, gl) \
    case Op::op: PF_COLUMN(GL_RUN_, gl, op) break;
#include "commands.def"
#undef GL_RUN_call
#undef GL_RUN_own
#undef GL_RUN_none
        }
        if (!check(&c, "", err)) return false;
    }
    return true;
}

// ---- the commands a call(fn) does not do (commands.def's `own` rows) --------------------
bool GLRenderer::op_Clear(const pf::Command &c, std::string &) {
    GLbitfield mask = 0;
    for (const pf::Arg &b : c.a) {
        switch (b.e) {
        case pf::Sym::Color: mask |= GL_COLOR_BUFFER_BIT; break;
        case pf::Sym::Depth: mask |= GL_DEPTH_BUFFER_BIT; break;
        case pf::Sym::Stencil: mask |= GL_STENCIL_BUFFER_BIT; break;
        default: mask |= GL_ACCUM_BUFFER_BIT; break;
        }
    }
    glClear(mask);
    return true;
}

bool GLRenderer::op_ActiveTexture(const pf::Command &c, std::string &) {
    active_ = static_cast<int>(c.a[0].i);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + c.a[0].i));
    return true;
}

bool GLRenderer::op_LoadMatrix(const pf::Command &c, std::string &) {
    GLdouble m[16];
    for (int k = 0; k < 16; k++) m[k] = c.a[static_cast<size_t>(k)].f;
    glLoadMatrixd(m);
    return true;
}

bool GLRenderer::op_MultMatrix(const pf::Command &c, std::string &) {
    GLdouble m[16];
    for (int k = 0; k < 16; k++) m[k] = c.a[static_cast<size_t>(k)].f;
    glMultMatrixd(m);
    return true;
}

bool GLRenderer::op_BindTexture(const pf::Command &c, std::string &) {
    glBindTexture(GL_TEXTURE_2D, c.texture < 0 ? 0 : tex_ids_[static_cast<size_t>(c.texture)]);
    return true;
}

// texture_filter and texture_wrap act on the named texture object, whatever the active
// unit has bound.
void GLRenderer::texture_parameters(const pf::Command &c, unsigned first, unsigned second) {
    GLint prev = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &prev);
    glBindTexture(GL_TEXTURE_2D, tex_ids_[static_cast<size_t>(c.texture)]);
    glTexParameteri(GL_TEXTURE_2D, first, static_cast<GLint>(gl_of(c.a[1].e)));
    glTexParameteri(GL_TEXTURE_2D, second, static_cast<GLint>(gl_of(c.a[2].e)));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(prev));
}

bool GLRenderer::op_TextureFilter(const pf::Command &c, std::string &) {
    texture_parameters(c, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER);
    return true;
}

bool GLRenderer::op_TextureWrap(const pf::Command &c, std::string &) {
    texture_parameters(c, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T);
    return true;
}

bool GLRenderer::op_TextureCompare(const pf::Command &c, std::string &) {
    texture_parameters(c, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC);
    return true;
}

bool GLRenderer::op_DepthTextureMode(const pf::Command &c, std::string &) {
    GLint prev = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &prev);
    glBindTexture(GL_TEXTURE_2D, tex_ids_[static_cast<size_t>(c.texture)]);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, static_cast<GLint>(gl_of(c.a[1].e)));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(prev));
    return true;
}

// glCopyTexSubImage2D of the depth buffer into level 0, the texture's size
bool GLRenderer::op_CopyTexDepth(const pf::Command &c, std::string &err) {
    const pf::Texture &t = f_.textures[static_cast<size_t>(c.texture)];
    GLint prev = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &prev);
    glBindTexture(GL_TEXTURE_2D, tex_ids_[static_cast<size_t>(c.texture)]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLint>(c.a[1].i),
                        static_cast<GLint>(c.a[2].i), t.width, t.height);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(prev));
    return check(&c, "", err);
}

bool GLRenderer::op_TexEnv(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    if (a[0].e == pf::Sym::RgbScale || a[0].e == pf::Sym::AlphaScale)
        glTexEnvf(GL_TEXTURE_ENV, gl_of(a[0].e), static_cast<GLfloat>(a[1].i));
    else
        glTexEnvi(GL_TEXTURE_ENV, gl_of(a[0].e), static_cast<GLint>(gl_of(a[1].e)));
    return true;
}

static void colour_of(const pf::Command &c, GLfloat col[4]) {
    for (int k = 0; k < 4; k++) col[k] = static_cast<GLfloat>(c.a[static_cast<size_t>(k)].f);
}

bool GLRenderer::op_TexEnvColor(const pf::Command &c, std::string &) {
    GLfloat col[4];
    colour_of(c, col);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
    return true;
}

bool GLRenderer::op_TexCoord(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    glMultiTexCoord4d(static_cast<GLenum>(GL_TEXTURE0 + a[0].i), a[1].f, a[2].f, a[3].f, a[4].f);
    return true;
}

bool GLRenderer::op_TexGenMode(const pf::Command &c, std::string &) {
    glTexGeni(gl_of(c.a[0].e), GL_TEXTURE_GEN_MODE, static_cast<GLint>(gl_of(c.a[1].e)));
    return true;
}

bool GLRenderer::op_TexGenPlane(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    GLdouble pl[4] = {a[2].f, a[3].f, a[4].f, a[5].f};
    glTexGendv(gl_of(a[0].e), gl_of(a[1].e), pl);
    return true;
}

bool GLRenderer::op_FogMode(const pf::Command &c, std::string &) {
    glFogi(GL_FOG_MODE, static_cast<GLint>(gl_of(c.a[0].e)));
    return true;
}

bool GLRenderer::op_FogParams(const pf::Command &c, std::string &) {
    glFogf(GL_FOG_DENSITY, static_cast<GLfloat>(c.a[0].f));
    glFogf(GL_FOG_START, static_cast<GLfloat>(c.a[1].f));
    glFogf(GL_FOG_END, static_cast<GLfloat>(c.a[2].f));
    return true;
}

bool GLRenderer::op_FogDensity(const pf::Command &c, std::string &) {
    glFogf(GL_FOG_DENSITY, static_cast<GLfloat>(c.a[0].f));
    return true;
}

bool GLRenderer::op_FogStart(const pf::Command &c, std::string &) {
    glFogf(GL_FOG_START, static_cast<GLfloat>(c.a[0].f));
    return true;
}

bool GLRenderer::op_FogEnd(const pf::Command &c, std::string &) {
    glFogf(GL_FOG_END, static_cast<GLfloat>(c.a[0].f));
    return true;
}

bool GLRenderer::op_FogColor(const pf::Command &c, std::string &) {
    GLfloat col[4];
    colour_of(c, col);
    glFogfv(GL_FOG_COLOR, col);
    return true;
}

bool GLRenderer::op_ClipPlane(const pf::Command &c, std::string &) {
    const std::vector<pf::Arg> &a = c.a;
    GLdouble eq[4] = {a[1].f, a[2].f, a[3].f, a[4].f};
    glClipPlane(a[0].i ? GL_CLIP_PLANE1 : GL_CLIP_PLANE0, eq);
    return true;
}

bool GLRenderer::op_DrawBuffer(const pf::Command &c, std::string &) {
    bool front = c.a[0].e == pf::Sym::Front;
    if (front != drawing_front_) exchange_color();
    drawing_front_ = front;
    return true;
}

bool GLRenderer::op_SwapBuffers(const pf::Command &, std::string &) {
    exchange_color();
    return true;
}

bool GLRenderer::op_DrawArrays(const pf::Command &c, std::string &) {
    draw(c);
    return true;
}

bool GLRenderer::op_DrawElements(const pf::Command &c, std::string &) {
    draw(c);
    return true;
}

bool GLRenderer::op_Snapshot(const pf::Command &c, std::string &err) {
    return !snap_ || snapshot(c, *snap_, err);
}

// ---- lighting: glLightfv / glMaterialfv / glLightModelfv with the values as written -----
namespace {

void float_values(const pf::Command &c, size_t first, GLfloat v[4]) {
    for (size_t k = 0; k < 4; k++)
        v[k] = first + k < c.a.size() ? static_cast<GLfloat>(c.a[first + k].f) : 0.0f;
}

}  // namespace

bool GLRenderer::op_Light(const pf::Command &c, std::string &) {
    GLfloat v[4];
    float_values(c, 2, v);
    glLightfv(static_cast<GLenum>(GL_LIGHT0 + c.a[0].i), gl_of(c.a[1].e), v);
    return true;
}

bool GLRenderer::op_Material(const pf::Command &c, std::string &) {
    GLfloat v[4];
    float_values(c, 2, v);
    glMaterialfv(gl_of(c.a[0].e), gl_of(c.a[1].e), v);
    return true;
}

bool GLRenderer::op_LightModel(const pf::Command &c, std::string &) {
    GLfloat v[4];
    float_values(c, 1, v);
    glLightModelfv(c.a[0].e == pf::Sym::Ambient ? GL_LIGHT_MODEL_AMBIENT : gl_of(c.a[0].e), v);
    return true;
}
