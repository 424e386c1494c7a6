// The interface both renderers (fixel and OSMesa) offer the host tools.
#ifndef FIXEL_TOOLS_RENDER_H
#define FIXEL_TOOLS_RENDER_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "passfile.h"

// Called at the end of every pass with its image: 8-bit RGBA, top row first, already
// in the form the comparison sees (565 quantized, alpha 255 where the format has none).
using SnapFn = std::function<bool(const pf::Pass &pass, const std::vector<uint8_t> &rgba,
                                  std::string &err)>;

// A renderer column of commands.def (`call(fn)`, `own` or `none`) expanded for Op `op`:
// PF_COLUMN(P, column, op) gives P##call(fn)(op), P##own(op) or P##none(op).  A P##call
// macro ends in PF_SKIP, which takes the trailing (op).
#define PF_PASTE(prefix, column) prefix##column
#define PF_COLUMN(prefix, column, op) PF_PASTE(prefix, column)(op)
#define PF_SKIP(op)

namespace pf {

// The checks and calls of a `call(fn)` column: fn gets one argument per parameter,
// a[k] converted by Conv (which reads Arg::type), after the context when it takes one.
// A command with fewer arguments than fn takes fails (a commands.def row whose args
// disagree with its call) instead of reading past them.
template <typename... P>
bool has_arguments(const Command &c, std::string &err) {
    if (c.a.size() >= sizeof...(P)) return true;
    err = std::string("commands.def: '") + c.name + "' has " + std::to_string(c.a.size()) +
          " arguments, its call takes " + std::to_string(sizeof...(P));
    return false;
}

template <typename Conv, typename... P, size_t... I>
void call_converted(void (*fn)(P...), const std::vector<Arg> &a, std::index_sequence<I...>) {
    fn(Conv{a[I]}...);
}

template <typename Conv, typename Ctx, typename... P, size_t... I>
void call_converted(void (*fn)(Ctx *, P...), Ctx *ctx, const std::vector<Arg> &a,
                    std::index_sequence<I...>) {
    fn(ctx, Conv{a[I]}...);
}

template <typename Conv, typename... P>
bool call_command(void (*fn)(P...), const Command &c, std::string &err) {
    if (!has_arguments<P...>(c, err)) return false;
    call_converted<Conv>(fn, c.a, std::index_sequence_for<P...>{});
    return true;
}

template <typename Conv, typename Ctx, typename... P>
bool call_command(void (*fn)(Ctx *, P...), Ctx *ctx, const Command &c, std::string &err) {
    if (!has_arguments<P...>(c, err)) return false;
    call_converted<Conv>(fn, ctx, c.a, std::index_sequence_for<P...>{});
    return true;
}

}  // namespace pf

#endif
