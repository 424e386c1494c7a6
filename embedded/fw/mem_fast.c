/* Word-wide memset and memcpy for the peer-scene bench images (peer_bench.c): what a
 * firmware links from its C library (the shared harness links newlib's), so that a flat
 * fill's count is the core's and not a byte loop's.  Aligned 32-bit words, four per
 * iteration, bytes at the ends.  Compiled with -fno-builtin
 * -fno-tree-loop-distribute-patterns so they do not turn into calls to themselves. */
#include <stddef.h>
#include <stdint.h>

void *memset(void *dst, int c, size_t n);
void *memcpy(void *dst, const void *src, size_t n);

void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    uint32_t v = (unsigned char)c;
    v |= v << 8;
    v |= v << 16;
    while (n && ((uintptr_t)d & 3u)) {
        *d++ = (unsigned char)c;
        n--;
    }
    {
        uint32_t *w = (uint32_t *)(void *)d;
        while (n >= 16) {
            w[0] = v;
            w[1] = v;
            w[2] = v;
            w[3] = v;
            w += 4;
            n -= 16;
        }
        while (n >= 4) {
            *w++ = v;
            n -= 4;
        }
        d = (unsigned char *)w;
    }
    while (n--)
        *d++ = (unsigned char)c;
    return dst;
}

void *memcpy(void *dst, const void *src, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    const unsigned char *s = (const unsigned char *)src;
    if ((((uintptr_t)d ^ (uintptr_t)s) & 3u) == 0) {
        while (n && ((uintptr_t)d & 3u)) {
            *d++ = *s++;
            n--;
        }
        {
            uint32_t *w = (uint32_t *)(void *)d;
            const uint32_t *r = (const uint32_t *)(const void *)s;
            while (n >= 16) {
                w[0] = r[0];
                w[1] = r[1];
                w[2] = r[2];
                w[3] = r[3];
                w += 4;
                r += 4;
                n -= 16;
            }
            while (n >= 4) {
                *w++ = *r++;
                n -= 4;
            }
            d = (unsigned char *)w;
            s = (const unsigned char *)r;
        }
    }
    while (n--)
        *d++ = *s++;
    return dst;
}

/* Not allowed in the core; defined so an image still links if it ever calls it. */
int memcmp(const void *a, const void *b, size_t n);
int memcmp(const void *a, const void *b, size_t n)
{
    const unsigned char *p = (const unsigned char *)a, *q = (const unsigned char *)b;
    for (; n; n--, p++, q++)
        if (*p != *q)
            return *p < *q ? -1 : 1;
    return 0;
}
