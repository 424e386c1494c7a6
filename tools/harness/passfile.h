// The pass-file parser shared by every host tool (docs/passes.md is the format).
//
// parse_file() turns a pass file into one flat list of commands that fixel-sim and
// fixel-ref both walk, so the two renderers can never disagree on what the file says.
// All syntax checks, range checks, quad splitting and repeat unrolling happen here; a
// renderer only maps each command onto its API.
//
// The command set and the words are tables (commands.def, symbols.def) that this parser
// and both renderers expand (run-fuzz checks fuzz_api.c against the first); adding a
// command starts there (docs/passes.md 9).
#ifndef FIXEL_TOOLS_PASSFILE_H
#define FIXEL_TOOLS_PASSFILE_H

#include <cstdint>
#include <string>
#include <vector>

namespace pf {

// Every symbolic word an argument, an option value or a flag can take (symbols.def).
enum class Sym : uint16_t {
    None = 0,
#define PF_SYM(name, word, fixel, gl) name,
#include "symbols.def"
    Count_
};

const char *sym_name(Sym s);

// Drawing and state commands: what the renderers execute, one per PF_OP and PF_INTERNAL
// row of commands.def (whose args strings give each Command's arguments).
enum class Op : uint8_t {
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) op,
#define PF_INTERNAL(op, fixel, gl) op,
#include "commands.def"
};

// One parsed argument.  Numbers keep the value as written (f, what GL gets) and its
// S15.16 form (x = round(f * 65536), what fixel gets); integers and booleans are in i.
struct Arg {
    bool set = false;
    char type = 0;                // the signature's type letter (f i u b s e r), once set
    double f = 0.0;
    int32_t x = 0;
    int64_t i = 0;
    Sym e = Sym::None;
    std::string s;
};

struct Command {
    Op op = Op::Snapshot;
    int line = 0;                 // source line (of the repeat body, when unrolled)
    const char *name = "";        // the command word, for messages
    std::vector<Arg> a;           // positional arguments
    // DrawArrays / DrawElements
    int array = -1;               // index into File::arrays
    Sym mode = Sym::None;         // Triangles, TriangleStrip or TriangleFan (quads are split)
    uint32_t first = 0, count = 0;
    Sym itype = Sym::None;        // Ubyte or Ushort
    std::vector<uint8_t> idx8;
    std::vector<uint16_t> idx16;
    std::vector<uint32_t> idx;    // the same indices, whatever their type
    int pass = -1;                // Snapshot: index into File::passes
    int texture = -1;             // BindTexture (-1: unbind), TextureFilter, TextureWrap
};

// A vertex block (`begin` ... `end` or `array NAME` ... `end`).
struct Array {
    std::string name;             // empty for begin blocks
    int line = 0;
    bool window = false;          // pre-transformed window coordinates
    bool is_short = false;        // integer positions, value = short * scale
    double scale = 1.0;           // short blocks
    int32_t scale_x = 65536;
    int size = 0;                 // position components per vertex (2..4)
    uint32_t count = 0;
    std::vector<double> gl_pos;   // count * 4: x y z w as GL gets them (short * scale, padded z=0 w=1)
    std::vector<int32_t> fx_pos;  // count * size, S15.16 (not short); padded to size
    std::vector<int16_t> fx_spos; // count * size (short)
    bool has_color = false;
    bool color_ub = false;        // colors=ub: 0..255 integers
    std::vector<double> gl_rgba;  // count * 4 as written (floats 0..1, or 0..255 when color_ub)
    std::vector<int32_t> fx_rgba; // count * 4, S15.16 (float colours)
    std::vector<uint8_t> ub_rgba; // count * 4 (color_ub), and round(clamp(c)*255) otherwise
    // texture coordinates per unit (`tc U S T [R [Q]]`): either every vertex has them for
    // unit U or none does; r = 0 and q = 1 when not written
    bool has_tc[2] = {false, false};
    std::vector<double> gl_tc[2]; // count * 4 as written
    std::vector<int32_t> fx_tc[2];// count * 4, S15.16
    // fog coordinate (`fog F`, window blocks only; 0 when absent)
    bool has_fog = false;
    std::vector<double> gl_fog;   // count
    std::vector<int32_t> fx_fog;  // count, S15.16
    // normal (`n X Y Z`, object blocks only): every vertex or none; without, the current
    // normal applies
    bool has_normal = false;
    std::vector<double> gl_normal;    // count * 3
    std::vector<int32_t> fx_normal;   // count * 3, S15.16
};

