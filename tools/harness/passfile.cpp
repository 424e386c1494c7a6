// Pass-file parser: table-driven `command arg arg ... key=value flag` lines.
// See passfile.h for the data model and docs/passes.md for the format.
#include "passfile.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace pf {

namespace {

// ---- words ---------------------------------------------------------------------------
struct SymName {
    Sym sym;
    const char *name;
};

const SymName kSymNames[] = {
#define PF_SYM(name, word, fixel, gl) {Sym::name, word},
#include "symbols.def"
};

// Sets of words an `e:<set>` argument accepts (terminated by Sym::None).
const Sym kSetCap[] = {Sym::DepthTest, Sym::ScissorTest, Sym::CullFace, Sym::PolygonOffsetFill,
                       Sym::AlphaTest, Sym::StencilTest, Sym::Blend, Sym::ColorLogicOp,
                       Sym::Texture2d, Sym::Fog, Sym::TextureGenS, Sym::TextureGenT,
                       Sym::TextureGenR, Sym::TextureGenQ, Sym::ClipPlane0, Sym::ClipPlane1,
                       Sym::Lighting, Sym::Light0, Sym::Light1, Sym::Light2, Sym::Light3,
                       Sym::Light4, Sym::Light5, Sym::Light6, Sym::Light7, Sym::ColorMaterial,
                       Sym::Normalize, Sym::RescaleNormal, Sym::LineStipple, Sym::None};
const Sym kSetFunc[] = {Sym::Never, Sym::Less, Sym::Equal, Sym::Lequal, Sym::Greater,
                        Sym::Notequal, Sym::Gequal, Sym::Always, Sym::None};
const Sym kSetShade[] = {Sym::Flat, Sym::Smooth, Sym::None};
const Sym kSetFace[] = {Sym::Front, Sym::Back, Sym::FrontAndBack, Sym::None};
const Sym kSetWinding[] = {Sym::Cw, Sym::Ccw, Sym::None};
const Sym kSetMatrix[] = {Sym::Modelview, Sym::Projection, Sym::Texture, Sym::None};
const Sym kSetMode[] = {Sym::Triangles, Sym::TriangleStrip, Sym::TriangleFan, Sym::Quads,
                        Sym::Points, Sym::Lines, Sym::LineStrip, Sym::LineLoop, Sym::None};
const Sym kSetBuffer[] = {Sym::Color, Sym::Depth, Sym::Stencil, Sym::Accum, Sym::None};
const Sym kSetDriver[] = {Sym::Softpipe, Sym::Llvmpipe, Sym::Both, Sym::None};
const Sym kSetFormat[] = {Sym::Rgb565, Sym::Rgb565be, Sym::Rgba8888, Sym::Xrgb8888, Sym::None};
const Sym kSetIType[] = {Sym::Ubyte, Sym::Ushort, Sym::None};
const Sym kSetColors[] = {Sym::Float, Sym::Ub, Sym::None};
const Sym kSetStencilOp[] = {Sym::Keep, Sym::Zero, Sym::Replace, Sym::Incr, Sym::Decr,
                             Sym::Invert, Sym::IncrWrap, Sym::DecrWrap, Sym::None};
// Blend factors.  Destination factors are the same set without src_alpha_saturate (GL 1.5
// table 4.2), so that word comes first and "dfactor" starts one word later.
const Sym kSetSFactor[] = {Sym::SrcAlphaSaturate, Sym::Zero, Sym::One, Sym::SrcColor,
                           Sym::OneMinusSrcColor, Sym::DstColor, Sym::OneMinusDstColor,
                           Sym::SrcAlpha, Sym::OneMinusSrcAlpha, Sym::DstAlpha,
                           Sym::OneMinusDstAlpha, Sym::ConstantColor, Sym::OneMinusConstantColor,
                           Sym::ConstantAlpha, Sym::OneMinusConstantAlpha, Sym::None};
const Sym *const kSetDFactor = kSetSFactor + 1;
const Sym kSetEquation[] = {Sym::FuncAdd, Sym::FuncSubtract, Sym::FuncReverseSubtract, Sym::Min,
                            Sym::Max, Sym::None};
const Sym kSetLogicOp[] = {Sym::Clear, Sym::And, Sym::AndReverse, Sym::Copy, Sym::AndInverted,
                           Sym::Noop, Sym::Xor, Sym::Or, Sym::Nor, Sym::Equiv, Sym::Invert,
                           Sym::OrReverse, Sym::CopyInverted, Sym::OrInverted, Sym::Nand,
                           Sym::Set, Sym::None};

// Texturing.  Magnification filters are the first two minification filters.
const Sym kSetMinFilter[] = {Sym::Nearest, Sym::Linear, Sym::NearestMipmapNearest,
                             Sym::LinearMipmapNearest, Sym::NearestMipmapLinear,
                             Sym::LinearMipmapLinear, Sym::None};
const Sym kSetMagFilter[] = {Sym::Nearest, Sym::Linear, Sym::None};
const Sym kSetWrap[] = {Sym::Repeat, Sym::ClampToEdge, Sym::MirroredRepeat, Sym::None};
const Sym kSetTexFormat[] = {Sym::Rgba8888, Sym::Rgb565, Sym::Rgba4444, Sym::Rgba5551, Sym::L8,
                             Sym::A8, Sym::La88, Sym::I8, Sym::P4, Sym::P8, Sym::Depth16,
                             Sym::Depth24, Sym::None};
const Sym kSetCompareMode[] = {Sym::CompareNone, Sym::CompareRToTexture, Sym::None};
const Sym kSetDepthMode[] = {Sym::Luminance, Sym::Intensity, Sym::AlphaMode, Sym::None};
const Sym kSetPaletteFormat[] = {Sym::Rgb565, Sym::Rgba8888, Sym::None};
const Sym kSetEnvPname[] = {Sym::TextureEnvMode, Sym::CombineRgb, Sym::CombineAlpha,
                            Sym::Src0Rgb, Sym::Src1Rgb, Sym::Src2Rgb, Sym::Src0Alpha,
                            Sym::Src1Alpha, Sym::Src2Alpha, Sym::Operand0Rgb, Sym::Operand1Rgb,
                            Sym::Operand2Rgb, Sym::Operand0Alpha, Sym::Operand1Alpha,
                            Sym::Operand2Alpha, Sym::RgbScale, Sym::AlphaScale, Sym::None};
const Sym kSetEnvMode[] = {Sym::Replace, Sym::Modulate, Sym::Decal, Sym::Blend, Sym::Add,
                           Sym::Combine, Sym::None};
// COMBINE_ALPHA takes the functions before the two dot products.
const Sym kSetCombineRgb[] = {Sym::Replace, Sym::Modulate, Sym::Add, Sym::AddSigned,
                              Sym::Interpolate, Sym::Subtract, Sym::Dot3Rgb, Sym::Dot3Rgba,
                              Sym::None};
const Sym kSetCombineAlpha[] = {Sym::Replace, Sym::Modulate, Sym::Add, Sym::AddSigned,
                                Sym::Interpolate, Sym::Subtract, Sym::None};
const Sym kSetSource[] = {Sym::Texture, Sym::Texture0, Sym::Texture1, Sym::Constant,
                          Sym::PrimaryColor, Sym::Previous, Sym::None};
// Alpha operands are the last two RGB operands.
const Sym kSetOperandRgb[] = {Sym::SrcColor, Sym::OneMinusSrcColor, Sym::SrcAlpha,
                              Sym::OneMinusSrcAlpha, Sym::None};
const Sym *const kSetOperandAlpha = kSetOperandRgb + 2;
const Sym kSetTexgenCoord[] = {Sym::S, Sym::T, Sym::R, Sym::Q, Sym::None};
const Sym kSetTexgenMode[] = {Sym::ObjectLinear, Sym::EyeLinear, Sym::SphereMap, Sym::None};
const Sym kSetTexgenPlane[] = {Sym::ObjectPlane, Sym::EyePlane, Sym::None};
const Sym kSetFogMode[] = {Sym::Linear, Sym::Exp, Sym::Exp2, Sym::None};
const Sym kSetAccumOp[] = {Sym::Accum, Sym::Load, Sym::Add, Sym::Mult, Sym::Return, Sym::None};
const Sym kSetDrawBuffer[] = {Sym::Front, Sym::Back, Sym::None};
// Lighting.  COLOR_MATERIAL's modes are the material parameters but shininess.
const Sym kSetLightPname[] = {Sym::Ambient, Sym::Diffuse, Sym::Specular, Sym::Position,
                              Sym::SpotDirection, Sym::SpotExponent, Sym::SpotCutoff,
                              Sym::ConstantAttenuation, Sym::LinearAttenuation,
                              Sym::QuadraticAttenuation, Sym::None};
const Sym kSetMaterialPname[] = {Sym::Shininess, Sym::Ambient, Sym::Diffuse, Sym::Specular,
                                 Sym::Emission, Sym::AmbientAndDiffuse, Sym::None};
const Sym *const kSetColorMaterialMode = kSetMaterialPname + 1;
const Sym kSetLightModelPname[] = {Sym::Ambient, Sym::TwoSide, Sym::LocalViewer, Sym::None};

struct SetDef {
    const char *name;
    const Sym *syms;
};

const SetDef kSets[] = {
    {"cap", kSetCap}, {"func", kSetFunc}, {"shade", kSetShade}, {"face", kSetFace},
    {"winding", kSetWinding}, {"matrix", kSetMatrix}, {"mode", kSetMode},
    {"buffer", kSetBuffer}, {"driver", kSetDriver}, {"format", kSetFormat},
    {"itype", kSetIType}, {"colors", kSetColors}, {"stencil_op", kSetStencilOp},
    {"sfactor", kSetSFactor}, {"dfactor", kSetDFactor}, {"equation", kSetEquation},
    {"logic_op", kSetLogicOp}, {"min_filter", kSetMinFilter}, {"mag_filter", kSetMagFilter},
    {"wrap", kSetWrap}, {"tex_format", kSetTexFormat}, {"palette_format", kSetPaletteFormat},
    {"env_pname", kSetEnvPname}, {"env_mode", kSetEnvMode}, {"combine_rgb", kSetCombineRgb},
    {"combine_alpha", kSetCombineAlpha}, {"source", kSetSource},
    {"operand_rgb", kSetOperandRgb}, {"operand_alpha", kSetOperandAlpha},
    {"texgen_coord", kSetTexgenCoord}, {"texgen_mode", kSetTexgenMode},
    {"texgen_plane", kSetTexgenPlane}, {"fog_mode", kSetFogMode}, {"accum_op", kSetAccumOp},
    {"draw_buffer", kSetDrawBuffer}, {"light_pname", kSetLightPname},
    {"material_pname", kSetMaterialPname}, {"color_material_mode", kSetColorMaterialMode},
    {"light_model_pname", kSetLightModelPname}, {"compare_mode", kSetCompareMode},
    {"depth_mode", kSetDepthMode},
};

// ---- the command table -----------------------------------------------------------------
// What the parser does with a command besides (or instead of) emitting it.
enum class Kind {
    Render,         // emitted as Command{op}
    Size, ColorBuffer, DepthBuffer, StencilBuffer, AccumBuffer, PeelBuffer, Layers,   // header
    PassStart, Note, Tolerance, SameAs,                                   // meta
    Repeat, Begin, ArrayDecl, End, Vertex,                                // blocks
    DrawArrays, DrawElements,
    TextureDecl,                                                          // texture block
    TexLevel, TexTexels, TexFill, TexChecker, TexGradient, TexNoise,      // ... its lines
    TexPalette, TexPaletteRamp,
    TexRef                                                                // names a texture
};

// args: positional arguments, space separated.  Types:
//   i integer   u unsigned integer   f number (also kept as S15.16)   b 0|1
//   s name ([A-Za-z0-9_.-], not starting with . or -)   e:SET a word of SET   r rest of line
// Suffixes: ?  optional (?=V gives the default V)   +  one or more (last only)   *N  N times.
// opts: key=TYPE options and bare flag words, in any order after the positionals.
struct CmdSpec {
    const char *name;
    Kind kind;
    Op op;
    const char *args;
    const char *opts;
    const char *usage;   // for messages and docs/passes.md
};

// The rows of commands.def; a word the parser consumes itself carries Op::Snapshot, which
// it never emits for a word.
const CmdSpec kCommands[] = {
#define PF_WORD(word, kind, args, opts, usage) {word, Kind::kind, Op::Snapshot, args, opts, usage},
#define PF_OP(op, word, kind, args, opts, usage, fixel, gl) \
    {word, Kind::kind, Op::op, args, opts, usage},
#include "commands.def"
};

// ---- compiled signatures ---------------------------------------------------------------
struct ArgSpec {
    char type = 'f';
    const Sym *set = nullptr;
    const char *set_name = "";
    bool optional = false;
    bool variadic = false;
    std::string def;
};

struct OptSpec {
    std::string key;
    bool flag = false;
    ArgSpec arg;
};

struct Compiled {
    const CmdSpec *spec;
    std::vector<ArgSpec> args;
    std::vector<OptSpec> opts;
};

std::vector<std::string> split_ws(const std::string &s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    std::string t;
    while (in >> t) out.push_back(t);
    return out;
}

const SetDef *find_set(const std::string &name) {
    for (const SetDef &d : kSets)
        if (name == d.name) return &d;
    return nullptr;
}

ArgSpec compile_arg(const std::string &tok, int *repeat) {
    ArgSpec a;
    *repeat = 1;
    std::string t = tok;
    size_t star = t.find('*');
    if (star != std::string::npos) {
        *repeat = std::atoi(t.c_str() + star + 1);
        t = t.substr(0, star);
    }
    size_t q = t.find('?');
    if (q != std::string::npos) {
        a.optional = true;
        if (q + 1 < t.size() && t[q + 1] == '=') a.def = t.substr(q + 2);
        t = t.substr(0, q);
    }
    if (!t.empty() && t.back() == '+') {
        a.variadic = true;
        t.pop_back();
    }
    a.type = t[0];
    if (a.type == 'e') {
        const SetDef *d = find_set(t.substr(2));
        if (!d) std::abort();   // table error: caught by any run of any tool
        a.set = d->syms;
        a.set_name = d->name;
    }
    return a;
}

const std::map<std::string, Compiled> &compiled_table() {
    static std::map<std::string, Compiled> table = [] {
        std::map<std::string, Compiled> t;
        for (const CmdSpec &c : kCommands) {
            Compiled comp;
            comp.spec = &c;
            for (const std::string &tok : split_ws(c.args)) {
                int rep = 1;
                ArgSpec a = compile_arg(tok, &rep);
                for (int k = 0; k < rep; k++) comp.args.push_back(a);
            }
            for (const std::string &tok : split_ws(c.opts)) {
                OptSpec o;
                size_t eq = tok.find('=');
                if (eq == std::string::npos) {
                    o.key = tok;
                    o.flag = true;
                } else {
                    int rep = 1;
                    o.key = tok.substr(0, eq);
                    o.arg = compile_arg(tok.substr(eq + 1), &rep);
                }
                comp.opts.push_back(o);
            }
            t[c.name] = comp;
        }
        return t;
    }();
    return table;
}

// ---- tokens ----------------------------------------------------------------------------
bool parse_number(const std::string &t, double *v) {
    if (t.empty()) return false;
    for (char c : t)
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
              c == 'e' || c == 'E'))
            return false;
    if (!(std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '.' || t[0] == '-' ||
          t[0] == '+'))
        return false;
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(t.c_str(), &end);
    if (errno != 0 || end != t.c_str() + t.size() || !std::isfinite(d)) return false;
    *v = d;
    return true;
}

