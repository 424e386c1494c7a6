// Pass files on a panel (fixel-panel --pass): the file is parsed and rendered by the same
// code as fixel-sim (tools/harness/passfile, tools/harness/render_fixel), and every pass's image is handed
// to fixel-panel's C side, which scales it onto the panel and flushes it.  No OpenImageIO:
// textures come from the pass file itself.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "passfile.h"
#include "render_fixel.h"

extern "C" {
typedef int (*fxp_pass_fn)(void *user, const char *pass, const uint8_t *rgba, int w, int h);
int fxp_pass_play(const char *path, double max_seconds, fxp_pass_fn fn, void *user, char *err,
                  size_t errlen);
}

int fxp_pass_play(const char *path, double max_seconds, fxp_pass_fn fn, void *user, char *err,
                  size_t errlen)
{
    pf::File f;
    std::string e;
    if (!pf::parse_file(path, f, e)) {
        std::snprintf(err, errlen, "%s", e.c_str());
        return -1;
    }
    FixelRenderer r(f);
    r.set_work_limit(max_seconds);
    SnapFn snap = [&](const pf::Pass &p, const std::vector<uint8_t> &rgba, std::string &se) {
        if (fn(user, p.name.c_str(), rgba.data(), f.width, f.height) != 0) {
            se = "pass " + p.name + ": the panel refused it";
            return false;
        }
        return true;
    };
    if (!r.setup(e) || !r.run(&snap, e)) {
        std::snprintf(err, errlen, "%s", e.c_str());
        return -1;
    }
    return 0;
}
