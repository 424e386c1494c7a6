/* Colour formats: packing 8-bit RGBA into each format's bytes and back.
 * Byte order is fixed per format (fixel.h), so every access is byte-wise and the
 * result is the same on any endianness. */
#ifndef FX_PIXEL_H
#define FX_PIXEL_H

#include "fx_internal.h"

/* round(v * 31 / 255) and round(v * 63 / 255) for v in 0..255, without a division
 * (checked for every v by tests/unit/test_pixel.c); as macros too, for the tables'
 * initialisers (pixel.c). */
#define FX_TO5(v) (((v) * 249u + 1014u) >> 11)
#define FX_TO6(v) (((v) * 253u + 505u) >> 10)
static FX_ALWAYS_INLINE uint32_t fx_to5(uint32_t v) { return FX_TO5(v); }
static FX_ALWAYS_INLINE uint32_t fx_to6(uint32_t v) { return FX_TO6(v); }
/* 4-, 5- and 6-bit channels back to 8 bits by bit replication, as GL expands a 565
 * buffer on read and a 565, 5551 or 4444 texel on sampling. */
static FX_ALWAYS_INLINE uint8_t fx_expand4(uint32_t v) { return (uint8_t)(v * 17u); }
static FX_ALWAYS_INLINE uint8_t fx_expand5(uint32_t v) { return (uint8_t)((v << 3) | (v >> 2)); }
static FX_ALWAYS_INLINE uint8_t fx_expand6(uint32_t v) { return (uint8_t)((v << 2) | (v >> 4)); }

/* An RGB565 value (R in the top bits) as 8-bit RGBA, alpha 1; forced inline, as the fast
 * spans' blending reads every destination pixel through it. */
static FX_ALWAYS_INLINE void fx_unpack565(uint32_t v, uint8_t out[4])
{
    out[0] = fx_expand5(v >> 11);
    out[1] = fx_expand6((v >> 5) & 63u);
    out[2] = fx_expand5(v & 31u);
    out[3] = 255;
}

/* fx_to5 and fx_to6 of every byte (pixel.c; test_pixel.c checks every entry): one load
 * where the arithmetic takes four instructions.  Hidden: position-independent builds
 * (armhf, aarch64 Linux) reach them PC-relative, not through a global offset table. */
#if defined(__GNUC__) && !defined(_WIN32)
#define FX_HIDDEN __attribute__((__visibility__("hidden")))
#else
#define FX_HIDDEN
#endif
extern FX_HIDDEN const uint8_t fx_to5_table[256], fx_to6_table[256];

static FX_ALWAYS_INLINE uint32_t fx_pack565(const uint8_t rgba[4])
{
    return (uint32_t)fx_to5_table[rgba[0]] << 11 | (uint32_t)fx_to6_table[rgba[1]] << 5 |
           fx_to5_table[rgba[2]];
}

/* An 8.16 colour's channels rounded to 8 bits (span.c, span_stencil.c). */
static FX_ALWAYS_INLINE void fx_rgba8_of(const int32_t c[4], uint8_t out[4])
{
    out[0] = (uint8_t)((uint32_t)(c[0] + 0x8000) >> 16);
    out[1] = (uint8_t)((uint32_t)(c[1] + 0x8000) >> 16);
    out[2] = (uint8_t)((uint32_t)(c[2] + 0x8000) >> 16);
    out[3] = (uint8_t)((uint32_t)(c[3] + 0x8000) >> 16);
}

/* The 565 pixel of an 8.16 colour c in [0, FX_C_MAX]: fx_pack565 of its rounded bytes
 * (fx_rgba8_of), straight from the accumulators; the mask keeps any c in the tables. */
static FX_ALWAYS_INLINE uint32_t fx_pack565_c(const int32_t c[3])
{
    return (uint32_t)fx_to5_table[((uint32_t)c[0] + 0x8000u) >> 16 & 0xFFu] << 11 |
           (uint32_t)fx_to6_table[((uint32_t)c[1] + 0x8000u) >> 16 & 0xFFu] << 5 |
           fx_to5_table[((uint32_t)c[2] + 0x8000u) >> 16 & 0xFFu];
}

static FX_ALWAYS_INLINE uint32_t fx_bytes_per_pixel(fx_format f)
{
    return (f == FX_RGB565 || f == FX_RGB565_BE) ? 2u : 4u;
}

/* The 565 format whose byte order is this machine's: a whole pixel of it, or of the
 * other one byte-swapped, is one 16-bit access (the buffers are 2-aligned, fixel.h).
 * Elsewhere (byte order unknown) pixels are accessed byte by byte: the same bytes. */
#if defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && defined(__GNUC__)
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define FX_NATIVE_565 FX_RGB565
#elif __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define FX_NATIVE_565 FX_RGB565_BE
#endif
#endif
#ifdef FX_NATIVE_565
typedef uint16_t fx_half __attribute__((__may_alias__));

