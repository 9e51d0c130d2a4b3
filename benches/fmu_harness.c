/*
 * Timing of an FMI 2.0 FMU's binary the way an importer calls it (docs/fmu.md):
 *
 *   cc -O2 -std=c99 benches/fmu_harness.c -ldl -o fmu_harness
 *   ./fmu_harness DIR/binaries/linux64/beam_particle.so '{GUID}' NX
 *
 * with DIR an unzipped FMU exported with parameter start values (`--param`). Prints the mean
 * time of one Model Exchange derivatives call (fmi2SetContinuousStates then
 * fmi2GetDerivatives, at states that change every call) and of one 1 ms Co-Simulation step
 * (fmi2DoStep, default integrator), each the best of five rounds.
 */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} callbacks;

static void logger(void *env, const char *name, int status, const char *category,
                   const char *message, ...) {
    (void)env;
    fprintf(stderr, "[%s %d %s] %s\n", name, status, category, message);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

#define LOAD(type, name)                                                                         \
    type name = (type)dlsym(lib, #name);                                                         \
    if (name == NULL) {                                                                          \
        fprintf(stderr, "no %s in the library\n", #name);                                        \
        return 1;                                                                                \
    }

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *,
                                       const callbacks *, int, int);
typedef fmi2Status (*setup_t)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*mode_t)(fmi2Component);
typedef fmi2Status (*states_t)(fmi2Component, const double *, size_t);
typedef fmi2Status (*derivatives_t)(fmi2Component, double *, size_t);
typedef fmi2Status (*step_t)(fmi2Component, double, double, int);
typedef void (*free_t)(fmi2Component);

int main(int argc, char **argv) {
    callbacks cb = {logger, calloc, free, NULL, NULL};
    double x[256], xs[256], dx[256], sink = 0.0, best_me = 1e30, best_cs = 1e30;
    int nx, round, k, i;
    void *lib;
    if (argc != 4) {
        fprintf(stderr, "usage: %s LIBRARY GUID NX\n", argv[0]);
        return 2;
    }
    nx = atoi(argv[3]);
    if (nx <= 0 || nx > 256) return 2;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (lib == NULL) {
        fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    {
        LOAD(instantiate_t, fmi2Instantiate)
        LOAD(setup_t, fmi2SetupExperiment)
        LOAD(mode_t, fmi2EnterInitializationMode)
        LOAD(mode_t, fmi2ExitInitializationMode)
        LOAD(mode_t, fmi2Reset)
        LOAD(states_t, fmi2SetContinuousStates)
        LOAD(states_t, fmi2GetContinuousStates)
        LOAD(derivatives_t, fmi2GetDerivatives)
        LOAD(step_t, fmi2DoStep)
        LOAD(free_t, fmi2FreeInstance)
        fmi2Component me = fmi2Instantiate("me", 0, argv[2], "", &cb, 0, 0);
        fmi2Component cs = fmi2Instantiate("cs", 1, argv[2], "", &cb, 0, 0);
        if (me == NULL || cs == NULL) return 1;
        fmi2SetupExperiment(me, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(me);
        fmi2ExitInitializationMode(me);
        fmi2GetContinuousStates(me, xs, (size_t)nx);
        for (round = 0; round < 5; round++) {
            const int calls = 200000;
            double t0 = now(), t;
            for (k = 0; k < calls; k++) {
                for (i = 0; i < nx; i++) x[i] = xs[i] + 1e-3 * (double)((k + i) & 7);
                if (fmi2SetContinuousStates(me, x, (size_t)nx) != 0) return 1;
                if (fmi2GetDerivatives(me, dx, (size_t)nx) != 0) return 1;
                sink += dx[nx - 1];
            }
            t = (now() - t0) / calls;
            if (t < best_me) best_me = t;
        }
        for (round = 0; round < 5; round++) {
            const int steps = 1000, runs = 10;
            double total = 0.0;
            int r;
            for (r = 0; r < runs; r++) {
                double t0;
                fmi2Reset(cs);
                fmi2SetupExperiment(cs, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(cs);
                fmi2ExitInitializationMode(cs);
                t0 = now();
                for (k = 0; k < steps; k++) {
                    if (fmi2DoStep(cs, 1e-3 * k, 1e-3, 1) != 0) return 1;
                }
                total += now() - t0;
            }
            if (total / (steps * runs) < best_cs) best_cs = total / (steps * runs);
        }
        printf("model exchange: %.0f ns per fmi2SetContinuousStates + fmi2GetDerivatives\n",
               best_me * 1e9);
        printf("co-simulation: %.2f us per 1 ms fmi2DoStep (Dopri5, default tolerance)\n",
               best_cs * 1e6);
        fmi2FreeInstance(me);
        fmi2FreeInstance(cs);
    }
    return sink == 12345.678 ? 3 : 0;
}
