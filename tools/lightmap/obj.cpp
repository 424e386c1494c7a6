#include "obj.h"

#include "lm_image.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lm {

namespace {

const double kMaxCoord = 1e7;   // |coordinate| limit: keeps areas and grids finite
const uint32_t kMaxCorners = 4096;  // corners of one polygon
const std::string kExtensionPrefix = "#lm ";  // the comment that carries vl and fl
// Memory bounded by bytes (issue 17, T2): the file, a logical line, and the elements
// the later stages multiply (each face costs charts, BVH nodes and bake samples).
const size_t kMaxFileBytes = size_t(256) << 20;
const size_t kMaxLineBytes = size_t(1) << 20;
const size_t kMaxElements = 2000000;    // v, vt, vn, vl statements each
const size_t kMaxFaces = 1000000;
const size_t kMaxTotalCorners = 4000000;

struct Reader {
    const std::string &name;
    Mesh &m;
    std::string &err;
    uint32_t line = 0;
    int32_t cur_object = -1, cur_group = -1, cur_material = -1, cur_smooth = 0;
    std::vector<uint32_t> pending_lines;  // per face: needs its positive indices checked

    Reader(const std::string &n, Mesh &mesh, std::string &e) : name(n), m(mesh), err(e) {}

    bool fail(const std::string &msg) {
        err = name + ":" + std::to_string(line) + ": " + msg;
        return false;
    }
    void warn(const std::string &msg) {
        m.warnings.push_back(name + ":" + std::to_string(line) + ": " + msg);
    }

    static bool number(const std::string &tok, double &out) {
        if (tok.empty() || tok.size() > 64) return false;
        for (char c : tok)
            if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'))
                return false;
        char *end = nullptr;
        errno = 0;
        double v = std::strtod(tok.c_str(), &end);
        if (end != tok.c_str() + tok.size() || !std::isfinite(v)) return false;
        out = v;
        return true;
    }
    static bool integer(const std::string &tok, long long &out) {
        if (tok.empty() || tok.size() > 18) return false;
        size_t i = tok[0] == '-' || tok[0] == '+' ? 1 : 0;
        if (i == tok.size()) return false;
        for (size_t k = i; k < tok.size(); k++)
            if (tok[k] < '0' || tok[k] > '9') return false;
        out = std::strtoll(tok.c_str(), nullptr, 10);
        return true;
    }

    bool coords(const std::vector<std::string> &t, size_t min, size_t max, double *out,
                size_t &n, const char *what) {
        n = t.size() - 1;
        if (n < min || n > max)
            return fail(std::string(what) + " takes " + std::to_string(min) +
                        (min == max ? "" : ".." + std::to_string(max)) + " numbers, got " +
                        std::to_string(n));
        for (size_t i = 0; i < n; i++) {
            if (!number(t[i + 1], out[i])) return fail("'" + t[i + 1] + "' is not a number");
            if (std::fabs(out[i]) > kMaxCoord)
                return fail("'" + t[i + 1] + "' is out of range (|value| > 1e7)");
        }
        return true;
    }

    // Resolves an OBJ index: positive 1-based (checked once the file is read, so forward
    // references work), negative relative to the count so far.
    bool index(const std::string &tok, size_t count, int32_t &out, const char *what) {
        long long i;
        if (!integer(tok, i)) return fail(std::string("bad ") + what + " index '" + tok + "'");
        if (i == 0) return fail(std::string(what) + " index 0 (OBJ indices start at 1)");
        if (i < 0) {
            if (-i > (long long)count)
                return fail(std::string(what) + " index " + tok + " refers before the first " + what);
            out = int32_t((long long)count + i);
        } else {
            if (i > 0x7fffffffLL) return fail(std::string(what) + " index " + tok + " is too large");
            out = int32_t(i - 1);
        }
        return true;
    }

    int32_t intern(std::vector<std::string> &table, const std::string &s) {
        for (size_t i = 0; i < table.size(); i++)
            if (table[i] == s) return int32_t(i);
        table.push_back(s);
        return int32_t(table.size() - 1);
    }

