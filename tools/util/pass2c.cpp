// pass2c: renders pass files with fixel on the host, exactly as fixel-sim does (the same
// FixelRenderer), while the recorder (embedded/rec) captures every fx_* call; writes the
// recordings as C scene tables the firmware replays from flash (docs/embedded.md).
//   pass2c [--builtin] [--max-ram BYTES] [--max-flash BYTES] [-v] -o OUT.c FILE.pass...
// --builtin first records the scenes of embedded/rec/builtin_scenes.cpp (textures, fog:
// calls the pass-file format has no command for yet).
// A file whose host run fails is left out with a message (conformance reports it);
// --max-ram leaves out scenes whose buffers need more RAM than a small board has,
// --max-flash the scenes (in file order) past the flash it can give the tables.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fxrec.h"
#include "passfile.h"
#include "render_fixel.h"

void fxrec_builtin_scenes();

static int usage() {
    std::fprintf(stderr, "usage: pass2c [--builtin] [--max-ram BYTES] [--max-flash BYTES] [-v] -o OUT.c FILE.pass...\n");
    return 2;
}

static std::string scene_name(const std::string &path) {
    size_t s = path.find_last_of('/');
    std::string b = s == std::string::npos ? path : path.substr(s + 1);
    size_t d = b.rfind(".pass");
    return d == std::string::npos ? b : b.substr(0, d);
}

int main(int argc, char **argv) {
    std::string out;
    std::vector<std::string> files;
    unsigned long max_ram = 0, max_flash = 0;
    bool verbose = false, builtin = false;
    for (int k = 1; k < argc; k++) {
        std::string a = argv[k];
        if (a == "-o" && k + 1 < argc) out = argv[++k];
        else if (a == "--max-ram" && k + 1 < argc) max_ram = std::strtoul(argv[++k], nullptr, 0);
        else if (a == "--max-flash" && k + 1 < argc) max_flash = std::strtoul(argv[++k], nullptr, 0);
        else if (a == "-v") verbose = true;
        else if (a == "--builtin") builtin = true;
        else if (!a.empty() && a[0] != '-') files.push_back(a);
        else return usage();
    }
    if (out.empty() || (files.empty() && !builtin)) return usage();
    if (builtin) fxrec_builtin_scenes();
    int left_out = 0;
    for (const std::string &path : files) {
        pf::File f;
        std::string err;
        if (!pf::parse_file(path, f, err)) {
            std::fprintf(stderr, "pass2c: left out %s: %s\n", path.c_str(), err.c_str());
            left_out++;
            continue;
        }
        fxrec::begin_scene(scene_name(path));
        bool ok;
        {
            FixelRenderer r(f);
            SnapFn snap = [&](const pf::Pass &p, const std::vector<uint8_t> &, std::string &) {
                uint32_t h = fxrec::checkpoint(p.name);
                if (verbose) std::printf("%s %s %08x\n", scene_name(path).c_str(), p.name.c_str(), h);
                return true;
            };
            ok = r.setup(err) && r.run(&snap, err);
        }
        fxrec::end_scene(ok);
        if (!ok) {
            std::fprintf(stderr, "pass2c: left out %s: %s\n", path.c_str(), err.c_str());
            left_out++;
        }
    }
    int dropped = fxrec::drop_over(static_cast<uint32_t>(max_ram), static_cast<uint32_t>(max_flash));
    std::string err;
    if (!fxrec::write_c(out, err)) {
        std::fprintf(stderr, "pass2c: %s\n", err.c_str());
        return 1;
    }
    std::printf("pass2c: %s: %zu files, %d left out (host run failed), %d over the RAM (%lu) or "
                "flash (%lu) limit\n%s",
                out.c_str(), files.size(), left_out, dropped, max_ram, max_flash,
                fxrec::summary().c_str());
    return 0;
}
