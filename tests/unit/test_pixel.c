/* 565 conversions (src/fx_pixel.h), exhaustively: the multiply-shift forms of
 * round(v * 31 / 255) and round(v * 63 / 255) for every 8-bit v, the tables holding
 * them, the packing straight from 8.16 accumulators for every colour a span holds, and
 * the 8-bit expansion by bit replication packing back to the same 5 and 6 bits for
 * every value, which the textured spans' 565 copy (src/span_tex.c, fx_span_copy565)
 * relies on. */
#include "fx_pixel.h"
#include "../check.h"

static uint32_t round_div(uint32_t n, uint32_t d)
{
    return (2u * n + d) / (2u * d);   /* halves up: v * 31 / 255 is never exactly .5 */
}

static void test_to5_to6(void)
{
    uint32_t v, bad5 = 0, bad6 = 0;
    for (v = 0; v < 256u; v++) {
        if (fx_to5(v) != round_div(v * 31u, 255u)) bad5++;
        if (fx_to6(v) != round_div(v * 63u, 255u)) bad6++;
    }
    CHECK_EQ(bad5, 0);
    CHECK_EQ(bad6, 0);
}

/* the tables are the formulas, entry by entry */
static void test_tables(void)
{
    uint32_t v, bad = 0;
    for (v = 0; v < 256u; v++)
        if (fx_to5_table[v] != round_div(v * 31u, 255u) ||
            fx_to6_table[v] != round_div(v * 63u, 255u))
            bad++;
    CHECK_EQ(bad, 0);
}

/* every 8.16 colour a span can hold, packed straight from the accumulators: the pixel
 * of its rounded bytes */
static void test_pack_from_accumulators(void)
{
    uint32_t c, bad = 0;
    for (c = 0; c <= (uint32_t)FX_C_MAX; c++) {
        int32_t acc[3];
        uint8_t rgba[4];
        acc[0] = acc[1] = acc[2] = (int32_t)c;
        rgba[0] = rgba[1] = rgba[2] = (uint8_t)((c + 0x8000u) >> 16);
        rgba[3] = 255;
        if (fx_pack565_c(acc) != (fx_to5(rgba[0]) << 11 | fx_to6(rgba[1]) << 5 | fx_to5(rgba[2])) ||
            fx_pack565(rgba) != fx_pack565_c(acc))
            bad++;
    }
    CHECK_EQ(bad, 0);
}

static void test_expand_packs_back(void)
{
    uint32_t v, bad = 0;
    for (v = 0; v < 32u; v++)
        if (fx_to5(fx_expand5(v)) != v) bad++;
    for (v = 0; v < 64u; v++)
        if (fx_to6(fx_expand6(v)) != v) bad++;
    CHECK_EQ(bad, 0);
}

/* every 565 value through load and store, both byte orders: the same bytes */
static void test_load_store_565(void)
{
    uint32_t v, bad = 0;
    for (v = 0; v < 65536u; v++) {
        uint8_t in[2], out[2], rgba[4];
        in[0] = (uint8_t)v;
        in[1] = (uint8_t)(v >> 8);
        fx_pixel_load(FX_RGB565, in, 0, rgba);
        fx_pixel_store(FX_RGB565, out, 0, rgba);
        if (out[0] != in[0] || out[1] != in[1]) bad++;
        fx_pixel_load(FX_RGB565_BE, in, 0, rgba);
        fx_pixel_store_masked(FX_RGB565_BE, out, 0, rgba, 0xF);
        if (out[0] != in[0] || out[1] != in[1]) bad++;
    }
    CHECK_EQ(bad, 0);
}

int main(void)
{
    test_to5_to6();
    test_tables();
    test_pack_from_accumulators();
    test_expand_packs_back();
    test_load_store_565();
    return CHECK_END(__FILE__);
}
