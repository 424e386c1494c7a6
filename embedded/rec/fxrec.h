// The host recorder: turns fx_* calls into scene tables (embedded/fxp_scene.h).
// The wrappers in the generated fxrec_wrap.cpp call into this; a host program linked
// with the generated wrap.flags records whatever it renders between begin_scene() and
// end_scene().  Only the outermost call is recorded (the core calling its own public
// functions is not a second call).
#ifndef FXREC_H
#define FXREC_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

extern "C" {
#include "fixel.h"
#include "fxp_api.h"
}

namespace fxrec {

extern int depth;

struct Guard {
    bool nested;
    Guard() : nested(depth++ > 0) {}
    ~Guard() { depth--; }
};

// A call the recording cannot carry (a pointer parameter no rule of gen_api.py covers).
void unsupported(const char *fn, const char *params);

// C initializer text of a field: scalars as numbers, arrays in braces.
template <typename T>
typename std::enable_if<std::is_integral<T>::value || std::is_enum<T>::value>::type
init(std::string &o, const T &v) {
    o += std::to_string(static_cast<long long>(v));
}
template <typename T, size_t N>
void init(std::string &o, const T (&a)[N]) {
    o += '{';
    for (size_t i = 0; i < N; i++) {
        if (i) o += ',';
        init(o, a[i]);
    }
    o += '}';
}

class Call {
public:
    Call(uint32_t op, const char *name);
    void ctx(const fx_context *c);
    void word(uint32_t w);
    void obj(int type, const void *p);
    void target(const fx_buffer *b);
    void array(const void *p, uint32_t size, uint32_t type, int32_t stride, uint32_t count);
    void indices(const void *p, uint32_t type, uint32_t count);
    void bytes(const void *p, uint32_t n);
    void structs(const char *ctype, const void *p, size_t elem, uint32_t count,
                 void (*emit)(std::string &, const void *));
    void end();

private:
    void blob(const std::string &ctype, const std::string &init, uint32_t elems, size_t esize = 0);
    const char *name_;
    bool active_;
};

// Recording control (tools/util/pass2c.cpp).
void begin_scene(const std::string &name);
// Records a checkpoint: the host's pending error (fx_get_error, which clears it on both
// sides alike) and the hash of every buffer attached so far.  Returns the hash.
uint32_t checkpoint(const std::string &pass);
// Ends the scene; keep = false drops it (the host run failed).  Returns its RAM need.
uint32_t end_scene(bool keep);
// Drops every scene whose RAM need exceeds max_ram, and then, in order, every scene that
// would take the tables past max_flash bytes (0: no limit); returns how many.
int drop_over(uint32_t max_ram, uint32_t max_flash);
// Writes every kept scene and the blobs they use as one C file.
bool write_c(const std::string &path, std::string &err);
// One line per kept scene: name, checkpoints, code words, RAM (for the make log).
std::string summary();

}  // namespace fxrec

#endif