bool parse_integer(const std::string &t, int64_t *v) {
    if (t.empty()) return false;
    size_t k = (t[0] == '-' || t[0] == '+') ? 1 : 0;
    if (k >= t.size()) return false;
    for (size_t j = k; j < t.size(); j++)
        if (!std::isdigit(static_cast<unsigned char>(t[j]))) return false;
    errno = 0;
    long long x = std::strtoll(t.c_str(), nullptr, 10);
    if (errno != 0 || x > INT32_MAX || x < INT32_MIN) return false;
    *v = x;
    return true;
}

bool valid_name(const std::string &t) {
    if (t.empty() || t[0] == '.' || t[0] == '-') return false;
    for (char c : t)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'))
            return false;
    return true;
}

bool lookup_sym(const Sym *set, const std::string &t, Sym *out) {
    for (const SymName &n : kSymNames) {
        if (t != n.name) continue;
        for (const Sym *s = set; *s != Sym::None; s++)
            if (*s == n.sym) {
                *out = n.sym;
                return true;
            }
    }
    return false;
}

std::string set_words(const Sym *set) {
    std::string w;
    for (const Sym *s = set; *s != Sym::None; s++) {
        if (!w.empty()) w += '|';
        w += sym_name(*s);
    }
    return w;
}

bool to_fixed(double v, int32_t *x) {
    double s = std::round(v * 65536.0);   // halves away from zero, as llround
    if (s > 2147483647.0 || s < -2147483648.0) return false;
    *x = static_cast<int32_t>(s);
    return true;
}

