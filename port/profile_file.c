/* Panels without code: `key value` profile files and the kernel's panel-mipi-dbi
 * firmware format (drivers/gpu/drm/tiny/panel-mipi-dbi.c). */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixel_port.h"

static const uint8_t mipi_dbi_magic[15] = {'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I', 0, 0, 0, 0, 0, 0, 0};

static int perr(char *err, size_t errlen, int code, const char *fmt, ...)
{
    va_list ap;
    if (err && errlen) {
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return code;
}

int fxp_mipi_dbi_parse(const uint8_t *file, size_t size, uint8_t *out, size_t cap,
                       size_t *len, char *err, size_t errlen)
{
    /* The checks panel-mipi-dbi makes (panel_mipi_dbi_check_commands), no more: at
     * least one command after the 16-byte header, every parameter count inside the file,
     * nothing left over.  A NOP with one parameter is a delay; a NOP with any other count
     * is sent as a command like any other, as the kernel does. */
    size_t i = sizeof mipi_dbi_magic + 1, n = 0;
    if (file == NULL || out == NULL || len == NULL) return FXP_EINVAL;
    if (size < sizeof mipi_dbi_magic + 1 || memcmp(file, mipi_dbi_magic, sizeof mipi_dbi_magic))
        return perr(err, errlen, FXP_EPARSE, "not a panel-mipi-dbi firmware file (no 'MIPI DBI' magic)");
    if (file[15] != 1)
        return perr(err, errlen, FXP_EPARSE, "panel-mipi-dbi file version %u (only 1 is defined)",
                    file[15]);
    if (size < sizeof mipi_dbi_magic + 1 + 2)
        return perr(err, errlen, FXP_EPARSE, "panel-mipi-dbi file of %zu bytes has no command",
                    size);
    while (i + 1 < size) {
        uint8_t c, k;
        c = file[i];
        k = file[i + 1];
        if (i + 2 + k > size)
            return perr(err, errlen, FXP_EPARSE,
                        "firmware command 0x%02X at byte %zu wants %u parameters, %zu left", c,
                        i, k, size - i - 2);
        if (n + 2u + k > cap)
            return perr(err, errlen, FXP_EPARSE, "firmware sequence longer than %zu bytes", cap);
        memcpy(out + n, file + i, 2u + k);
        n += 2u + k;
        i += 2u + k;
    }
    if (i != size)
        return perr(err, errlen, FXP_EPARSE, "firmware malformed: %zu stray byte(s) at byte %zu",
                    size - i, i);
    *len = n;
    return 0;
}

int fxp_mipi_dbi_write(const char *path, const uint8_t *seq, size_t len)
{
    FILE *f = fopen(path, "wb");
    uint8_t version = 1;
    int ok;
    if (f == NULL) return FXP_EIO;
    ok = fwrite(mipi_dbi_magic, 1, sizeof mipi_dbi_magic, f) == sizeof mipi_dbi_magic &&
         fwrite(&version, 1, 1, f) == 1 && fwrite(seq, 1, len, f) == len;
    ok = (fclose(f) == 0) && ok;
    return ok ? 0 : FXP_EIO;
}

int fxp_panel_firmware(const fxp_panel *p, uint8_t *out, size_t cap, size_t *len)
{
    size_t n = 0;
    const uint8_t tail[] = {
        FXP_CMD_COLMOD, 1, (uint8_t)(p->pixfmt == FXP_PIX_RGB666 ? 0x66 : 0x55),
        FXP_CMD_MADCTL, 1, (uint8_t)(p->madctl[0] | (p->bgr ? FXP_MADCTL_BGR : 0)),
        (uint8_t)(p->invert ? FXP_CMD_INVON : FXP_CMD_INVOFF), 0,
        FXP_CMD_SLPOUT, 0, FXP_SEQ_DELAY(120), FXP_CMD_NORON, 0, FXP_CMD_DISPON, 0};
    if (p == NULL || out == NULL || len == NULL) return FXP_EINVAL;
    if (p->init_len > cap) return FXP_EINVAL;
    if (p->init_len) memcpy(out, p->init, p->init_len);
    n = p->init_len;
    if (!(p->flags & FXP_PANEL_SEQ_COMPLETE)) {
        if (n + sizeof tail > cap) return FXP_EINVAL;
        memcpy(out + n, tail, sizeof tail);
        n += sizeof tail;
    }
    *len = n;
    return 0;
}

static int read_file(const char *path, uint8_t **data, size_t *size, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t n = 0, cap = 0;
    if (f == NULL)
        return perr(err, errlen, FXP_EPARSE, "%s: %s", path, strerror(errno));
    for (;;) {
        size_t got;
        if (n == cap) {
            uint8_t *nb = (uint8_t *)realloc(buf, cap ? cap * 2 : 4096);
            if (nb == NULL) {
                free(buf);
                fclose(f);
                return perr(err, errlen, FXP_EPARSE, "%s: out of memory", path);
            }
            buf = nb;
            cap = cap ? cap * 2 : 4096;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
        if (n > (1u << 20)) {
            free(buf);
            fclose(f);
            return perr(err, errlen, FXP_EPARSE, "%s: larger than 1 MiB", path);
        }
    }
    fclose(f);
    *data = buf;
    *size = n;
    return 0;
}

static int number(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 0);
    if (errno || end == s || *end || v < lo || v > hi) return 0;
    *out = v;
    return 1;
}

static int pair(const char *s, char sep, long *a, long *b)
{
    char tmp[64];
    char *p;
    if (strlen(s) >= sizeof tmp) return 0;
    strcpy(tmp, s);
    p = strchr(tmp, sep);
    if (p == NULL) return 0;
    *p = 0;
    return number(tmp, 0, 65535, a) && number(p + 1, 0, 65535, b);
}

/* A line holds at most LINE_MAX_BYTES characters and MAX_TOK values (a command and its
 * 255 parameters fit): longer lines and more values are errors, never cut. */
#define LINE_MAX_BYTES 4095
#define MAX_TOK 260

/* The rest of a line after its key, without surrounding blanks: firmware paths and
 * names keep their commas (panel-mipi-dbi firmware is `<compatible>.bin`, and every
 * compatible has one: adafruit,st7789-pitft.bin). */
static char *rest_of_line(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') s++;
    while (*s && *s != ' ' && *s != '\t' && *s != '\r') s++;   /* the key */
    while (*s == ' ' || *s == '\t' || *s == '=') s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) *--e = 0;
    return s;
}