/* The swap as GCC's builtin: one REV16 on ARMv6-M and later, where the shifts and masks
 * written out cost three instructions. */
static FX_ALWAYS_INLINE uint32_t fx_native565(fx_format f, uint32_t v)
{
    return f == FX_NATIVE_565 ? v : __builtin_bswap16((uint16_t)v);
}
#endif

/* A 565 pixel's value stored to / loaded from p in format f's byte order. */
static FX_ALWAYS_INLINE void fx_store565(fx_format f, uint8_t *p, uint32_t v)
{
#ifdef FX_NATIVE_565
    *(fx_half *)(void *)p = (uint16_t)fx_native565(f, v);
#else
    uint32_t lo = f == FX_RGB565 ? 0u : 1u;
    p[lo] = (uint8_t)v;
    p[lo ^ 1u] = (uint8_t)(v >> 8);
#endif
}

static FX_ALWAYS_INLINE uint32_t fx_load565(fx_format f, const uint8_t *p)
{
#ifdef FX_NATIVE_565
    return fx_native565(f, *(const fx_half *)(const void *)p);
#else
    uint32_t lo = f == FX_RGB565 ? 0u : 1u;
    return (uint32_t)p[lo] | (uint32_t)p[lo ^ 1u] << 8;
#endif
}

/* Stores rgba at pixel x of a row, every channel; forced inline, for the fast spans
 * (the -Os builds would call it otherwise).  Formats without alpha ignore A; XRGB8888's
 * X byte is written 0xFF. */
static FX_ALWAYS_INLINE void fx_pixel_store(fx_format f, uint8_t *row, int32_t x,
                                            const uint8_t rgba[4])
{
    uint8_t *p = row + (uint32_t)x * fx_bytes_per_pixel(f);
    switch (f) {
    case FX_RGBA8888:
        p[0] = rgba[0]; p[1] = rgba[1]; p[2] = rgba[2]; p[3] = rgba[3];
        break;
    case FX_XRGB8888:
        p[2] = rgba[0]; p[1] = rgba[1]; p[0] = rgba[2]; p[3] = 0xFF;
        break;
    default:
        fx_store565(f, p, fx_pack565(rgba));
        break;
    }
}

/* Stores rgba at pixel x of a row, channel by channel under mask (bit 0 R .. bit 3 A),
 * as fx_pixel_store does for a full mask. */
static inline void fx_pixel_store_masked(fx_format f, uint8_t *row, int32_t x,
                                         const uint8_t rgba[4], uint8_t mask)
{
    uint8_t *p = row + (uint32_t)x * fx_bytes_per_pixel(f);
    switch (f) {
    case FX_RGBA8888:
        if (mask & 1) p[0] = rgba[0];
        if (mask & 2) p[1] = rgba[1];
        if (mask & 4) p[2] = rgba[2];
        if (mask & 8) p[3] = rgba[3];
        break;
    case FX_XRGB8888:
        if (mask & 1) p[2] = rgba[0];
        if (mask & 2) p[1] = rgba[1];
        if (mask & 4) p[0] = rgba[2];
        p[3] = 0xFF;
        break;
    default: {
        uint32_t lo = f == FX_RGB565 ? 0u : 1u, old;
        if (mask == 0xF) {
            fx_pixel_store(f, row, x, rgba);
            break;
        }
        old = (uint32_t)p[lo] | (uint32_t)p[lo ^ 1u] << 8;
        uint32_t keep = (mask & 1 ? 0u : 0xF800u) | (mask & 2 ? 0u : 0x07E0u) |
                        (mask & 4 ? 0u : 0x001Fu);
        uint32_t v = (old & keep) | (fx_pack565(rgba) & ~keep);
        p[lo] = (uint8_t)v;
        p[lo ^ 1u] = (uint8_t)(v >> 8);
        break;
    }
    }
}

/* Reads pixel x of a row as 8-bit RGBA; alpha is 255 on formats without it. */
static FX_ALWAYS_INLINE void fx_pixel_load(fx_format f, const uint8_t *row, int32_t x, uint8_t rgba[4])
{
    const uint8_t *p = row + (uint32_t)x * fx_bytes_per_pixel(f);
    switch (f) {
    case FX_RGBA8888:
        rgba[0] = p[0]; rgba[1] = p[1]; rgba[2] = p[2]; rgba[3] = p[3];
        break;
    case FX_XRGB8888:
        rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = 255;
        break;
    default:
        fx_unpack565(fx_load565(f, p), rgba);
        break;
    }
}

/* Writes n pixels of one colour from x on, in aligned words (the buffers' alignment,
 * fixel.h); fx_pixel_fill_bytes takes the pixel as the format's bytes. */
void fx_pixel_fill(fx_format f, uint8_t *row, int32_t x, int32_t n, const uint8_t rgba[4]);
void fx_pixel_fill_bytes(fx_format f, uint8_t *row, int32_t x, int32_t n, const uint8_t bytes[4]);

#endif