    static std::string rest(const std::vector<std::string> &t) {
        std::string s;
        for (size_t i = 1; i < t.size(); i++) {
            if (i > 1) s += ' ';
            s += t[i];
        }
        return s;
    }

    bool face(const std::vector<std::string> &t) {
        size_t n = t.size() - 1;
        if (n > kMaxCorners)
            return fail("face has " + std::to_string(n) + " corners (limit " +
                        std::to_string(kMaxCorners) + ")");
        if (m.faces.size() >= kMaxFaces || m.corners.size() + n > kMaxTotalCorners)
            return fail("more than " + std::to_string(kMaxFaces) + " faces or " +
                        std::to_string(kMaxTotalCorners) + " corners (the builder's limit)");
        if (n < 3) {
            warn("degenerate face with " + std::to_string(n) + " corner" + (n == 1 ? "" : "s") +
                 ": skipped");
            return true;
        }
        Face f;
        f.first = uint32_t(m.corners.size());
        f.count = uint32_t(n);
        f.object = cur_object;
        f.group = cur_group;
        f.material = cur_material;
        f.smooth = cur_smooth;
        f.line = line;
        for (size_t k = 1; k <= n; k++) {
            const std::string &tok = t[k];
            Corner c;
            std::string parts[3];
            int np = 0;
            size_t start = 0;
            for (;;) {
                size_t slash = tok.find('/', start);
                if (np == 3) return fail("bad face corner '" + tok + "'");
                parts[np++] = tok.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
                if (slash == std::string::npos) break;
                start = slash + 1;
            }
            if (!index(parts[0], m.positions.size(), c.v, "vertex")) return false;
            if (np >= 2 && !parts[1].empty() && !index(parts[1], m.uvs.size(), c.vt, "texture vertex"))
                return false;
            if (np == 3) {
                if (parts[2].empty()) return fail("bad face corner '" + tok + "'");
                if (!index(parts[2], m.normals.size(), c.vn, "normal")) return false;
            }
            if (np == 2 && parts[1].empty()) return fail("bad face corner '" + tok + "'");
            m.corners.push_back(c);
        }
        m.faces.push_back(f);
        return true;
    }

    bool lm_face(const std::vector<std::string> &t) {
        if (m.faces.empty() || m.faces.back().line == 0 || last_was_face == false)
            return fail("'fl' must follow an 'f' line");
        Face &f = m.faces.back();
        if (t.size() - 1 != size_t(f.count) + 1)
            return fail("'fl' takes a page and " + std::to_string(f.count) + " light-map indices");
        long long page;
        if (!integer(t[1], page) || page < 0 || page > 65535) return fail("bad light-map page '" + t[1] + "'");
        f.lm_page = int32_t(page);
        for (uint32_t k = 0; k < f.count; k++)
            if (!index(t[k + 2], m.lm_uvs.size(), m.corners[f.first + k].vl, "light-map vertex"))
                return false;
        return true;
    }

    bool last_was_face = false;