// Converts one token per spec; returns "" or an error message.
std::string convert(const ArgSpec &a, const std::string &t, Arg *out) {
    out->set = true;
    out->type = a.type;
    out->s = t;
    switch (a.type) {
    case 'f':
        if (!parse_number(t, &out->f)) return "expected a number, got '" + t + "'";
        if (!to_fixed(out->f, &out->x)) return "'" + t + "' is outside the S15.16 range";
        return "";
    case 'i':
    case 'u':
        if (!parse_integer(t, &out->i)) return "expected an integer, got '" + t + "'";
        if (a.type == 'u' && out->i < 0) return "expected a non-negative integer, got '" + t + "'";
        out->f = static_cast<double>(out->i);
        return "";
    case 'b':
        if (t != "0" && t != "1") return "expected 0 or 1, got '" + t + "'";
        out->i = t == "1";
        return "";
    case 's':
        if (!valid_name(t)) return "'" + t + "' is not a valid name ([A-Za-z0-9_.-])";
        return "";
    case 'e':
        if (!lookup_sym(a.set, t, &out->e))
            return "expected " + set_words(a.set) + ", got '" + t + "'";
        return "";
    default:
        return "internal: bad signature";
    }
}

bool token_fits(const ArgSpec &a, const std::string &t) {
    Arg tmp;
    return convert(a, t, &tmp).empty();
}

// ---- the parser ------------------------------------------------------------------------
struct Parsed {
    const Compiled *cmd = nullptr;
    std::vector<Arg> a;
    std::vector<Arg> opt;     // one per OptSpec, in table order
};

struct VertexIn {
    int ncomp = 0;
    double pos[4] = {0, 0, 0, 1};
    bool has_color = false;
    double rgba[4] = {0, 0, 0, 0};
    bool has_tc[2] = {false, false};
    double tc[2][4] = {{0, 0, 0, 1}, {0, 0, 0, 1}};
    bool has_fog = false;
    double fog = 0;
    bool has_normal = false;
    double normal[3] = {0, 0, 1};
};

struct Block {
    Kind kind;
    int line;
    // repeat
    uint32_t times = 0;
    size_t cmd_start = 0;
    // vertex blocks
    Array arr;
    Sym mode = Sym::None;
    std::vector<VertexIn> verts;
    // texture blocks: the texture, the level being filled and its texels so far
    Texture tex;
    bool mipmaps = false;
    int level = 0;
    std::vector<uint32_t> texels;
};

// ---- texture data ----------------------------------------------------------------------
// A texel (or palette entry) written as exactly texel_bits / 4 hex digits (p4: one).
bool parse_hex(const std::string &t, int bits, uint32_t *v) {
    size_t digits = static_cast<size_t>((bits + 3) / 4);
    if (t.size() != digits) return false;
    uint32_t x = 0;
    for (char c : t) {
        int d;
        if (c >= '0' && c <= '9') d = c - '0';
        else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
        else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
        else return false;
        x = x << 4 | static_cast<uint32_t>(d);
    }
    *v = x;
    return true;
}

// The texture generators' pseudo-random numbers (docs/passes.md): a 32-bit LCG,
// x = x * 1103515245 + 12345, taking bits 16..30.
struct Lcg {
    uint32_t x;
    uint32_t next() {
        x = x * 1103515245u + 12345u;
        return (x >> 16) & 0x7fffu;
    }
};

uint32_t channel_of(uint32_t v, const Channel &c) { return (v >> c.shift) & ((1u << c.bits) - 1u); }

const size_t kMaxCommands = 4000000;
const uint32_t kMaxVertices = 65536;
// Memory is bounded by bytes, not by counts alone (issue 17, T2): the input, each
// logical line (continuations joined) and an estimate of what parsing builds from it
// (commands with their index lists, vertex blocks, texture levels) each have a limit,
// and going over one fails at once with file:line instead of ending in bad_alloc.
const size_t kMaxFileBytes = size_t(64) << 20;
const size_t kMaxLineBytes = size_t(1) << 20;
const size_t kMaxParsedBytes = size_t(512) << 20;

size_t command_bytes(const Command &c) {
    return sizeof(Command) + c.a.size() * sizeof(Arg) + c.idx8.size() + 2 * c.idx16.size() +
           4 * c.idx.size();
}

class Parser {
public:
    Parser(const std::string &path, File &out) : path_(path), f_(out) {}

    bool run(const std::string &text, std::string &err);

private:
    bool fail(int line, const std::string &msg) {
        err_ = path_ + ":" + std::to_string(line) + ": " + msg;
        return false;
    }
    // Counts n more bytes of parsed data against kMaxParsedBytes (multiplied by `times`
    // copies, without overflow); false after fail() when they do not fit.
    bool charge(int line, size_t n, size_t times, const char *what) {
        size_t room = kMaxParsedBytes - parsed_bytes_;
        if (n != 0 && (times > room / n || n * times > room))
            return fail(line, "the parsed data would pass the parser's " +
                                  std::to_string(kMaxParsedBytes >> 20) + " MiB limit (" +
                                  what + ")");
        parsed_bytes_ += n * times;
        return true;
    }
    size_t parsed_bytes_ = 0;
    bool line(int ln, const std::vector<std::string> &tok);
    bool parse_args(int ln, const Compiled &c, const std::vector<std::string> &tok, Parsed &p);
    bool vertex(int ln, const std::vector<std::string> &tok);
    bool texture_line(int ln, Kind kind, const Parsed &p);
    bool tex_env_value(int ln, std::vector<Arg> &a);
    bool lighting_values(int ln, Op op, const std::vector<Arg> &a);
    bool finish_level(int ln, Block &b);
    bool finish_texture(Block &b);
    int find_texture(const std::string &name) const {
        for (size_t k = 0; k < f_.textures.size(); k++)
            if (f_.textures[k].name == name) return static_cast<int>(k);
        return -1;
    }
    bool finish_block(int ln);
    bool finish_array(Block &b);
    bool emit_draw(int ln, const char *name, int array, Sym mode, const std::vector<uint32_t> &idx,
                   bool indexed, Sym itype, uint32_t first, uint32_t count);
    void snapshot(int ln) {
        if (cur_pass_ < 0) return;
        Command c;
        c.op = Op::Snapshot;
        c.line = ln;
        c.name = "pass";
        c.pass = cur_pass_;
        f_.cmds.push_back(c);
    }
    int find_array(const std::string &name) const {
        for (size_t k = 0; k < f_.arrays.size(); k++)
            if (f_.arrays[k].name == name) return static_cast<int>(k);
        return -1;
    }

    std::string path_;
    File &f_;
    std::string err_;
    std::vector<Block> stack_;
    bool seen_size_ = false;
    bool header_open_ = true;   // no pass and no drawing/state command yet
    int cur_pass_ = -1;
    Tolerance file_tol_[DRIVER_COUNT];
};

bool Parser::parse_args(int ln, const Compiled &c, const std::vector<std::string> &tok,
                        Parsed &p) {
    p.cmd = &c;
    p.opt.assign(c.opts.size(), Arg());
    size_t k = 1;
    const char *name = c.spec->name;
    if (!c.args.empty() && c.args[0].type == 'r') {
        Arg a;
        a.set = true;
        for (size_t j = 1; j < tok.size(); j++) {
            if (j > 1) a.s += ' ';
            a.s += tok[j];
        }
        p.a.push_back(a);
        return true;
    }
    for (const ArgSpec &as : c.args) {
        bool avail = k < tok.size() && tok[k].find('=') == std::string::npos;
        if (as.variadic) {
            size_t n0 = p.a.size();
            while (k < tok.size() && tok[k].find('=') == std::string::npos) {
                Arg a;
                std::string e = convert(as, tok[k], &a);
                if (!e.empty()) return fail(ln, std::string(name) + ": " + e);
                p.a.push_back(a);
                k++;
            }
            if (p.a.size() == n0)
                return fail(ln, std::string(name) + ": missing arguments (usage: " + c.spec->usage +
                                    ")");
            continue;
        }
        if (as.optional) {
            Arg a;
            if (avail && token_fits(as, tok[k])) {
                convert(as, tok[k], &a);
                k++;
            } else if (!as.def.empty()) {
                convert(as, as.def, &a);
            } else {
                a.set = false;
            }
            p.a.push_back(a);
            continue;
        }
        if (!avail) {
            return fail(ln, std::string(name) + ": too few arguments (usage: " + c.spec->usage +
                                ")");
        }
        Arg a;
        std::string e = convert(as, tok[k], &a);
        if (!e.empty()) return fail(ln, std::string(name) + ": " + e);
        p.a.push_back(a);
        k++;
    }
    for (; k < tok.size(); k++) {
        const std::string &t = tok[k];
        size_t eq = t.find('=');
        std::string key = eq == std::string::npos ? t : t.substr(0, eq);
        size_t oi = 0;
        for (; oi < c.opts.size(); oi++)
            if (c.opts[oi].key == key && c.opts[oi].flag == (eq == std::string::npos)) break;
        if (oi == c.opts.size()) {
            if (c.opts.empty())
                return fail(ln, std::string(name) + ": too many arguments ('" + t + "'; usage: " +
                                    c.spec->usage + ")");
            return fail(ln, std::string(name) + ": unknown option '" + t + "' (usage: " +
                                c.spec->usage + ")");
        }
        if (p.opt[oi].set) return fail(ln, std::string(name) + ": '" + key + "' given twice");
        if (c.opts[oi].flag) {
            p.opt[oi].set = true;
        } else {
            std::string e = convert(c.opts[oi].arg, t.substr(eq + 1), &p.opt[oi]);
            if (!e.empty()) return fail(ln, std::string(name) + " " + key + "=: " + e);
        }
    }
    return true;
}

