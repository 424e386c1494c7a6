// Walks a parsed pass file with OSMesa (fixed-function GL 1.x calls).  The Gallium
// driver is whatever GALLIUM_DRIVER selects when the library initialises.
#ifndef FIXEL_TOOLS_RENDER_GL_H
#define FIXEL_TOOLS_RENDER_GL_H

#include <string>
#include <vector>

#include "render.h"

struct osmesa_context;

class GLRenderer {
public:
    explicit GLRenderer(const pf::File &file);
    ~GLRenderer();
    // native565: render rgb565/rgb565be files into an OSMESA_RGB_565 buffer instead of
    // quantizing an RGBA8 image (an experiment; the documented default is off).
    bool setup(bool native565, std::string &err);
    bool run(const SnapFn *snap, std::string &err);
    // glFinish (for timing).
    void finish();
    std::string renderer() const { return renderer_; }
    std::string info() const { return info_; }          // bit depths etc.
    std::vector<std::string> warnings() const { return warnings_; }
    // Lint: also feed every draw back (GL_FEEDBACK) and count the pixel centres that lie
    // exactly on a triangle edge (at 1/256 pixel), where drivers' tie rules decide.  Read
    // per pass with edge_hits() after run().
    void set_edge_check(bool on) { edge_check_ = on; }
    const std::vector<long> &edge_hits() const { return edge_hits_; }

private:
    // One handler per `own` row of commands.def's GL column (render_gl.cpp).
#define GL_DECLARE_call(fn) PF_SKIP
#define GL_DECLARE_own(op) bool op_##op(const pf::Command &c, std::string &err);
#define GL_DECLARE_none(op)
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) PF_COLUMN(GL_DECLARE_, gl, op)
#define PF_INTERNAL(op, fixel, gl) PF_COLUMN(GL_DECLARE_, gl, op)
#include "commands.def"
#undef GL_DECLARE_call
#undef GL_DECLARE_own
#undef GL_DECLARE_none
    void texture_parameters(const pf::Command &c, unsigned first, unsigned second);
    bool check(const pf::Command *c, const char *what, std::string &err);
    void draw(const pf::Command &c);
    void draw_vertices(const pf::Command &c);
    void feedback(const pf::Command &c);
    bool snapshot(const pf::Command &c, const SnapFn &snap, std::string &err);
    void exchange_color();
    void peel_begin();
    void peel_end();

    const pf::File &f_;
    const SnapFn *snap_ = nullptr;   // run()'s, for op_Snapshot
    osmesa_context *ctx_ = nullptr;
    bool native565_ = false;
    std::vector<uint8_t> mem_;
    std::string renderer_, info_;
    std::vector<std::string> warnings_;
    bool edge_check_ = false;
    long edge_count_ = 0;
    std::vector<long> edge_hits_;
    std::vector<float> fb_;
    std::vector<unsigned> tex_ids_;   // GL texture object of each File::textures entry
    int active_ = 0;                  // the active texture unit
    // draw_buffer / swap_buffers: GL's one colour buffer holds the draw buffer, other_
    // the other colour buffer (see exchange_color)
    bool drawing_front_ = false;
    std::vector<uint8_t> other_;
    // The peel buffer, emulated (peel_buffer, peel_test): a depth texture of the whole
    // buffer on unit kPeelUnit, sampled at each fragment's window position with r its
    // window depth, compared by peel_func_, the result in alpha and the alpha test.
    static constexpr int kPeelUnit = 2;
    unsigned peel_tex_ = 0;
    bool peel_on_ = false;
    unsigned peel_func_ = 0x0204;   // GL_GREATER
};

#endif
