/* The built-in panel profiles: data only.  Offsets and MADCTL per rotation follow from
 * where each module's glass sits in its controller's memory (docs/port.md, "Adding a
 * panel"); tests/port checks every rotation of every profile against the emulator. */
#include <string.h>

#include "fixel_port.h"

/* Vendor registers only: the port itself sends COLMOD, MADCTL, INVON/INVOFF, SLPOUT,
 * NORON and DISPON after the sequence (fxp_display_open). */
static const uint8_t ili9341_init[] = {
    0xEF, 3, 0x03, 0x80, 0x02,
    0xCF, 3, 0x00, 0xC1, 0x30,          /* power control B */
    0xED, 4, 0x64, 0x03, 0x12, 0x81,    /* power on sequence */
    0xE8, 3, 0x85, 0x00, 0x78,          /* driver timing A */
    0xCB, 5, 0x39, 0x2C, 0x00, 0x34, 0x02,  /* power control A */
    0xF7, 1, 0x20,                      /* pump ratio */
    0xEA, 2, 0x00, 0x00,                /* driver timing B */
    0xC0, 1, 0x23,                      /* power control 1: VRH */
    0xC1, 1, 0x10,                      /* power control 2: SAP, BT */
    0xC5, 2, 0x3E, 0x28,                /* VCOM 1 */
    0xC7, 1, 0x86,                      /* VCOM 2 */
    0xB1, 2, 0x00, 0x18,                /* frame rate 79 Hz */
    0xB6, 4, 0x08, 0x82, 0x27, 0x00,    /* display function (4 parameters, as the kernel sends) */
    0xF2, 1, 0x00,                      /* 3-gamma off */
    0x26, 1, 0x01,                      /* gamma curve 1 */
    0xE0, 15, 0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03,
    0x0E, 0x09, 0x00,                   /* positive gamma */
    0xE1, 15, 0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C,
    0x31, 0x36, 0x0F,                   /* negative gamma */
};

/* ST7789V: the register values of the common 240x240 / 240x320 / 135x240 / 170x320
 * IPS modules (TFT_eSPI's ST7789 set; fbtft fb_st7789v sends the same registers).  VDVVRHEN
 * (C2) takes two parameters, CMDEN and a fixed 0xFF; the gamma tables are 14 bytes each. */
static const uint8_t st7789_init[] = {
    0xB2, 5, 0x0C, 0x0C, 0x00, 0x33, 0x33,  /* porch */
    0xB7, 1, 0x35,                      /* gate control: VGH 13.26 V, VGL -10.43 V */
    0xBB, 1, 0x19,                      /* VCOM */
    0xC0, 1, 0x2C,                      /* LCM control */
    0xC2, 2, 0x01, 0xFF,                /* VDV / VRH from command */
    0xC3, 1, 0x12,                      /* VRH */
    0xC4, 1, 0x20,                      /* VDV */
    0xC6, 1, 0x0F,                      /* 60 Hz */
    0xD0, 2, 0xA4, 0xA1,                /* power control 1 */
    0xE0, 14, 0xD0, 0x00, 0x02, 0x07, 0x0A, 0x28, 0x32, 0x44, 0x42, 0x06, 0x0E, 0x12,
    0x14, 0x17,                         /* positive gamma */
    0xE1, 14, 0xD0, 0x00, 0x02, 0x07, 0x0A, 0x28, 0x31, 0x54, 0x47, 0x0E, 0x1C, 0x17,
    0x1B, 0x1E,                         /* negative gamma */
};