bool Parser::vertex(int ln, const std::vector<std::string> &tok) {
    Block &b = stack_.back();
    VertexIn v;
    size_t k = 1;
    while (k < tok.size() && v.ncomp < 4 && parse_number(tok[k], &v.pos[v.ncomp])) {
        v.ncomp++;
        k++;
    }
    if (v.ncomp < 2) return fail(ln, "v: expected 2 to 4 coordinates");
    while (k < tok.size()) {
        if (tok[k] == "rgba") {
            if (v.has_color) return fail(ln, "v: rgba given twice");
            for (int c = 0; c < 4; c++) {
                if (k + 1 + static_cast<size_t>(c) >= tok.size() ||
                    !parse_number(tok[k + 1 + static_cast<size_t>(c)], &v.rgba[c]))
                    return fail(ln, "v: rgba needs 4 numbers");
            }
            v.has_color = true;
            k += 5;
        } else if (tok[k] == "tc") {
            // tc UNIT S T [R [Q]]
            if (k + 1 >= tok.size() || (tok[k + 1] != "0" && tok[k + 1] != "1"))
                return fail(ln, "v: tc needs a unit 0 or 1, then 2 to 4 coordinates");
            int u = tok[k + 1] == "1";
            if (v.has_tc[u]) return fail(ln, "v: tc " + tok[k + 1] + " given twice");
            k += 2;
            int n = 0;
            while (k < tok.size() && n < 4 && parse_number(tok[k], &v.tc[u][n])) {
                n++;
                k++;
            }
            if (n < 2) return fail(ln, "v: tc needs a unit 0 or 1, then 2 to 4 coordinates");
            v.has_tc[u] = true;
        } else if (tok[k] == "fog") {
            if (v.has_fog) return fail(ln, "v: fog given twice");
            if (k + 1 >= tok.size() || !parse_number(tok[k + 1], &v.fog))
                return fail(ln, "v: fog needs a number");
            if (v.fog < 0) return fail(ln, "v: the fog coordinate must be >= 0");
            v.has_fog = true;
            k += 2;
        } else if (tok[k] == "n") {
            if (v.has_normal) return fail(ln, "v: n given twice");
            for (int c = 0; c < 3; c++) {
                if (k + 1 + static_cast<size_t>(c) >= tok.size() ||
                    !parse_number(tok[k + 1 + static_cast<size_t>(c)], &v.normal[c]))
                    return fail(ln, "v: n needs 3 numbers");
            }
            v.has_normal = true;
            k += 4;
        } else {
            double dummy;
            if (parse_number(tok[k], &dummy)) return fail(ln, "v: more than 4 coordinates");
            return fail(ln, "v: unknown vertex attribute '" + tok[k] + "' (known: rgba, tc, fog, n)");
        }
    }
    if (b.verts.size() >= kMaxVertices)
        return fail(ln, "too many vertices in one block (at most 65536)");
    // the vertex, then its copies in the block's arrays (positions, colours, 2 texture
    // units in doubles and S15.16) and the window vertices a renderer builds
    if (!charge(ln, 4 * sizeof v, 1, "vertex blocks")) return false;
    b.verts.push_back(v);
    return true;
}

bool Parser::finish_array(Block &b) {
    Array &a = b.arr;
    int ln = b.line;
    if (b.verts.empty()) return fail(ln, "vertex block without vertices");
    a.count = static_cast<uint32_t>(b.verts.size());
    a.has_color = b.verts[0].has_color;
    a.has_fog = b.verts[0].has_fog;
    a.has_normal = b.verts[0].has_normal;
    for (int u = 0; u < 2; u++) a.has_tc[u] = b.verts[0].has_tc[u];
    int maxc = 0;
    for (const VertexIn &v : b.verts) {
        if (v.has_color != a.has_color)
            return fail(ln, "either every vertex of a block has rgba or none has");
        for (int u = 0; u < 2; u++)
            if (v.has_tc[u] != a.has_tc[u])
                return fail(ln, "either every vertex of a block has tc " + std::to_string(u) +
                                    " or none has");
        if (v.has_fog != a.has_fog)
            return fail(ln, "either every vertex of a block has fog or none has");
        if (v.has_normal != a.has_normal)
            return fail(ln, "either every vertex of a block has n or none has");
        if (v.ncomp > maxc) maxc = v.ncomp;
    }
    if (a.has_fog && !a.window)
        return fail(ln, "fog coordinates are for window blocks (object vertices fog by |z_eye|)");
    if (a.has_normal && a.window)
        return fail(ln, "normals are for object blocks (window vertices are not lit)");
    a.size = maxc;
    if (a.is_short) {
        for (const VertexIn &v : b.verts) {
            if (v.ncomp != maxc)
                return fail(ln, "short blocks need the same number of coordinates on every vertex");
            for (int c = 0; c < v.ncomp; c++) {
                double p = v.pos[c];
                if (p != std::floor(p) || p < -32768 || p > 32767)
                    return fail(ln, "short blocks take integer coordinates in -32768..32767");
            }
        }
    }
    for (const VertexIn &v : b.verts) {
        double g[4] = {0, 0, 0, 1};
        for (int c = 0; c < v.ncomp; c++) g[c] = a.is_short ? v.pos[c] * a.scale : v.pos[c];
        if (a.window) {
            if (std::fabs(g[0]) > 8192 || std::fabs(g[1]) > 8192)
                return fail(ln, "window coordinates x, y must lie within +-8192");
            if (g[2] < 0 || g[2] > 1) return fail(ln, "window z must lie in [0, 1]");
            if (g[3] <= 0) return fail(ln, "window w must be > 0");
        }
        for (int c = 0; c < 4; c++) a.gl_pos.push_back(g[c]);
        for (int c = 0; c < a.size; c++) {
            if (a.is_short) {
                a.fx_spos.push_back(static_cast<int16_t>(v.pos[c]));
            } else {
                double p = c < v.ncomp ? v.pos[c] : (c == 3 ? 1.0 : 0.0);
                int32_t x;
                if (!to_fixed(p, &x)) return fail(ln, "coordinate outside the S15.16 range");
                a.fx_pos.push_back(x);
            }
        }
        for (int u = 0; u < 2; u++) {
            if (!a.has_tc[u]) continue;
            for (int c = 0; c < 4; c++) {
                int32_t x;
                if (!to_fixed(v.tc[u][c], &x))
                    return fail(ln, "texture coordinate outside the S15.16 range");
                a.gl_tc[u].push_back(v.tc[u][c]);
                a.fx_tc[u].push_back(x);
            }
        }
        if (a.has_normal) {
            for (int c = 0; c < 3; c++) {
                int32_t x;
                if (!to_fixed(v.normal[c], &x)) return fail(ln, "normal outside the S15.16 range");
                a.gl_normal.push_back(v.normal[c]);
                a.fx_normal.push_back(x);
            }
        }
        if (a.has_fog) {
            int32_t x;
            if (!to_fixed(v.fog, &x)) return fail(ln, "fog coordinate outside the S15.16 range");
            a.gl_fog.push_back(v.fog);
            a.fx_fog.push_back(x);
        }
        if (a.has_color) {
            for (int c = 0; c < 4; c++) {
                double cv = v.rgba[c];
                a.gl_rgba.push_back(cv);
                if (a.color_ub) {
                    if (cv != std::floor(cv) || cv < 0 || cv > 255)
                        return fail(ln, "colors=ub takes integer rgba values 0..255");
                    a.ub_rgba.push_back(static_cast<uint8_t>(cv));
                } else {
                    int32_t x;
                    if (!to_fixed(cv, &x)) return fail(ln, "colour outside the S15.16 range");
                    a.fx_rgba.push_back(x);
                    double cl = cv < 0 ? 0 : cv > 1 ? 1 : cv;
                    a.ub_rgba.push_back(static_cast<uint8_t>(std::lround(cl * 255.0)));
                }
            }
        }
    }
    return true;
}

