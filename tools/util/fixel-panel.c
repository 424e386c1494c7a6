/* fixel-panel: animated scenes on an SPI panel (spidev + libgpiod), or on the bus-level
 * emulator, with a frame-time and bus-use report.  docs/port.md has the wiring.
 *
 *   fixel-panel --panel ili9341 --device /dev/spidev0.0 --dc gpiochip0:25 \
 *               --reset gpiochip0:24 --backlight gpiochip0:18 --rotation 1 --clock 62.5
 *   fixel-panel --emulate --panel st7789-240x240 --scene bounce --png out.png
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fixel.h"
#include "fixel_port.h"

static void usage(void)
{
    unsigned i;
    printf("usage: fixel-panel [options]\n"
           "  --panel NAME        built-in profile (default ili9341):");
    for (i = 0; i < fxp_panel_count; i++) printf(" %s", fxp_panels[i]->name);
    printf("\n"
           "  --panel-file PATH   a profile file (docs/port.md), may name a panel-mipi-dbi firmware\n"
           "  --rotation R        0..3 (x 90 degrees clockwise)\n"
           "  --clock MHZ         pixel clock (default: the profile's)\n"
           "  --cmd-clock MHZ     command clock (default: the profile's, 10)\n"
           "  --device PATH       spidev device (default /dev/spidev0.0)\n"
           "  --mode 0|3          SPI mode (default: the profile's)\n"
           "  --bits 8|16         pixel word size (16: little-endian RGB565 sent as words)\n"
           "  --bufsiz N          spidev transfer size (default: /sys/module/spidev/parameters/bufsiz)\n"
           "  --dc LINE --reset LINE --backlight LINE --power LINE\n"
           "                      LINE is CHIP:OFFSET (gpiochip0:25, or the chip's label:\n"
           "                      pinctrl-rp1:25) or a line name (GPIO25)\n"
           "  --te LINE           the panel's TE output: TEON, each frame waits for its edge\n"
           "                      (with --emulate any LINE: the emulator's TE)\n"
           "  --te-offset-us N    start N us after the edge (a bus slower than the scan: ~1000)\n"
           "  --pwm CHIP:CH       PWM backlight (/sys/class/pwm, e.g. pwmchip0:0)\n"
           "  --brightness N      backlight 0..1000 (with --pwm; default 1000)\n"
           "  --spi-clock-mhz F   the SPI controller's input clock (spi-bcm2835: the core\n"
           "                      clock, e.g. 400), to report the real SCK\n"
           "  --write-firmware P  write the profile's init sequence as a panel-mipi-dbi\n"
           "                      firmware file and exit\n"
           "  --scene cube|tris|bounce   what to animate (default cube; bounce: partial updates)\n"
           "  --frames N          frames to show (default 300, 1..10000000)\n"
           "  --async             flush on a second thread, double buffered\n"
           "  --bands N           render in bands of N rows into two band buffers, each band\n"
           "                      sent while the next renders (cube and tris)\n"
           "  --emulate           the bus-level emulator instead of hardware (virtual clock)\n"
           "  --png PATH          with --emulate: the glass after the last frame\n"
           "  --pass FILE         show every pass of a pass file (docs/passes.md), scaled to\n"
           "                      fit; with --emulate each is checked on the glass\n"
           "  --quiet-frames      only the summary line\n");
}

static int parse_line(const char *s, fxp_gpio *g)
{
    const char *colon = strrchr(s, ':');
    memset(g, 0, sizeof *g);
    g->offset = -1;
    if (colon && colon[1]) {
        static char chips[4][64];
        static int n;
        char *end;
        long off = strtol(colon + 1, &end, 10);
        if (*end == 0 && off >= 0 && colon - s < 63) {
            char *c = chips[n++ & 3];
            memcpy(c, s, (size_t)(colon - s));
            c[colon - s] = 0;
            g->chip = c;
            g->offset = (int)off;
            return 0;
        }
    }
    g->name = s;
    g->offset = 0;
    return 0;
}

/* Whole-argument numbers: "x", "3abc", "-3" where a count is wanted are errors. */
static int arg_long(const char *opt, const char *v, long lo, long hi, long *out)
{
    char *end;
    long n;
    errno = 0;
    n = strtol(v, &end, 10);
    if (errno || end == v || *end || n < lo || n > hi) {
        fprintf(stderr, "fixel-panel: %s '%s': a whole number %ld..%ld\n", opt, v, lo, hi);
        return 0;
    }
    *out = n;
    return 1;
}

