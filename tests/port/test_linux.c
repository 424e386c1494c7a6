/* The Linux transport without hardware: spidev replaced through fxp_linux_sys (chunking
 * to bufsiz, EINTR, short transfers, clocks and word sizes per phase, mode read-back),
 * and the GPIO error paths against what this machine has (no such chip, no such line
 * name).  Built twice: against libgpiod v1 and v2.  The real kernel: `make test-vm`. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <linux/spi/spidev.h>
#include <pthread.h>
#include <sys/ioctl.h>
#include <time.h>

#include "fixel_port.h"
#include "../check.h"

typedef struct fake {
    uint8_t mode;
    uint8_t force_mode;     /* read back a different mode */
    uint32_t speed;
    int eintr_every;        /* fail every n-th transfer with EINTR (before moving data) */
    int short_every;        /* move only half of every n-th transfer */
    int fail_emsgsize_over; /* EMSGSIZE beyond this many bytes (the driver's bufsiz) */
    int calls;
    uint8_t *got;
    size_t ngot, cap;
    unsigned transfers, eintrs, shorts;
    uint32_t max_len;
    uint32_t speeds[2];     /* speed of 1-byte transfers, of longer ones */
    uint8_t bpw_seen[2];
    int only8;              /* the controller takes 8-bit words only (spi-bcm2835) */
    unsigned bpw16_transfers;
    /* hold: transfers block until released (a slow bus, to see the overlap) */
    int hold, released, in_transfer;
    pthread_mutex_t mu;
    pthread_cond_t cv;
} fake;

static int fake_ioctl(void *user, int fd, unsigned long req, void *arg)
{
    fake *f = (fake *)user;
    (void)fd;
    if (req == SPI_IOC_WR_MODE) {
        f->mode = *(uint8_t *)arg;
        return 0;
    }
    if (req == SPI_IOC_RD_MODE) {
        *(uint8_t *)arg = f->force_mode ? f->force_mode : f->mode;
        return 0;
    }
    if (req == SPI_IOC_WR_BITS_PER_WORD) {
        if (f->only8 && *(uint8_t *)arg != 8) {
            errno = EINVAL;   /* spi_setup: bits_per_word not in the controller's mask */
            return -1;
        }
        return 0;
    }
    if (req == SPI_IOC_WR_MAX_SPEED_HZ) {
        f->speed = *(uint32_t *)arg;
        return 0;
    }
    if (req == SPI_IOC_RD_MAX_SPEED_HZ) {
        *(uint32_t *)arg = f->speed;
        return 0;
    }
    if (req == SPI_IOC_MESSAGE(1)) {
        struct spi_ioc_transfer *tr = (struct spi_ioc_transfer *)arg;
        uint32_t n = tr->len;
        if (f->hold) {
            pthread_mutex_lock(&f->mu);
            f->in_transfer = 1;
            pthread_cond_broadcast(&f->cv);
            while (!f->released) pthread_cond_wait(&f->cv, &f->mu);
            f->in_transfer = 0;
            pthread_mutex_unlock(&f->mu);
        }
        f->calls++;
        if (tr->bits_per_word == 16) f->bpw16_transfers++;
        if (f->only8 && tr->bits_per_word != 0 && tr->bits_per_word != 8) {
            errno = EINVAL;
            return -1;
        }
        if (f->fail_emsgsize_over && n > (uint32_t)f->fail_emsgsize_over) {
            errno = EMSGSIZE;
            return -1;
        }
        if (f->eintr_every && f->calls % f->eintr_every == 0) {
            f->eintrs++;
            errno = EINTR;
            return -1;
        }
        if (f->short_every && f->calls % f->short_every == 0 && n >= 4) {
            n /= 2;
            f->shorts++;
        }
        if (f->ngot + n > f->cap) {
            f->cap = (f->ngot + n) * 2;
            f->got = (uint8_t *)realloc(f->got, f->cap);
        }
        memcpy(f->got + f->ngot, (const void *)(uintptr_t)tr->tx_buf, n);
        f->ngot += n;
        f->transfers++;
        if (tr->len > f->max_len) f->max_len = tr->len;
        f->speeds[tr->len > 1] = tr->speed_hz;
        f->bpw_seen[tr->len > 1] = tr->bits_per_word;
        return (int)n;
    }
    errno = ENOTTY;
    return -1;
}

