/* The Linux transport: pixels through spidev (SPI_IOC_MESSAGE, chunked to the driver's
 * bufsiz, EINTR and short transfers retried), DC / RESET / backlight / power through
 * libgpiod.  FXP_GPIOD_V2 (set by port/port.mk from `pkg-config --atleast-version=2.0
 * libgpiod`) selects the v2 API (Debian 13, bookworm-backports); otherwise the v1 API
 * (Debian 12's 1.6).  Every line request is held until fxp_linux_close: gpio-sim and
 * some drivers return a released output to its default level. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include <gpiod.h>
#include <linux/spi/spidev.h>

#include "fixel_port.h"

#ifndef FXP_GPIOD_V2
#define FXP_GPIOD_V2 0
#endif

/* lines[0..3] are the fxp_line outputs, lines[LINE_TE] the TE input */
#define LINE_TE 4
#define NLINES 5
static const char *const line_names[NLINES] = {"DC", "RESET", "backlight", "power", "TE"};

typedef struct fxp_gpio_req {
    int wired;
    int invert;             /* physical level = active ^ invert */
    char desc[96];          /* "DC (gpiochip0:25)" for messages */
#if FXP_GPIOD_V2
    struct gpiod_line_request *req;
    unsigned int offset;
    struct gpiod_edge_event_buffer *events;
#else
    struct gpiod_chip *chip;
    struct gpiod_line *line;
    int from_find;          /* found by name: close with gpiod_line_close_chip */
#endif
} fxp_gpio_req;

struct fxp_linux {
    fxp_transport t;
    fxp_linux_sys sys;
    int fd, own_fd;
    uint8_t mode, bpw;
    uint32_t cmd_hz, pixel_hz, bufsiz;
    int dc_level;
    fxp_gpio_req lines[NLINES];
    char sysfs[256];
    fxp_linux_info info;
    uint8_t no_cs;
    /* PWM backlight: the channel's directory and period */
    char pwm_dir[360];
    uint32_t pwm_period;
    /* background transfers (data_start): one sender thread, one job at a time */
    pthread_t sender;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int sender_up, job, job_stop, job_rc;
    const uint8_t *job_p;
    size_t job_n;
    uint32_t job_hz;
    uint8_t job_bpw;
    char err[256];
};

const char *fxp_linux_gpiod_api(void)
{
    return FXP_GPIOD_V2 ? "libgpiod v2" : "libgpiod v1";
}

