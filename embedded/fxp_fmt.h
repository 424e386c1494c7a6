/* Formatting for firmware without printf: each writes at p and returns the end (no
 * terminating zero).  Used by the scene player, the band firmware and the bench. */
#ifndef FXP_FMT_H
#define FXP_FMT_H

#include <stdint.h>

char *fxp_fmt_hex(char *p, uint32_t v);     /* 8 lower-case hex digits */
char *fxp_fmt_dec(char *p, uint32_t v);
char *fxp_fmt_str(char *p, const char *s);

#endif