static fxp_linux_config base_config(void)
{
    fxp_linux_config c;
    memset(&c, 0, sizeof c);
    c.spidev = "/dev/null";
    c.cmd_hz = 10000000;
    c.pixel_hz = 62500000;
    return c;
}

static void test_chunking(void)
{
    static uint8_t frame[320 * 240 * 2];
    unsigned bufsizes[3] = {4096, 1000, 65536};
    unsigned k;
    size_t i;
    char err[256];
    for (i = 0; i < sizeof frame; i++) frame[i] = (uint8_t)(i * 7 + (i >> 9));
    for (k = 0; k < 3; k++) {
        fake f;
        fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
        fxp_linux_config c = base_config();
        fxp_linux *l;
        fxp_transport *t;
        memset(&f, 0, sizeof f);
        sys.user = &f;
        c.bufsiz = bufsizes[k];
        c.mode = 3;
        f.eintr_every = 3;
        f.short_every = 2;
        f.fail_emsgsize_over = (int)bufsizes[k];
        l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
        CHECK_MSG(l != NULL, "%s", err);
        if (l == NULL) continue;
        CHECK_EQ(f.mode, 3);
        CHECK_EQ(f.speed, 62500000);
        CHECK_EQ(fxp_linux_bufsiz(l), bufsizes[k]);
        t = fxp_linux_transport(l);
        CHECK_EQ(t->command(t->user, FXP_CMD_RAMWR), 0);
        CHECK_EQ(t->data(t->user, frame, sizeof frame, FXP_DATA_PIXELS), 0);
        /* every byte arrived once, in order, in transfers no larger than bufsiz */
        CHECK_EQ(f.ngot, 1 + sizeof frame);
        CHECK(f.got[0] == FXP_CMD_RAMWR);
        CHECK(memcmp(f.got + 1, frame, sizeof frame) == 0);
        CHECK(f.max_len <= bufsizes[k]);
        CHECK(f.eintrs > 0);
        CHECK(f.shorts > 0);
        CHECK_EQ(f.speeds[0], 10000000);   /* the command byte at the command clock */
        CHECK_EQ(f.speeds[1], 62500000);   /* pixels at the pixel clock */
        CHECK_EQ(f.bpw_seen[1], 8);
        CHECK(f.transfers >= 1 + (sizeof frame + bufsizes[k] - 1) / bufsizes[k]);
        {
            fxp_linux_info info;
            fxp_linux_get_info(l, &info);
            /* the pixel bytes timed once each (pieces under 256 bytes are not) */
            CHECK(info.measured_bytes <= sizeof frame && info.measured_bytes >= sizeof frame * 99 / 100);
        }
        fxp_linux_close(l);
        free(f.got);
    }
    /* 16-bit words: pixels of a little-endian RGB565 buffer go as words, never split */
    {
        fake f;
        fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
        fxp_linux_config c = base_config();
        fxp_linux *l;
        fxp_transport *t;
        uint16_t words[3001];
        memset(&f, 0, sizeof f);
        sys.user = &f;
        c.bufsiz = 1001;   /* odd: chunks must still hold whole words */
        c.bits_per_word = 16;
        f.short_every = 3;
        for (i = 0; i < 3001; i++) words[i] = (uint16_t)(i * 37);
        l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
        CHECK_MSG(l != NULL, "%s", err);
        if (l) {
            t = fxp_linux_transport(l);
            CHECK(t->caps & FXP_CAN_WORDS16);
            CHECK_EQ(t->data(t->user, words, sizeof words, FXP_DATA_PIXELS | FXP_DATA_WORDS16), 0);
            CHECK_EQ(f.ngot, sizeof words);
            CHECK(memcmp(f.got, words, sizeof words) == 0);
            CHECK_EQ(f.bpw_seen[1], 16);
            CHECK(f.max_len <= 1000);
            CHECK(t->data(t->user, words, 3, FXP_DATA_PIXELS | FXP_DATA_WORDS16) < 0);
            fxp_linux_close(l);
        }
        free(f.got);
    }
    /* a driver that refuses the transfer size names the cause */
    {
        fake f;
        fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
        fxp_linux_config c = base_config();
        fxp_linux *l;
        fxp_transport *t;
        memset(&f, 0, sizeof f);
        sys.user = &f;
        c.bufsiz = 8192;   /* configured larger than the driver's */
        f.fail_emsgsize_over = 4096;
        l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
        CHECK(l != NULL);
        if (l) {
            t = fxp_linux_transport(l);
            CHECK(t->data(t->user, frame, 8192, FXP_DATA_PIXELS) < 0);
            CHECK_MSG(strstr(t->error(t->user), "bufsiz") != NULL, "%s", t->error(t->user));
            fxp_linux_close(l);
        }
        free(f.got);
    }
    /* a mode the controller does not take is reported */
    {
        fake f;
        fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
        fxp_linux_config c = base_config();
        memset(&f, 0, sizeof f);
        sys.user = &f;
        f.force_mode = 1;
        c.mode = 3;
        CHECK(fxp_linux_open_sys(&c, &sys, 99, err, sizeof err) == NULL);
        CHECK_MSG(strstr(err, "SPI mode") != NULL, "%s", err);
        c.mode = 2;
        CHECK(fxp_linux_open_sys(&c, &sys, 99, err, sizeof err) == NULL);
        CHECK_MSG(strstr(err, "mode 2") != NULL, "%s", err);
    }
}