bool Parser::emit_draw(int ln, const char *name, int array, Sym mode,
                       const std::vector<uint32_t> &idx_in, bool indexed, Sym itype,
                       uint32_t first, uint32_t count) {
    const Array &a = f_.arrays[static_cast<size_t>(array)];
    std::vector<uint32_t> idx = idx_in;
    uint32_t n = indexed ? static_cast<uint32_t>(idx.size()) : count;
    if (!indexed && (static_cast<uint64_t>(first) + count > a.count))
        return fail(ln, std::string(name) + ": vertices " + std::to_string(first) + ".." +
                            std::to_string(static_cast<uint64_t>(first) + count) +
                            " exceed the array's " + std::to_string(a.count));
    for (uint32_t i : idx) {
        if (i >= a.count)
            return fail(ln, std::string(name) + ": index " + std::to_string(i) +
                                " is past the array's " + std::to_string(a.count) + " vertices");
        if (itype == Sym::Ubyte && i > 255)
            return fail(ln, std::string(name) + ": ubyte index " + std::to_string(i) + " > 255");
    }
    if (mode == Sym::Triangles && n % 3 != 0)
        return fail(ln, std::string(name) + ": triangles need a multiple of 3 vertices");
    if (mode == Sym::Quads) {
        if (n % 4 != 0) return fail(ln, std::string(name) + ": quads need a multiple of 4 vertices");
        // Both renderers get every quad as the triangles (v0 v1 v2) (v0 v2 v3).
        std::vector<uint32_t> q;
        if (!indexed) {
            for (uint32_t k = 0; k < count; k++) idx.push_back(first + k);
            itype = Sym::Ushort;
            indexed = true;
        }
        for (size_t k = 0; k + 3 < idx.size(); k += 4) {
            uint32_t v0 = idx[k], v1 = idx[k + 1], v2 = idx[k + 2], v3 = idx[k + 3];
            q.insert(q.end(), {v0, v1, v2, v0, v2, v3});
        }
        idx = q;
        mode = Sym::Triangles;
    }
    Command c;
    c.line = ln;
    c.name = name;
    c.array = array;
    c.mode = mode;
    if (indexed) {
        c.op = Op::DrawElements;
        c.itype = itype;
        c.idx = idx;
        c.count = static_cast<uint32_t>(idx.size());
        for (uint32_t i : idx) {
            if (itype == Sym::Ubyte)
                c.idx8.push_back(static_cast<uint8_t>(i));
            else
                c.idx16.push_back(static_cast<uint16_t>(i));
        }
    } else {
        c.op = Op::DrawArrays;
        c.first = first;
        c.count = count;
    }
    if (!charge(ln, command_bytes(c), 1, "draw commands")) return false;
    f_.cmds.push_back(c);
    return true;
}

bool Parser::finish_block(int ln) {
    Block b = stack_.back();
    stack_.pop_back();
    if (b.kind == Kind::TextureDecl) return finish_texture(b);
    if (b.kind == Kind::Repeat) {
        size_t body = f_.cmds.size() - b.cmd_start;
        if (b.times == 0) {
            f_.cmds.resize(b.cmd_start);
            return true;
        }
        if (f_.cmds.size() + body * (b.times - 1) > kMaxCommands)
            return fail(b.line, "repeat unrolls to more than 4000000 commands");
        size_t body_bytes = 0;
        for (size_t k = 0; k < body; k++) body_bytes += command_bytes(f_.cmds[b.cmd_start + k]);
        if (!charge(b.line, body_bytes, b.times - 1, "the repeat unrolled")) {
            f_.cmds.resize(b.cmd_start);
            return false;
        }
        for (uint32_t t = 1; t < b.times; t++)
            for (size_t k = 0; k < body; k++) f_.cmds.push_back(f_.cmds[b.cmd_start + k]);
        return true;
    }
    if (!finish_array(b)) return false;
    f_.arrays.push_back(b.arr);
    int idx = static_cast<int>(f_.arrays.size()) - 1;
    if (b.kind == Kind::Begin)
        return emit_draw(b.line, "begin", idx, b.mode, {}, false, Sym::None, 0, b.arr.count);
    (void)ln;
    return true;
}