static int arg_mhz(const char *opt, const char *v, double lo, double hi, double *out)
{
    char *end;
    double f;
    errno = 0;
    f = strtod(v, &end);
    if (errno || end == v || *end || !(f >= lo && f <= hi)) {
        fprintf(stderr, "fixel-panel: %s '%s': MHz, %g..%g\n", opt, v, lo, hi);
        return 0;
    }
    *out = f;
    return 1;
}

/* ---- pass files (--pass): each pass's image scaled onto the panel ---------------------- */
typedef int (*fxp_pass_fn)(void *user, const char *pass, const uint8_t *rgba, int w, int h);
int fxp_pass_play(const char *path, double max_seconds, fxp_pass_fn fn, void *user, char *err,
                  size_t errlen);

typedef struct player {
    fxp_display *d;
    fx_buffer *fb;
    fxp_emu *emu;
    int rotation, quiet, shown;
    long mismatched;            /* glass pixels unlike the framebuffer (--emulate) */
} player;

/* 565 as the emulated glass shows it: 5/6 bits widened to 6, then to 8 */
static void glass_rgb(uint16_t v, uint8_t out[3])
{
    uint32_t r = v >> 11, g = (v >> 5) & 63u, b = v & 31u;
    r = r << 1 | r >> 4;
    b = b << 1 | b >> 4;
    out[0] = (uint8_t)(r << 2 | r >> 4);
    out[1] = (uint8_t)(g << 2 | g >> 4);
    out[2] = (uint8_t)(b << 2 | b >> 4);
}

static int show_pass(void *user, const char *name, const uint8_t *rgba, int w, int h)
{
    player *p = (player *)user;
    int W = p->d->width, H = p->d->height, x, y, sw, sh, ox, oy;
    uint8_t *px = (uint8_t *)p->fb->data;
    /* fit inside, keep the aspect, centre, black around */
    if ((int64_t)W * h <= (int64_t)H * w) {
        sw = W;
        sh = (int)((int64_t)h * W / w);
    } else {
        sh = H;
        sw = (int)((int64_t)w * H / h);
    }
    if (sw < 1) sw = 1;
    if (sh < 1) sh = 1;
    ox = (W - sw) / 2;
    oy = (H - sh) / 2;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            uint32_t v = 0;
            if (x >= ox && x < ox + sw && y >= oy && y < oy + sh) {
                const uint8_t *s = rgba + ((size_t)((y - oy) * h / sh) * w + (size_t)((x - ox) * w / sw)) * 4;
                v = (uint32_t)(s[0] >> 3) << 11 | (uint32_t)(s[1] >> 2) << 5 | (uint32_t)(s[2] >> 3);
            }
            px[(size_t)y * p->fb->stride + 2 * (size_t)x] = (uint8_t)(v >> 8);   /* RGB565_BE */
            px[(size_t)y * p->fb->stride + 2 * (size_t)x + 1] = (uint8_t)v;
        }
    if (fxp_flush_full(p->d, p->fb) < 0) return 1;
    p->shown++;
    if (p->emu) {
        uint16_t gw, gh, u, vv;
        uint8_t *glass;
        fxp_emu_glass_size(p->emu, &gw, &gh);
        glass = (uint8_t *)malloc((size_t)gw * gh * 4);
        if (glass == NULL) return 1;
        fxp_emu_glass(p->emu, glass);
        for (vv = 0; vv < gh; vv++)
            for (u = 0; u < gw; u++) {
                int fx, fy;
                uint8_t want[3];
                const uint8_t *b;
                switch (p->rotation) {
                case 0: fx = u; fy = vv; break;
                case 1: fx = vv; fy = gw - 1 - u; break;
                case 2: fx = gw - 1 - u; fy = gh - 1 - vv; break;
                default: fx = gh - 1 - vv; fy = u; break;
                }
                b = px + (size_t)fy * p->fb->stride + 2 * (size_t)fx;
                glass_rgb((uint16_t)(b[0] << 8 | b[1]), want);
                if (memcmp(glass + ((size_t)vv * gw + u) * 4, want, 3) != 0) p->mismatched++;
            }
        free(glass);
    }
    if (!p->quiet) printf("pass %s: %dx%d shown as %dx%d at %d,%d\n", name, w, h, sw, sh, ox, oy);
    return 0;
}

/* ---- --bands: the frame in bands through two band buffers ------------------------------ */
typedef struct band_clock {
    fxp_bands *bands;
    fxp_emu *emu;
    double last;
} band_clock;

