/* fx_depth_sort: back to front by eye depth under the modelview, stable, bad input. */
#include <string.h>
#include "fixel.h"
#include "../check.h"

/* four triangles at eye z -5, -2, -9, -2 (the two at -2 keep their order) */
static const fx_fixed pos[] = {
    0, 0, -5 * FX_ONE,  FX_ONE, 0, -5 * FX_ONE,  0, FX_ONE, -5 * FX_ONE,
    0, 0, -2 * FX_ONE,  FX_ONE, 0, -2 * FX_ONE,  0, FX_ONE, -2 * FX_ONE,
    0, 0, -9 * FX_ONE,  FX_ONE, 0, -9 * FX_ONE,  0, FX_ONE, -9 * FX_ONE,
    0, 0, -2 * FX_ONE,  FX_ONE, 0, -2 * FX_ONE,  0, FX_ONE, -2 * FX_ONE,
};

int main(void)
{
    fx_context ctx;
    uint16_t idx[12] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 }, before[12];
    int32_t keys[4];
    fx_init(&ctx);
    fx_vertex_array(&ctx, 3, FX_FIXED_TYPE, 0, 12, 0, pos);
    fx_depth_sort(&ctx, idx, 4, keys);
    CHECK_EQ(fx_get_error(&ctx), FX_NO_ERROR);
    CHECK_EQ(idx[0], 6);   /* z -9 first */
    CHECK_EQ(idx[3], 0);   /* then -5 */
    CHECK_EQ(idx[6], 3);   /* then the two at -2, in their order */
    CHECK_EQ(idx[9], 9);
    CHECK_EQ(idx[10], 10);
    /* the modelview counts: turned around (rotated 180 about y) the order reverses */
    fx_rotate(&ctx, FX_FIXED(180), 0, FX_ONE, 0);
    fx_depth_sort(&ctx, idx, 4, keys);
    CHECK_EQ(idx[0], 3);
    CHECK_EQ(idx[3], 9);
    CHECK_EQ(idx[9], 6);
    /* bad input changes nothing */
    memcpy(before, idx, sizeof idx);
    idx[5] = 12;
    fx_depth_sort(&ctx, idx, 4, keys);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    idx[5] = before[5];
    CHECK(memcmp(idx, before, sizeof idx) == 0);
    fx_depth_sort(&ctx, idx, 4, NULL);
    CHECK_EQ(fx_get_error(&ctx), FX_INVALID_VALUE);
    return CHECK_END(__FILE__);
}