static void setf(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (err == NULL || errlen == 0) return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

static const char *errno_hint(int e)
{
    switch (e) {
    case ENOENT: return " (no such device: check the name, `ls /dev/gpiochip* /dev/spidev*`)";
    case EBUSY: return " (line busy: another program or a kernel driver holds it, see gpioinfo)";
    case EACCES:
    case EPERM: return " (permission denied: run as root or add the user to the gpio/spi group)";
    case EINVAL: return " (invalid: offset beyond the chip's lines or unsupported setting)";
    default: return "";
    }
}

static int errno_code(int e)
{
    switch (e) {
    case ENOENT:
    case ENODEV:
    case ENXIO: return FXP_ENODEV;
    case EBUSY: return FXP_EBUSY;
    case EACCES:
    case EPERM: return FXP_EPERM;
    default: return FXP_EIO;
    }
}

static int sys_ioctl(fxp_linux *l, unsigned long req, void *arg)
{
    if (l->sys.ioctl) return l->sys.ioctl(l->sys.user, l->fd, req, arg);
    return ioctl(l->fd, req, arg);
}

/* ---- GPIO ---------------------------------------------------------------------------- */
#if FXP_GPIOD_V2
/* A chip by path, number, device name or label (v2 has no lookup by label of its own:
 * every /dev/gpiochip* is asked for its label). */
static struct gpiod_chip *open_chip_v2(const char *chip, char *path, size_t plen)
{
    struct gpiod_chip *c;
    DIR *dir;
    struct dirent *ent;
    if (chip[0] == '/')
        snprintf(path, plen, "%s", chip);
    else if (chip[0] >= '0' && chip[0] <= '9')
        snprintf(path, plen, "/dev/gpiochip%s", chip);
    else
        snprintf(path, plen, "/dev/%s", chip);
    c = gpiod_chip_open(path);
    if (c || chip[0] == '/' || errno != ENOENT) return c;
    dir = opendir("/dev");
    if (dir == NULL) return NULL;
    while (c == NULL && (ent = readdir(dir)) != NULL) {
        struct gpiod_chip_info *info;
        if (strncmp(ent->d_name, "gpiochip", 8) != 0) continue;
        snprintf(path, plen, "/dev/%s", ent->d_name);
        c = gpiod_chip_open(path);
        if (c == NULL) continue;
        info = gpiod_chip_get_info(c);
        if (info == NULL || strcmp(gpiod_chip_info_get_label(info), chip) != 0) {
            gpiod_chip_close(c);
            c = NULL;
        }
        if (info) gpiod_chip_info_free(info);
    }
    closedir(dir);
    if (c == NULL) {
        snprintf(path, plen, "%s (no chip of that name or label)", chip);
        errno = ENOENT;
    }
    return c;
}

/* Searches every /dev/gpiochip* for a line name. */
static struct gpiod_chip *find_line_v2(const char *name, int *offset, char *path, size_t plen)
{
    DIR *dir = opendir("/dev");
    struct dirent *ent;
    struct gpiod_chip *found = NULL;
    if (dir == NULL) return NULL;
    while (found == NULL && (ent = readdir(dir)) != NULL) {
        struct gpiod_chip *c;
        int off;
        if (strncmp(ent->d_name, "gpiochip", 8) != 0) continue;
        snprintf(path, plen, "/dev/%s", ent->d_name);
        c = gpiod_chip_open(path);
        if (c == NULL) continue;
        off = gpiod_chip_get_line_offset_from_name(c, name);
        if (off >= 0) {
            found = c;
            *offset = off;
        } else {
            gpiod_chip_close(c);
        }
    }
    closedir(dir);
    if (found == NULL) errno = ENOENT;
    return found;
}
#endif

static int gpio_wired(const fxp_gpio *g)
{
    return (g->chip && g->chip[0]) || (g->name && g->name[0]);
}

static int request_line(fxp_linux *l, unsigned which, const fxp_gpio *g, const char *consumer,
                        int initial_active, char *err, size_t errlen)
{
    fxp_gpio_req *r = &l->lines[which];
    int value, input = which == LINE_TE;
    r->invert = (which == FXP_LINE_RESET) ^ (g->active_low != 0);
    value = initial_active ^ r->invert;
    if (g->name && g->name[0])
        snprintf(r->desc, sizeof r->desc, "%s line '%s'", line_names[which], g->name);
    else
        snprintf(r->desc, sizeof r->desc, "%s line %s:%d", line_names[which], g->chip,
                 g->offset);
#if FXP_GPIOD_V2
    {
        char path[300];
        struct gpiod_chip *chip;
        struct gpiod_chip_info *info;
        struct gpiod_line_info *li;
        struct gpiod_line_settings *s;
        struct gpiod_line_config *lc;
        struct gpiod_request_config *rc;
        int off = g->offset, e;
        if (g->name && g->name[0]) {
            chip = find_line_v2(g->name, &off, path, sizeof path);
            if (chip == NULL) {
                setf(err, errlen, "%s: no GPIO chip has a line of that name", r->desc);
                return FXP_ENODEV;
            }
        } else {
            chip = open_chip_v2(g->chip, path, sizeof path);
            if (chip == NULL) {
                e = errno;
                setf(err, errlen, "%s: cannot open GPIO chip %s: %s%s", r->desc, path,
                     strerror(e), errno_hint(e));
                return errno_code(e);
            }
        }
        info = gpiod_chip_get_info(chip);
        if (info) {
            size_t nl = gpiod_chip_info_get_num_lines(info);
            gpiod_chip_info_free(info);
            if (off < 0 || (size_t)off >= nl) {
                setf(err, errlen, "%s: %s has %zu lines (0..%zu)", r->desc, path, nl, nl - 1);
                gpiod_chip_close(chip);
                return FXP_ENODEV;
            }
        }
        li = gpiod_chip_get_line_info(chip, (unsigned int)off);
        if (li && gpiod_line_info_is_used(li)) {
            const char *who = gpiod_line_info_get_consumer(li);
            setf(err, errlen, "%s (%s offset %d): line busy, already used by '%s'", r->desc,
                 path, off, who && who[0] ? who : "the kernel");
            gpiod_line_info_free(li);
            gpiod_chip_close(chip);
            return FXP_EBUSY;
        }
        if (li) gpiod_line_info_free(li);
        s = gpiod_line_settings_new();
        lc = gpiod_line_config_new();
        rc = gpiod_request_config_new();
        r->offset = (unsigned int)off;
        r->req = NULL;
        if (s && lc && rc) {
            if (input) {
                gpiod_line_settings_set_direction(s, GPIOD_LINE_DIRECTION_INPUT);
                gpiod_line_settings_set_edge_detection(s, GPIOD_LINE_EDGE_RISING);
                gpiod_line_settings_set_active_low(s, g->active_low != 0);
            } else {
                gpiod_line_settings_set_direction(s, GPIOD_LINE_DIRECTION_OUTPUT);
                gpiod_line_settings_set_output_value(s, value ? GPIOD_LINE_VALUE_ACTIVE
                                                              : GPIOD_LINE_VALUE_INACTIVE);
            }
            gpiod_request_config_set_consumer(rc, consumer);
            if (gpiod_line_config_add_line_settings(lc, &r->offset, 1, s) == 0)
                r->req = gpiod_chip_request_lines(chip, rc, lc);
        }
        e = errno;
        if (s) gpiod_line_settings_free(s);
        if (lc) gpiod_line_config_free(lc);
        if (rc) gpiod_request_config_free(rc);
        gpiod_chip_close(chip);   /* the request lives on its own file descriptor */
        if (r->req == NULL) {
            setf(err, errlen, "%s (%s offset %d): request failed: %s%s", r->desc, path, off,
                 strerror(e), errno_hint(e));
            return errno_code(e);
        }
        if (input && (r->events = gpiod_edge_event_buffer_new(16)) == NULL) {
            gpiod_line_request_release(r->req);
            r->req = NULL;
            setf(err, errlen, "%s: out of memory", r->desc);
            return FXP_EIO;
        }
    }
#else
    {
        int e;
        if (g->name && g->name[0]) {
            r->line = gpiod_line_find(g->name);
            if (r->line == NULL) {
                e = errno;
                setf(err, errlen, "%s: no GPIO chip has a line of that name%s", r->desc,
                     e && e != ENOENT ? errno_hint(e) : "");
                return FXP_ENODEV;
            }
            r->chip = gpiod_line_get_chip(r->line);
            r->from_find = 1;
        } else {
            const char *cname = g->chip;
            r->chip = gpiod_chip_open_lookup(cname);
            if (r->chip == NULL) {
                e = errno;
                setf(err, errlen, "%s: cannot open GPIO chip '%s': %s%s", r->desc, cname,
                     strerror(e), errno_hint(e));
                return errno_code(e);
            }
            if (g->offset < 0 || (unsigned)g->offset >= gpiod_chip_num_lines(r->chip)) {
                setf(err, errlen, "%s: %s has %u lines (0..%u)", r->desc,
                     gpiod_chip_name(r->chip), gpiod_chip_num_lines(r->chip),
                     gpiod_chip_num_lines(r->chip) - 1);
                gpiod_chip_close(r->chip);
                r->chip = NULL;
                return FXP_ENODEV;
            }
            r->line = gpiod_chip_get_line(r->chip, (unsigned)g->offset);
            if (r->line == NULL) {
                e = errno;
                setf(err, errlen, "%s: %s%s", r->desc, strerror(e), errno_hint(e));
                gpiod_chip_close(r->chip);
                r->chip = NULL;
                return errno_code(e);
            }
        }
        if (gpiod_line_is_used(r->line)) {
            const char *who = gpiod_line_consumer(r->line);
            setf(err, errlen, "%s (%s offset %u): line busy, already used by '%s'", r->desc,
                 gpiod_chip_name(r->chip), gpiod_line_offset(r->line),
                 who && who[0] ? who : "the kernel");
            if (r->from_find) gpiod_line_close_chip(r->line);
            else gpiod_chip_close(r->chip);
            r->chip = NULL;
            r->line = NULL;
            return FXP_EBUSY;
        }
        if ((input ? (g->active_low ? gpiod_line_request_falling_edge_events(r->line, consumer)
                                    : gpiod_line_request_rising_edge_events(r->line, consumer))
                   : gpiod_line_request_output(r->line, consumer, value)) < 0) {
            e = errno;
            setf(err, errlen, "%s (%s offset %u): request failed: %s%s", r->desc,
                 gpiod_chip_name(r->chip), gpiod_line_offset(r->line), strerror(e),
                 errno_hint(e));
            if (r->from_find) gpiod_line_close_chip(r->line);
            else gpiod_chip_close(r->chip);
            r->chip = NULL;
            r->line = NULL;
            return errno_code(e);
        }
    }
#endif
    r->wired = 1;
    if (which < LINE_TE) l->t.wired |= 1u << which;
    return 0;
}

static void release_line(fxp_gpio_req *r)
{
    if (!r->wired) return;
#if FXP_GPIOD_V2
    gpiod_line_request_release(r->req);
    r->req = NULL;
    if (r->events) gpiod_edge_event_buffer_free(r->events);
    r->events = NULL;
#else
    gpiod_line_release(r->line);
    if (r->from_find) gpiod_line_close_chip(r->line);
    else gpiod_chip_close(r->chip);
    r->line = NULL;
    r->chip = NULL;
#endif
    r->wired = 0;
}

static int set_line(fxp_linux *l, fxp_line which, int active)
{
    fxp_gpio_req *r = &l->lines[which];
    int v = (active != 0) ^ r->invert, rc;
    if (!r->wired) return FXP_ENODEV;
#if FXP_GPIOD_V2
    rc = gpiod_line_request_set_value(r->req, r->offset,
                                      v ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE);
#else
    rc = gpiod_line_set_value(r->line, v);
#endif
    if (rc < 0) {
        int e = errno;
        setf(l->err, sizeof l->err, "%s: set to %d failed: %s", r->desc, v, strerror(e));
        return errno_code(e);
    }
    return 0;
}

/* ---- SPI ------------------------------------------------------------------------------ */
static int xfer(fxp_linux *l, const uint8_t *p, size_t n, uint32_t hz, uint8_t bpw)
{
    size_t chunk_max = l->bufsiz;
    if (bpw > 8) chunk_max &= ~(size_t)1;
    while (n > 0) {
        struct spi_ioc_transfer tr;
        size_t chunk = n < chunk_max ? n : chunk_max;
        int rc;
        memset(&tr, 0, sizeof tr);
        tr.tx_buf = (uint64_t)(uintptr_t)p;
        tr.len = (uint32_t)chunk;
        tr.speed_hz = hz;
        tr.bits_per_word = bpw;
        {
            struct timespec a, b;
            int timed = hz == l->pixel_hz && chunk >= 256;
            if (timed) clock_gettime(CLOCK_MONOTONIC, &a);
            rc = sys_ioctl(l, SPI_IOC_MESSAGE(1), &tr);
            if (timed && rc > 0) {
                clock_gettime(CLOCK_MONOTONIC, &b);
                l->info.measured_bytes += (uint64_t)rc;
                l->info.measured_ns += (uint64_t)((int64_t)(b.tv_sec - a.tv_sec) * 1000000000 +
                                                  (b.tv_nsec - a.tv_nsec));
            }
        }
        if (rc < 0) {
            int e = errno;
            if (e == EINTR) continue;   /* interrupted before anything moved: again */
            setf(l->err, sizeof l->err, "spidev transfer of %zu bytes at %u Hz: %s%s", chunk, hz,
                 strerror(e),
                 e == EMSGSIZE ? " (larger than spidev's bufsiz: check "
                                 "/sys/module/spidev/parameters/bufsiz)" : "");
            return FXP_EIO;
        }
        if (rc == 0) {
            setf(l->err, sizeof l->err, "spidev transfer of %zu bytes moved nothing", chunk);
            return FXP_EIO;
        }
        if ((size_t)rc > chunk) rc = (int)chunk;
        if (bpw > 8) rc &= ~1;   /* never split a word */
        if (rc == 0) continue;
        p += rc;
        n -= (size_t)rc;
    }
    return 0;
}

/* ---- background transfers: bands go out while the next one renders ------------------- */
static void *sender_main(void *arg)
{
    fxp_linux *l = (fxp_linux *)arg;
    pthread_mutex_lock(&l->mu);
    for (;;) {
        int rc;
        while (!l->job && !l->job_stop) pthread_cond_wait(&l->cv, &l->mu);
        if (!l->job) break;
        pthread_mutex_unlock(&l->mu);
        rc = xfer(l, l->job_p, l->job_n, l->job_hz, l->job_bpw);
        pthread_mutex_lock(&l->mu);
        l->job_rc = rc;
        l->job = 0;
        pthread_cond_broadcast(&l->cv);
    }
    pthread_mutex_unlock(&l->mu);
    return NULL;
}

/* Waits for the job in flight; its status. */
static int lx_data_wait(void *user)
{
    fxp_linux *l = (fxp_linux *)user;
    int rc;
    if (!l->sender_up) return 0;
    pthread_mutex_lock(&l->mu);
    while (l->job) pthread_cond_wait(&l->cv, &l->mu);
    rc = l->job_rc;
    l->job_rc = 0;
    pthread_mutex_unlock(&l->mu);
    return rc;
}

static int set_dc(fxp_linux *l, int level);

static int lx_data_start(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_linux *l = (fxp_linux *)user;
    int rc = lx_data_wait(l);
    if (rc < 0) return rc;
    if ((flags & FXP_DATA_WORDS16) && (l->bpw != 16 || (n & 1u))) {
        setf(l->err, sizeof l->err, "16-bit words need bits_per_word 16 and an even length");
        return FXP_EINVAL;
    }
    if ((rc = set_dc(l, 1)) < 0) return rc;
    if (!l->sender_up) {
        if (pthread_mutex_init(&l->mu, NULL) != 0) return FXP_EIO;
        if (pthread_cond_init(&l->cv, NULL) != 0) {
            pthread_mutex_destroy(&l->mu);
            return FXP_EIO;
        }
        if (pthread_create(&l->sender, NULL, sender_main, l) != 0) {
            pthread_cond_destroy(&l->cv);
            pthread_mutex_destroy(&l->mu);
            setf(l->err, sizeof l->err, "cannot start the SPI sender thread");
            return FXP_EIO;
        }
        l->sender_up = 1;
    }
    pthread_mutex_lock(&l->mu);
    l->job_p = (const uint8_t *)bytes;
    l->job_n = n;
    l->job_hz = (flags & FXP_DATA_PIXELS) ? l->pixel_hz : l->cmd_hz;
    l->job_bpw = (flags & FXP_DATA_WORDS16) ? 16 : 8;
    l->job = 1;
    pthread_cond_broadcast(&l->cv);
    pthread_mutex_unlock(&l->mu);
    return 0;
}

static int set_dc(fxp_linux *l, int level)
{
    int rc;
    if (!l->lines[FXP_LINE_DC].wired || l->dc_level == level) return 0;
    rc = set_line(l, FXP_LINE_DC, level);
    if (rc == 0) l->dc_level = level;
    return rc;
}

static int lx_command(void *user, uint8_t c)
{
    fxp_linux *l = (fxp_linux *)user;
    int rc = lx_data_wait(l);   /* DC must not move under a running transfer */
    if (rc < 0) return rc;
    rc = set_dc(l, 0);
    return rc < 0 ? rc : xfer(l, &c, 1, l->cmd_hz, 8);
}

static int lx_data(void *user, const void *bytes, size_t n, unsigned flags)
{
    fxp_linux *l = (fxp_linux *)user;
    int rc = lx_data_wait(l);
    uint8_t bpw = 8;
    if (rc < 0) return rc;
    rc = set_dc(l, 1);
    if (rc < 0) return rc;
    if (flags & FXP_DATA_WORDS16) {
        if (l->bpw != 16 || (n & 1u)) {
            setf(l->err, sizeof l->err, "16-bit words need bits_per_word 16 and an even length");
            return FXP_EINVAL;
        }
        bpw = 16;
    }
    return xfer(l, (const uint8_t *)bytes, n, (flags & FXP_DATA_PIXELS) ? l->pixel_hz : l->cmd_hz,
                bpw);
}

static int lx_line(void *user, fxp_line line, int active)
{
    fxp_linux *l = (fxp_linux *)user;
    if ((unsigned)line > FXP_LINE_POWER) return FXP_EINVAL;
    if (line == FXP_LINE_DC) {
        int rc = set_line(l, line, active);
        if (rc == 0) l->dc_level = active != 0;
        return rc;
    }
    return set_line(l, line, active);
}

/* The next rising edge of TE: events already queued are stale (an edge before the
 * call), so they are read first; then up to timeout_us for a new one. */
static int lx_wait_te(void *user, uint32_t timeout_us)
{
    fxp_linux *l = (fxp_linux *)user;
    fxp_gpio_req *r = &l->lines[LINE_TE];
    int64_t ns = (int64_t)timeout_us * 1000;
    int got;
    if (!r->wired) return FXP_ENODEV;
#if FXP_GPIOD_V2
    while (gpiod_line_request_wait_edge_events(r->req, 0) > 0)
        if (gpiod_line_request_read_edge_events(r->req, r->events, 16) < 0) break;
    got = gpiod_line_request_wait_edge_events(r->req, ns);
    if (got > 0 && gpiod_line_request_read_edge_events(r->req, r->events, 16) < 0) got = -1;
#else
    {
        struct timespec zero = {0, 0}, ts;
        struct gpiod_line_event ev;
        while (gpiod_line_event_wait(r->line, &zero) > 0)
            if (gpiod_line_event_read(r->line, &ev) < 0) break;
        ts.tv_sec = (time_t)(ns / 1000000000);
        ts.tv_nsec = (long)(ns % 1000000000);
        got = gpiod_line_event_wait(r->line, &ts);
        if (got > 0 && gpiod_line_event_read(r->line, &ev) < 0) got = -1;
    }
#endif
    if (got < 0) {
        int e = errno;
        setf(l->err, sizeof l->err, "%s: waiting for an edge: %s", r->desc, strerror(e));
        return errno_code(e);
    }
    return got > 0 ? 0 : FXP_ETIMEDOUT;
}

static int lx_set_mode(void *user, unsigned mode)
{
    fxp_linux *l = (fxp_linux *)user;
    uint8_t m, rm = 0;
    if (mode > 3) return FXP_EINVAL;
    if (mode == l->mode) return 0;
    m = (uint8_t)(mode | (l->no_cs ? SPI_NO_CS : 0));
    if (sys_ioctl(l, SPI_IOC_WR_MODE, &m) < 0 || sys_ioctl(l, SPI_IOC_RD_MODE, &rm) < 0 ||
        rm != m) {
        setf(l->err, sizeof l->err, "spidev: cannot set SPI mode %u (the panel's)", mode);
        return FXP_EIO;
    }
    l->mode = (uint8_t)mode;
    return 0;
}

/* ---- PWM backlight (/sys/class/pwm) ----------------------------------------------------- */
static int write_sysfs(const char *dir, const char *file, unsigned long v, char *err, size_t errlen)
{
    char path[480];
    FILE *f;
    int ok;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    f = fopen(path, "w");
    if (f == NULL) {
        int e = errno;
        setf(err, errlen, "PWM backlight: %s: %s%s", path, strerror(e), errno_hint(e));
        return errno_code(e);
    }
    ok = fprintf(f, "%lu\n", v) > 0;
    ok = (fclose(f) == 0) && ok;
    if (!ok) {
        int e = errno;
        setf(err, errlen, "PWM backlight: writing %lu to %s: %s", v, path, strerror(e));
        return errno_code(e);
    }
    return 0;
}

static int lx_backlight_level(void *user, uint32_t permille)
{
    fxp_linux *l = (fxp_linux *)user;
    unsigned long duty;
    if (l->pwm_dir[0] == 0) return FXP_ENODEV;
    if (permille > 1000) permille = 1000;
    duty = (unsigned long)((uint64_t)l->pwm_period * permille / 1000u);
    return write_sysfs(l->pwm_dir, "duty_cycle", duty, l->err, sizeof l->err);
}

static int open_pwm(fxp_linux *l, const char *spec, uint32_t period, char *err, size_t errlen)
{
    char chip[64], dir[340];
    const char *colon = strrchr(spec, ':');
    char *end;
    long ch;
    DIR *dd;
    int rc;
    if (colon == NULL || colon == spec || (size_t)(colon - spec) >= sizeof chip) {
        setf(err, errlen, "PWM backlight '%s': give chip and channel, pwmchip0:0", spec);
        return FXP_EINVAL;
    }
    ch = strtol(colon + 1, &end, 10);
    if (*end || end == colon + 1 || ch < 0 || ch > 255) {
        setf(err, errlen, "PWM backlight '%s': channel is a number", spec);
        return FXP_EINVAL;
    }
    memcpy(chip, spec, (size_t)(colon - spec));
    chip[colon - spec] = 0;
    snprintf(dir, sizeof dir, "%s/class/pwm/%s", l->sysfs, chip);
    snprintf(l->pwm_dir, sizeof l->pwm_dir, "%s/pwm%ld", dir, ch);
    if ((dd = opendir(l->pwm_dir)) == NULL) {
        /* not exported yet: export it (the kernel creates pwmN) */
        if ((rc = write_sysfs(dir, "export", (unsigned long)ch, err, errlen)) < 0) goto fail;
        if ((dd = opendir(l->pwm_dir)) == NULL) {
            setf(err, errlen, "PWM backlight: %s did not appear after export", l->pwm_dir);
            rc = FXP_ENODEV;
            goto fail;
        }
    }
    closedir(dd);
    l->pwm_period = period ? period : 1000000u;
    /* duty first: a period shorter than the old duty is refused */
    if ((rc = write_sysfs(l->pwm_dir, "duty_cycle", 0, err, errlen)) < 0 ||
        (rc = write_sysfs(l->pwm_dir, "period", l->pwm_period, err, errlen)) < 0 ||
        (rc = write_sysfs(l->pwm_dir, "enable", 1, err, errlen)) < 0)
        goto fail;
    l->t.backlight_level = lx_backlight_level;
    return 0;
fail:
    l->pwm_dir[0] = 0;
    return rc;
}

/* ---- the real clock --------------------------------------------------------------------- */
uint32_t fxp_bcm2835_spi_hz(uint32_t clk, uint32_t hz)
{
    uint32_t cdiv;
    if (clk == 0 || hz == 0) return 0;
    if (hz >= clk / 2) return clk / 2;
    cdiv = (uint32_t)(((uint64_t)clk + hz - 1) / hz);
    cdiv += cdiv & 1u;
    if (cdiv >= 65536) return clk / 65536;
    return clk / cdiv;
}

static int read_text(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t n;
    if (f == NULL) return -1;
    n = fread(buf, 1, cap - 1, f);
    fclose(f);
    buf[n] = 0;
    return (int)n;
}

/* Which controller drives the spidev: its of_node's compatible (or driver link) some
 * levels above /sys/class/spidev/spidevB.C/device. */
static void detect_controller(fxp_linux *l, const char *spidev, uint32_t controller_hz)
{
    const char *base = strrchr(spidev, '/');
    char path[512], buf[256];
    const char *up[3] = {"/..", "/../..", "/../../.."};
    int i;
    base = base ? base + 1 : spidev;
    for (i = 0; i < 3 && l->info.controller[0] == 0; i++) {
        int n, k;
        snprintf(path, sizeof path, "%s/class/spidev/%s/device%s/of_node/compatible", l->sysfs,
                 base, up[i]);
        n = read_text(path, buf, sizeof buf);
        for (k = 0; n > 0 && k < n; k += (int)strlen(buf + k) + 1)
            if (strcmp(buf + k, "brcm,bcm2835-spi") == 0)
                snprintf(l->info.controller, sizeof l->info.controller, "spi-bcm2835");
        snprintf(path, sizeof path, "%s/class/spidev/%s/device%s/driver", l->sysfs, base, up[i]);
        n = (int)readlink(path, buf, sizeof buf - 1);
        if (n > 0) {
            const char *b;
            buf[n] = 0;
            b = strrchr(buf, '/');
            b = b ? b + 1 : buf;
            if (strcmp(b, "spi-bcm2835") == 0) snprintf(l->info.controller, sizeof l->info.controller, "%.63s", b);
        }
    }
    l->info.controller_hz = controller_hz;
    if (l->info.controller_hz == 0 && strcmp(l->info.controller, "spi-bcm2835") == 0) {
        /* the VPU (core) clock feeds the SPI block; debugfs shows its rate to root */
        snprintf(path, sizeof path, "%s/kernel/debug/clk/vpu/clk_rate", l->sysfs);
        if (read_text(path, buf, sizeof buf) > 0) l->info.controller_hz = (uint32_t)strtoul(buf, NULL, 10);
    }
}

static void lx_delay(void *user, uint32_t us)
{
    struct timespec ts, rem;
    (void)user;
    ts.tv_sec = us / 1000000u;
    ts.tv_nsec = (long)(us % 1000000u) * 1000L;
    while (nanosleep(&ts, &rem) < 0 && errno == EINTR) ts = rem;
}

static const char *lx_error(void *user)
{
    fxp_linux *l = (fxp_linux *)user;
    return l->err[0] ? l->err : NULL;
}

static uint32_t read_bufsiz(const char *sysfs)
{
    char path[300];
    FILE *f;
    snprintf(path, sizeof path, "%s/module/spidev/parameters/bufsiz", sysfs);
    f = fopen(path, "r");
    unsigned long v = 0;
    if (f) {
        if (fscanf(f, "%lu", &v) != 1) v = 0;
        fclose(f);
    }
    return v >= 16 && v <= (1u << 24) ? (uint32_t)v : 4096u;
}

fxp_linux *fxp_linux_open_sys(const fxp_linux_config *cfg, const fxp_linux_sys *sys,
                              int spi_fd, char *err, size_t errlen)
{
    fxp_linux *l;
    uint8_t mode, bpw8 = 8, rmode = 0;
    uint32_t max_hz, rhz = 0;
    const char *consumer;
    int rc;
    if (cfg == NULL) {
        setf(err, errlen, "fxp_linux_open: NULL config");
        return NULL;
    }
    if (cfg->mode != 0 && cfg->mode != 3) {
        setf(err, errlen, "SPI mode %u: panels use mode 0 (or 3 without CS)", cfg->mode);
        return NULL;
    }
    if (cfg->bits_per_word != 0 && cfg->bits_per_word != 8 && cfg->bits_per_word != 16) {
        setf(err, errlen, "bits per word %u: 8 or 16", cfg->bits_per_word);
        return NULL;
    }
    if (cfg->pixel_hz == 0) {
        setf(err, errlen, "pixel clock not set");
        return NULL;
    }
    l = (fxp_linux *)calloc(1, sizeof *l);
    if (l == NULL) {
        setf(err, errlen, "out of memory");
        return NULL;
    }
    if (sys) l->sys = *sys;
    snprintf(l->sysfs, sizeof l->sysfs, "%s", sys && sys->sysfs ? sys->sysfs : "/sys");
    l->fd = -1;
    l->dc_level = -1;
    l->mode = cfg->mode;
    l->no_cs = cfg->no_cs;
    l->bpw = cfg->bits_per_word ? cfg->bits_per_word : 8;
    l->pixel_hz = cfg->pixel_hz;
    l->cmd_hz = cfg->cmd_hz ? cfg->cmd_hz : cfg->pixel_hz;
    l->bufsiz = cfg->bufsiz ? cfg->bufsiz : read_bufsiz(l->sysfs);
    l->t.user = l;
    l->t.command = lx_command;
    l->t.data = lx_data;
    l->t.line = lx_line;
    l->t.delay_us = lx_delay;
    l->t.error = lx_error;
    l->t.set_mode = lx_set_mode;
    l->t.data_start = lx_data_start;
    l->t.data_wait = lx_data_wait;
    l->t.caps = l->bpw == 16 ? FXP_CAN_WORDS16 : 0;

    if (spi_fd >= 0) {
        l->fd = spi_fd;
    } else {
        const char *dev = cfg->spidev ? cfg->spidev : "/dev/spidev0.0";
        l->fd = open(dev, O_RDWR | O_CLOEXEC);
        if (l->fd < 0) {
            int e = errno;
            setf(err, errlen, "cannot open %s: %s%s", dev, strerror(e),
                 e == ENOENT ? " (enable SPI and spidev: dtparam=spi=on, or a spidev overlay)"
                             : errno_hint(e));
            free(l);
            return NULL;
        }
        l->own_fd = 1;
    }
    /* the lines first: a request that fails leaves the SPI device as it was */
    consumer = cfg->consumer ? cfg->consumer : "fixel";
    if (gpio_wired(&cfg->dc)) {
        if ((rc = request_line(l, FXP_LINE_DC, &cfg->dc, consumer, 1, err, errlen)) < 0) goto fail;
        l->dc_level = 1;
    } else if (sys == NULL) {
        setf(err, errlen, "the DC line is required (4-wire SPI): give its chip and offset or name");
        goto fail;
    }
    if (gpio_wired(&cfg->reset) &&
        request_line(l, FXP_LINE_RESET, &cfg->reset, consumer, 0, err, errlen) < 0)
        goto fail;
    if (gpio_wired(&cfg->backlight) &&
        request_line(l, FXP_LINE_BACKLIGHT, &cfg->backlight, consumer, 0, err, errlen) < 0)
        goto fail;
    if (gpio_wired(&cfg->power) &&
        request_line(l, FXP_LINE_POWER, &cfg->power, consumer, 0, err, errlen) < 0)
        goto fail;
    if (gpio_wired(&cfg->te)) {
        if (request_line(l, LINE_TE, &cfg->te, consumer, 0, err, errlen) < 0) goto fail;
        l->t.wait_te = lx_wait_te;
        l->t.caps |= FXP_CAN_TE;
    }
    if (cfg->pwm && cfg->pwm[0] && open_pwm(l, cfg->pwm, cfg->pwm_period_ns, err, errlen) < 0)
        goto fail;
    mode = (uint8_t)(cfg->mode | (cfg->no_cs ? SPI_NO_CS : 0));
    max_hz = l->pixel_hz > l->cmd_hz ? l->pixel_hz : l->cmd_hz;
    if (sys_ioctl(l, SPI_IOC_WR_MODE, &mode) < 0 || sys_ioctl(l, SPI_IOC_RD_MODE, &rmode) < 0 ||
        rmode != mode) {
        int e = errno;
        setf(err, errlen, "spidev: cannot set SPI mode 0x%02X%s: %s", mode,
             cfg->no_cs ? " (SPI_NO_CS depends on the controller)" : "",
             rmode != mode && e == 0 ? "read back differs" : strerror(e));
        goto fail;
    }
    if (l->bpw == 16) {
        /* spi_setup refuses a word size the controller lacks (spi-bcm2835: 8 only): then
         * 8-bit words and byte-swapped pixels, as mipi_dbi does (swap_bytes) */
        uint8_t bpw16 = 16;
        if (sys_ioctl(l, SPI_IOC_WR_BITS_PER_WORD, &bpw16) < 0) {
            l->bpw = 8;
            l->t.caps &= ~FXP_CAN_WORDS16;
            l->info.words16_refused = 1;
        }
    }
    if (sys_ioctl(l, SPI_IOC_WR_BITS_PER_WORD, &bpw8) < 0) {
        setf(err, errlen, "spidev: cannot set 8 bits per word: %s", strerror(errno));
        goto fail;
    }
    if (sys_ioctl(l, SPI_IOC_WR_MAX_SPEED_HZ, &max_hz) < 0 ||
        sys_ioctl(l, SPI_IOC_RD_MAX_SPEED_HZ, &rhz) < 0) {
        setf(err, errlen, "spidev: cannot set %u Hz: %s", max_hz, strerror(errno));
        goto fail;
    }
    /* the clocks on the wire */
    l->info.requested_cmd_hz = l->cmd_hz;
    l->info.requested_pixel_hz = l->pixel_hz;
    l->info.bits_per_word = l->bpw;
    detect_controller(l, cfg->spidev ? cfg->spidev : "/dev/spidev0.0", cfg->controller_hz);
    if (strcmp(l->info.controller, "spi-bcm2835") == 0 && l->info.controller_hz) {
        l->info.cmd_hz = fxp_bcm2835_spi_hz(l->info.controller_hz, l->cmd_hz);
        l->info.pixel_hz = fxp_bcm2835_spi_hz(l->info.controller_hz, l->pixel_hz);
        l->info.exact = 1;
    } else {
        l->info.cmd_hz = l->cmd_hz;
        l->info.pixel_hz = l->pixel_hz;
    }
    if (rhz && rhz < l->info.pixel_hz) l->info.pixel_hz = rhz;   /* the device's limit */
    if (rhz && rhz < l->info.cmd_hz) l->info.cmd_hz = rhz;
    return l;
fail:
    fxp_linux_close(l);
    return NULL;
}

fxp_linux *fxp_linux_open(const fxp_linux_config *cfg, char *err, size_t errlen)
{
    return fxp_linux_open_sys(cfg, NULL, -1, err, errlen);
}

fxp_transport *fxp_linux_transport(fxp_linux *l)
{
    return l ? &l->t : NULL;
}

uint32_t fxp_linux_bufsiz(const fxp_linux *l)
{
    return l ? l->bufsiz : 0;
}

void fxp_linux_get_info(const fxp_linux *l, fxp_linux_info *info)
{
    if (l && info) *info = l->info;
}

void fxp_linux_close(fxp_linux *l)
{
    int i;
    if (l == NULL) return;
    if (l->sender_up) {
        lx_data_wait(l);
        pthread_mutex_lock(&l->mu);
        l->job_stop = 1;
        pthread_cond_broadcast(&l->cv);
        pthread_mutex_unlock(&l->mu);
        pthread_join(l->sender, NULL);
        pthread_cond_destroy(&l->cv);
        pthread_mutex_destroy(&l->mu);
    }
    for (i = 0; i < NLINES; i++) release_line(&l->lines[i]);
    if (l->own_fd && l->fd >= 0) close(l->fd);
    free(l);
}
