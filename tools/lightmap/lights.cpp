#include "lights.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lm {

namespace {

const int kMaxSamples = 1024;

struct Parser {
    std::string name;
    int line = 0;
    std::string &err;
    explicit Parser(const std::string &n, std::string &e) : name(n), err(e) {}

    bool fail(const std::string &m) {
        err = name + ":" + std::to_string(line) + ": " + m;
        return false;
    }
    static bool num(const std::string &s, double &out) {
        if (s.empty() || s.size() > 64) return false;
        for (char c : s)
            if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'))
                return false;
        char *end = nullptr;
        double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() + s.size() || !std::isfinite(v) || std::fabs(v) > 1e9) return false;
        out = v;
        return true;
    }
    bool nums(const std::string &key, const std::string &s, double *out, int n) {
        size_t start = 0;
        for (int i = 0; i < n; i++) {
            size_t comma = s.find(',', start);
            if ((comma == std::string::npos) != (i == n - 1))
                return fail(key + "= takes " + std::to_string(n) + " comma-separated numbers");
            std::string part = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (!num(part, out[i])) return fail(key + "=: '" + part + "' is not a number");
            start = comma + 1;
        }
        return true;
    }
    bool count(const std::string &key, const std::string &s, int &out, int lo, int hi) {
        double v;
        if (!num(s, v) || v != std::floor(v) || v < lo || v > hi)
            return fail(key + "= takes an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
        out = int(v);
        return true;
    }
    bool nonneg(const std::string &key, double v) {
        if (v < 0) return fail(key + " must not be negative");
        return true;
    }

    bool statement(const std::vector<std::string> &t, Scene &sc) {
        const std::string &k = t[0];
        std::vector<std::string> pos;
        std::vector<std::pair<std::string, std::string>> opt;
        for (size_t i = 1; i < t.size(); i++) {
            size_t eq = t[i].find('=');
            if (eq == std::string::npos) {
                if (!opt.empty()) return fail("positional argument '" + t[i] + "' after options");
                pos.push_back(t[i]);
            } else {
                std::string key = t[i].substr(0, eq);
                for (auto &o : opt)
                    if (o.first == key) return fail("option " + key + "= given twice");
                opt.push_back({key, t[i].substr(eq + 1)});
            }
        }
        auto positional = [&](double *v, size_t n, const char *usage) {
            if (pos.size() != n) return fail(std::string("usage: ") + usage);
            for (size_t i = 0; i < n; i++)
                if (!num(pos[i], v[i])) return fail("'" + pos[i] + "' is not a number");
            return true;
        };
        if (k == "ambient") {
            double c[3];
            if (!positional(c, 3, "ambient R G B [occlusion=DIST] [samples=N]")) return false;
            for (double x : c)
                if (!nonneg("ambient colour", x)) return false;
            sc.ambient = Vec3{c[0], c[1], c[2]};
            for (auto &o : opt) {
                if (o.first == "occlusion") {
                    if (!nums(o.first, o.second, &sc.ao_distance, 1) || !nonneg("occlusion", sc.ao_distance))
                        return false;
                } else if (o.first == "samples") {
                    if (!count(o.first, o.second, sc.ao_samples, 1, kMaxSamples)) return false;
                } else {
                    return fail("ambient: unknown option " + o.first + "= (occlusion, samples)");
                }
            }
            return true;
        }
        if (k == "emissive") {
            if (!pos.empty()) return fail("usage: emissive [intensity=I] [samples=N]");
            for (auto &o : opt) {
                if (o.first == "intensity") {
                    if (!nums(o.first, o.second, &sc.emissive_intensity, 1) ||
                        !nonneg("intensity", sc.emissive_intensity))
                        return false;
                } else if (o.first == "samples") {
                    if (!count(o.first, o.second, sc.emissive_samples, 1, kMaxSamples)) return false;
                } else {
                    return fail("emissive: unknown option " + o.first + "= (intensity, samples)");
                }
            }
            return true;
        }
        if (k == "point" || k == "spot" || k == "directional") {
            Light L;
            L.line = line;
            double p[6];
            // point and spot share their options; a spot adds its direction and cone
            bool point = k != "directional", spot = k == "spot";
            if (!positional(p, spot ? 6 : 3,
                            spot ? "spot X Y Z DX DY DZ [cutoff=DEG] [exponent=E] [color=R,G,B] [intensity=I] "
                                   "[attenuation=C,L,Q] [radius=R] [samples=N] [range=D]"
                            : point ? "point X Y Z [color=R,G,B] [intensity=I] [attenuation=C,L,Q] "
                                      "[radius=R] [samples=N] [range=D]"
                                    : "directional DX DY DZ [color=R,G,B] [intensity=I] [angle=DEG] "
                                      "[samples=N]"))
                return false;
            L.kind = spot ? Light::Spot : point ? Light::Point : Light::Directional;
            if (point) {
                L.position = Vec3{p[0], p[1], p[2]};
                if (spot) {
                    Vec3 d{p[3], p[4], p[5]};
                    if (length(d) < 1e-12) return fail("spot: the direction is zero");
                    L.direction = normalize(d);
                    L.cutoff = 45;
                }
            } else {
                Vec3 d{p[0], p[1], p[2]};
                if (length(d) < 1e-12) return fail("directional: the direction is zero");
                L.direction = normalize(d);
            }
            for (auto &o : opt) {
                const std::string &key = o.first;
                if (key == "color" || key == "colour") {
                    double c[3];
                    if (!nums(key, o.second, c, 3)) return false;
                    for (double x : c)
                        if (!nonneg("color", x)) return false;
                    L.color = Vec3{c[0], c[1], c[2]};
                } else if (key == "intensity") {
                    if (!nums(key, o.second, &L.intensity, 1) || !nonneg("intensity", L.intensity)) return false;
                } else if (key == "samples") {
                    if (!count(key, o.second, L.samples, 1, kMaxSamples)) return false;
                } else if (point && key == "attenuation") {
                    double a[3];
                    if (!nums(key, o.second, a, 3)) return false;
                    for (double x : a)
                        if (!nonneg("attenuation", x)) return false;
                    if (a[0] + a[1] + a[2] <= 0) return fail("attenuation: all three are zero");
                    L.att_c = a[0], L.att_l = a[1], L.att_q = a[2];
                } else if (point && key == "radius") {
                    if (!nums(key, o.second, &L.radius, 1) || !nonneg("radius", L.radius)) return false;
                } else if (point && key == "range") {
                    if (!nums(key, o.second, &L.range, 1) || !nonneg("range", L.range)) return false;
                } else if (spot && key == "cutoff") {
                    // GL's range: 0..90 degrees (180, no cone, is a point light)
                    if (!nums(key, o.second, &L.cutoff, 1)) return false;
                    if (L.cutoff < 0 || L.cutoff > 90) return fail("cutoff= takes 0..90 degrees");
                } else if (spot && key == "exponent") {
                    if (!nums(key, o.second, &L.exponent, 1)) return false;
                    if (L.exponent < 0 || L.exponent > 128) return fail("exponent= takes 0..128");
                } else if (!point && key == "angle") {
                    if (!nums(key, o.second, &L.angle, 1)) return false;
                    if (L.angle < 0 || L.angle >= 90) return fail("angle= takes 0 <= degrees < 90");
                } else {
                    return fail(k + ": unknown option " + key + "=" +
                                (spot    ? " (cutoff, exponent, color, intensity, attenuation, radius, samples, range)"
                                 : point ? " (color, intensity, attenuation, radius, samples, range)"
                                         : " (color, intensity, angle, samples)"));
                }
            }
            if (point && L.att_c == 0 && L.att_l == 0 && L.att_q == 0)
                return fail("attenuation: all three are zero");
            sc.lights.push_back(L);
            return true;
        }
        if (k == "fog") {
            if (!pos.empty()) return fail("usage: fog height=Y0,Y1 [density=D] [color=R,G,B]");
            Fog f;
            f.enabled = true;
            bool have_height = false;
            for (auto &o : opt) {
                if (o.first == "height") {
                    double h[2];
                    if (!nums(o.first, o.second, h, 2)) return false;
                    if (!(h[1] > h[0])) return fail("fog height=Y0,Y1 needs Y1 > Y0");
                    f.y0 = h[0], f.y1 = h[1];
                    have_height = true;
                } else if (o.first == "density") {
                    if (!nums(o.first, o.second, &f.density, 1)) return false;
                    if (f.density < 0 || f.density > 1) return fail("fog density= takes 0..1");
                } else if (o.first == "color" || o.first == "colour") {
                    double c[3];
                    if (!nums(o.first, o.second, c, 3)) return false;
                    for (double x : c)
                        if (x < 0 || x > 1) return fail("fog color= takes 0..1 each");
                    f.color = Vec3{c[0], c[1], c[2]};
                } else {
                    return fail("fog: unknown option " + o.first + "= (height, density, color)");
                }
            }
            if (!have_height) return fail("fog needs height=Y0,Y1");
            sc.fog = f;
            return true;
        }
        return fail("unknown statement '" + k + "' (ambient, point, spot, directional, emissive, fog)");
    }
};

}  // namespace

