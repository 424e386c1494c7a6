/* The conformance firmware: replays every scene of the linked table from flash,
 * prints one line per checkpoint through semihosting, and measures the stack it used
 * (painted before the run, scanned after) beside the static bound. */
#include <stdint.h>
#include "player.h"
#include "semihost.h"

#ifndef FW_ARENA
#define FW_ARENA 65536
#endif
#ifndef FW_MACHINE
#define FW_MACHINE "?"
#endif

extern uint32_t _stack_bottom;
static fx_context ctx;
/* FW_ARENA_SECTION: where a large arena lives (the mps2 images: ".psram", their 16 MB
 * RAM outside the 4 MB data SSRAM: embedded/fw/mps2.ld, mps2-an500.ld); default: .bss
 * with the rest. */
#ifdef FW_ARENA_SECTION
__attribute__((section(FW_ARENA_SECTION)))
#endif
static uint32_t arena[FW_ARENA / 4];

static void say(const char *what, uint32_t v)
{
    char b[80], *p = b;
    p = fxp_fmt_str(p, "# ");
    p = fxp_fmt_str(p, what);
    p = fxp_fmt_dec(p, v);
    *p++ = '\n';
    *p = 0;
    sh_puts(b);
}

int main(void)
{
    fxp_result r;
    volatile uint32_t *s;
    uint32_t *sp = (uint32_t *)__builtin_frame_address(0);
    for (s = &_stack_bottom; s < sp - 64; s++)
        *s = 0xA5A5A5A5u;
    sh_puts("# fixel scene player on " FW_MACHINE "\n");
    say("context bytes ", (uint32_t)sizeof ctx);
    say("arena bytes ", (uint32_t)sizeof arena);
    fxp_run_set(&fxp_set, &ctx, arena, sizeof arena, sh_puts, &r);
    for (s = &_stack_bottom; *s == 0xA5A5A5A5u; s++) {
    }
    say("stack used by the run, bytes (player + core, measured) ", (uint32_t)((uintptr_t)sp - (uintptr_t)s));
    if (s == &_stack_bottom) {
        sh_puts("fxp STACK OVERFLOW: the run reached the bottom of the stack\n");
        return 1;
    }
    return r.failed || r.scenes == 0 ? 1 : 0;
}