static const uint8_t st7735r_init[] = {
    0xB1, 3, 0x01, 0x2C, 0x2D,          /* frame rate, normal mode */
    0xB2, 3, 0x01, 0x2C, 0x2D,          /* idle mode */
    0xB3, 6, 0x01, 0x2C, 0x2D, 0x01, 0x2C, 0x2D,  /* partial mode */
    0xB4, 1, 0x07,                      /* no column inversion */
    0xC0, 3, 0xA2, 0x02, 0x84,          /* power control 1 */
    0xC1, 1, 0xC5,
    0xC2, 2, 0x0A, 0x00,
    0xC3, 2, 0x8A, 0x2A,
    0xC4, 2, 0x8A, 0xEE,
    0xC5, 1, 0x0E,                      /* VCOM */
    /* gamma: the kernel's st7735r driver (16 bytes each) */
    0xE0, 16, 0x02, 0x1C, 0x07, 0x12, 0x37, 0x32, 0x29, 0x2D, 0x29, 0x25, 0x2B, 0x39,
    0x00, 0x01, 0x03, 0x10,
    0xE1, 16, 0x03, 0x1D, 0x07, 0x06, 0x2E, 0x2C, 0x29, 0x2D, 0x2E, 0x2E, 0x37, 0x3F,
    0x00, 0x00, 0x02, 0x10,
};

static const uint8_t ili9488_init[] = {
    0xE0, 15, 0x00, 0x03, 0x09, 0x08, 0x16, 0x0A, 0x3F, 0x78, 0x4C, 0x09, 0x0A, 0x08,
    0x16, 0x1A, 0x0F,                   /* positive gamma */
    0xE1, 15, 0x00, 0x16, 0x19, 0x03, 0x0F, 0x05, 0x32, 0x45, 0x46, 0x04, 0x0E, 0x0D,
    0x35, 0x37, 0x0F,                   /* negative gamma */
    0xC0, 2, 0x17, 0x15,                /* power control 1 */
    0xC1, 1, 0x41,                      /* power control 2 */
    0xC5, 3, 0x00, 0x12, 0x80,          /* VCOM */
    0xB0, 1, 0x00,                      /* interface mode: SDO used */
    0xB1, 1, 0xA0,                      /* frame rate 60 Hz */
    0xB4, 1, 0x02,                      /* 2-dot inversion */
    0xB6, 2, 0x02, 0x02,                /* display function */
    0xE9, 1, 0x00,                      /* image function: 24-bit data bus off */
    0xF7, 4, 0xA9, 0x51, 0x2C, 0x82,    /* adjust control 3 */
};

#define MY FXP_MADCTL_MY
#define MX FXP_MADCTL_MX
#define MV FXP_MADCTL_MV

/* ILI93xx/ILI9488 modules: the glass is mirrored in x against the controller's memory,
 * so upright needs MX (the kernel's table: 0 = MX, 90 = MV, 180 = MY, 270 = MV|MX|MY). */
static const fxp_panel ili9341 = {
    "ili9341", 240, 320, {0, 0, 0, 0}, {0, 0, 0, 0},
    {MX, MV, MY, MV | MX | MY}, 1, 0, FXP_PIX_RGB565, 0,
    10000000, 40000000, 20, 120, 10,
    ili9341_init, sizeof ili9341_init, 0
};

/* ST7789: 240x320 memory, glass not mirrored (0 = none, 90 = MX|MV, 180 = MX|MY,
 * 270 = MV|MY); smaller glasses sit inside the memory, hence the offsets.  The modules
 * these match are IPS glass with an RGB filter (MADCTL RGB, INVON): Adafruit's 1.3"/1.54"
 * 240x240 and 2.0" 240x320, Waveshare's, the TTGO T-Display 135x240 and the 1.9"
 * 170x320.  A BGR module takes `bgr 1` in a profile file. */