static double now_s(void);

/* fxp_bands_done, with each band's rendering put on the emulator's clock */
static int band_cb(void *user, const fx_context *ctx, uint16_t first_row, uint16_t rows)
{
    band_clock *bc = (band_clock *)user;
    double t = now_s();
    if (bc->emu) fxp_emu_advance(bc->emu, (uint64_t)((t - bc->last) * 1e9));
    bc->last = t;
    return fxp_bands_done(bc->bands, ctx, first_row, rows);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

/* ---- scenes ----------------------------------------------------------------------------- */
static const int16_t cube_v[8 * 3] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                                      -1, -1, 1,  1, -1, 1,  1, 1, 1,  -1, 1, 1};
static const uint8_t cube_c[8 * 4] = {255, 0,   0,   255, 0,   255, 0,   255, 0,   0,   255,
                                      255, 255, 255, 0,   255, 255, 0,   255, 255, 0,   255,
                                      255, 255, 255, 255, 255, 255, 40,  40,  40,  255};
static const uint8_t cube_i[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                   3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};

static void scene_cube(fx_context *ctx, int frame, int w, int h)
{
    fx_fixed aspect = (fx_fixed)((int64_t)FX_ONE * w / h);
    fx_viewport(ctx, 0, 0, w, h);
    fx_clear_color(ctx, FX_ONE / 10, FX_ONE / 10, FX_ONE / 6, FX_ONE);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT | FX_DEPTH_BUFFER_BIT);
    fx_enable(ctx, FX_DEPTH_TEST);
    fx_enable(ctx, FX_CULL_FACE);
    fx_matrix_mode(ctx, FX_PROJECTION);
    fx_load_identity(ctx);
    fx_frustum(ctx, -aspect / 2, aspect / 2, -FX_ONE / 2, FX_ONE / 2, FX_ONE, FX_FIXED(20));
    fx_matrix_mode(ctx, FX_MODELVIEW);
    fx_load_identity(ctx);
    fx_translate(ctx, 0, 0, FX_FIXED(-5));
    fx_rotate(ctx, FX_FIXED(frame * 3), FX_ONE, FX_ONE / 2, FX_ONE / 4);
    fx_vertex_array(ctx, 3, FX_SHORT, 0, 8, FX_ONE, cube_v);
    fx_color_array(ctx, 4, FX_UNSIGNED_BYTE, 0, 8, cube_c);
    fx_draw_elements(ctx, FX_TRIANGLES, 36, FX_UNSIGNED_BYTE, cube_i);
}

static fx_window_vertex wv(int32_t x, int32_t y, uint8_t r, uint8_t g, uint8_t b)
{
    fx_window_vertex v;
    memset(&v, 0, sizeof v);
    v.x = x;
    v.y = y;
    v.z = FX_ONE / 2;
    v.w = FX_ONE;
    v.rgba[0] = r;
    v.rgba[1] = g;
    v.rgba[2] = b;
    v.rgba[3] = 255;
    v.tex[0][3] = v.tex[1][3] = FX_ONE;
    return v;
}

static void scene_tris(fx_context *ctx, int frame, int w, int h)
{
    fx_window_vertex v[6];
    int32_t s = frame % 64;
    fx_viewport(ctx, 0, 0, w, h);
    fx_clear_color(ctx, 0, 0, 0, FX_ONE);
    fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    v[0] = wv(FX_FIXED(s), FX_FIXED(0), 255, 0, 0);
    v[1] = wv(FX_FIXED(w - 1), FX_FIXED(s * h / 64), 0, 255, 0);
    v[2] = wv(FX_FIXED(w / 2), FX_FIXED(h - 1), 0, 0, 255);
    v[3] = wv(FX_FIXED(0), FX_FIXED(h - 1 - s), 255, 255, 0);
    v[4] = wv(FX_FIXED(w - 1 - s), FX_FIXED(h / 2), 0, 255, 255);
    v[5] = wv(FX_FIXED(w / 3), FX_FIXED(0), 255, 0, 255);
    fx_draw_window(ctx, FX_TRIANGLES, v, 6);
}