    bool statement(const std::vector<std::string> &t) {
        const std::string &k = t[0];
        bool was_face = last_was_face;
        last_was_face = false;
        double c[7];
        size_t n;
        if ((k == "v" && m.positions.size() >= kMaxElements) ||
            (k == "vt" && m.uvs.size() >= kMaxElements) ||
            (k == "vn" && m.normals.size() >= kMaxElements) ||
            (k == "vl" && m.lm_uvs.size() >= kMaxElements))
            return fail("more than " + std::to_string(kMaxElements) + " '" + k +
                        "' statements (the builder's limit)");
        if (k == "v") {
            if (!coords(t, 3, 7, c, n, "v")) return false;
            if (n == 5) return fail("v takes x y z [w] or x y z r g b");
            m.positions.push_back(Vec3{c[0], c[1], c[2]});
        } else if (k == "vt") {
            if (!coords(t, 1, 3, c, n, "vt")) return false;
            m.uvs.push_back(Vec3{c[0], n > 1 ? c[1] : 0.0, n > 2 ? c[2] : 0.0});
            m.uv_dims.push_back(uint8_t(n));
        } else if (k == "vn") {
            if (!coords(t, 3, 3, c, n, "vn")) return false;
            m.normals.push_back(Vec3{c[0], c[1], c[2]});
        } else if (k == "vl") {
            if (!coords(t, 2, 2, c, n, "vl")) return false;
            m.lm_uvs.push_back(Vec2{c[0], c[1]});
        } else if (k == "f" || k == "fo") {
            if (!face(t)) return false;
            last_was_face = t.size() - 1 >= 3;
        } else if (k == "fl") {
            last_was_face = was_face;
            if (!lm_face(t)) return false;
            last_was_face = false;
        } else if (k == "o") {
            cur_object = intern(m.objects, rest(t));
        } else if (k == "g") {
            cur_group = intern(m.groups, rest(t));
        } else if (k == "usemtl") {
            if (t.size() < 2) return fail("usemtl needs a name");
            cur_material = intern(m.materials, rest(t));
        } else if (k == "mtllib") {
            if (t.size() < 2) return fail("mtllib needs a file name");
            for (size_t i = 1; i < t.size(); i++) m.mtllibs.push_back(t[i]);
        } else if (k == "s") {
            if (t.size() != 2) return fail("s takes one value (a number or off)");
            long long s;
            if (t[1] == "off") cur_smooth = 0;
            else if (integer(t[1], s) && s >= 0 && s <= 0x7fffffff) cur_smooth = int32_t(s);
            else return fail("bad smoothing group '" + t[1] + "'");
        } else {
            // l, p, vp, cstype, curv, surf, ... and anything unknown: kept out of the bake.
            m.ignored_statements++;
        }
        return true;
    }

    bool finish() {
        // Positive indices may refer forward: check them now, naming the face's line.
        for (const Face &f : m.faces) {
            for (uint32_t k = 0; k < f.count; k++) {
                const Corner &c = m.corners[f.first + k];
                line = f.line;
                if (c.v < 0 || size_t(c.v) >= m.positions.size())
                    return fail("vertex index " + std::to_string(c.v + 1) + " out of range (" +
                                std::to_string(m.positions.size()) + " vertices)");
                if (c.vt >= 0 && size_t(c.vt) >= m.uvs.size())
                    return fail("texture vertex index " + std::to_string(c.vt + 1) +
                                " out of range (" + std::to_string(m.uvs.size()) + ")");
                if (c.vn >= 0 && size_t(c.vn) >= m.normals.size())
                    return fail("normal index " + std::to_string(c.vn + 1) + " out of range (" +
                                std::to_string(m.normals.size()) + ")");
                if (c.vl >= 0 && size_t(c.vl) >= m.lm_uvs.size())
                    return fail("light-map vertex index " + std::to_string(c.vl + 1) +
                                " out of range (" + std::to_string(m.lm_uvs.size()) + ")");
            }
        }
        return true;
    }
};

void tokenize(const std::string &s, std::vector<std::string> &out) {
    out.clear();
    size_t i = 0, n = s.size();
    while (i < n) {
        while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\f' || s[i] == '\v')) i++;
        if (i >= n) break;
        size_t j = i;
        while (j < n && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\f' || s[j] == '\v')) j++;
        out.push_back(s.substr(i, j - i));
        i = j;
    }
}

}  // namespace

bool parse_obj(const std::string &name, const std::string &text, Mesh &mesh, std::string &err) {
    mesh = Mesh();
    mesh.path = name;
    if (text.size() > kMaxFileBytes) {
        err = name + ": " + std::to_string(text.size()) + " bytes, more than the " +
              std::to_string(kMaxFileBytes >> 20) + " MiB an OBJ may have";
        return false;
    }
    Reader r(name, mesh, err);
    std::vector<std::string> tok;
    size_t pos = 0, n = text.size();
    uint32_t line_no = 0;
    std::string joined;
    uint32_t first_line = 0;
    while (pos < n) {
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = n;
        std::string l = text.substr(pos, eol - pos);
        pos = eol + 1;
        line_no++;
        if (!l.empty() && l.back() == '\r') l.pop_back();
        if (l.find('\0') != std::string::npos) {
            r.line = line_no;
            return r.fail("NUL byte: not a text OBJ file");
        }
        if (joined.empty()) first_line = line_no;
        if (joined.size() + l.size() > kMaxLineBytes) {
            r.line = first_line;
            return r.fail("line longer than " + std::to_string(kMaxLineBytes) +
                          " bytes (continuations included)");
        }
        if (!l.empty() && l.back() == '\\') {
            l.pop_back();
            joined += l + " ";
            if (pos < n) continue;
        } else {
            joined += l;
        }
        // The builder's second UV set rides in comments (`#lm vl ...`, `#lm fl ...`), which
        // every OBJ reader skips: the only lines that are not comments to this reader.
        size_t lead = joined.find_first_not_of(" \t");
        bool extension = lead != std::string::npos && joined.compare(lead, kExtensionPrefix.size(), kExtensionPrefix) == 0;
        if (extension) joined.erase(0, lead + kExtensionPrefix.size());
        size_t hash = joined.find('#');
        if (hash != std::string::npos) joined.resize(hash);
        r.line = first_line;
        tokenize(joined, tok);
        joined.clear();
        if (tok.empty()) continue;
        if (extension && tok[0] != "vl" && tok[0] != "fl") return r.fail("'#lm' takes vl or fl");
        if (!r.statement(tok)) return false;
    }
    return r.finish();
}

bool read_obj(const std::string &path, Mesh &mesh, std::string &err) {
    // a directory opens as an empty stream on Linux: it would read as a mesh of no faces
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        err = path + ": is a directory, not an OBJ file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = path + ": cannot open (" + std::strerror(errno) + ")";
        return false;
    }
    // at most one byte past the limit is read: a huge file fails without being loaded
    std::string text;
    char buf[65536];
    while (in && text.size() <= kMaxFileBytes) {
        in.read(buf, sizeof buf);
        text.append(buf, size_t(in.gcount()));
    }
    if (in.bad()) {
        err = path + ": read error";
        return false;
    }
    return parse_obj(path, text, mesh, err);
}