/* A display flushed through the fake spidev: the bytes are the window and the frame. */
static void test_display_over_fake(void)
{
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_display d;
    fx_buffer fb;
    static uint16_t px[240 * 240];
    char err[256];
    size_t i;
    memset(&f, 0, sizeof f);
    sys.user = &f;
    c.bufsiz = 4096;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return;
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("st7789-240x240"), fxp_linux_transport(l), 0), 0);
    for (i = 0; i < 240 * 240; i++) px[i] = (uint16_t)(i * 2654435761u >> 16);
    fx_buffer_init(&fb, FX_RGB565_BE, 240, 240, px, sizeof px);
    f.ngot = 0;
    CHECK_EQ(fxp_flush_full(&d, &fb), 0);
    /* CASET 0..239, RASET 0..239, RAMWR, then the frame untouched */
    {
        static const uint8_t head[] = {0x2A, 0, 0, 0, 239, 0x2B, 0, 0, 0, 239, 0x2C};
        CHECK_EQ(f.ngot, sizeof head + sizeof px);
        CHECK(memcmp(f.got, head, sizeof head) == 0);
        CHECK(memcmp(f.got + sizeof head, px, sizeof px) == 0);
    }
    fxp_linux_close(l);
    free(f.got);
}

/* Defect 4: 16-bit words asked of a controller that has 8 only: the open succeeds, the
 * pixels go as 8-bit words byte-swapped (mipi_dbi's swap_bytes), the wire is the same. */