// A texture block (`texture NAME FORMAT W H ...` ... `end`).  Texel values are the
// format's packed integers (texel_bits() wide): rgba8888 0xRRGGBBAA, rgb565 / rgba4444 /
// rgba5551 the 16-bit value (R in the top bits), la88 0xLLAA, l8 / a8 / p8 a byte, p4 a
// nibble.  Rows are stored t = 0 first, as glTexImage2D and fixel read them.
struct Texture {
    std::string name;
    int line = 0;
    Sym format = Sym::Rgba8888;
    int width = 0, height = 0;    // level 0
    Sym palette_format = Sym::None;   // Rgb565 or Rgba8888 for p4 / p8
    std::vector<uint32_t> palette;    // 16 (p4) or 256 (p8) packed palette values
    std::vector<std::vector<uint32_t>> levels;   // level l: level_size(width, l) * level_size(height, l)
};

// Bits of one texel of a texture format (palette formats: the index), 0 if not one.
int texel_bits(Sym format);
// Size of mipmap level l of a dimension: max(1, size >> l).
int level_size(int size, int l);
// The channels of a texture format's packed value, most significant first: shift and
// width of each (rgba8888: 4 x 8 bits, rgb565: 5 6 5, l8: 8, p4: 4, ...).
struct Channel {
    int shift, bits;
};
std::vector<Channel> texel_channels(Sym format);
// The next mipmap level of a w x h level of packed texels: a 2x2 box filter on each
// channel, rounded half up (1x2 or 2x1 where a dimension is already 1).  The chain
// builder of the `mipmaps` flag and of tools/util/fixel-mipmap.
std::vector<uint32_t> next_mip_level(Sym format, const std::vector<uint32_t> &src, int w, int h);
// A w x h level of packed texels as the bytes fixel samples (fixel.h, textures): rgba8888
// bytes R G B A, 16-bit values little-endian, la88 bytes L A, p4 two indices a byte
// (first in the high nibble, rows padded to whole bytes).
std::vector<uint8_t> pack_level(Sym format, const std::vector<uint32_t> &v, int w, int h);

struct Tolerance {
    int max = 0;    // largest channel error allowed (8-bit LSB) for a pixel to count as good
    int over = 0;   // pixels allowed above `max`
};

enum { DRIVER_SOFTPIPE = 0, DRIVER_LLVMPIPE = 1, DRIVER_COUNT = 2 };
const char *driver_name(int d);

struct Pass {
    std::string name;
    int line = 0;
    std::string note;
    Tolerance tol[DRIVER_COUNT];
    // `same_as PASS`: this pass's fixel image is also compared with an earlier pass's
    // fixel image (two ways of building one picture), under same_tol
    std::string same_as;
    Tolerance same_tol;
};

struct File {
    std::string path;
    int width = 0, height = 0;
    Sym color_format = Sym::Rgba8888;
    int depth_bits = 0;
    int stencil_bits = 0;
    int accum_bits = 0;
    bool peel_buffer = false;     // a second, read-only depth buffer (peel_test)
    int layers = 0;               // bench: full-frame layers per frame (0: one per pass)
    std::string note;             // file-level `note`
    std::vector<Pass> passes;
    std::vector<Array> arrays;
    std::vector<Texture> textures;
    std::vector<Command> cmds;    // flat, repeats unrolled; each pass ends with a Snapshot
};

// Reads and parses a pass file.  On failure returns false and sets err to
// "path:line: message".
bool parse_file(const std::string &path, File &out, std::string &err);
bool parse_text(const std::string &path, const std::string &text, File &out, std::string &err);

// One usage line per command of the grammar, in table order (fixel-ref --commands).
std::string command_usages();

// The colour buffer format's name as written in files ("rgb565", ...).
const char *format_name(Sym fmt);

}  // namespace pf

#endif