bool Parser::line(int ln, const std::vector<std::string> &tok) {
    const std::string &word = tok[0];
    bool in_vertex_block = !stack_.empty() && (stack_.back().kind == Kind::Begin ||
                                               stack_.back().kind == Kind::ArrayDecl);
    const auto &table = compiled_table();
    auto it = table.find(word);
    if (in_vertex_block && word != "v" && word != "vertex" && word != "end")
        return fail(ln, "expected 'v' or 'end' in the vertex block opened at line " +
                            std::to_string(stack_.back().line));
    if (it == table.end()) return fail(ln, "unknown command '" + word + "'");
    const Compiled &c = it->second;
    Kind kind = c.spec->kind;
    bool texture_data = kind >= Kind::TexLevel && kind <= Kind::TexPaletteRamp;
    bool in_texture_block = !stack_.empty() && stack_.back().kind == Kind::TextureDecl;
    if (in_texture_block && !texture_data && kind != Kind::End)
        return fail(ln, "expected texture data (level texels fill checker gradient noise palette "
                        "palette_ramp) or 'end' in the texture block opened at line " +
                            std::to_string(stack_.back().line));
    if (texture_data && !in_texture_block)
        return fail(ln, "'" + word + "' outside a texture block");
    if (kind == Kind::Vertex) {
        if (!in_vertex_block) return fail(ln, "'" + word + "' outside a begin/array block");
        return vertex(ln, tok);
    }
    Parsed p;
    if (!parse_args(ln, c, tok, p)) return false;

    if (!seen_size_ && kind != Kind::Size) return fail(ln, "the file must start with 'size W H'");
    bool in_repeat = !stack_.empty();
    switch (kind) {
    case Kind::Size:
    case Kind::ColorBuffer:
    case Kind::DepthBuffer:
    case Kind::StencilBuffer:
    case Kind::AccumBuffer:
    case Kind::PeelBuffer:
    case Kind::Layers:
        if (!header_open_)
            return fail(ln, "'" + word + "' belongs in the header, before any pass or drawing");
        break;
    case Kind::PassStart:
    case Kind::Note:
    case Kind::Tolerance:
    case Kind::SameAs:
        if (in_repeat) return fail(ln, "'" + word + "' inside a repeat block");
        break;
    default:
        break;
    }
    switch (kind) {
    case Kind::Size: {
        if (seen_size_) return fail(ln, "size given twice");
        int64_t w = p.a[0].i, h = p.a[1].i;
        if (w < 1 || h < 1 || w > 2048 || h > 2048)
            return fail(ln, "size must be 1..2048 in each dimension");
        f_.width = static_cast<int>(w);
        f_.height = static_cast<int>(h);
        seen_size_ = true;
        return true;
    }
    case Kind::ColorBuffer:
        f_.color_format = p.a[0].e;
        return true;
    case Kind::DepthBuffer:
        if (p.a[0].i != 0 && p.a[0].i != 16 && p.a[0].i != 24)
            return fail(ln, "depth_buffer takes 0, 16 or 24");
        f_.depth_bits = static_cast<int>(p.a[0].i);
        return true;
    case Kind::StencilBuffer:
        if (p.a[0].i > 8) return fail(ln, "stencil_buffer takes 0..8");
        f_.stencil_bits = static_cast<int>(p.a[0].i);
        return true;
    case Kind::AccumBuffer:
        if (p.a[0].i != 0 && p.a[0].i != 16) return fail(ln, "accum_buffer takes 0 or 16");
        f_.accum_bits = static_cast<int>(p.a[0].i);
        return true;
    case Kind::PeelBuffer:
        if (p.a[0].i > 1) return fail(ln, "peel_buffer takes 0 or 1");
        f_.peel_buffer = p.a[0].i == 1;
        return true;
    case Kind::Layers:
        f_.layers = static_cast<int>(p.a[0].i);
        return true;
    case Kind::PassStart: {
        for (const Pass &q : f_.passes)
            if (q.name == p.a[0].s)
                return fail(ln, "pass '" + p.a[0].s + "' already defined at line " +
                                    std::to_string(q.line));
        snapshot(ln);
        Pass np;
        np.name = p.a[0].s;
        np.line = ln;
        for (int d = 0; d < DRIVER_COUNT; d++) np.tol[d] = file_tol_[d];
        f_.passes.push_back(np);
        cur_pass_ = static_cast<int>(f_.passes.size()) - 1;
        header_open_ = false;
        return true;
    }
    case Kind::Note: {
        std::string &dst = cur_pass_ < 0 ? f_.note : f_.passes.back().note;
        if (!dst.empty()) dst += ' ';
        dst += p.a[0].s;
        return true;
    }
    case Kind::Tolerance: {
        // options: max, over, driver
        bool to[DRIVER_COUNT] = {true, true};
        if (p.opt[2].set) {
            to[DRIVER_SOFTPIPE] = p.opt[2].e != Sym::Llvmpipe;
            to[DRIVER_LLVMPIPE] = p.opt[2].e != Sym::Softpipe;
        }
        if (!p.opt[0].set && !p.opt[1].set) return fail(ln, "tolerance: give max= and/or over=");
        if (cur_pass_ < 0 && !header_open_)
            return fail(ln, "file-wide tolerance must come before the first pass");
        for (int d = 0; d < DRIVER_COUNT; d++) {
            if (!to[d]) continue;
            Tolerance &t = cur_pass_ < 0 ? file_tol_[d] : f_.passes.back().tol[d];
            if (p.opt[0].set) t.max = static_cast<int>(p.opt[0].i);
            if (p.opt[1].set) t.over = static_cast<int>(p.opt[1].i);
        }
        return true;
    }
    case Kind::SameAs: {
        if (cur_pass_ < 0) return fail(ln, "same_as belongs inside a pass");
        Pass &cp = f_.passes.back();
        if (!cp.same_as.empty()) return fail(ln, "same_as given twice in pass '" + cp.name + "'");
        bool found = false;
        for (size_t k = 0; k + 1 < f_.passes.size(); k++) found = found || f_.passes[k].name == p.a[0].s;
        if (!found) return fail(ln, "same_as: no earlier pass named '" + p.a[0].s + "'");
        cp.same_as = p.a[0].s;
        if (p.opt[0].set) cp.same_tol.max = static_cast<int>(p.opt[0].i);
        if (p.opt[1].set) cp.same_tol.over = static_cast<int>(p.opt[1].i);
        return true;
    }
    case Kind::Repeat: {
        Block b;
        b.kind = Kind::Repeat;
        b.line = ln;
        b.times = static_cast<uint32_t>(p.a[0].i);
        b.cmd_start = f_.cmds.size();
        stack_.push_back(b);
        header_open_ = false;
        return true;
    }
    case Kind::Begin:
    case Kind::ArrayDecl: {
        Block b;
        b.kind = kind;
        b.line = ln;
        Array &a = b.arr;
        a.line = ln;
        if (kind == Kind::Begin) {
            b.mode = p.a[0].e;
        } else {
            if (find_array(p.a[0].s) >= 0)
                return fail(ln, "array '" + p.a[0].s + "' already defined");
            a.name = p.a[0].s;
        }
        a.window = p.opt[0].set;
        a.is_short = p.opt[1].set;
        if (p.opt[2].set) {
            if (!a.is_short) return fail(ln, "scale= only applies to short blocks");
            if (p.opt[2].f <= 0) return fail(ln, "scale must be > 0");
            a.scale = p.opt[2].f;
            a.scale_x = p.opt[2].x;
        }
        if (a.is_short && a.window) return fail(ln, "window blocks cannot be short");
        a.color_ub = p.opt[3].set && p.opt[3].e == Sym::Ub;
        stack_.push_back(b);
        header_open_ = false;
        return true;
    }
    case Kind::End:
        if (stack_.empty()) return fail(ln, "'end' without a block");
        return finish_block(ln);
    case Kind::TextureDecl: {
        if (in_repeat) return fail(ln, "'texture' inside a repeat block");
        const std::string &name = p.a[0].s;
        if (name == "none") return fail(ln, "'none' is not a texture name (bind_texture none unbinds)");
        if (find_texture(name) >= 0) return fail(ln, "texture '" + name + "' already defined");
        int64_t w = p.a[2].i, h = p.a[3].i;
        if (w < 1 || h < 1 || w > 2048 || h > 2048)
            return fail(ln, "texture size must be 1..2048 in each dimension");
        // the packed levels of a whole chain (4/3 of level 0), and the renderers' bytes
        if (!charge(ln, static_cast<size_t>(w) * static_cast<size_t>(h) * 4u * 2u, 1,
                    "textures"))
            return false;
        Block b;
        b.kind = Kind::TextureDecl;
        b.line = ln;
        Texture &t = b.tex;
        t.name = name;
        t.line = ln;
        t.format = p.a[1].e;
        t.width = static_cast<int>(w);
        t.height = static_cast<int>(h);
        bool indexed = t.format == Sym::P4 || t.format == Sym::P8;
        if (indexed != p.opt[0].set)
            return fail(ln, indexed ? "p4 and p8 textures need palette=rgb565|rgba8888"
                                    : "palette= is for p4 and p8 textures");
        if (indexed) t.palette_format = p.opt[0].e;
        b.mipmaps = p.opt[1].set;
        if (b.mipmaps && indexed)
            return fail(ln, "mipmaps cannot be built for palette textures: give each level");
        stack_.push_back(b);
        header_open_ = false;
        return true;
    }
    case Kind::TexLevel:
    case Kind::TexTexels:
    case Kind::TexFill:
    case Kind::TexChecker:
    case Kind::TexGradient:
    case Kind::TexNoise:
    case Kind::TexPalette:
    case Kind::TexPaletteRamp:
        return texture_line(ln, kind, p);
    case Kind::TexRef: {
        Command cmd;
        cmd.op = c.spec->op;
        cmd.line = ln;
        cmd.name = c.spec->name;
        cmd.a = p.a;
        if (cmd.op == Op::BindTexture && p.a[0].s == "none") {
            cmd.texture = -1;
        } else {
            cmd.texture = find_texture(p.a[0].s);
            if (cmd.texture < 0)
                return fail(ln, "no texture named '" + p.a[0].s + "' (declare it first)");
            Sym tf = f_.textures[static_cast<size_t>(cmd.texture)].format;
            bool depth_op = cmd.op == Op::TextureCompare || cmd.op == Op::DepthTextureMode ||
                            cmd.op == Op::CopyTexDepth;
            if (depth_op && tf != Sym::Depth16 && tf != Sym::Depth24)
                return fail(ln, std::string("'") + cmd.name + "' needs a depth16 or depth24 texture");
            if (cmd.op == Op::CopyTexDepth && f_.depth_bits == 0)
                return fail(ln, "copy_tex_depth needs a depth buffer");
        }
        if (!charge(ln, command_bytes(cmd), 1, "commands")) return false;
        f_.cmds.push_back(cmd);
        header_open_ = false;
        return true;
    }
    case Kind::DrawArrays:
    case Kind::DrawElements: {
        int ai = find_array(p.a[0].s);
        if (ai < 0) return fail(ln, "no array named '" + p.a[0].s + "' (declare it first)");
        header_open_ = false;
        if (kind == Kind::DrawArrays)
            return emit_draw(ln, c.spec->name, ai, p.a[1].e, {}, false, Sym::None,
                             static_cast<uint32_t>(p.a[2].i), static_cast<uint32_t>(p.a[3].i));
        Sym itype = p.a[2].set ? p.a[2].e : Sym::Ushort;
        std::vector<uint32_t> idx;
        for (size_t k = 3; k < p.a.size(); k++) idx.push_back(static_cast<uint32_t>(p.a[k].i));
        return emit_draw(ln, c.spec->name, ai, p.a[1].e, idx, true, itype, 0, 0);
    }
    case Kind::Render: {
        if (c.spec->op == Op::ActiveTexture && p.a[0].i > 1)
            return fail(ln, "active_texture takes 0 or 1");
        if (c.spec->op == Op::TexCoord && p.a[0].i > 1) return fail(ln, "texcoord: unit 0 or 1");
        if (c.spec->op == Op::ClipPlane && p.a[0].i > 1)
            return fail(ln, "clip_plane: plane 0 or 1 (fixel has two)");
        if ((c.spec->op == Op::FogParams || c.spec->op == Op::FogDensity) && p.a[0].f < 0)
            return fail(ln, "the fog density must be >= 0");
        if (c.spec->op == Op::TexEnv && !tex_env_value(ln, p.a)) return false;
        if ((c.spec->op == Op::Light || c.spec->op == Op::Material ||
             c.spec->op == Op::LightModel) && !lighting_values(ln, c.spec->op, p.a))
            return false;
        Command cmd;
        cmd.op = c.spec->op;
        cmd.line = ln;
        cmd.name = c.spec->name;
        cmd.a = p.a;
        if (!charge(ln, command_bytes(cmd), 1, "commands")) return false;
        f_.cmds.push_back(cmd);
        header_open_ = false;
        return true;
    }
    case Kind::Vertex:
        break;
    }
    return fail(ln, "internal: unhandled command");
}