bool parse_lights(const std::string &name, const std::string &text, Scene &scene, std::string &err) {
    // bounded by bytes (issue 17, T2): a lights file is a few lines
    const size_t kMaxFileBytes = size_t(16) << 20, kMaxLineBytes = size_t(64) << 10;
    scene = Scene();
    Parser p(name, err);
    if (text.size() > kMaxFileBytes) {
        err = name + ": " + std::to_string(text.size()) + " bytes, more than the " +
              std::to_string(kMaxFileBytes >> 20) + " MiB a lights file may have";
        return false;
    }
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) {
        p.line++;
        if (l.size() > kMaxLineBytes)
            return p.fail("line longer than " + std::to_string(kMaxLineBytes) + " bytes");
        if (l.find('\0') != std::string::npos) return p.fail("NUL byte: not a text file");
        size_t hash = l.find('#');
        if (hash != std::string::npos) l.resize(hash);
        std::vector<std::string> t;
        std::istringstream ls(l);
        std::string w;
        while (ls >> w) t.push_back(w);
        if (t.empty()) continue;
        if (!p.statement(t, scene)) return false;
    }
    return true;
}

bool read_lights(const std::string &path, Scene &scene, std::string &err) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        err = path + ": is a directory, not a lights file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        err = path + ": cannot open (" + std::strerror(errno) + ")";
        return false;
    }
    std::string text;
    char buf[65536];
    while (in && text.size() <= (size_t(16) << 20)) {
        in.read(buf, sizeof buf);
        text.append(buf, size_t(in.gcount()));
    }
    if (in.bad()) {
        err = path + ": read error";
        return false;
    }
    return parse_lights(path, text, scene, err);
}

}  // namespace lm