static const fxp_panel st7789_240x320 = {
    "st7789-240x320", 240, 320, {0, 0, 0, 0}, {0, 0, 0, 0},
    {0, MX | MV, MX | MY, MV | MY}, 0, 1, FXP_PIX_RGB565, 0,
    10000000, 62500000, 20, 120, 10,
    st7789_init, sizeof st7789_init, 0
};
/* 1.3"/1.54" 240x240: glass at memory rows 0..239. */
static const fxp_panel st7789_240x240 = {
    "st7789-240x240", 240, 240, {0, 0, 0, 80}, {0, 0, 80, 0},
    {0, MX | MV, MX | MY, MV | MY}, 0, 1, FXP_PIX_RGB565, 3,
    10000000, 62500000, 20, 120, 10,
    st7789_init, sizeof st7789_init, 0
};
/* 1.14" 135x240 (TTGO T-Display): glass at memory (52, 40). */
static const fxp_panel st7789_135x240 = {
    "st7789-135x240", 135, 240, {52, 40, 53, 40}, {40, 53, 40, 52},
    {0, MX | MV, MX | MY, MV | MY}, 0, 1, FXP_PIX_RGB565, 0,
    10000000, 62500000, 20, 120, 10,
    st7789_init, sizeof st7789_init, 0
};
/* 1.9" 170x320: glass at memory (35, 0). */
static const fxp_panel st7789_170x320 = {
    "st7789-170x320", 170, 320, {35, 0, 35, 0}, {0, 35, 0, 35},
    {0, MX | MV, MX | MY, MV | MY}, 0, 1, FXP_PIX_RGB565, 0,
    10000000, 62500000, 20, 120, 10,
    st7789_init, sizeof st7789_init, 0
};
/* ST7735R 1.8" 128x160, the "green tab" module (Adafruit's tab-colour naming): 132x162
 * memory, glass at (2, 1), mounted mirrored in both axes, BGR filter, no inversion.  The
 * "red tab" and "black tab" modules (the kernel's jd-t18003-t01) put the glass at (0, 0):
 * a profile file with `base st7735r` and `offsets 0 0 0 0 0 0 0 0`; black tab also
 * `bgr 0`. */
static const fxp_panel st7735r = {
    "st7735r", 128, 160, {2, 1, 2, 1}, {1, 2, 1, 2},
    {MX | MY, MY | MV, 0, MX | MV}, 1, 0, FXP_PIX_RGB565, 0,
    10000000, 24000000, 20, 120, 10,
    st7735r_init, sizeof st7735r_init, 0
};
/* ILI9488 3.5" 320x480: over SPI it takes 18-bit pixels only. */
static const fxp_panel ili9488 = {
    "ili9488", 320, 480, {0, 0, 0, 0}, {0, 0, 0, 0},
    {MX, MV, MY, MV | MX | MY}, 1, 0, FXP_PIX_RGB666, 0,
    10000000, 40000000, 20, 120, 10,
    ili9488_init, sizeof ili9488_init, 0
};

const fxp_panel *const fxp_panels[] = {
    &ili9341, &st7789_240x240, &st7789_240x320, &st7789_135x240, &st7789_170x320,
    &st7735r, &ili9488,
};
const unsigned fxp_panel_count = sizeof fxp_panels / sizeof fxp_panels[0];

const fxp_panel *fxp_panel_find(const char *name)
{
    unsigned i;
    if (name == NULL) return NULL;
    for (i = 0; i < fxp_panel_count; i++)
        if (strcmp(fxp_panels[i]->name, name) == 0) return fxp_panels[i];
    return NULL;
}

/* The controller maps a logical (column, page) to memory by: MV exchanges them, then MX
 * mirrors memory x over gram_w and MY memory y over gram_h.  The window (0..w-1, 0..h-1)
 * plus the offset must land exactly on the glass rectangle. */
void fxp_panel_derive_offsets(fxp_panel *p, uint16_t gram_w, uint16_t gram_h, uint16_t x0,
                              uint16_t y0)
{
    unsigned r;
    for (r = 0; r < 4; r++) {
        uint8_t m = p->madctl[r];
        /* the glass extent along memory x and y */
        int lo_x = x0, lo_y = y0;
        int ox = (m & FXP_MADCTL_MX) ? gram_w - x0 - p->width : lo_x;
        int oy = (m & FXP_MADCTL_MY) ? gram_h - y0 - p->height : lo_y;
        if (m & FXP_MADCTL_MV) {   /* columns run along memory y, pages along x */
            p->xoff[r] = (uint16_t)oy;
            p->yoff[r] = (uint16_t)ox;
        } else {
            p->xoff[r] = (uint16_t)ox;
            p->yoff[r] = (uint16_t)oy;
        }
    }
}
