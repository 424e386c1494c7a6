/* Colour fills shared by spans and clears, and the 565 packing tables. */
#include <string.h>
#include "fx_pixel.h"

/* The tables' entries, written out by the preprocessor from fx_to5 / fx_to6's formulas. */
#define FX_BYTES16(F, b) F(b), F(b + 1u), F(b + 2u), F(b + 3u), F(b + 4u), F(b + 5u), \
    F(b + 6u), F(b + 7u), F(b + 8u), F(b + 9u), F(b + 10u), F(b + 11u), F(b + 12u), \
    F(b + 13u), F(b + 14u), F(b + 15u)
#define FX_BYTES256(F) FX_BYTES16(F, 0u), FX_BYTES16(F, 16u), FX_BYTES16(F, 32u), \
    FX_BYTES16(F, 48u), FX_BYTES16(F, 64u), FX_BYTES16(F, 80u), FX_BYTES16(F, 96u), \
    FX_BYTES16(F, 112u), FX_BYTES16(F, 128u), FX_BYTES16(F, 144u), FX_BYTES16(F, 160u), \
    FX_BYTES16(F, 176u), FX_BYTES16(F, 192u), FX_BYTES16(F, 208u), FX_BYTES16(F, 224u), \
    FX_BYTES16(F, 240u)
FX_HIDDEN const uint8_t fx_to5_table[256] = { FX_BYTES256(FX_TO5) };
FX_HIDDEN const uint8_t fx_to6_table[256] = { FX_BYTES256(FX_TO6) };

/* Words stored over the caller's pixel arrays: GCC and Clang are told they may alias
 * them. */
#if defined(__GNUC__)
typedef uint32_t fx_word __attribute__((__may_alias__));
#else
typedef uint32_t fx_word;
#endif

/* n pixels of 2 bytes b from p (2-aligned, as every 16-bit buffer is): words of two
 * pixels where the address allows, 8 pixels an iteration. */
static void fx_fill16(uint8_t *p, int32_t n, const uint8_t b[2])
{
    union { uint8_t b[4]; uint32_t w; } pair;
    fx_word *q;
    if (n > 0 && ((uintptr_t)p & 2u) != 0) {
        p[0] = b[0];
        p[1] = b[1];
        p += 2;
        n--;
    }
    pair.b[0] = pair.b[2] = b[0];
    pair.b[1] = pair.b[3] = b[1];
    q = (fx_word *)(void *)p;
    for (; n >= 8; n -= 8, q += 4) {
        q[0] = pair.w;
        q[1] = pair.w;
        q[2] = pair.w;
        q[3] = pair.w;
    }
    for (; n >= 2; n -= 2)
        *q++ = pair.w;
    if (n > 0) {
        p = (uint8_t *)q;
        p[0] = b[0];
        p[1] = b[1];
    }
}

/* n pixels of 4 bytes b from p (4-aligned, as every 32-bit buffer is). */
static void fx_fill32(uint8_t *p, int32_t n, const uint8_t b[4])
{
    union { uint8_t b[4]; uint32_t w; } px;
    fx_word *q = (fx_word *)(void *)p;
    px.b[0] = b[0];
    px.b[1] = b[1];
    px.b[2] = b[2];
    px.b[3] = b[3];
    for (; n >= 4; n -= 4, q += 4) {
        q[0] = px.w;
        q[1] = px.w;
        q[2] = px.w;
        q[3] = px.w;
    }
    for (; n > 0; n--)
        *q++ = px.w;
}

void fx_pixel_fill_bytes(fx_format f, uint8_t *row, int32_t x, int32_t n, const uint8_t bytes[4])
{
    if (fx_bytes_per_pixel(f) == 2u)
        fx_fill16(row + 2u * (uint32_t)x, n, bytes);
    else
        fx_fill32(row + 4u * (uint32_t)x, n, bytes);
}

void fx_pixel_fill(fx_format f, uint8_t *row, int32_t x, int32_t n, const uint8_t rgba[4])
{
    uint8_t bytes[4];
    fx_pixel_store_masked(f, bytes, 0, rgba, 0xF);
    fx_pixel_fill_bytes(f, row, x, n, bytes);
}