/* A 24x24 object bouncing over a flat background: only the old and new place change. */
static void scene_bounce(fx_context *ctx, int frame, int w, int h, int32_t *pos)
{
    const int32_t S = 24;
    fx_window_vertex v[4];
    int32_t x, y, px = (w - S) * 2, py = (h - S) * 2;
    fx_viewport(ctx, 0, 0, w, h);
    if (frame == 0) {
        fx_clear_color(ctx, FX_ONE / 8, FX_ONE / 4, FX_ONE / 8, FX_ONE);
        fx_clear(ctx, FX_COLOR_BUFFER_BIT);
    } else {   /* repaint where it was */
        fx_enable(ctx, FX_SCISSOR_TEST);
        fx_scissor(ctx, pos[0], pos[1], S, S);
        fx_clear(ctx, FX_COLOR_BUFFER_BIT);
        fx_disable(ctx, FX_SCISSOR_TEST);
    }
    x = (frame * 5) % px;
    y = (frame * 3) % py;
    if (x > w - S) x = px - x;
    if (y > h - S) y = py - y;
    v[0] = wv(FX_FIXED(x), FX_FIXED(y), 255, 255, 255);
    v[1] = wv(FX_FIXED(x + S), FX_FIXED(y), 255, 0, 0);
    v[2] = wv(FX_FIXED(x + S), FX_FIXED(y + S), 0, 255, 0);
    v[3] = wv(FX_FIXED(x), FX_FIXED(y + S), 0, 0, 255);
    fx_draw_window(ctx, FX_TRIANGLE_FAN, v, 4);
    pos[0] = x;
    pos[1] = y;
}

int main(int argc, char **argv)
{
    const char *panel_name = "ili9341", *panel_file = NULL, *scene = "cube", *png = NULL;
    fxp_linux_config cfg;
    fxp_panel_store store;
    const fxp_panel *panel;
    fxp_panel custom;
    fxp_display *d;
    fxp_transport *bus;
    fxp_emu *emu = NULL;
    fxp_linux *lx = NULL;
    fxp_async *async = NULL;
    void *async_mem = NULL;
    int rotation = 0, frames = 300, emulate = 0, use_async = 0, quiet = 0, mode = -1, i, frame;
    long n;
    long brightness = 1000, te_offset = 0, band_rows = 0;
    fxp_bands bands;
    band_clock bclock;
    void *band_mem[4] = {NULL, NULL, NULL, NULL};
    fx_buffer band_depth;
    uint32_t band_arena = 0;
    uint64_t emu_t0 = 0;
    const char *write_fw = NULL, *pass_file = NULL;
    double clock_mhz = 0, cmd_mhz = 0, spi_clk_mhz = 0;
    fxp_linux_info info;
    uint32_t wire_hz;
    char err[256];
    fx_context *ctx;
    fx_buffer fb[2], depth;
    void *mem[2], *zmem;
    int32_t pos[2] = {0, 0};
    double t_render = 0, t_flush = 0, t0;
    uint64_t bus_ns0 = 0, bytes0 = 0, transfers0 = 0;
    uint64_t virt_frames_ns = 0;

    memset(&cfg, 0, sizeof cfg);
    cfg.spidev = "/dev/spidev0.0";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define ARG(name) (strcmp(a, name) == 0 && v && (i++, 1))
        if (ARG("--panel")) panel_name = v;
        else if (ARG("--panel-file")) panel_file = v;
        else if (ARG("--rotation")) {
            if (!arg_long(a, v, 0, 3, &n)) return 2;
            rotation = (int)n;
        } else if (ARG("--clock")) {
            if (!arg_mhz(a, v, 0.001, 200, &clock_mhz)) return 2;
        } else if (ARG("--cmd-clock")) {
            if (!arg_mhz(a, v, 0.001, 200, &cmd_mhz)) return 2;
        } else if (ARG("--spi-clock-mhz")) {
            if (!arg_mhz(a, v, 1, 4000, &spi_clk_mhz)) return 2;
        } else if (ARG("--device")) cfg.spidev = v;
        else if (ARG("--mode")) {
            if (!arg_long(a, v, 0, 3, &n) || (n != 0 && n != 3)) {
                if (n == 1 || n == 2) fprintf(stderr, "fixel-panel: --mode 0 or 3\n");
                return 2;
            }
            mode = (int)n;
        } else if (ARG("--bits")) {
            if (!arg_long(a, v, 8, 16, &n) || (n != 8 && n != 16)) {
                if (n > 8 && n < 16) fprintf(stderr, "fixel-panel: --bits 8 or 16\n");
                return 2;
            }
            cfg.bits_per_word = (uint8_t)n;
        } else if (ARG("--bufsiz")) {
            if (!arg_long(a, v, 16, 16777216, &n)) return 2;
            cfg.bufsiz = (uint32_t)n;
        } else if (ARG("--dc")) parse_line(v, &cfg.dc);
        else if (ARG("--reset")) parse_line(v, &cfg.reset);
        else if (ARG("--backlight")) parse_line(v, &cfg.backlight);
        else if (ARG("--power")) parse_line(v, &cfg.power);
        else if (ARG("--te")) parse_line(v, &cfg.te);
        else if (ARG("--te-offset-us")) {
            if (!arg_long(a, v, 0, 100000, &te_offset)) return 2;
        }
        else if (ARG("--pwm")) cfg.pwm = v;
        else if (ARG("--brightness")) {
            if (!arg_long(a, v, 0, 1000, &brightness)) return 2;
        } else if (ARG("--write-firmware")) write_fw = v;
        else if (ARG("--bands")) {
            if (!arg_long(a, v, 1, 4096, &band_rows)) return 2;
        }
        else if (ARG("--scene")) {
            if (strcmp(v, "cube") && strcmp(v, "tris") && strcmp(v, "bounce")) {
                fprintf(stderr, "fixel-panel: --scene cube, tris or bounce, not '%s'\n", v);
                return 2;
            }
            scene = v;
        } else if (ARG("--frames")) {
            if (!arg_long(a, v, 1, 10000000, &n)) return 2;
            frames = (int)n;
        } else if (ARG("--png")) png = v;
        else if (ARG("--pass")) pass_file = v;
        else if (strcmp(a, "--async") == 0) use_async = 1;
        else if (strcmp(a, "--emulate") == 0) emulate = 1;
        else if (strcmp(a, "--quiet-frames") == 0) quiet = 1;
        else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage();
            return 0;
        } else {
            fprintf(stderr, "fixel-panel: unknown or incomplete option '%s' (--help)\n", a);
            return 2;
        }