// tex_env PNAME VALUE: the value's set depends on the name (GL rejects the others).
bool Parser::tex_env_value(int ln, std::vector<Arg> &a) {
    const std::string &t = a[1].s;
    Sym pn = a[0].e;
    if (pn == Sym::RgbScale || pn == Sym::AlphaScale) {
        if (t != "1" && t != "2" && t != "4")
            return fail(ln, std::string("tex_env ") + sym_name(pn) + " takes 1, 2 or 4");
        a[1].i = t[0] - '0';
        a[1].f = static_cast<double>(a[1].i);
        return true;
    }
    const Sym *set;
    switch (pn) {
    case Sym::TextureEnvMode: set = kSetEnvMode; break;
    case Sym::CombineRgb: set = kSetCombineRgb; break;
    case Sym::CombineAlpha: set = kSetCombineAlpha; break;
    case Sym::Src0Rgb: case Sym::Src1Rgb: case Sym::Src2Rgb:
    case Sym::Src0Alpha: case Sym::Src1Alpha: case Sym::Src2Alpha: set = kSetSource; break;
    case Sym::Operand0Rgb: case Sym::Operand1Rgb: case Sym::Operand2Rgb: set = kSetOperandRgb; break;
    default: set = kSetOperandAlpha; break;
    }
    if (!lookup_sym(set, t, &a[1].e))
        return fail(ln, std::string("tex_env ") + sym_name(pn) + ": expected " + set_words(set) +
                            ", got '" + t + "'");
    return true;
}

// light / material / light_model: as many values as the parameter has (GL 1.5 table 2.10),
// in GL's ranges (fixel and GL would both refuse the others).
bool Parser::lighting_values(int ln, Op op, const std::vector<Arg> &a) {
    size_t first = op == Op::LightModel ? 1 : 2;
    const char *word = op == Op::Light ? "light" : (op == Op::Material ? "material" : "light_model");
    Sym pn = a[first - 1].e;
    size_t want = 1;
    if (op == Op::Light && a[0].i > 7) return fail(ln, "light: 0..7 (fixel has 8 lights)");
    if (pn == Sym::Ambient || pn == Sym::Diffuse || pn == Sym::Specular || pn == Sym::Position ||
        pn == Sym::Emission || pn == Sym::AmbientAndDiffuse)
        want = 4;
    else if (pn == Sym::SpotDirection)
        want = 3;
    if (a.size() - first != want)
        return fail(ln, std::string(word) + " " + sym_name(pn) + " takes " + std::to_string(want) +
                            (want == 1 ? " value" : " values"));
    double v = a[first].f;
    if ((pn == Sym::SpotExponent || pn == Sym::Shininess) && (v < 0 || v > 128))
        return fail(ln, std::string(word) + " " + sym_name(pn) + " lies in [0, 128]");
    if (pn == Sym::SpotCutoff && !((v >= 0 && v <= 90) || v == 180))
        return fail(ln, "light spot_cutoff lies in [0, 90] or is 180");
    if ((pn == Sym::ConstantAttenuation || pn == Sym::LinearAttenuation ||
         pn == Sym::QuadraticAttenuation) && v < 0)
        return fail(ln, std::string("light ") + sym_name(pn) + " must be >= 0");
    return true;
}

// One line of a texture block: a level's data or the palette.
bool Parser::texture_line(int ln, Kind kind, const Parsed &p) {
    Block &b = stack_.back();
    Texture &t = b.tex;
    int bits = texel_bits(t.format);
    int w = level_size(t.width, b.level), h = level_size(t.height, b.level);
    size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::vector<Channel> ch = texel_channels(t.format);
    auto hex = [&](const std::string &tok, int nbits, uint32_t *v) {
        if (parse_hex(tok, nbits, v)) return true;
        return fail(ln, "'" + tok + "' is not a " + sym_name(nbits == bits ? t.format : t.palette_format) +
                            " value (" + std::to_string((nbits + 3) / 4) + " hex digits)");
    };
    auto whole_level = [&]() {
        if (!b.texels.empty()) return fail(ln, "level " + std::to_string(b.level) + " already has texels");
        return true;
    };
    switch (kind) {
    case Kind::TexLevel: {
        if (p.a[0].i != b.level + 1)
            return fail(ln, "levels come in order: expected level " + std::to_string(b.level + 1));
        if (w == 1 && h == 1) return fail(ln, "level " + std::to_string(b.level) + " is 1x1: no level after it");
        if (!finish_level(ln, b)) return false;
        b.level++;
        return true;
    }
    case Kind::TexTexels: {
        for (const std::string &tok : split_ws(p.a[0].s)) {
            uint32_t v;
            if (!hex(tok, bits, &v)) return false;
            if (b.texels.size() >= n)
                return fail(ln, "more than " + std::to_string(n) + " texels in level " + std::to_string(b.level));
            b.texels.push_back(v);
        }
        return true;
    }
    case Kind::TexFill:
    case Kind::TexChecker:
    case Kind::TexGradient:
    case Kind::TexNoise: {
        if (!whole_level()) return false;
        uint32_t c[4] = {0, 0, 0, 0};
        int nc = kind == Kind::TexFill ? 1 : kind == Kind::TexGradient ? 4 : 2;
        for (int k = 0; k < nc; k++) {
            size_t ai = kind == Kind::TexNoise ? static_cast<size_t>(k) + 1 : static_cast<size_t>(k);
            if (kind == Kind::TexNoise && !p.a[ai].set) {
                c[k] = k == 0 ? 0u : static_cast<uint32_t>((uint64_t(1) << bits) - 1);
                continue;
            }
            if (!hex(p.a[ai].s, bits, &c[k])) return false;
        }
        if (kind == Kind::TexNoise && p.a[1].set != p.a[2].set)
            return fail(ln, "noise takes a seed, or a seed and two values");
        uint32_t cell = kind == Kind::TexChecker && p.opt[0].set ? static_cast<uint32_t>(p.opt[0].i) : 1;
        if (cell == 0) return fail(ln, "checker size must be >= 1");
        Lcg rng{static_cast<uint32_t>(kind == Kind::TexNoise ? p.a[0].i : 0)};
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                uint32_t v = 0;
                switch (kind) {
                case Kind::TexFill: v = c[0]; break;
                case Kind::TexChecker:
                    v = ((static_cast<uint32_t>(i) / cell + static_cast<uint32_t>(j) / cell) & 1u) ? c[1] : c[0];
                    break;
                case Kind::TexGradient: {
                    double fs = w > 1 ? static_cast<double>(i) / (w - 1) : 0.0;
                    double ft = h > 1 ? static_cast<double>(j) / (h - 1) : 0.0;
                    for (const Channel &q : ch) {
                        double v00 = channel_of(c[0], q), v10 = channel_of(c[1], q);
                        double v01 = channel_of(c[2], q), v11 = channel_of(c[3], q);
                        double x = (v00 * (1 - fs) + v10 * fs) * (1 - ft) + (v01 * (1 - fs) + v11 * fs) * ft;
                        v |= static_cast<uint32_t>(std::floor(x + 0.5)) << q.shift;
                    }
                    break;
                }
                default:   // noise: each channel uniform in [lo, hi] of the two values
                    for (const Channel &q : ch) {
                        uint32_t lo = channel_of(c[0], q), hi = channel_of(c[1], q);
                        if (lo > hi) std::swap(lo, hi);
                        v |= (lo + rng.next() % (hi - lo + 1)) << q.shift;
                    }
                    break;
                }
                b.texels.push_back(v);
            }
        return true;
    }
    case Kind::TexPalette:
    case Kind::TexPaletteRamp: {
        if (t.palette_format == Sym::None) return fail(ln, "only p4 and p8 textures have a palette");
        int pbits = t.palette_format == Sym::Rgb565 ? 16 : 32;
        size_t need = t.format == Sym::P4 ? 16 : 256;
        if (kind == Kind::TexPalette) {
            for (const std::string &tok : split_ws(p.a[0].s)) {
                uint32_t v;
                if (!hex(tok, pbits, &v)) return false;
                if (t.palette.size() >= need)
                    return fail(ln, "more than " + std::to_string(need) + " palette entries");
                t.palette.push_back(v);
            }
            return true;
        }
        if (!t.palette.empty()) return fail(ln, "the palette already has entries");
        uint32_t c0, c1;
        if (!hex(p.a[0].s, pbits, &c0) || !hex(p.a[1].s, pbits, &c1)) return false;
        for (size_t k = 0; k < need; k++) {
            uint32_t v = 0;
            for (const Channel &q : texel_channels(t.palette_format)) {
                double a0 = channel_of(c0, q), a1 = channel_of(c1, q);
                double x = a0 + (a1 - a0) * static_cast<double>(k) / static_cast<double>(need - 1);
                v |= static_cast<uint32_t>(std::floor(x + 0.5)) << q.shift;
            }
            t.palette.push_back(v);
        }
        return true;
    }
    default:
        break;
    }
    return fail(ln, "internal: unhandled texture line");
}

