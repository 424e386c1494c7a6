/* The emulator's glass as a PNG file, in plain C: 8-bit RGBA, the image data in stored
 * (uncompressed) deflate blocks, so no zlib and no OpenImageIO are needed (fixel-panel
 * links only libgpiod).  The file is written next to its name and renamed into place
 * when every write and the close succeeded; on failure the old file stays as it was.
 * A name that is not a regular file (a device such as /dev/full, or a link to one) is
 * written in place: renaming over it would replace the device node. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fixel_port.h"

typedef struct png_out {
    FILE *f;
    int ok;
    uint32_t crc;       /* of the chunk being written */
    uint32_t adler_a, adler_b;
} png_out;

static uint32_t crc_update(uint32_t crc, const uint8_t *p, size_t n)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        crc ^= p[i];
        for (k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc;
}

static void put(png_out *o, const void *p, size_t n, int in_chunk)
{
    if (o->ok && fwrite(p, 1, n, o->f) != n) o->ok = 0;
    if (in_chunk) o->crc = crc_update(o->crc, (const uint8_t *)p, n);
}

static void be32(uint8_t *b, uint32_t v)
{
    b[0] = (uint8_t)(v >> 24);
    b[1] = (uint8_t)(v >> 16);
    b[2] = (uint8_t)(v >> 8);
    b[3] = (uint8_t)v;
}

static void chunk_begin(png_out *o, const char *type, uint32_t len)
{
    uint8_t b[4];
    be32(b, len);
    put(o, b, 4, 0);
    o->crc = 0xFFFFFFFFu;
    put(o, type, 4, 1);
}

static void chunk_end(png_out *o)
{
    uint8_t b[4];
    be32(b, o->crc ^ 0xFFFFFFFFu);
    put(o, b, 4, 0);
}

/* Image bytes inside the zlib stream: counted by Adler-32 as well. */
static void zdata(png_out *o, const uint8_t *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        o->adler_a = (o->adler_a + p[i]) % 65521u;
        o->adler_b = (o->adler_b + o->adler_a) % 65521u;
    }
    put(o, p, n, 1);
}

static int write_rgba(const char *path, const uint8_t *rgba, uint32_t w, uint32_t h)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    const uint32_t row = w * 4u + 1u;              /* filter byte + pixels */
    const uint64_t raw = (uint64_t)row * h;
    const uint32_t block = 65535u;
    uint64_t blocks = (raw + block - 1) / block, left = raw, idat;
    uint8_t b[16];
    char tmp[1024];
    struct stat st;
    int in_place;
    png_out o;
    uint32_t y, x;
    if (w == 0 || h == 0 || raw > 0x7FFFFFFFu) return -1;
    idat = 2 + blocks * 5 + raw + 4;
    if (idat > 0x7FFFFFFFu || (size_t)snprintf(tmp, sizeof tmp, "%s.tmp", path) >= sizeof tmp)
        return -1;
    memset(&o, 0, sizeof o);
    in_place = stat(path, &st) == 0 && !S_ISREG(st.st_mode);
    o.f = fopen(in_place ? path : tmp, "wb");
    if (o.f == NULL) return -1;
    o.ok = 1;
    o.adler_a = 1;
    put(&o, sig, 8, 0);
    chunk_begin(&o, "IHDR", 13);
    be32(b, w);
    be32(b + 4, h);
    b[8] = 8;   /* bits per channel */
    b[9] = 6;   /* RGBA */
    b[10] = b[11] = b[12] = 0;
    put(&o, b, 13, 1);
    chunk_end(&o);
    chunk_begin(&o, "IDAT", (uint32_t)idat);
    b[0] = 0x78;   /* deflate, 32 KB window */
    b[1] = 0x01;   /* check bits: 0x7801 % 31 == 0 */
    put(&o, b, 2, 1);
    /* stored blocks of up to 65535 bytes, cut anywhere in the row stream */
    for (y = 0, x = 0; left > 0;) {
        uint32_t n = left > block ? block : (uint32_t)left;
        uint32_t done = 0;
        b[0] = (uint8_t)(left == n ? 1 : 0);   /* BFINAL, BTYPE 00 */
        b[1] = (uint8_t)n;
        b[2] = (uint8_t)(n >> 8);
        b[3] = (uint8_t)~n;
        b[4] = (uint8_t)(~n >> 8);
        put(&o, b, 5, 1);
        while (done < n) {
            /* x: position inside the row, 0 = the filter byte */
            if (x == 0) {
                uint8_t filter = 0;
                zdata(&o, &filter, 1);
                done++;
                x = 1;
            } else {
                uint32_t take = row - x;
                if (take > n - done) take = n - done;
                zdata(&o, rgba + (size_t)y * w * 4u + (x - 1u), take);
                done += take;
                x += take;
                if (x == row) {
                    x = 0;
                    y++;
                }
            }
        }
        left -= n;
    }
    be32(b, o.adler_b << 16 | o.adler_a);
    put(&o, b, 4, 1);
    chunk_end(&o);
    chunk_begin(&o, "IEND", 0);
    chunk_end(&o);
    if (fflush(o.f) != 0) o.ok = 0;
    if (fclose(o.f) != 0) o.ok = 0;
    if (!o.ok || (!in_place && rename(tmp, path) != 0)) {
        int e = errno;
        if (!in_place) remove(tmp);
        errno = e;
        return -1;
    }
    return 0;
}

int fxp_emu_write_png(const fxp_emu *e, const char *path)
{
    uint16_t w = 0, h = 0;
    uint8_t *rgba;
    int rc;
    if (e == NULL || path == NULL) return -1;
    fxp_emu_glass_size(e, &w, &h);
    rgba = (uint8_t *)malloc((size_t)w * h * 4u);
    if (rgba == NULL) return -1;
    fxp_emu_glass(e, rgba);
    rc = write_rgba(path, rgba, w, h);
    free(rgba);
    return rc;
}