static void test_words16_fallback(void)
{
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_display d;
    fxp_linux_info info;
    fx_buffer fb;
    static uint16_t px[240 * 320];
    char err[256];
    size_t i;
    memset(&f, 0, sizeof f);
    f.only8 = 1;
    sys.user = &f;
    c.bits_per_word = 16;
    c.bufsiz = 4096;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return;
    fxp_linux_get_info(l, &info);
    CHECK_EQ(info.words16_refused, 1);
    CHECK_EQ(info.bits_per_word, 8);
    CHECK(!(fxp_linux_transport(l)->caps & FXP_CAN_WORDS16));
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("ili9341"), fxp_linux_transport(l), 0), 0);
    for (i = 0; i < 240 * 320; i++) px[i] = (uint16_t)(i * 40503u);
    fx_buffer_init(&fb, FX_RGB565, 240, 320, px, sizeof px);   /* host order */
    f.ngot = 0;
    CHECK_MSG(fxp_flush_full(&d, &fb) == 0, "%s", fxp_display_error(&d));
    CHECK_EQ(f.bpw16_transfers, 0);
    CHECK_EQ(f.ngot, 11 + sizeof px);
    {
        int same = 1;
        for (i = 0; i < 240 * 320 && same; i++)
            same = f.got[11 + 2 * i] == (uint8_t)(px[i] >> 8) && f.got[12 + 2 * i] == (uint8_t)px[i];
        CHECK(same);   /* MSB first on the wire, as 16-bit words would have been */
    }
    fxp_linux_close(l);
    free(f.got);
}

/* Defect 5: the display applies the panel's SPI mode (3 for the CS-less 240x240). */
static void test_panel_mode(void)
{
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_display d;
    char err[256];
    memset(&f, 0, sizeof f);
    sys.user = &f;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return;
    CHECK_EQ(f.mode, 0);
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("st7789-240x240"), fxp_linux_transport(l), 0), 0);
    CHECK_EQ(f.mode, 3);
    f.force_mode = 1;   /* a controller that cannot: the open says so */
    CHECK(fxp_display_open(&d, fxp_panel_find("ili9341"), fxp_linux_transport(l), 0) < 0);
    CHECK_MSG(strstr(fxp_display_error(&d), "SPI mode") != NULL, "%s", fxp_display_error(&d));
    fxp_linux_close(l);
    free(f.got);
}

static int mkfile(const char *path, const char *text, size_t n)
{
    FILE *fp = fopen(path, "wb");
    if (fp == NULL) return -1;
    fwrite(text, 1, n, fp);
    return fclose(fp);
}

static void mkdirs(const char *path)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", path);
    if (system(cmd) != 0) printf("  mkdir -p %s failed\n", path);
}

/* Defect 7: spi-bcm2835's SCK is the core clock over an even divider. */
static void test_real_clock(const char *tmp)
{
    char root[512], path[700], err[256];
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_linux_info info;
    CHECK_EQ(fxp_bcm2835_spi_hz(400000000, 62500000), 50000000);   /* cdiv 7 -> 8 */
    CHECK_EQ(fxp_bcm2835_spi_hz(400000000, 10000000), 10000000);   /* 40 */
    CHECK_EQ(fxp_bcm2835_spi_hz(250000000, 32000000), 31250000);   /* 8 */
    CHECK_EQ(fxp_bcm2835_spi_hz(400000000, 80000000), 66666666);   /* 5 -> 6 */
    CHECK_EQ(fxp_bcm2835_spi_hz(400000000, 300000000), 200000000); /* clk / 2 at most */
    CHECK_EQ(fxp_bcm2835_spi_hz(400000000, 1000), 400000000 / 65536); /* slowest */
    snprintf(root, sizeof root, "%s/sysfs", tmp);
    snprintf(path, sizeof path, "%s/class/spidev/spidev0.0/device", root);
    mkdirs(path);
    snprintf(path, sizeof path, "%s/class/spidev/spidev0.0/of_node", root);
    mkdirs(path);
    snprintf(path, sizeof path, "%s/class/spidev/spidev0.0/of_node/compatible", root);
    CHECK_EQ(mkfile(path, "brcm,bcm2835-spi\0", 17), 0);
    memset(&f, 0, sizeof f);
    sys.user = &f;
    sys.sysfs = root;
    c.spidev = "/dev/spidev0.0";
    c.controller_hz = 400000000;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l) {
        fxp_linux_get_info(l, &info);
        CHECK(strcmp(info.controller, "spi-bcm2835") == 0);
        CHECK_EQ(info.exact, 1);
        CHECK_EQ(info.requested_pixel_hz, 62500000);
        CHECK_EQ(info.pixel_hz, 50000000);
        CHECK_EQ(info.cmd_hz, 10000000);
        printf("  bcm2835 at 400 MHz: 62.5 MHz asked -> %u Hz on the wire\n", info.pixel_hz);
        fxp_linux_close(l);
    }
    /* the core clock from debugfs when not given */
    snprintf(path, sizeof path, "%s/kernel/debug/clk/vpu", root);
    mkdirs(path);
    snprintf(path, sizeof path, "%s/kernel/debug/clk/vpu/clk_rate", root);
    CHECK_EQ(mkfile(path, "250000000\n", 10), 0);
    c.controller_hz = 0;
    c.pixel_hz = 40000000;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l) {
        fxp_linux_get_info(l, &info);
        CHECK_EQ(info.controller_hz, 250000000);
        CHECK_EQ(info.pixel_hz, 31250000);   /* 40 MHz: cdiv 7 -> 8 */
        fxp_linux_close(l);
    }
    /* another controller: the requested clock, said to be unverified */
    sys.sysfs = tmp;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK(l != NULL);
    if (l) {
        fxp_linux_get_info(l, &info);
        CHECK_EQ(info.exact, 0);
        CHECK_EQ(info.pixel_hz, 40000000);
        fxp_linux_close(l);
    }
    free(f.got);
}