bool read_mtl(const std::string &path, std::vector<Material> &out, std::string &err) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = path + ": cannot open";
        return false;
    }
    std::string l;
    std::vector<std::string> t;
    uint32_t line = 0;
    while (std::getline(in, l)) {
        line++;
        size_t hash = l.find('#');
        if (hash != std::string::npos) l.resize(hash);
        tokenize(l, t);
        if (t.empty()) continue;
        if (t[0] == "newmtl" && t.size() >= 2) {
            Material m;
            m.name = t[1];
            for (size_t i = 2; i < t.size(); i++) m.name += " " + t[i];
            out.push_back(m);
        } else if ((t[0] == "Kd" || t[0] == "Ke") && t.size() >= 4 && !out.empty()) {
            double c[3];
            for (int i = 0; i < 3; i++)
                if (!Reader::number(t[i + 1], c[i]) || c[i] < 0) {
                    err = path + ":" + std::to_string(line) + ": bad " + t[0] + " (three numbers >= 0)";
                    return false;
                }
            (t[0] == "Kd" ? out.back().kd : out.back().ke) = Vec3{c[0], c[1], c[2]};
        } else if (t[0] == "map_Kd" && t.size() >= 2 && !out.empty()) {
            out.back().map_kd = t.back();  // options (-s, -o ...) come before the file name
        }
    }
    return true;
}

void read_materials(const Mesh &mesh, std::vector<Material> &out, std::vector<std::string> &warnings) {
    std::filesystem::path dir = std::filesystem::path(mesh.path).parent_path();
    for (const std::string &lib : mesh.mtllibs) {
        std::string err;
        size_t first = out.size();
        std::filesystem::path lp = dir / lib;
        if (!read_mtl(lp.string(), out, err)) {
            warnings.push_back(err + " (its materials reflect white and emit nothing)");
            continue;
        }
        for (size_t i = first; i < out.size(); i++) {
            if (out[i].map_kd.empty()) continue;
            // fixel textures stop at 2048 (FX_MAX_SIZE), as the pass file's do
            if (!read_image((lp.parent_path() / out[i].map_kd).string(), 2048, out[i].tex_w, out[i].tex_h, out[i].tex,
                            err))
                warnings.push_back(err + " (material " + out[i].name + " reflects its Kd alone)");
        }
    }
}

std::string fmt_num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace lm