#undef ARG
    }
    if (panel_file) {
        if (fxp_panel_load(&store, panel_file, err, sizeof err) < 0) {
            fprintf(stderr, "fixel-panel: %s\n", err);
            return 1;
        }
        panel = &store.panel;
    } else if ((panel = fxp_panel_find(panel_name)) == NULL) {
        fprintf(stderr, "fixel-panel: no panel '%s' (--help lists them)\n", panel_name);
        return 2;
    }
    custom = *panel;
    if (clock_mhz > 0) custom.pixel_hz = (uint32_t)(clock_mhz * 1e6 + 0.5);
    if (cmd_mhz > 0) custom.cmd_hz = (uint32_t)(cmd_mhz * 1e6 + 0.5);
    if (mode >= 0) custom.spi_mode = (uint8_t)mode;
    if (png && !emulate) {
        fprintf(stderr, "fixel-panel: --png needs --emulate (it is the emulator's glass)\n");
        return 2;
    }
    if (write_fw) {
        static uint8_t seq[FXP_INIT_MAX + 64];
        size_t len;
        if (fxp_panel_firmware(panel, seq, sizeof seq, &len) != 0) {
            fprintf(stderr, "fixel-panel: %s: sequence too long for a firmware file\n", panel->name);
            return 1;
        }
        if (fxp_mipi_dbi_write(write_fw, seq, len) != 0) {
            fprintf(stderr, "fixel-panel: cannot write %s: %s\n", write_fw, strerror(errno));
            return 1;
        }
        printf("%s: panel-mipi-dbi firmware, %u bytes of commands (%s, the complete power-up)\n",
               write_fw, (unsigned)len, panel->name);
        return 0;
    }

    if (emulate) {
        const fxp_emu_model *m = fxp_emu_model_find(panel_file ? panel->name : panel_name);
        if (m == NULL && panel_file) m = fxp_emu_model_find("ili9341");
        if (m == NULL) {
            fprintf(stderr, "fixel-panel: no emulator model for %s\n", panel->name);
            return 1;
        }
        emu = fxp_emu_new(m);
        bus = fxp_emu_transport(emu, custom.cmd_hz, custom.pixel_hz, cfg.bufsiz ? cfg.bufsiz : 4096, 0);
    } else {
        cfg.mode = custom.spi_mode;
        cfg.cmd_hz = custom.cmd_hz;
        cfg.pixel_hz = custom.pixel_hz;
        cfg.controller_hz = (uint32_t)(spi_clk_mhz * 1e6 + 0.5);
        lx = fxp_linux_open(&cfg, err, sizeof err);
        if (lx == NULL) {
            fprintf(stderr, "fixel-panel: %s\n", err);
            return 1;
        }
        bus = fxp_linux_transport(lx);
    }
    d = (fxp_display *)malloc(sizeof *d);
    ctx = (fx_context *)malloc(sizeof *ctx);
    if (fxp_display_open(d, &custom, bus, (unsigned)rotation) < 0) {
        fprintf(stderr, "fixel-panel: %s\n", fxp_display_error(d));
        return 1;
    }
    /* the cost model and the bus-use figure run on the clock the wire really has */
    memset(&info, 0, sizeof info);
    wire_hz = custom.pixel_hz;
    if (lx) {
        fxp_linux_get_info(lx, &info);
        wire_hz = info.pixel_hz;
        fxp_display_set_clocks(d, info.cmd_hz, info.pixel_hz, fxp_linux_bufsiz(lx), 20000);
        printf("SPI: pixel clock %.3f MHz asked, %.3f MHz %s; commands %.3f MHz%s\n",
               info.requested_pixel_hz / 1e6, info.pixel_hz / 1e6,
               info.exact ? "on the wire" : "assumed (controller divider unknown)",
               info.cmd_hz / 1e6, info.controller[0] ? "" : "");
        if (info.exact)
            printf("SPI: %s, controller clock %.1f MHz\n", info.controller,
                   info.controller_hz / 1e6);
        else if (info.controller[0])
            printf("SPI: %s: give --spi-clock-mhz (its core clock) for the real SCK\n",
                   info.controller);
        if (info.words16_refused)
            printf("SPI: the controller takes no 16-bit words: 8-bit words, pixels byte-swapped\n");
    } else {
        fxp_display_set_clocks(d, custom.cmd_hz, custom.pixel_hz, cfg.bufsiz ? cfg.bufsiz : 4096, 0);
    }
    /* with --emulate, --te (any value) uses the emulator's TE line */
    if ((cfg.te.chip || cfg.te.name) && fxp_display_te(d, 1, (uint32_t)te_offset, 100000) < 0) {
        fprintf(stderr, "fixel-panel: %s\n", fxp_display_error(d));
        return 1;
    }
    if (cfg.pwm) {
        if (fxp_display_brightness(d, (uint32_t)brightness) < 0) {
            fprintf(stderr, "fixel-panel: %s\n", fxp_display_error(d));
            return 1;
        }
    } else if (bus->wired & (1u << FXP_LINE_BACKLIGHT)) {
        fxp_display_backlight(d, brightness > 0);
    }

    {
        fx_format f = cfg.bits_per_word == 16 ? FX_RGB565 : FX_RGB565_BE;
        uint32_t nb = fx_buffer_bytes(f, d->width, d->height);
        uint32_t zn = fx_buffer_bytes(FX_DEPTH16, d->width, d->height);
        for (i = 0; i < 2; i++) {
            mem[i] = calloc(1, nb);
            fx_buffer_init(&fb[i], f, d->width, d->height, mem[i], nb);
        }
        zmem = calloc(1, zn);
        fx_buffer_init(&depth, FX_DEPTH16, d->width, d->height, zmem, zn);
    }
    fx_init(ctx);
    fx_attach(ctx, FX_COLOR_BACK, &fb[0]);
    fx_attach(ctx, FX_COLOR_FRONT, &fb[1]);
    fx_attach(ctx, FX_DEPTH, &depth);
    if (use_async) {
        async_mem = malloc(fxp_async_bytes());
        if (fxp_async_start(&async, async_mem, d) < 0) {
            fprintf(stderr, "fixel-panel: cannot start the flush thread\n");
            return 1;
        }
    }
    if (band_rows) {
        fx_memory_plan plan;
        uint32_t cb, db;
        if (strcmp(scene, "bounce") == 0 || use_async || pass_file || band_rows > d->height) {
            fprintf(stderr, "fixel-panel: --bands N (N <= %u) goes with --scene cube or tris, "
                    "without --async or --pass\n", d->height);
            return 2;
        }
        int zb = strcmp(scene, "cube") == 0 ? 16 : 0;   /* tris draws without depth */
        /* the scenes: 12 (cube) or 2 (tris) smooth triangles, a handful of state changes
         * and clears; clipping at the edges may add a few */
        if (fx_band_memory(&plan, fb[0].format, d->width, (uint16_t)band_rows, (uint8_t)zb, 0, 0, 0,
                           24, 0, 8, 2) != FX_NO_ERROR) {
            fprintf(stderr, "fixel-panel: --bands %ld: no memory plan\n", band_rows);
            return 2;
        }
        cb = fx_buffer_bytes(fb[0].format, d->width, (uint16_t)band_rows);
        db = zb ? fx_buffer_bytes(FX_DEPTH16, d->width, (uint16_t)band_rows) : 0;
        band_arena = plan.arena;
        band_mem[0] = calloc(1, cb);
        band_mem[1] = calloc(1, cb);
        band_mem[2] = calloc(1, db ? db : 1);
        band_mem[3] = malloc(band_arena);
        if (!band_mem[0] || !band_mem[1] || !band_mem[2] || !band_mem[3] ||
            fxp_bands_init(&bands, d, ctx, (fx_format)fb[0].format, (uint16_t)band_rows, band_mem[0],
                           band_mem[1], cb) < 0) {
            fprintf(stderr, "fixel-panel: bands: %s\n", fxp_display_error(d));
            return 1;
        }
        fx_attach(ctx, FX_COLOR_BACK, fxp_bands_first(&bands));
        if (db) {
            fx_buffer_init(&band_depth, FX_DEPTH16, d->width, (uint16_t)band_rows, band_mem[2], db);
            fx_attach(ctx, FX_DEPTH, &band_depth);
        } else {
            fx_attach(ctx, FX_DEPTH, NULL);
        }
        fx_attach(ctx, FX_COLOR_FRONT, NULL);
        bclock.bands = &bands;
        bclock.emu = emu;
        printf("bands: %ld rows, band memory 2 x %u B colour + %u B depth + %u B arena = %u B\n",
               band_rows, cb, db, band_arena, 2 * cb + db + band_arena);
    }
    if (emu) {
        fxp_emu_reset_stats(emu);
        emu_t0 = fxp_emu_now_ns(emu);
    }
    bytes0 = d->stats.pixel_bytes + d->stats.cmd_bytes + d->stats.param_bytes;
    t0 = now_s();
    if (pass_file) {
        player pl;
        memset(&pl, 0, sizeof pl);
        pl.d = d;
        pl.fb = &fb[0];
        pl.emu = emu;
        pl.rotation = rotation;
        pl.quiet = quiet;
        if (fb[0].format != FX_RGB565_BE) {
            fprintf(stderr, "fixel-panel: --pass sends RGB565 big-endian frames (leave --bits 8)\n");
            return 2;
        }
        if (fxp_pass_play(pass_file, 120.0, show_pass, &pl, err, sizeof err) != 0) {
            fprintf(stderr, "fixel-panel: %s\n", err[0] ? err : fxp_display_error(d));
            return 1;
        }
        printf("%s: %d pass(es) on %s %ux%u rot %d", pass_file, pl.shown, panel->name, d->width,
               d->height, rotation * 90);
        if (emu) printf(", glass %s (%ld pixels differ)", pl.mismatched ? "WRONG" : "exact",
                        pl.mismatched);
        printf("\n");
        if (pl.mismatched || (emu && fxp_emu_errors(emu))) {
            if (emu && fxp_emu_errors(emu))
                fprintf(stderr, "fixel-panel: emulator: %s\n", fxp_emu_first_error(emu));
            return 1;
        }
        frames = 0;
    }
    for (frame = 0; frame < frames; frame++) {
        double a = now_s(), b;
        fx_rect dirty;
        fxp_damage dmg;
        int rc;
        if (strcmp(scene, "bounce") == 0) {
            if (use_async && frame > 0) {   /* bring the new back buffer up to date */
                fx_rect all = {0, 0, d->width, d->height};
                fxp_copy_rect(&ctx->color[0], &ctx->color[1], &all);
            }
            scene_bounce(ctx, frame, d->width, d->height, pos);
        } else if (band_rows) {
            fx_error fe;
            fxp_bands_first(&bands);
            ctx->color[0].data = band_mem[0];
            fe = fx_frame_begin(ctx, band_mem[3], band_arena,
                                d->height, (uint16_t)band_rows);
            if (fe == FX_NO_ERROR) {
                if (strcmp(scene, "tris") == 0) scene_tris(ctx, frame, d->width, d->height);
                else scene_cube(ctx, frame, d->width, d->height);
                bclock.last = now_s();
                fe = fx_frame_end(ctx, band_cb, &bclock);
            }
            rc = fxp_bands_finish(&bands);
            if (fe != FX_NO_ERROR || rc < 0) {
                fprintf(stderr, "fixel-panel: frame %d in bands: %s (fixel error %d)\n", frame,
                        rc < 0 ? fxp_display_error(d) : "render", (int)fe);
                return 1;
            }
            t_render += now_s() - a;
            continue;
        } else if (strcmp(scene, "tris") == 0) {
            scene_tris(ctx, frame, d->width, d->height);
        } else {
            scene_cube(ctx, frame, d->width, d->height);
        }
        if (fx_get_error(ctx) != FX_NO_ERROR) {
            fprintf(stderr, "fixel-panel: render error %d\n", (int)fx_get_error(ctx));
            return 1;
        }
        fx_dirty_rect(ctx, &dirty);
        fx_dirty_reset(ctx);
        fxp_damage_clear(&dmg);
        fxp_damage_add(&dmg, &dirty, &d->cost);
        b = now_s();
        t_render += b - a;
        if (async) {
            fx_swap_buffers(ctx);
            rc = fxp_async_submit(async, &ctx->color[1], &dmg);
        } else {
            rc = fxp_flush_damage(d, &ctx->color[0], &dmg);
        }
        if (rc < 0) {
            fprintf(stderr, "fixel-panel: frame %d: %s\n", frame, fxp_display_error(d));
            return 1;
        }
        t_flush += now_s() - b;
        if (!quiet && frame % 60 == 59)
            printf("frame %d: render %.2f ms, flush %.2f ms (averages)\n", frame + 1,
                   t_render * 1e3 / (frame + 1), t_flush * 1e3 / (frame + 1));
    }
    if (async) {
        fxp_async_wait(async);
        fxp_async_stop(async);
    }
    if (emu) virt_frames_ns = fxp_emu_stats(emu)->busy_ns;
    if (frames > 0) {   /* (--pass reported above) */
        double wall = now_s() - t0;
        uint64_t bytes = d->stats.pixel_bytes + d->stats.cmd_bytes + d->stats.param_bytes - bytes0;
        double per = (double)bytes / frames;
        printf("%s %ux%u rot %d scene %s, %d frames at %.1f MHz (%s): %.0f B/frame, "
               "%.1f transfers/frame, render %.2f ms/frame",
               panel->name, d->width, d->height, rotation * 90, scene, frames,
               custom.pixel_hz / 1e6, emu ? "emulated" : cfg.spidev, per,
               emu ? (double)(fxp_emu_stats(emu)->transfers - transfers0) / frames : 0.0,
               t_render * 1e3 / frames);
        if (emu) {
            double bus_ms = (double)virt_frames_ns / 1e6 / frames;
            uint32_t writes, torn;
            fxp_emu_tearing(emu, &writes, &torn);
            printf(", bus %.3f ms/frame -> %.1f fps bus-bound", bus_ms, 1e3 / bus_ms);
            if (band_rows) {
                double frame_ms = (double)(fxp_emu_now_ns(emu) - emu_t0) / 1e6 / frames;
                printf(", bands: %.3f ms/frame with rendering (%.1f%% of bus-bound)", frame_ms,
                       100.0 * bus_ms / frame_ms);
            }
            if (writes) printf(", %u of %u frame writes torn%s", torn, writes, d->te ? " (TE sync)" : "");
            printf("\n");
        } else {
            double ceiling = per * 8 / wire_hz;
            fxp_linux_get_info(lx, &info);
            printf(", %.1f fps, bus use %.0f%% of %.3f MHz", frames / wall,
                   100.0 * ceiling * frames / wall, wire_hz / 1e6);
            if (info.measured_ns)
                printf(", pixels moved at %.2f Mbit/s (ioctl time)",
                       (double)info.measured_bytes * 8e3 / (double)info.measured_ns);
            printf("\n");
        }
        (void)bus_ns0;
    }
    if (emu && fxp_emu_errors(emu)) {
        fprintf(stderr, "fixel-panel: emulator saw %u violation(s): %s\n", fxp_emu_errors(emu),
                fxp_emu_first_error(emu));
        return 1;
    }
    if (emu && png) {
        if (fxp_emu_write_png(emu, png) != 0) {
            fprintf(stderr, "fixel-panel: cannot write %s: %s\n", png, strerror(errno));
            return 1;
        }
    }
    fxp_display_close(d);
    fxp_emu_free(emu);
    fxp_linux_close(lx);
    for (i = 0; i < 2; i++) free(mem[i]);
    for (i = 0; i < 4; i++) free(band_mem[i]);
    free(zmem);
    free(async_mem);
    free(d);
    free(ctx);
    return 0;
}
