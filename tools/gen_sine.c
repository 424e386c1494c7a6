/* Host generator for the quarter-wave sine table in src/matrix.c.
 * Prints round(sin(i * 90 degrees / 16) * 2^30) for i = 0..16 as C initialisers.
 * Build and run: cc -std=c99 -O2 tools/gen_sine.c -lm -o gen_sine && ./gen_sine */
#include <math.h>
#include <stdio.h>

#define STEPS 16

int main(void)
{
    const double pi = 3.14159265358979323846;
    int i;
    for (i = 0; i <= STEPS; i++) {
        double v = sin((double)i * (pi / 2.0) / STEPS) * 1073741824.0;
        printf("%s%10ldu,%s", i % 6 == 0 ? "    " : " ", (long)floor(v + 0.5),
               (i % 6 == 5 || i == STEPS) ? "\n" : "");
    }
    return 0;
}
