/* Runs inside the `make test-vm` guest: the Linux transport against a real kernel's
 * gpio-sim chip ("fixel-sim": 0 DC "fixel-dc", 1 RESET "fixel-reset", 2 backlight
 * "fixel-bl", 3 TE input "fixel-te" driven through its pull, 4 SCK, 5 MOSI, 6 CS taken by
 * spi-gpio) and /dev/spidev0.0 on spi-gpio.
 *   vm_test SIM_SYSFS_DIR     (the gpiochip directory holding sim_gpioN/)
 * Outputs are read back through sim_gpioN/value. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include <linux/spi/spidev.h>
#include <pthread.h>

#include "fixel.h"
#include "fixel_port.h"
#include "../check.h"

static const char *sim;

static int sim_value(int line)
{
    char path[512], buf[8] = {0};
    int fd, n;
    snprintf(path, sizeof path, "%s/sim_gpio%d/value", sim, line);
    fd = open(path, O_RDONLY);
    if (fd < 0) return -1;
    n = (int)read(fd, buf, sizeof buf - 1);
    close(fd);
    return n > 0 ? buf[0] - '0' : -1;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

/* The panel's TE output, played by gpio-sim: the input's pull goes up (a rising edge,
 * delivered as an edge event) and down again every period. */
static int sim_pull(int line, const char *v)
{
    char path[512];
    int fd, ok;
    snprintf(path, sizeof path, "%s/sim_gpio%d/pull", sim, line);
    fd = open(path, O_WRONLY);
    if (fd < 0) return -1;
    ok = write(fd, v, strlen(v)) == (ssize_t)strlen(v);
    close(fd);
    return ok ? 0 : -1;
}

typedef struct te_gen {
    int pulses, period_ms;
    volatile int stop;
    double rise[64];
    int n;
} te_gen;

static void sleep_ms(int ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (long)(ms % 1000) * 1000000L;
    nanosleep(&ts, NULL);
}

static void *te_thread(void *arg)
{
    te_gen *g = (te_gen *)arg;
    int i;
    for (i = 0; i < g->pulses && !g->stop && i < 64; i++) {
        sleep_ms(g->period_ms - 2);
        g->rise[g->n] = now_s();
        if (sim_pull(3, "pull-up") == 0) g->n++;
        sleep_ms(2);
        sim_pull(3, "pull-down");
    }
    return NULL;
}

static fxp_linux_config config(uint8_t mode)
{
    fxp_linux_config c;
    memset(&c, 0, sizeof c);
    c.spidev = "/dev/spidev0.0";
    c.mode = mode;
    c.cmd_hz = 500000;
    c.pixel_hz = 1000000;
    c.dc.name = "fixel-dc";                 /* by line name */
    c.dc.offset = 0;
    c.reset.chip = "fixel-sim";            /* by chip label (v1) / path (v2), offset */
    c.reset.offset = 1;
    c.backlight.name = "fixel-bl";
    c.backlight.offset = 0;
    c.te.name = "fixel-te";                 /* input with rising-edge events */
    c.consumer = "fixel-vm";
    return c;
}