/* PWM backlight through /sys/class/pwm (a copy of its files under tmp). */
static void test_pwm(const char *tmp)
{
    char root[512], path[700], err[256], buf[64];
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_display d;
    FILE *fp;
    snprintf(root, sizeof root, "%s/sysfs-pwm", tmp);
    snprintf(path, sizeof path, "rm -rf '%s'", root);   /* from scratch: pwm1 not exported */
    if (system(path) != 0) printf("  %s failed\n", path);
    snprintf(path, sizeof path, "%s/class/pwm/pwmchip0", root);
    mkdirs(path);
    snprintf(path, sizeof path, "%s/class/pwm/pwmchip0/export", root);
    CHECK_EQ(mkfile(path, "", 0), 0);
    memset(&f, 0, sizeof f);
    sys.user = &f;
    sys.sysfs = root;
    c.pwm = "pwmchip0:1";
    /* export written, but no kernel to make pwm1 appear: the error says so */
    CHECK(fxp_linux_open_sys(&c, &sys, 99, err, sizeof err) == NULL);
    CHECK_MSG(strstr(err, "pwm1") && strstr(err, "export"), "%s", err);
    fp = fopen(path, "r");
    CHECK(fp && fgets(buf, sizeof buf, fp) && strcmp(buf, "1\n") == 0);
    if (fp) fclose(fp);
    snprintf(path, sizeof path, "%s/class/pwm/pwmchip0/pwm1", root);
    mkdirs(path);
    c.pwm_period_ns = 50000;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return;
    CHECK_EQ(fxp_display_open(&d, fxp_panel_find("ili9341"), fxp_linux_transport(l), 0), 0);
    CHECK_EQ(fxp_display_brightness(&d, 250), 0);
    {
        const char *names[3] = {"period", "duty_cycle", "enable"};
        const char *want[3] = {"50000\n", "12500\n", "1\n"};
        int k;
        for (k = 0; k < 3; k++) {
            snprintf(path, sizeof path, "%s/class/pwm/pwmchip0/pwm1/%s", root, names[k]);
            fp = fopen(path, "r");
            buf[0] = 0;
            if (fp) {
                if (!fgets(buf, sizeof buf, fp)) buf[0] = 0;
                fclose(fp);
            }
            CHECK_MSG(strcmp(buf, want[k]) == 0, "%s: '%s'", names[k], buf);
        }
    }
    CHECK_EQ(fxp_display_backlight(&d, 0), 0);   /* no backlight line: PWM off */
    fxp_linux_close(l);
    free(f.got);
}

