// fixel-bench: fill rate of fixel and of OSMesa on the same pass files.
//
//   fixel-bench [-n FRAMES] [--sizes 320x240:rgb565,640x480:rgba8888] [--budget SECONDS] [--bands H]
//               [--fixel-only] [--csv FILE] FILE.pass...
//
// A frame is one execution of the whole command list of a file (every pass, no PNGs);
// OSMesa frames end with glFinish.  Each renderer gets two warm-up frames, then runs
// up to FRAMES frames (at least 3, and fewer when --budget seconds are used up); the
// median frame time counts.  Mpixel/s = width * height * layers / median time, where
// layers is the file's `layers` value (the full-frame layers its geometry covers; the
// number of passes when absent).  The three OSMesa configurations run in separate
// processes (the driver is chosen by the environment when the library loads):
// llvmpipe with LP_NUM_THREADS=1, llvmpipe with its default thread count, softpipe.
// The last column is fixel / llvmpipe-1-thread.  Never fails on speed.
//
// --sizes overrides the size written in the files (bench files draw in normalized device
// coordinates so that they fit any size), and with :FORMAT (rgb565 rgb565be rgba8888
// xrgb8888) fixel's colour format; OSMesa always renders RGBA8888.
//
// --bands H adds fixel in band mode (docs/bands.md: every frame recorded and replayed in
// bands of H rows) and its time relative to full-frame mode.  --fixel-only leaves OSMesa
// out (the gallery scenes: band against full frame).  --csv also writes the table as CSV.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "passfile.h"
#include "render_fixel.h"
#include "render_gl.h"

