/* fxcount: a QEMU TCG plugin that counts executed guest instructions exactly.
 *
 *   qemu-system-arm ... -plugin libfxcount.so,lo=0x..,hi=0x..,mark=0x..,out=FILE
 *
 * Counts every instruction, and separately those with lo <= address < hi (the core's
 * .text).  Each time the instruction at `mark` executes (the first instruction of the
 * firmware's bench_mark function) both counts are recorded; at exit one line per mark is
 * written to FILE (or through qemu's log):  "mark N all A range R"  with the counts at
 * that moment.  Differences between marks give the cost of what ran between them.
 * Single vCPU (the Cortex-M machines): inline counter updates need no locking.
 *
 * Profile (optional):  prof=FILE,pevery=N,pphase=P  also counts every instruction address
 * on its own (an inline add per instruction to a counter of that address) and, at each
 * mark, keeps a copy of those counters; at exit FILE gets, for every window from mark
 * N*s+P to mark N*s+P+1, one line per address executed in it:  "win s ADDR COUNT"
 * (ADDR in hex).  embedded/scripts/peer_ipp.py turns them into per-function figures. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "qemu_plugin_api.h"

#ifndef FXCOUNT_PLUGIN_VERSION
#define FXCOUNT_PLUGIN_VERSION 1
#endif

QEMU_PLUGIN_EXPORT int qemu_plugin_version = FXCOUNT_PLUGIN_VERSION;

#define MAX_MARKS 256

static uint64_t count_all, count_range;
static uint64_t lo, hi = UINT64_MAX, mark = UINT64_MAX;
static uint64_t marks_all[MAX_MARKS], marks_range[MAX_MARKS];
static unsigned marks;
static const char *out_path;

/* profile: counters per instruction address, stable storage for the inline adds */
#define PROF_MAX (1u << 17)
#define PROF_SLOTS (1u << 19)
static const char *prof_path;
static unsigned prof_every, prof_phase;
static uint64_t *prof_addr, *prof_count;
static uint32_t *prof_slot;     /* hash slots: entry index + 1, 0 = free */
static uint32_t prof_n;
static uint64_t *prof_snap[MAX_MARKS];
static uint32_t prof_snap_n[MAX_MARKS];

static uint64_t *prof_counter(uint64_t a)
{
    uint32_t h = (uint32_t)((a * 0x9E3779B97F4A7C15ull) >> 40) & (PROF_SLOTS - 1u);
    while (prof_slot[h]) {
        if (prof_addr[prof_slot[h] - 1u] == a)
            return &prof_count[prof_slot[h] - 1u];
        h = (h + 1u) & (PROF_SLOTS - 1u);
    }
    if (prof_n >= PROF_MAX)
        return NULL;
    prof_addr[prof_n] = a;
    prof_slot[h] = ++prof_n;
    return &prof_count[prof_n - 1u];
}

static void on_mark(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    if (marks < MAX_MARKS) {
        marks_all[marks] = count_all;
        marks_range[marks] = count_range;
        if (prof_path) {
            prof_snap[marks] = malloc((prof_n ? prof_n : 1u) * sizeof(uint64_t));
            if (prof_snap[marks]) {
                memcpy(prof_snap[marks], prof_count, prof_n * sizeof(uint64_t));
                prof_snap_n[marks] = prof_n;
            }
        }
        marks++;
    }
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    size_t n = qemu_plugin_tb_n_insns(tb), i, in_range = 0;
    (void)id;
    /* Every instruction of a block: one inline add for the whole block would miscount
     * a block left early (a fault), so count per instruction. */
    for (i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t a = qemu_plugin_insn_vaddr(insn);
        if (a == mark)
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &count_all, 1);
        if (prof_path) {
            uint64_t *c = prof_counter(a);
            if (c)
                qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, c, 1);
        }
        if (a >= lo && a < hi) {
            qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64,
                                                       &count_range, 1);
            in_range++;
        }
    }
    (void)in_range;
}

static void fx_at_exit(qemu_plugin_id_t id, void *udata)
{
    char line[128];
    unsigned k;
    FILE *f = out_path ? fopen(out_path, "w") : NULL;
    (void)id;
    (void)udata;
    for (k = 0; k <= marks; k++) {
        uint64_t a = k < marks ? marks_all[k] : count_all;
        uint64_t r = k < marks ? marks_range[k] : count_range;
        snprintf(line, sizeof line, "%s %u all %" PRIu64 " range %" PRIu64 "\n",
                 k < marks ? "mark" : "exit", k, a, r);
        if (f)
            fputs(line, f);
        else
            qemu_plugin_outs(line);
    }
    if (f)
        fclose(f);
    if (prof_path && prof_every) {
        FILE *p = fopen(prof_path, "w");
        unsigned s0;
        if (prof_n >= PROF_MAX)
            qemu_plugin_outs("fxcount: profile table full, later addresses not profiled\n");
        for (s0 = 0; p && s0 * prof_every + prof_phase + 1u < marks; s0++) {
            unsigned m0 = s0 * prof_every + prof_phase;
            const uint64_t *a = prof_snap[m0], *b = prof_snap[m0 + 1u];
            uint32_t i, na = prof_snap_n[m0], nb = prof_snap_n[m0 + 1u];
            if (!b)
                continue;
            for (i = 0; i < nb; i++) {
                uint64_t d = b[i] - (a && i < na ? a[i] : 0);
                if (d)
                    fprintf(p, "win %u %" PRIx64 " %" PRIu64 "\n", s0, prof_addr[i], d);
            }
        }
        if (p)
            fclose(p);
    }
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv);

int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    int i;
    (void)info;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strncmp(a, "lo=", 3) == 0)
            lo = strtoull(a + 3, NULL, 0);
        else if (strncmp(a, "hi=", 3) == 0)
            hi = strtoull(a + 3, NULL, 0);
        else if (strncmp(a, "mark=", 5) == 0)
            mark = strtoull(a + 5, NULL, 0) & ~(uint64_t)1;   /* Thumb bit */
        else if (strncmp(a, "out=", 4) == 0)
            out_path = a + 4;
        else if (strncmp(a, "prof=", 5) == 0)
            prof_path = a + 5;
        else if (strncmp(a, "pevery=", 7) == 0)
            prof_every = (unsigned)strtoul(a + 7, NULL, 0);
        else if (strncmp(a, "pphase=", 7) == 0)
            prof_phase = (unsigned)strtoul(a + 7, NULL, 0);
        else
            return -1;
    }
    if (prof_path) {
        prof_addr = calloc(PROF_MAX, sizeof *prof_addr);
        prof_count = calloc(PROF_MAX, sizeof *prof_count);
        prof_slot = calloc(PROF_SLOTS, sizeof *prof_slot);
        if (!prof_addr || !prof_count || !prof_slot)
            return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, fx_at_exit, NULL);
    return 0;
}