/* Bands on Linux: data_start hands the band to the sender thread and returns while the
 * transfer runs (here: held until released), the next bus call waits for it. */
static void test_background(void)
{
    fake f;
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fxp_linux_config c = base_config();
    fxp_linux *l;
    fxp_transport *t;
    static uint8_t band[320 * 16 * 2];
    char err[256];
    size_t i;
    memset(&f, 0, sizeof f);
    pthread_mutex_init(&f.mu, NULL);
    pthread_cond_init(&f.cv, NULL);
    sys.user = &f;
    c.bufsiz = 65536;
    l = fxp_linux_open_sys(&c, &sys, 99, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return;
    t = fxp_linux_transport(l);
    for (i = 0; i < sizeof band; i++) band[i] = (uint8_t)(i * 13);
    CHECK(t->data_start != NULL && t->data_wait != NULL);
    CHECK_EQ(t->command(t->user, FXP_CMD_RAMWR), 0);
    pthread_mutex_lock(&f.mu);
    f.hold = 1;
    pthread_mutex_unlock(&f.mu);
    CHECK_EQ(t->data_start(t->user, band, sizeof band, FXP_DATA_PIXELS), 0);
    /* returned: the transfer is running (or about to), nothing has arrived yet */
    pthread_mutex_lock(&f.mu);
    while (!f.in_transfer) pthread_cond_wait(&f.cv, &f.mu);
    CHECK_EQ(f.ngot, 1);
    f.released = 1;
    pthread_cond_broadcast(&f.cv);
    pthread_mutex_unlock(&f.mu);
    CHECK_EQ(t->data_wait(t->user), 0);
    CHECK_EQ(f.ngot, 1 + sizeof band);
    CHECK(memcmp(f.got + 1, band, sizeof band) == 0);
    CHECK_EQ(f.speeds[1], 62500000);
    fxp_linux_close(l);
    free(f.got);
}

static void test_gpio_errors(void)
{
    char err[256];
    fxp_linux_config c = base_config();
    fxp_linux_sys sys = {fake_ioctl, NULL, NULL};
    fake f;
    memset(&f, 0, sizeof f);
    sys.user = &f;
    /* no such chip */
    c.dc.chip = "gpiochip-fixel-none";
    c.dc.offset = 3;
    CHECK(fxp_linux_open_sys(&c, &sys, 99, err, sizeof err) == NULL);
    CHECK_MSG(strstr(err, "DC line") && strstr(err, "gpiochip-fixel-none"), "%s", err);
    printf("  no chip:  %s\n", err);
    /* no such line name */
    c.dc.chip = NULL;
    c.reset.name = "fixel-no-such-line";
    c.dc.name = "fixel-no-such-dc";
    CHECK(fxp_linux_open_sys(&c, &sys, 99, err, sizeof err) == NULL);
    CHECK_MSG(strstr(err, "fixel-no-such-dc") && strstr(err, "no GPIO chip"), "%s", err);
    printf("  no line:  %s\n", err);
    /* no spidev */
    c = base_config();
    c.spidev = "/dev/spidev-fixel-none";
    CHECK(fxp_linux_open(&c, err, sizeof err) == NULL);
    CHECK_MSG(strstr(err, "/dev/spidev-fixel-none") != NULL, "%s", err);
    printf("  no spidev: %s\n", err);
    /* without a DC line the real transport refuses */
    c.spidev = "/dev/null";
    CHECK(fxp_linux_open(&c, err, sizeof err) == NULL);
    printf("  /dev/null: %s\n", err);
}

int main(int argc, char **argv)
{
    const char *tmp = argc > 1 ? argv[1] : "/tmp";
    printf("Linux transport built against %s\n", fxp_linux_gpiod_api());
    test_chunking();
    test_display_over_fake();
    test_words16_fallback();
    test_panel_mode();
    test_real_clock(tmp);
    test_pwm(tmp);
    test_background();
    test_gpio_errors();
    return CHECK_END(fxp_linux_gpiod_api());
}
