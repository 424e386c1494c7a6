/* The test harness of the unit tests (tests/unit, tests/cfg) and the port tests
 * (tests/port): each CHECK counts a pass or reports file:line and the failed condition
 * (CHECK_MSG adds a printf-style message, CHECK_EQ both values); CHECK_END(name) prints
 * "name: N passed, N failed" and is main's exit status (1 when any check failed). */
#ifndef FIXEL_TESTS_CHECK_H
#define FIXEL_TESTS_CHECK_H

#include <stdio.h>

static int check_passed, check_failed;

#define CHECK(cond)                                                                      \
    do {                                                                                 \
        if (cond) {                                                                      \
            check_passed++;                                                              \
        } else {                                                                         \
            check_failed++;                                                              \
            printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);              \
        }                                                                                \
    } while (0)

#define CHECK_MSG(cond, ...)                                                             \
    do {                                                                                 \
        if (cond) {                                                                      \
            check_passed++;                                                              \
        } else {                                                                         \
            check_failed++;                                                              \
            printf("%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);              \
            printf(__VA_ARGS__);                                                         \
            printf("\n");                                                                \
        }                                                                                \
    } while (0)

#define CHECK_EQ(a, b)                                                                   \
    do {                                                                                 \
        long long check_a = (long long)(a), check_b = (long long)(b);                    \
        if (check_a == check_b) {                                                        \
            check_passed++;                                                              \
        } else {                                                                         \
            check_failed++;                                                              \
            printf("%s:%d: %s == %lld, expected %s == %lld\n", __FILE__, __LINE__, #a,   \
                   check_a, #b, check_b);                                                \
        }                                                                                \
    } while (0)

#define CHECK_END(name)                                                                  \
    (printf("%s: %d passed, %d failed\n", (name), check_passed, check_failed),           \
     check_failed != 0)

#endif