namespace {

struct Timing {
    bool ok = false;
    double median_ms = 0;
    int frames = 0;
    std::string err;
};

double now_ms() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

template <typename Frame>
Timing time_frames(int frames, double budget_ms, Frame frame) {
    Timing t;
    std::string err;
    for (int k = 0; k < 2; k++)
        if (!frame(err)) {
            t.err = err;
            return t;
        }
    std::vector<double> ms;
    double start = now_ms();
    while (static_cast<int>(ms.size()) < frames) {
        double t0 = now_ms();
        if (!frame(err)) {
            t.err = err;
            return t;
        }
        ms.push_back(now_ms() - t0);
        if (ms.size() >= 3 && now_ms() - start > budget_ms) break;
    }
    std::sort(ms.begin(), ms.end());
    size_t n = ms.size();
    t.median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    t.frames = static_cast<int>(n);
    t.ok = true;
    return t;
}

// A --sizes entry: WxH, optionally :FORMAT (the colour buffer's); 0x0 = the file's own.
struct Size {
    int w = 0, h = 0;
    pf::Sym format = pf::Sym::None;
    std::string text;   // as given
};

const std::pair<const char *, pf::Sym> kColorFormats[] = {
    {"rgb565", pf::Sym::Rgb565}, {"rgb565be", pf::Sym::Rgb565be},
    {"rgba8888", pf::Sym::Rgba8888}, {"xrgb8888", pf::Sym::Xrgb8888}};

const char *color_format_name(pf::Sym s) {
    for (const auto &c : kColorFormats)
        if (c.second == s) return c.first;
    return "?";
}

bool load(const std::string &path, const Size &sz, pf::File &f, std::string &err) {
    if (!pf::parse_file(path, f, err)) return false;
    if (sz.w > 0) {
        f.width = sz.w;
        f.height = sz.h;
    }
    if (sz.format != pf::Sym::None) f.color_format = sz.format;
    return true;
}

// Child: time OSMesa in this process and print "ok <median_ms> <frames> <renderer>".
int child(const std::string &path, const Size &sz, int frames, double budget_ms) {
    pf::File f;
    std::string err;
    if (!load(path, sz, f, err)) {
        std::printf("error %s\n", err.c_str());
        return 1;
    }
    GLRenderer r(f);
    if (!r.setup(false, err)) {
        std::printf("error %s\n", err.c_str());
        return 1;
    }
    Timing t = time_frames(frames, budget_ms, [&](std::string &e) {
        bool ok = r.run(nullptr, e);
        r.finish();
        return ok;
    });
    if (!t.ok) {
        std::printf("error %s\n", t.err.c_str());
        return 1;
    }
    std::printf("ok %.6f %d %s\n", t.median_ms, t.frames, r.renderer().c_str());
    return 0;
}

struct Config {
    const char *label;
    const char *driver;
    const char *threads;   // nullptr: unset LP_NUM_THREADS
};

const Config kConfigs[] = {
    {"llvmpipe-1", "llvmpipe", "1"},
    {"llvmpipe-N", "llvmpipe", nullptr},
    {"softpipe", "softpipe", nullptr},
};

Timing spawn(const char *self, const Config &c, const std::string &path, const Size &sz, int frames,
             double budget_s) {
    Timing t;
    int fd[2];
    if (pipe(fd) != 0) {
        t.err = "pipe failed";
        return t;
    }
    pid_t pid = fork();
    if (pid < 0) {
        t.err = "fork failed";
        return t;
    }
    if (pid == 0) {
        dup2(fd[1], 1);
        close(fd[0]);
        close(fd[1]);
        setenv("GALLIUM_DRIVER", c.driver, 1);
        if (c.threads)
            setenv("LP_NUM_THREADS", c.threads, 1);
        else
            unsetenv("LP_NUM_THREADS");
        std::string size = sz.text.empty() ? "0x0" : sz.text;
        std::string n = std::to_string(frames), b = std::to_string(budget_s);
        execl(self, self, "--child", path.c_str(), "--size", size.c_str(), "-n", n.c_str(),
              "--budget", b.c_str(), static_cast<char *>(nullptr));
        _exit(127);
    }
    close(fd[1]);
    std::string out;
    char buf[512];
    ssize_t got;
    while ((got = read(fd[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(got));
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (out.compare(0, 3, "ok ") == 0) {
        t.ok = std::sscanf(out.c_str() + 3, "%lf %d", &t.median_ms, &t.frames) == 2;
        if (!t.ok) t.err = "bad child output";
    } else {
        t.err = out.empty() ? "child failed" : out.substr(0, out.find('\n'));
    }
    return t;
}

bool parse_size(const std::string &s, Size &sz) {
    sz = Size();
    sz.text = s;
    size_t colon = s.find(':');
    if (colon != std::string::npos) {
        for (const auto &c : kColorFormats)
            if (s.substr(colon + 1) == c.first) sz.format = c.second;
        if (sz.format == pf::Sym::None) return false;
    }
    if (s.compare(0, colon, "0x0") == 0) return true;
    return std::sscanf(s.c_str(), "%dx%d", &sz.w, &sz.h) == 2 && sz.w > 0 && sz.h > 0 &&
           sz.w <= 2048 && sz.h <= 2048;
}

int usage() {
    std::fprintf(stderr, "usage: fixel-bench [-n FRAMES] [--sizes WxH,WxH...] [--budget SECONDS] [--bands H]\n"
                         "                   [--fixel-only] [--csv FILE] FILE.pass...\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    int frames = 20;
    double budget_s = 2.0;
    std::vector<Size> sizes;
    std::vector<std::string> files;
    bool is_child = false, fixel_only = false;
    int bands = 0;
    std::string csv_path;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        bool has = k + 1 < argc;
        if (a == "-n" && has) {
            frames = std::max(3, std::atoi(argv[++k]));
        } else if (a == "--budget" && has) {
            budget_s = std::atof(argv[++k]);
        } else if ((a == "--sizes" || a == "--size") && has) {
            std::string list = argv[++k];
            size_t p = 0;
            while (p <= list.size()) {
                size_t q = list.find(',', p);
                if (q == std::string::npos) q = list.size();
                Size sz;
                if (!parse_size(list.substr(p, q - p), sz)) return usage();
                sizes.push_back(sz);
                p = q + 1;
            }
        } else if (a == "--bands" && has) {
            bands = std::atoi(argv[++k]);
            if (bands < 1 || bands > 2048) return usage();
        } else if (a == "--fixel-only") {
            fixel_only = true;
        } else if (a == "--csv" && has) {
            csv_path = argv[++k];
        } else if (a == "--child") {
            is_child = true;
        } else if (!a.empty() && a[0] != '-') {
            files.push_back(a);
        } else {
            return usage();
        }
    }
    if (files.empty()) return usage();
    if (is_child) {
        return child(files[0], sizes.empty() ? Size() : sizes[0], frames, budget_s * 1000.0);
    }
    if (sizes.empty()) sizes.push_back(Size());   // the files' own sizes and formats

    std::printf("fixel-bench: Mpixel/s = width*height*layers / median frame time (%d frames max, "
                "%.1f s budget per renderer)\n", frames, budget_s);
    FILE *csv = nullptr;
    if (!csv_path.empty()) {
        csv = std::fopen(csv_path.c_str(), "w");
        if (!csv) {
            std::fprintf(stderr, "fixel-bench: cannot write %s\n", csv_path.c_str());
            return 1;
        }
        std::fprintf(csv, "file,size,layers,fixel,llvmpipe_1,llvmpipe_n,softpipe,fixel_over_llvmpipe_1,"
                          "fixel_bands,bands_over_full\n");
    }
    char band_head[32];
    std::snprintf(band_head, sizeof band_head, "bands-%d", bands);
    std::printf("%-20s %18s %6s %10s", "file", "size", "layers", "fixel");
    if (!fixel_only)
        std::printf(" %11s %11s %10s %8s", "llvmpipe-1", "llvmpipe-N", "softpipe", "fx/lp-1");
    if (bands) std::printf(" %10s %10s", band_head, "band/full");
    std::printf("\n");
    // The bound of a flat opaque fill: memset of a colour buffer of the same size (the
    // issue's target is fixel's flat pass within 2x of it).
    for (const auto &sz : sizes) {
        if (sz.w == 0) continue;
        size_t bpp = sz.format == pf::Sym::Rgb565 || sz.format == pf::Sym::Rgb565be ? 2 : 4;
        std::vector<uint8_t> buf(static_cast<size_t>(sz.w) * sz.h * bpp);
        volatile uint8_t sink = 0;
        Timing t = time_frames(frames, budget_s * 1000.0, [&](std::string &) {
            for (int k = 0; k < 10; k++) std::memset(buf.data(), 0x40 + k, buf.size());
            sink = sink + buf[buf.size() / 2];
            return true;
        });
        double rate = static_cast<double>(sz.w) * sz.h * 10 / 1e6 / (t.median_ms / 1000.0);
        std::printf("%-20s %18s %6d %10.1f\n", "memset", sz.text.c_str(), 10, rate);
        if (csv) std::fprintf(csv, "memset,%s,10,%.1f,,,,,,\n", sz.text.c_str(), rate);
    }
    for (const std::string &path : files) {
        for (const auto &sz : sizes) {
            pf::File f;
            std::string err;
            if (!load(path, sz, f, err)) {
                std::printf("%s\n", err.c_str());
                continue;
            }
            int layers = f.layers ? f.layers : static_cast<int>(f.passes.size());
            double mpix = static_cast<double>(f.width) * f.height * layers / 1e6;
            auto time_fixel = [&](int band_rows) {
                FixelRenderer fr(f);
                fr.set_bands(std::min(band_rows, f.height), true);
                Timing t;
                std::string e;
                if (fr.setup(e))
                    t = time_frames(frames, budget_s * 1000.0,
                                    [&](std::string &m) { return fr.run(nullptr, m); });
                else
                    t.err = e;
                return t;
            };
            // [0] fixel, [1..3] the OSMesa configurations, [4] fixel in band mode
            Timing t[5];
            t[0] = time_fixel(0);
            for (int c = 0; c < 3 && !fixel_only; c++)
                t[c + 1] = spawn(argv[0], kConfigs[c], path, sz, frames, budget_s);
            if (bands) t[4] = time_fixel(bands);
            auto rate = [&](const Timing &x) {
                char b[32];
                if (x.ok && x.median_ms > 0)
                    std::snprintf(b, sizeof b, "%.1f", mpix / (x.median_ms / 1000.0));
                else
                    std::snprintf(b, sizeof b, "error");
                return std::string(b);
            };
            auto ratio = [](const Timing &num, const Timing &den) {
                char b[32];
                if (num.ok && den.ok && den.median_ms > 0 && num.median_ms > 0)
                    std::snprintf(b, sizeof b, "%.2f", num.median_ms / den.median_ms);
                else
                    std::snprintf(b, sizeof b, "-");
                return std::string(b);
            };
            std::string name = path.substr(path.find_last_of('/') + 1);
            char size[32];
            std::snprintf(size, sizeof size, "%dx%d:%s", f.width, f.height, color_format_name(f.color_format));
            std::printf("%-20s %18s %6d %10s", name.c_str(), size, layers, rate(t[0]).c_str());
            if (!fixel_only)
                std::printf(" %11s %11s %10s %8s", rate(t[1]).c_str(), rate(t[2]).c_str(),
                            rate(t[3]).c_str(), ratio(t[1], t[0]).c_str());
            if (bands) std::printf(" %10s %10s", rate(t[4]).c_str(), ratio(t[4], t[0]).c_str());
            std::printf("\n");
            if (csv)
                std::fprintf(csv, "%s,%s,%d,%s,%s,%s,%s,%s,%s,%s\n", name.c_str(), size, layers,
                             rate(t[0]).c_str(), fixel_only ? "" : rate(t[1]).c_str(),
                             fixel_only ? "" : rate(t[2]).c_str(), fixel_only ? "" : rate(t[3]).c_str(),
                             fixel_only ? "" : ratio(t[1], t[0]).c_str(), bands ? rate(t[4]).c_str() : "",
                             bands ? ratio(t[4], t[0]).c_str() : "");
            const char *labels[5] = {"fixel", "llvmpipe-1", "llvmpipe-N", "softpipe", "fixel bands"};
            for (int k = 0; k < 5; k++) {
                bool used = k == 0 || (k < 4 && !fixel_only) || (k == 4 && bands);
                if (used && !t[k].ok) std::printf("    %s: %s\n", labels[k], t[k].err.c_str());
            }
            std::fflush(stdout);
        }
    }
    if (csv) std::fclose(csv);
    return 0;
}