bool Parser::finish_level(int ln, Block &b) {
    size_t n = static_cast<size_t>(level_size(b.tex.width, b.level)) *
               static_cast<size_t>(level_size(b.tex.height, b.level));
    if (b.texels.size() != n)
        return fail(ln, "level " + std::to_string(b.level) + " of texture '" + b.tex.name + "' has " +
                            std::to_string(b.texels.size()) + " texels, needs " + std::to_string(n));
    b.tex.levels.push_back(b.texels);
    b.texels.clear();
    return true;
}

// The texture's last level, the mipmaps built from it (2x2 box filter per channel,
// rounded), the palette's size.
bool Parser::finish_texture(Block &b) {
    Texture &t = b.tex;
    if (!finish_level(b.line, b)) return false;
    if (t.palette_format != Sym::None) {
        size_t need = t.format == Sym::P4 ? 16 : 256;
        if (t.palette.size() != need)
            return fail(b.line, "texture '" + t.name + "' needs " + std::to_string(need) +
                                    " palette entries, has " + std::to_string(t.palette.size()));
    }
    while (b.mipmaps) {
        int l = static_cast<int>(t.levels.size()) - 1;
        int w = level_size(t.width, l), h = level_size(t.height, l);
        if (w == 1 && h == 1) break;
        t.levels.push_back(next_mip_level(t.format, t.levels.back(), w, h));
    }
    f_.textures.push_back(t);
    return true;
}

bool Parser::run(const std::string &text, std::string &err) {
    std::istringstream in(text);
    std::string raw, joined;
    int ln = 0, start_ln = 0;
    bool ok = true;
    while (ok && std::getline(in, raw)) {
        ln++;
        size_t hash = raw.find('#');
        if (hash != std::string::npos) raw.resize(hash);
        while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\t' || raw.back() == '\r'))
            raw.pop_back();
        if (joined.empty()) start_ln = ln;
        if (joined.size() + raw.size() > kMaxLineBytes) {
            fail(start_ln, "line longer than " + std::to_string(kMaxLineBytes) +
                               " bytes (continuations included)");
            err = err_;
            return false;
        }
        if (!raw.empty() && raw.back() == '\\') {
            raw.pop_back();
            joined += raw + " ";
            continue;
        }
        joined += raw;
        std::vector<std::string> tok = split_ws(joined);
        joined.clear();
        if (tok.empty()) continue;
        ok = line(start_ln, tok);
    }
    if (ok && !joined.empty()) {
        std::vector<std::string> tok = split_ws(joined);
        if (!tok.empty()) ok = line(start_ln, tok);
    }
    if (ok && !stack_.empty()) ok = fail(stack_.back().line, "block not closed with 'end'");
    if (ok && !seen_size_) ok = fail(ln, "no 'size' line");
    if (ok && f_.passes.empty()) ok = fail(ln, "no 'pass' in the file");
    if (ok) snapshot(ln);
    if (!ok) err = err_;
    return ok;
}

}  // namespace

const char *sym_name(Sym s) {
    for (const SymName &n : kSymNames)
        if (n.sym == s) return n.name;
    return "?";
}

const char *format_name(Sym fmt) { return sym_name(fmt); }

int texel_bits(Sym format) {
    switch (format) {
    case Sym::Rgba8888: return 32;
    case Sym::Rgb565: case Sym::Rgba4444: case Sym::Rgba5551: case Sym::La88: return 16;
    case Sym::L8: case Sym::A8: case Sym::I8: case Sym::P8: return 8;
    case Sym::P4: return 4;
    case Sym::Depth16: return 16;
    case Sym::Depth24: return 32;
    default: return 0;
    }
}

std::vector<uint32_t> next_mip_level(Sym format, const std::vector<uint32_t> &src, int w, int h) {
    std::vector<Channel> ch = texel_channels(format);
    int w2 = level_size(w, 1), h2 = level_size(h, 1);
    int nx = w > 1 ? 2 : 1, ny = h > 1 ? 2 : 1;
    uint32_t cnt = static_cast<uint32_t>(nx * ny);
    std::vector<uint32_t> dst;
    for (int j = 0; j < h2; j++)
        for (int i = 0; i < w2; i++) {
            uint32_t v = 0;
            for (const Channel &q : ch) {
                uint32_t sum = 0;
                for (int y = 0; y < ny; y++)
                    for (int x = 0; x < nx; x++)
                        sum += channel_of(src[static_cast<size_t>((ny * j + y) * w + nx * i + x)], q);
                v |= ((sum + cnt / 2) / cnt) << q.shift;
            }
            dst.push_back(v);
        }
    return dst;
}

std::vector<uint8_t> pack_level(Sym fmt, const std::vector<uint32_t> &v, int w, int h) {
    std::vector<uint8_t> out;
    for (int j = 0; j < h; j++) {
        const uint32_t *row = &v[static_cast<size_t>(j) * static_cast<size_t>(w)];
        for (int i = 0; i < w; i++) {
            uint32_t x = row[i];
            if (fmt == Sym::Depth16 || fmt == Sym::Depth24) {
                // native endian, as fixel's depth buffers and depth textures
                uint16_t x16 = static_cast<uint16_t>(x);
                const uint8_t *p = fmt == Sym::Depth16 ? reinterpret_cast<const uint8_t *>(&x16)
                                                       : reinterpret_cast<const uint8_t *>(&x);
                out.insert(out.end(), p, p + (fmt == Sym::Depth16 ? 2 : 4));
                continue;
            }
            switch (texel_bits(fmt)) {
            case 32:
                for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(x >> s));
                break;
            case 16:
                if (fmt == Sym::La88) {
                    out.push_back(static_cast<uint8_t>(x >> 8));
                    out.push_back(static_cast<uint8_t>(x));
                } else {
                    out.push_back(static_cast<uint8_t>(x));
                    out.push_back(static_cast<uint8_t>(x >> 8));
                }
                break;
            case 8: out.push_back(static_cast<uint8_t>(x)); break;
            default:   // 4
                if (i % 2 == 0)
                    out.push_back(static_cast<uint8_t>(x << 4));
                else
                    out.back() = static_cast<uint8_t>(out.back() | x);
                break;
            }
        }
    }
    return out;
}

int level_size(int size, int l) {
    int s = size >> l;
    return s > 0 ? s : 1;
}

std::vector<Channel> texel_channels(Sym format) {
    switch (format) {
    case Sym::Rgba8888: return {{24, 8}, {16, 8}, {8, 8}, {0, 8}};
    case Sym::Rgb565: return {{11, 5}, {5, 6}, {0, 5}};
    case Sym::Rgba4444: return {{12, 4}, {8, 4}, {4, 4}, {0, 4}};
    case Sym::Rgba5551: return {{11, 5}, {6, 5}, {1, 5}, {0, 1}};
    case Sym::La88: return {{8, 8}, {0, 8}};
    case Sym::P4: return {{0, 4}};
    case Sym::Depth16: return {{0, 16}};
    case Sym::Depth24: return {{0, 24}};
    default: return {{0, 8}};
    }
}

std::string command_usages() {
    std::string o;
    for (const CmdSpec &c : kCommands) {
        o += c.usage;
        o += '\n';
    }
    o += "\nword sets:\n";
    for (const SetDef &d : kSets) {
        o += "  ";
        o += d.name;
        o += ": " + set_words(d.syms) + "\n";
    }
    return o;
}

const char *driver_name(int d) { return d == DRIVER_SOFTPIPE ? "softpipe" : "llvmpipe"; }

bool parse_text(const std::string &path, const std::string &text, File &out, std::string &err) {
    out = File();
    out.path = path;
    if (text.size() > kMaxFileBytes) {
        err = path + ": " + std::to_string(text.size()) + " bytes, more than the " +
              std::to_string(kMaxFileBytes >> 20) + " MiB a pass file may have";
        return false;
    }
    Parser p(path, out);
    return p.run(text, err);
}

bool parse_file(const std::string &path, File &out, std::string &err) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = path + ": cannot open: " + std::strerror(errno);
        return false;
    }
    // read at most one byte past the limit: a huge file fails without being loaded
    std::string text;
    char buf[65536];
    while (in && text.size() <= kMaxFileBytes) {
        in.read(buf, sizeof buf);
        text.append(buf, static_cast<size_t>(in.gcount()));
    }
    if (in.bad()) {
        err = path + ": cannot read: " + std::strerror(errno);
        return false;
    }
    return parse_text(path, text, out, err);
}

}  // namespace pf
