/* fxp_fmt.h */
#include "fxp_fmt.h"

char *fxp_fmt_hex(char *p, uint32_t v)
{
    int i;
    for (i = 7; i >= 0; i--)
        *p++ = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
    return p;
}

char *fxp_fmt_dec(char *p, uint32_t v)
{
    char t[10];
    int n = 0;
    do {
        t[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v);
    while (n)
        *p++ = t[--n];
    return p;
}

char *fxp_fmt_str(char *p, const char *s)
{
    while (*s)
        *p++ = *s++;
    return p;
}
