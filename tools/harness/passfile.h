// The pass-file parser shared by every host tool (docs/passes.md is the format).
//
// parse_file() turns a pass file into one flat list of commands that fixel-sim and
// fixel-ref both walk, so the two renderers can never disagree on what the file says.
// All syntax checks, range checks, quad splitting and repeat unrolling happen here; a
// renderer only maps each command onto its API.
//
// Adding a command: add an Op (renderers switch over Op without a default, so -Wall
// names every renderer that does not handle it yet), any new words to Sym and
// kSymNames, a row to kCommands in passfile.cpp, and the calls in render_fixel.cpp and
// render_gl.cpp.  Document it in docs/passes.md.
#ifndef FIXEL_TOOLS_PASSFILE_H
#define FIXEL_TOOLS_PASSFILE_H

#include <cstdint>
#include <string>
#include <vector>

namespace pf {

// Every symbolic word an argument, an option value or a flag can take.  A word may
// belong to several sets (see kSets in passfile.cpp).
enum class Sym : uint16_t {
    None = 0,
    // capabilities (enable / disable)
    DepthTest, ScissorTest, CullFace, PolygonOffsetFill, AlphaTest, StencilTest, Blend,
    ColorLogicOp,
    // comparison functions
    Never, Less, Equal, Lequal, Greater, Notequal, Gequal, Always,
    // shading
    Flat, Smooth,
    // faces and windings
    Front, Back, FrontAndBack, Cw, Ccw,
    // matrix modes
    Modelview, Projection, Texture,
    // primitives
    Triangles, TriangleStrip, TriangleFan, Quads,
    // buffers (clear)
    Color, Depth, Stencil, Accum,
    // reference drivers (tolerance driver=)
    Softpipe, Llvmpipe, Both,
    // colour buffer formats
    Rgb565, Rgb565be, Rgba8888, Xrgb8888,
    // index types
    Ubyte, Ushort,
    // colour encodings of vertex blocks (colors=)
    Float, Ub,
    // stencil operations (Zero is also a blend factor, Invert also a logic op)
    Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap,
    // blend factors (and Zero)
    One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha,
    DstAlpha, OneMinusDstAlpha, ConstantColor, OneMinusConstantColor, ConstantAlpha,
    OneMinusConstantAlpha, SrcAlphaSaturate,
    // blend equations
    FuncAdd, FuncSubtract, FuncReverseSubtract, Min, Max,
    // logic ops (and Invert), in the order of GL's table
    Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, OrReverse,
    CopyInverted, OrInverted, Nand, Set,
    // texturing and fog capabilities (enable / disable; texture_2d and texture_gen_* act on
    // the active unit)
    Texture2d, Fog, TextureGenS, TextureGenT, TextureGenR, TextureGenQ,
    // texture filters (Linear is also a fog mode)
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear,
    LinearMipmapLinear,
    // texture wraps
    Repeat, ClampToEdge, MirroredRepeat,
    // texture formats besides Rgb565 and Rgba8888
    Rgba4444, Rgba5551, L8, A8, La88, P4, P8,
    // tex_env parameter names
    TextureEnvMode, CombineRgb, CombineAlpha, Src0Rgb, Src1Rgb, Src2Rgb, Src0Alpha, Src1Alpha,
    Src2Alpha, Operand0Rgb, Operand1Rgb, Operand2Rgb, Operand0Alpha, Operand1Alpha,
    Operand2Alpha, RgbScale, AlphaScale,
    // environment modes (and Replace, Blend, Add) and combine functions (and Replace,
    // Modulate, Add)
    Modulate, Decal, Add, Combine, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba,
    // combine sources (and Texture)
    Texture0, Texture1, Constant, PrimaryColor, Previous,
    // texgen coordinates, modes and planes
    S, T, R, Q, ObjectLinear, EyeLinear, SphereMap, ObjectPlane, EyePlane,
    // fog modes (and Linear)
    Exp, Exp2,
    // accumulation operations (and Accum, Add)
    Load, Mult, Return,
    // user clip planes (enable / disable)
    ClipPlane0, ClipPlane1,
    Count_
};

const char *sym_name(Sym s);

// Drawing and state commands: what the renderers execute.
enum class Op : uint8_t {
    Viewport,       // a: i x, i y, u w, u h
    DepthRange,     // a: f near, f far
    Scissor,        // a: i x, i y, u w, u h
    Enable,         // a: e cap
    Disable,        // a: e cap
    ClearColor,     // a: f r, f g, f b, f a
    ClearDepth,     // a: f d
    Clear,          // a: e buffer...  (one or more)
    DepthFunc,      // a: e func
    DepthMask,      // a: b
    ColorMask,      // a: b r, b g, b b, b a
    ShadeModel,     // a: e flat|smooth
    CullFaceMode,   // a: e front|back|front_and_back
    FrontFace,      // a: e cw|ccw
    PolygonOffset,  // a: f factor, f units
    AlphaFunc,      // a: e func, f ref
    StencilFunc,    // a: e func, i ref, u mask
    StencilFuncSeparate,  // a: e face, e func, i ref, u mask
    StencilOp,      // a: e sfail, e dpfail, e dppass
    StencilOpSeparate,    // a: e face, e sfail, e dpfail, e dppass
    StencilMask,    // a: u mask
    StencilMaskSeparate,  // a: e face, u mask
    ClearStencil,   // a: i s
    BlendFunc,      // a: e src, e dst
    BlendFuncSeparate,    // a: e src_rgb, e dst_rgb, e src_alpha, e dst_alpha
    BlendEquation,  // a: e mode
    BlendEquationSeparate,  // a: e mode_rgb, e mode_alpha
    BlendColor,     // a: f r g b a
    LogicOp,        // a: e op
    MatrixMode,     // a: e modelview|projection|texture
    ActiveTexture,  // a: u unit
    LoadIdentity,
    PushMatrix,
    PopMatrix,
    Translate,      // a: f x y z
    Rotate,         // a: f degrees, f x y z
    Scale,          // a: f x y z
    Frustum,        // a: f l r b t n f
    Ortho,          // a: f l r b t n f
    LoadMatrix,     // a: 16 f, column-major
    MultMatrix,     // a: 16 f, column-major
    Color,          // a: f r g b a  (the current colour)
    // texturing (textures are File::textures; Command::texture indexes them, -1 = none)
    BindTexture,    // texture (the active unit)
    TextureFilter,  // texture; a: e min, e mag
    TextureWrap,    // texture; a: e wrap_s, e wrap_t
    TexEnv,         // a: e pname, then a[1].e (a word) or a[1].i (rgb_scale, alpha_scale)
    TexEnvColor,    // a: f r g b a
    TexCoord,       // a: u unit, f s t r q (r = 0, q = 1 when not written)
    TexGenMode,     // a: e coord (s t r q), e mode
    TexGenPlane,    // a: e coord, e object_plane|eye_plane, f a b c d
    // fog
    FogMode,        // a: e linear|exp|exp2
    FogParams,      // a: f density, f start, f end
    FogDensity,     // a: f
    FogStart,       // a: f
    FogEnd,         // a: f
    FogColor,       // a: f r g b a
    // accumulation buffer
    Accum,          // a: e op, f value
    ClearAccum,     // a: f r g b a
    AccumSaturate,  // a: b  (fixel only)
    ForceGeneralSpans,  // a: b  (fixel only)
    ClipPlane,      // a: u plane (0 or 1), f a b c d
    DrawBuffer,     // a: e front|back
    SwapBuffers,
    DrawArrays,     // array, mode, first, count
    DrawElements,   // array, mode, itype, idx8/idx16
    Snapshot        // end of pass `pass`: store the back colour buffer as its image
};

// One parsed argument.  Numbers keep the value as written (f, what GL gets) and its
// S15.16 form (x = round(f * 65536), what fixel gets); integers and booleans are in i.
struct Arg {
    bool set = false;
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
// builder of the `mipmaps` flag and of tools/fixel-mipmap.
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
