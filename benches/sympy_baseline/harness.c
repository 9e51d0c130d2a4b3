/* Timing harness for the SymPy-C baseline kernels of the beam with a moving particle, the
 * generated C kernel (flexlink_c.c) and the generated Rust kernel (rust_kernel.rs).
 *
 * First checks every kernel against the mpmath reference cases (ref_cases.h), then times
 * 10^7 calls of each and prints the ratios to the generated C kernel. The inputs cycle through a 16-entry table and the angle is nudged on
 * every call, the kernels live in their own translation units (no LTO), and every output is
 * accumulated into a sink that is printed, so the compiler can neither hoist nor drop calls.
 *
 * Build: see run.sh
 * Usage: ./harness [calls] [repeats]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ref_cases.h"

typedef void (*kernel_fn)(const double p[5], const double q[4], const double qd[4],
                          const double in[2], double m_out[10], double r_out[4]);

void beam_particle_expanded(const double *, const double *, const double *, const double *,
                            double *, double *);
void beam_particle_pow(const double *, const double *, const double *, const double *, double *,
                       double *);
void beam_particle_flexlink(const double *, const double *, const double *, const double *,
                            double *, double *);
void beam_particle_rust(const double *, const double *, const double *, const double *, double *,
                        double *);

#define KERNELS 4

#define TABLE 16

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Largest error against the reference, relative to the size of each output vector. */
static double check(kernel_fn k) {
    double worst = 0.0;
    for (int c = 0; c < N_REF; c++) {
        const double *row = REF[c];
        double m[10], r[4];
        k(row, row + 5, row + 9, row + 13, m, r);
        double scale_m = 0.0, scale_r = 0.0;
        for (int i = 0; i < 10; i++) scale_m = fmax(scale_m, fabs(row[15 + i]));
        for (int i = 0; i < 4; i++) scale_r = fmax(scale_r, fabs(row[25 + i]));
        for (int i = 0; i < 10; i++) worst = fmax(worst, fabs(m[i] - row[15 + i]) / scale_m);
        for (int i = 0; i < 4; i++) worst = fmax(worst, fabs(r[i] - row[25 + i]) / fmax(scale_r, 1e-300));
    }
    return worst;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double time_kernel(kernel_fn k, long calls, double *sink) {
    static double qs[TABLE][4], qds[TABLE][4], ins[TABLE][2];
    const double p[5] = {0.5, 20.0, 1.0, 0.1, 9.81};
    for (int i = 0; i < TABLE; i++) {
        double s = (double)i / TABLE;
        qs[i][0] = 0.05 * sin(7.0 * s);
        qs[i][1] = -0.08 * cos(5.0 * s);
        qs[i][2] = 0.05 + 0.9 * s;
        qs[i][3] = -3.0 + 6.0 * s;
        qds[i][0] = 0.4 * cos(3.0 * s);
        qds[i][1] = -0.7 * sin(2.0 * s);
        qds[i][2] = 1.5 - 3.0 * s;
        qds[i][3] = 2.0 * sin(4.0 * s);
        ins[i][0] = 0.3 - s;
        ins[i][1] = 0.1 * s;
    }
    double acc = 0.0, m[10], r[4];
    double t0 = now_s();
    for (long n = 0; n < calls; n++) {
        int i = (int)(n & (TABLE - 1));
        double q[4] = {qs[i][0], qs[i][1], qs[i][2], qs[i][3] + 1e-9 * (double)(n & 1023)};
        k(p, q, qds[i], ins[i], m, r);
        acc += m[0] + m[4] + m[7] + m[9] + m[3] + r[0] + r[1] + r[2] + r[3];
    }
    double t1 = now_s();
    *sink += acc;
    return (t1 - t0) / (double)calls * 1e9;
}

int main(int argc, char **argv) {
    long calls = argc > 1 ? atol(argv[1]) : 10000000L;
    int repeats = argc > 2 ? atoi(argv[2]) : 5;
    if (calls <= 0 || repeats <= 0 || repeats > 64) {
        fprintf(stderr, "usage: harness [calls > 0] [1 <= repeats <= 64]\n");
        return 2;
    }
    const char *names[KERNELS] = {"expanded", "pow", "flexlink-c", "rust"};
    kernel_fn kernels[KERNELS] = {beam_particle_expanded, beam_particle_pow,
                                  beam_particle_flexlink, beam_particle_rust};
    double sink = 0.0, median[KERNELS];
    int failed = 0;
    for (int v = 0; v < KERNELS; v++) {
        double err = check(kernels[v]);
        printf("%-10s max rel. error vs reference: %.2e\n", names[v], err);
        if (!(err < 1e-12)) failed = 1;
    }
    if (failed) {
        fprintf(stderr, "kernel disagrees with the reference values\n");
        return 1;
    }
    /* Interleaved repeats, so a change of the machine's load affects every kernel alike. */
    double ns[KERNELS][64];
    for (int k = 0; k < repeats; k++)
        for (int v = 0; v < KERNELS; v++) ns[v][k] = time_kernel(kernels[v], calls, &sink);
    for (int v = 0; v < KERNELS; v++) {
        qsort(ns[v], (size_t)repeats, sizeof ns[v][0], cmp);
        median[v] = ns[v][repeats / 2];
        printf("%-10s %ld calls x %d: median %.1f ns/call, min %.1f ns/call\n", names[v], calls,
               repeats, median[v], ns[v][0]);
    }
    printf("SymPy-C expanded / flexlink-c: %.2f\n", median[0] / median[2]);
    printf("SymPy-C pow      / flexlink-c: %.2f\n", median[1] / median[2]);
    printf("rust             / flexlink-c: %.2f\n", median[3] / median[2]);
    printf("(sink %g)\n", sink);
    return 0;
}