int main(int argc, char **argv)
{
    char err[256];
    fxp_linux_config c;
    fxp_linux *l, *l2;
    fxp_transport *t;
    fxp_display d;
    uint32_t bufsiz;
    if (argc < 3) {
        fprintf(stderr, "usage: vm_test SIM_SYSFS_DIR CHIP_DEV\n");
        return 2;
    }
    sim = argv[1];
    printf("vm-test: %s, chip %s, sysfs %s\n", fxp_linux_gpiod_api(), argv[2], sim);
    c = config(3);
    /* RESET by the chip's label with both APIs (v2 has no label lookup of its own), DC
     * and backlight by line name: nothing depends on how the chips were numbered */
    sim_pull(3, "pull-down");
    l = fxp_linux_open(&c, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (l == NULL) return CHECK_END("vm-test");
    t = fxp_linux_transport(l);
    bufsiz = fxp_linux_bufsiz(l);
    printf("vm-test: spidev bufsiz %u\n", bufsiz);
    /* initial levels: DC high (data), RESET released (high), backlight off */
    CHECK_EQ(sim_value(0), 1);
    CHECK_EQ(sim_value(1), 1);
    CHECK_EQ(sim_value(2), 0);
    CHECK_EQ(sim_value(6), 1);   /* CS idle high */
    /* toggled and read back */
    CHECK_EQ(t->line(t->user, FXP_LINE_RESET, 1), 0);
    CHECK_EQ(sim_value(1), 0);
    CHECK_EQ(t->line(t->user, FXP_LINE_RESET, 0), 0);
    CHECK_EQ(sim_value(1), 1);
    CHECK_EQ(t->line(t->user, FXP_LINE_BACKLIGHT, 1), 0);
    CHECK_EQ(sim_value(2), 1);
    CHECK_EQ(t->command(t->user, FXP_CMD_NOP), 0);
    CHECK_EQ(sim_value(0), 0);   /* DC low after a command */
    CHECK_EQ(t->data(t->user, "\x00\x01", 2, 0), 0);
    CHECK_EQ(sim_value(0), 1);   /* and high for data */
    CHECK_EQ(sim_value(6), 1);
    /* a second request of the same lines is refused with a message naming the holder */
    l2 = fxp_linux_open(&c, err, sizeof err);
    CHECK(l2 == NULL);
    CHECK_MSG(strstr(err, "busy") && strstr(err, "fixel-vm"), "%s", err);
    printf("vm-test: second open: %s\n", err);
    fxp_linux_close(l2);
    /* the SPI lines belong to spi-gpio */
    {
        fxp_linux_config c2 = config(0);
        c2.dc.name = NULL;
        c2.dc.chip = c.reset.chip;
        c2.dc.offset = 6;
        c2.reset.chip = NULL;
        c2.backlight.name = NULL;
        l2 = fxp_linux_open(&c2, err, sizeof err);
        CHECK(l2 == NULL);
        CHECK_MSG(strstr(err, "busy") != NULL, "%s", err);
        printf("vm-test: CS line: %s\n", err);
        fxp_linux_close(l2);
    }
    /* mode 3 and the speed as the driver reports them */
    {
        int fd = open("/dev/spidev0.0", O_RDWR);
        uint8_t mode = 0;
        uint32_t hz = 0;
        uint8_t *big = (uint8_t *)calloc(1, bufsiz + 1);
        struct spi_ioc_transfer tr;
        CHECK(fd >= 0);
        CHECK_EQ(ioctl(fd, SPI_IOC_RD_MODE, &mode), 0);
        CHECK_EQ(mode, 3);
        CHECK_EQ(ioctl(fd, SPI_IOC_RD_MAX_SPEED_HZ, &hz), 0);
        CHECK_EQ(hz, 1000000);
        /* one transfer over bufsiz is refused: the transport must chunk */
        memset(&tr, 0, sizeof tr);
        tr.tx_buf = (uint64_t)(uintptr_t)big;
        tr.len = bufsiz + 1;
        tr.speed_hz = 1000000;
        CHECK(ioctl(fd, SPI_IOC_MESSAGE(1), &tr) < 0 && errno == EMSGSIZE);
        tr.len = bufsiz;
        CHECK_EQ(ioctl(fd, SPI_IOC_MESSAGE(1), &tr), (int)bufsiz);
        free(big);
        close(fd);
    }
    /* a panel brought up and whole frames sent: far more than bufsiz, so chunked */
    {
        const fxp_panel *p = fxp_panel_find("ili9341");
        fxp_panel q = *p;
        fx_buffer fb;
        fx_context ctx;
        static uint16_t px[240 * 320];
        fx_rect r = {0, 0, 240, 320};
        double t0, t1;
        q.cmd_hz = 500000;
        q.pixel_hz = 1000000;
        CHECK_MSG(fxp_display_open(&d, &q, t, 0) == 0, "%s", fxp_display_error(&d));
        CHECK_EQ(sim_value(1), 1);   /* out of reset */
        fx_buffer_init(&fb, FX_RGB565_BE, 240, 320, px, sizeof px);
        fx_init(&ctx);
        fx_attach(&ctx, FX_COLOR_BACK, &fb);
        fx_clear_color(&ctx, FX_ONE, 0, FX_ONE / 2, FX_ONE);
        fx_clear(&ctx, FX_COLOR_BUFFER_BIT);
        /* TE: no edge yet -> timeout; edges from gpio-sim -> each wait returns after one */
        CHECK(t->caps & FXP_CAN_TE);
        {
            double a = now_s();
            CHECK_EQ(t->wait_te(t->user, 60000), FXP_ETIMEDOUT);
            CHECK(now_s() - a >= 0.055);
        }
        {
            te_gen g;
            pthread_t th;
            int k, got = 0;
            double worst = 0;
            memset(&g, 0, sizeof g);
            g.pulses = 40;
            g.period_ms = 30;
            CHECK_EQ(pthread_create(&th, NULL, te_thread, &g), 0);
            for (k = 0; k < 5; k++) {
                int rc = t->wait_te(t->user, 500000);
                double at = now_s();
                int last = g.n;   /* edges raised so far (the waker may be counted late) */
                if (rc == 0) got++;
                if (rc == 0 && last > 0 && at - g.rise[last - 1] > worst) worst = at - g.rise[last - 1];
                CHECK_EQ(rc, 0);
            }
            /* a flush with TE on waits for the next edge too */
            CHECK_MSG(fxp_display_te(&d, 1, 0, 500000) == 0, "%s", fxp_display_error(&d));
            {
                fx_rect small = {0, 0, 8, 8};
                CHECK_MSG(fxp_flush_rect(&d, &fb, &small) == 0, "%s", fxp_display_error(&d));
                CHECK_EQ(d.stats.te_waits, 1);
            }
            g.stop = 1;
            pthread_join(th, NULL);
            CHECK_EQ(got, 5);
            printf("vm-test: TE through gpio-sim edge events: %d waits returned, worst %.1f ms "
                   "after the edge was raised (TCG)\n", got, worst * 1e3);
            CHECK_EQ(fxp_display_te(&d, 0, 0, 0), 0);
        }
        t0 = now_s();
        d.stats.pixel_bytes = 0;
        CHECK_MSG(fxp_flush_rect(&d, &fb, &r) == 0, "%s", fxp_display_error(&d));
        t1 = now_s();
        CHECK_EQ(d.stats.pixel_bytes, 240 * 320 * 2);
        CHECK(240u * 320 * 2 > bufsiz);
        {
            /* what the bus really moved: spi-gpio bit-bangs as fast as the CPU toggles
             * (its per-bit delay is empty), whatever speed_hz says: the measurement, not
             * the request, is what the cost model should believe */
            fxp_linux_info info;
            double mbps;
            fxp_linux_get_info(l, &info);
            CHECK(info.measured_bytes >= 240u * 320 * 2);
            mbps = info.measured_ns ? (double)info.measured_bytes * 8e3 / (double)info.measured_ns : 0;
            CHECK(mbps > 0.01);
            CHECK_EQ(info.exact, 0);   /* spi-gpio: the clock is not known exactly */
            printf("vm-test: pixels measured at %.3f Mbit/s on spi-gpio (1 MHz asked)\n", mbps);
        }
        printf("vm-test: %u-byte frame through spidev (bufsiz %u: %u transfers) in %.2f s "
               "(spi-gpio bit-banging gpio-sim under TCG)\n", 240 * 320 * 2, bufsiz,
               (240 * 320 * 2 + bufsiz - 1) / bufsiz, t1 - t0);
        /* a band through the sender thread: fxp_flush_band returns while spidev moves it */
        {
            static uint16_t bandmem[240 * 32];
            fx_buffer band;
            double a, b, c2;
            fx_buffer_init(&band, FX_RGB565_BE, 240, 32, bandmem, sizeof bandmem);
            d.stats.pixel_bytes = 0;
            a = now_s();
            CHECK_MSG(fxp_flush_band(&d, &band, 64, 32) == 0, "%s", fxp_display_error(&d));
            b = now_s();
            /* handed to the sender thread, not sent in the call: how much of the transfer
             * overlaps is a timing figure (printed below), never asserted (TCG scheduling
             * on a loaded CI machine decides it) */
            CHECK_EQ(d.pending, 1);
            CHECK_MSG(fxp_display_wait(&d) == 0, "%s", fxp_display_error(&d));
            c2 = now_s();
            CHECK_EQ(d.pending, 0);
            CHECK_EQ(d.stats.pixel_bytes, 240 * 32 * 2);
            printf("vm-test: 240x32 band: fxp_flush_band returned after %.1f ms, the transfer "
                   "ended %.1f ms later (sender thread)\n", (b - a) * 1e3, (c2 - b) * 1e3);
        }
        CHECK_EQ(fxp_display_backlight(&d, 1), 0);
        CHECK_EQ(sim_value(2), 1);
        CHECK_EQ(sim_value(6), 1);   /* CS released after the frame */
        CHECK_EQ(sim_value(0), 1);
    }
    fxp_linux_close(l);
    return CHECK_END("vm-test");
}