/* Reads a firmware file named in a profile: as given, else next to the profile. */
static int read_firmware(const char *path, const char *dir, uint8_t **data, size_t *size,
                         char *err, size_t errlen)
{
    char alt[1024];
    if (path[0] != '/' && dir && dir[0]) {
        FILE *f = fopen(path, "rb");
        if (f) {
            fclose(f);
        } else if ((size_t)snprintf(alt, sizeof alt, "%s/%s", dir, path) < sizeof alt) {
            f = fopen(alt, "rb");
            if (f) {
                fclose(f);
                path = alt;
            }
        }
    }
    return read_file(path, data, size, err, errlen);
}

static int parse_profile(fxp_panel_store *st, const char *text, size_t len, const char *dir,
                         char *err, size_t errlen)
{
    size_t pos = 0;
    unsigned lineno = 0;
    int have_init = 0, have_offsets = 0, have_origin = 0;
    long gram_w = 0, gram_h = 0, ox = 0, oy = 0;
    size_t n = 0;
    fxp_panel *p;
    if (st == NULL || text == NULL) return FXP_EINVAL;
    memset(st, 0, sizeof *st);
    p = &st->panel;
    p->pixfmt = FXP_PIX_RGB565;
    p->cmd_hz = 10000000;
    p->pixel_hz = 32000000;
    p->reset_low_us = 20;
    p->reset_wait_ms = 120;
    p->power_wait_ms = 10;
    strcpy(st->name, "custom");
    while (pos < len) {
        char line[LINE_MAX_BYTES + 1], whole[LINE_MAX_BYTES + 1];
        char *tok[MAX_TOK];
        int nt = 0;
        size_t l = 0;
        char *s;
        long v, a, b;
        lineno++;
        while (pos < len && text[pos] != '\n') {
            if (l == LINE_MAX_BYTES)
                return perr(err, errlen, FXP_EPARSE, "line %u: longer than %d bytes", lineno,
                            LINE_MAX_BYTES);
            if (text[pos] == 0)
                return perr(err, errlen, FXP_EPARSE, "line %u: a NUL byte (not a text file?)",
                            lineno);
            line[l++] = text[pos];
            pos++;
        }
        pos++;
        line[l] = 0;
        if ((s = strchr(line, '#')) != NULL) *s = 0;
        memcpy(whole, line, strlen(line) + 1);
        for (s = strtok(line, " \t\r,="); s; s = strtok(NULL, " \t\r,=")) {
            if (nt == MAX_TOK)
                return perr(err, errlen, FXP_EPARSE, "line %u: more than %d values", lineno,
                            MAX_TOK - 1);
            tok[nt++] = s;
        }
        if (nt == 0) continue;
#define BAD(...) return perr(err, errlen, FXP_EPARSE, __VA_ARGS__)
#define NEED(k)                                                                           \
    do {                                                                                  \
        if (nt != (k) + 1) BAD("line %u: %s takes %d value(s)", lineno, tok[0], (k));   \
    } while (0)
        if (strcmp(tok[0], "base") == 0) {
            const fxp_panel *base;
            NEED(1);
            base = fxp_panel_find(tok[1]);
            if (base == NULL) BAD("line %u: no built-in panel '%s'", lineno, tok[1]);
            *p = *base;
            snprintf(st->name, sizeof st->name, "%s", base->name);
            if (base->init_len > FXP_INIT_MAX) BAD("line %u: base init too long", lineno);
            memcpy(st->init, base->init, base->init_len);
            n = base->init_len;
        } else if (strcmp(tok[0], "name") == 0) {
            const char *nm = rest_of_line(whole);
            if (nm[0] == 0) BAD("line %u: name takes a value", lineno);
            if (strlen(nm) >= sizeof st->name)
                BAD("line %u: name longer than %zu bytes", lineno, sizeof st->name - 1);
            snprintf(st->name, sizeof st->name, "%s", nm);
        } else if (strcmp(tok[0], "size") == 0 || strcmp(tok[0], "gram") == 0) {
            NEED(1);
            if (!pair(tok[1], 'x', &a, &b) || a == 0 || b == 0 || a > FX_MAX_SIZE ||
                b > FX_MAX_SIZE)
                BAD("line %u: %s wants WIDTHxHEIGHT, got '%s'", lineno, tok[0], tok[1]);
            if (tok[0][0] == 's') {
                p->width = (uint16_t)a;
                p->height = (uint16_t)b;
            } else {
                gram_w = a;
                gram_h = b;
            }
        } else if (strcmp(tok[0], "origin") == 0) {
            NEED(2);
            if (!number(tok[1], 0, 4095, &ox) || !number(tok[2], 0, 4095, &oy))
                BAD("line %u: origin wants X Y", lineno);
            have_origin = 1;
        } else if (strcmp(tok[0], "madctl") == 0) {
            int r;
            NEED(4);
            for (r = 0; r < 4; r++) {
                if (!number(tok[1 + r], 0, 255, &v)) BAD("line %u: madctl value '%s'", lineno, tok[1 + r]);
                p->madctl[r] = (uint8_t)(v & ~FXP_MADCTL_BGR);
            }
            p->flags |= FXP_PANEL_MADCTL_SET;
        } else if (strcmp(tok[0], "offsets") == 0) {
            int r;
            NEED(8);
            for (r = 0; r < 4; r++) {
                if (!number(tok[1 + 2 * r], 0, 4095, &a) || !number(tok[2 + 2 * r], 0, 4095, &b))
                    BAD("line %u: offsets want 4 pairs X Y", lineno);
                p->xoff[r] = (uint16_t)a;
                p->yoff[r] = (uint16_t)b;
            }
            have_offsets = 1;
        } else if (strcmp(tok[0], "bgr") == 0 || strcmp(tok[0], "invert") == 0 ||
                   strcmp(tok[0], "spi-mode") == 0) {
            NEED(1);
            if (!number(tok[1], 0, 3, &v) || (tok[0][0] != 's' && v > 1) ||
                (tok[0][0] == 's' && v != 0 && v != 3))
                BAD("line %u: %s '%s'", lineno, tok[0], tok[1]);
            if (tok[0][0] == 'b') p->bgr = (uint8_t)v;
            else if (tok[0][0] == 'i') p->invert = (uint8_t)v;
            else p->spi_mode = (uint8_t)v;
        } else if (strcmp(tok[0], "format") == 0) {
            NEED(1);
            if (!number(tok[1], 16, 18, &v) || (v != 16 && v != 18))
                BAD("line %u: format is 16 or 18", lineno);
            p->pixfmt = (uint8_t)v;
        } else if (strcmp(tok[0], "cmd-clock") == 0 || strcmp(tok[0], "pixel-clock") == 0) {
            NEED(1);
            if (!number(tok[1], 1000, 200000000, &v)) BAD("line %u: clock in Hz", lineno);
            if (tok[0][0] == 'c') p->cmd_hz = (uint32_t)v;
            else p->pixel_hz = (uint32_t)v;
        } else if (strcmp(tok[0], "reset-us") == 0 || strcmp(tok[0], "reset-ms") == 0 ||
                   strcmp(tok[0], "power-ms") == 0) {
            NEED(1);
            if (!number(tok[1], 0, 65535, &v)) BAD("line %u: %s value", lineno, tok[0]);
            if (strcmp(tok[0], "reset-us") == 0) p->reset_low_us = (uint16_t)v;
            else if (strcmp(tok[0], "reset-ms") == 0) p->reset_wait_ms = (uint16_t)v;
            else p->power_wait_ms = (uint16_t)v;
        } else if (strcmp(tok[0], "init") == 0 || strcmp(tok[0], "delay") == 0) {
            int k;
            if (!have_init) {
                n = 0;
                have_init = 1;
            }
            if (tok[0][0] == 'd') {
                NEED(1);
                if (!number(tok[1], 0, 255 * 20, &v)) BAD("line %u: delay in ms (<= 5100)", lineno);
                while (v > 0) {   /* one delay entry holds at most 255 ms */
                    long step = v > 255 ? 255 : v;
                    if (n + 3 > FXP_INIT_MAX) BAD("line %u: init sequence too long", lineno);
                    st->init[n++] = 0;
                    st->init[n++] = 1;
                    st->init[n++] = (uint8_t)step;
                    v -= step;
                }
                continue;
            }
            if (nt < 2) BAD("line %u: init wants a command and its parameters", lineno);
            if (nt - 2 > 255) BAD("line %u: init takes at most 255 parameters, not %d", lineno, nt - 2);
            if (n + (size_t)nt > FXP_INIT_MAX)
                BAD("line %u: init sequence longer than %d bytes", lineno, FXP_INIT_MAX);
            if (!number(tok[1], 0, 255, &v)) BAD("line %u: command '%s'", lineno, tok[1]);
            st->init[n++] = (uint8_t)v;
            st->init[n++] = (uint8_t)(nt - 2);
            for (k = 2; k < nt; k++) {
                if (!number(tok[k], 0, 255, &v)) BAD("line %u: parameter '%s'", lineno, tok[k]);
                st->init[n++] = (uint8_t)v;
            }
        } else if (strcmp(tok[0], "firmware") == 0) {
            uint8_t *data;
            size_t size, got, k;
            int rc;
            char why[256];
            const char *path = rest_of_line(whole);
            if (path[0] == 0) BAD("line %u: firmware takes a path", lineno);
            if (read_firmware(path, dir, &data, &size, why, sizeof why) < 0)
                BAD("line %u: firmware %s", lineno, why);
            rc = fxp_mipi_dbi_parse(data, size, st->init, FXP_INIT_MAX, &got, why, sizeof why);
            free(data);
            if (rc < 0) BAD("line %u: firmware %s: %s", lineno, path, why);
            n = got;
            have_init = 1;
            /* the file is the whole power-up sequence, as panel-mipi-dbi runs it; its
             * COLMOD says the pixel format */
            p->flags |= FXP_PANEL_SEQ_COMPLETE;
            for (k = 0; k + 1 < n; k += 2u + st->init[k + 1])
                if (st->init[k] == FXP_CMD_COLMOD && st->init[k + 1] >= 1 && k + 2 < n)
                    p->pixfmt = (st->init[k + 2] & 7u) == 6 ? FXP_PIX_RGB666 : FXP_PIX_RGB565;
        } else {
            BAD("line %u: unknown key '%s'", lineno, tok[0]);
        }
#undef NEED
#undef BAD
    }
    if (p->width == 0 || p->height == 0)
        return perr(err, errlen, FXP_EPARSE, "profile has no size (size WIDTHxHEIGHT or base)");
    if (have_origin || gram_w) {
        if (have_offsets)
            return perr(err, errlen, FXP_EPARSE, "give offsets or gram + origin, not both");
        if (gram_w == 0) gram_w = p->width, gram_h = p->height;
        if (ox + p->width > gram_w || oy + p->height > gram_h)
            return perr(err, errlen, FXP_EPARSE, "glass %ux%u at %ld,%ld leaves the %ldx%ld memory",
                        p->width, p->height, ox, oy, gram_w, gram_h);
        fxp_panel_derive_offsets(p, (uint16_t)gram_w, (uint16_t)gram_h, (uint16_t)ox,
                                 (uint16_t)oy);
    }
    p->name = st->name;
    p->init = n ? st->init : NULL;
    p->init_len = (uint16_t)n;
    return 0;
}

int fxp_panel_parse(fxp_panel_store *st, const char *text, size_t len, char *err,
                    size_t errlen)
{
    return parse_profile(st, text, len, NULL, err, errlen);
}

/* Errors name the file: "my.panel: line 2: unknown key 'bogus'". */
int fxp_panel_load(fxp_panel_store *st, const char *path, char *err, size_t errlen)
{
    uint8_t *data;
    size_t size;
    char why[512], dir[1024];
    const char *slash;
    int rc;
    if (st == NULL || path == NULL) return FXP_EINVAL;
    rc = read_file(path, &data, &size, err, errlen);   /* names the path itself */
    if (rc < 0) return rc;
    slash = strrchr(path, '/');
    if (slash && (size_t)(slash - path) < sizeof dir) {
        memcpy(dir, path, (size_t)(slash - path));
        dir[slash - path] = 0;
    } else {
        dir[0] = 0;
    }
    rc = parse_profile(st, (const char *)data, size, dir, why, sizeof why);
    free(data);
    if (rc < 0) perr(err, errlen, rc, "%s: %s", path, why);
    return rc;
}
