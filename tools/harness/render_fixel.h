// Walks a parsed pass file with fixel (fx_* calls only).
#ifndef FIXEL_TOOLS_RENDER_FIXEL_H
#define FIXEL_TOOLS_RENDER_FIXEL_H

#include <chrono>
#include <memory>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "fixel.h"
#include "render.h"

class FixelRenderer {
public:
    explicit FixelRenderer(const pf::File &file);
    ~FixelRenderer();
    // Allocates the buffers (fx_buffer_bytes / fx_buffer_init), attaches them, draws into
    // the back buffer, sets viewport and scissor to the whole buffer.
    bool setup(std::string &err);
    // Executes every command; snap may be null (benchmarks: no snapshots).  A fixel
    // error after any command fails with "file:line: ...".
    bool run(const SnapFn *snap, std::string &err);
    // Band mode (docs/bands.md), set before setup: rows > 0 draws every frame through
    // fx_frame_begin / fx_frame_end into band buffers of `rows` rows, which are loaded
    // from and stored back to the frame-size buffers band by band (as a tile renderer
    // keeps a frame between frames).  frame_per_pass: each pass is one frame and its
    // snapshot is taken after fx_frame_end; otherwise the whole command list is one
    // frame and no snapshot is taken (compare frame_bytes afterwards).
    void set_bands(int rows, bool frame_per_pass);
    // Every draw through the general span (fx_force_general_spans; the file's own
    // force_general_spans commands are then ignored), set before setup.
    void set_force_general(bool on) { force_general_ = on; }
    // A work limit for run() (issue 17, T3): past `seconds` of rendering (0: none) it
    // stops with "file:line: work limit ..." at the command (or the part of a large draw)
    // that crossed it.  Draws of more than kDrawChunk triangles are then drawn in parts
    // of that many (triangle lists and strips; the same triangles in the same order, so
    // the same bytes) so that even one enormous draw stops on time.
    void set_work_limit(double seconds) { max_seconds_ = seconds; }
    static constexpr uint32_t kDrawChunk = 256;
    // The spans the draws of the last run chose: (span kind, fast case, colour format)
    // as the state key picked them (fixel_work.h's fx_raster, read after each draw).
    const std::set<std::tuple<int, int, int>> &spans_used() const { return spans_; }
    // Every frame-size buffer's bytes (back, front, depth, stencil, accum, peel), in that order,
    // with the name of each: what band mode must reproduce exactly.
    void frame_bytes(std::vector<std::pair<const char *, const std::vector<uint8_t> *>> &out) const;

private:
    // One handler per `own` row of commands.def's fixel column (render_fixel.cpp).
#define FX_DECLARE_call(fn) PF_SKIP
#define FX_DECLARE_own(op) bool op_##op(const pf::Command &c, std::string &err);
#define FX_DECLARE_none(op)
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) PF_COLUMN(FX_DECLARE_, fixel, op)
#define PF_INTERNAL(op, fixel, gl) PF_COLUMN(FX_DECLARE_, fixel, op)
#include "commands.def"
#undef FX_DECLARE_call
#undef FX_DECLARE_own
#undef FX_DECLARE_none
    static void matrix_of(const pf::Command &c, fx_fixed m[16]);
    bool texture_changed(const pf::Command &c, fx_error fe, std::string &err);
    bool set_fog(int first, const pf::Command &c);
    bool draw_and_note(const pf::Command &c, std::string &err);
    bool check(const pf::Command *c, const char *what, std::string &err);
    bool over_limit(const pf::Command &c, std::string &err);
    bool draw_parts(const pf::Command &c, fx_enum mode, const fx_window_vertex *wv,
                    std::string &err);
    bool draw(const pf::Command &c, std::string &err);
    bool begin_frame(std::string &err);
    bool end_frame(std::string &err);
    void copy_band(uint16_t first_row, uint16_t rows, bool store);
    static int band_done(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows);

    const pf::File &f_;
    const SnapFn *snap_ = nullptr;   // run()'s, for op_Snapshot
    std::unique_ptr<fx_context> ctx_;
    std::vector<uint8_t> mem_back_, mem_front_, mem_depth_, mem_stencil_, mem_accum_, mem_peel_;
    fx_buffer back_{}, front_{}, depth_{}, stencil_{}, accum_{}, peel_{};
    static constexpr int kBuffers = 6;   // the frame-size buffers, as copy_band walks them
    // Band mode: band buffers (the attached ones), the arena, the next band expected.
    bool force_general_ = false;
    // A normal array is set: draws without normals then clear it.  Files that never
    // give normals never call fx_normal_array, so their recordings replay on cores
    // built without lighting (FX_CFG_LIGHTING 0 refuses the call).
    bool normal_array_ = false;
    double max_seconds_ = 0;
    std::chrono::steady_clock::time_point start_;
    std::set<std::tuple<int, int, int>> spans_;
    int band_rows_ = 0;
    bool frame_per_pass_ = true;
    std::vector<uint8_t> band_mem_[kBuffers];
    fx_buffer band_[kBuffers]{};
    std::unique_ptr<uint64_t[]> arena_;   // uninitialised: its pages are touched as used
    int next_row_ = 0;
    std::vector<std::vector<fx_window_vertex>> window_;   // per array (window arrays only)
    std::vector<fx_window_vertex> scratch_;
    fx_fixed current_[4] = {FX_ONE, FX_ONE, FX_ONE, FX_ONE};
    // Textures of the file: texel bytes per level and the palette (the caller memory fixel
    // samples), and each fx_texture.  fixel binds a copy, so a filter or wrap change is
    // followed by a rebind on every unit that has the texture bound (GL's texture objects).
    struct Tex {
        std::vector<std::vector<uint8_t>> levels;
        std::vector<uint8_t> palette;
        fx_texture tex{};
    };
    std::vector<Tex> tex_;
    int bound_[FX_TEXTURE_UNITS] = {-1, -1};
    uint8_t active_ = 0;
    fx_fixed current_tc_[FX_TEXTURE_UNITS][4] = {{0, 0, 0, FX_ONE}, {0, 0, 0, FX_ONE}};
    fx_fixed fog_[3] = {FX_ONE, 0, FX_ONE};   // density, start, end (GL's initial values)
};

const char *fx_error_name(fx_error e);

#endif
