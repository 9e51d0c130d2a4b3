/*
 * The model-independent part of a flexlink FMU: the instance every FMI version's functions work
 * on, and the evaluation of the model's equations through the kernels. A generated
 * `flexlink_fmu_model.h` binds the kernels of one model to the `fmu_` names used here and holds
 * the variable table (the same table `modelDescription.xml` was written from).
 *
 * States are x = [q, q'], derivatives x' = [q', q''] with q'' = M(q)^-1 (r(q, q', u) - K q):
 * the model's fused `accelerations` where it has one, otherwise M and r assembled over the
 * mesh and a dense L D L^T solve here.
 */
#ifndef FLEXLINK_FMU_H
#define FLEXLINK_FMU_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/** What a variable of the table stands for; `index` counts within its kind. */
enum fmu_kind {
    FMU_PARAMETER,
    FMU_Q,
    FMU_QD,
    FMU_DER_Q,
    FMU_DER_QD,
    FMU_INPUT,
    FMU_OUTPUT,
    FMU_KINETIC,
    FMU_POTENTIAL,
    FMU_ENERGY,
    /* The Co-Simulation integrator: 0 for adaptive Dopri5, 1 for fixed RK4 substeps (Integer). */
    FMU_CS_INTEGRATOR,
    /* Dopri5's relative and absolute tolerance. */
    FMU_CS_TOLERANCE,
    /* RK4's largest substep. */
    FMU_CS_MAX_STEP
};

/** One variable: its value reference is its position in the table. */
typedef struct fmu_variable {
    const char *name;
    enum fmu_kind kind;
    int index;
    double start;
    /* 1 for an Integer variable, 0 for a Real. */
    int is_integer;
} fmu_variable;

#include "flexlink_fmu_model.h"

#define FMU_NX (2 * FMU_N)
#define FMU_NP_ALLOC (FMU_NP > 0 ? FMU_NP : 1)
#define FMU_NU_ALLOC (FMU_NU > 0 ? FMU_NU : 1)
#define FMU_NV ((int)(sizeof fmu_variables / sizeof fmu_variables[0]))

/** Everything Get/SetFMUstate copies: the values the importer set and the integrator's state. */
typedef struct fmu_values {
    double time;
    double x[FMU_NX];
    double u[FMU_NU_ALLOC];
    double p[FMU_NP_ALLOC];
    int integrator;
    double tolerance;
    double max_step;
    /* Dopri5's proposed next step, kept across communication steps; 0 before the first. */
    double h;
} fmu_values;

/** Where in its life an instance is (the FMI state machine, coarsely). */
enum fmu_phase { FMU_INSTANTIATED, FMU_INITIALIZING, FMU_RUNNING, FMU_TERMINATED, FMU_FAILED };

/** Logs through the importer's logger: `status` as the FMI version numbers it. */
typedef void (*fmu_log_function)(void *instance, int status, const char *category,
                                 const char *message);

typedef struct fmu_instance {
    fmu_values v;
    enum fmu_phase phase;
    int is_cosimulation;
    int logging;
    /* The parameters as the kernels read them, rebuilt when one changes. */
    int params_stale;
    fmu_params params;
#ifdef FMU_HAS_ACCELERATIONS
    fmu_prepared prepared;
#else
    double stiffness[FMU_N][FMU_N];
    double mass[FMU_N][FMU_N];
    double rhs[FMU_N];
#endif
    /* x' at the current values, valid until a value changes. */
    int derivatives_valid;
    double xdot[FMU_NX];
    /* The kernels' full evaluation (outputs, energies), valid until a value changes. */
    int eval_valid;
    fmu_output eval;
    /* Dopri5's stages; k[0] holds f at the current state when `fsal_valid`. */
    int fsal_valid;
    double k[7][FMU_NX];
    double y[FMU_NX];
    double y_new[FMU_NX];
    /* The FMI version's logger and its context. */
    fmu_log_function log;
    void *log_context;
    char name[128];
} fmu_instance;

/** Logs an error (always) or, with logging on, anything else; printf-style. */
static void fmu_logf(fmu_instance *c, int status, const char *category, const char *format, ...) {
    char message[512];
    va_list args;
    size_t i;
    if (c == NULL || c->log == NULL) {
        return;
    }
    if (!c->logging && strcmp(category, "logStatusError") != 0) {
        return;
    }
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    /* The importer's logger takes the message as a format string: no conversions in it. */
    for (i = 0; message[i] != '\0'; i++) {
        if (message[i] == '%') {
            message[i] = ' ';
        }
    }
    c->log(c, status, category, message);
}

/** Start values of every variable, time zero, no integrator history. */
static void fmu_reset_values(fmu_instance *c) {
    int i;
    memset(&c->v, 0, sizeof c->v);
    for (i = 0; i < FMU_NV; i++) {
        const fmu_variable *var = &fmu_variables[i];
        switch (var->kind) {
        case FMU_PARAMETER: c->v.p[var->index] = var->start; break;
        case FMU_Q: c->v.x[var->index] = var->start; break;
        case FMU_QD: c->v.x[FMU_N + var->index] = var->start; break;
        case FMU_INPUT: c->v.u[var->index] = var->start; break;
        case FMU_CS_INTEGRATOR: c->v.integrator = (int)var->start; break;
        case FMU_CS_TOLERANCE: c->v.tolerance = var->start; break;
        case FMU_CS_MAX_STEP: c->v.max_step = var->start; break;
        default: break;
        }
    }
    c->phase = FMU_INSTANTIATED;
    c->params_stale = 1;
    c->derivatives_valid = 0;
    c->eval_valid = 0;
    c->fsal_valid = 0;
}

/** Forgets everything computed from the values, after one of them changed. */
static void fmu_values_changed(fmu_instance *c) {
    c->derivatives_valid = 0;
    c->eval_valid = 0;
    c->fsal_valid = 0;
}

/** The kernels' parameters (and what is computed from them alone) from the values. */
static void fmu_update_params(fmu_instance *c) {
    if (!c->params_stale) {
        return;
    }
    c->params = fmu_params_from_array(c->v.p);
#ifdef FMU_HAS_ACCELERATIONS
    fmu_prepare(&c->params, &c->prepared);
#else
    {
        /* K is constant: read it once per parameter set from the full evaluation. */
        int i, j;
        fmu_eval(&c->params, c->v.x, c->v.x + FMU_N, c->v.u, &c->eval);
        for (i = 0; i < FMU_N; i++) {
            for (j = 0; j < FMU_N; j++) {
                c->stiffness[i][j] = c->eval.stiffness[i][j];
            }
        }
    }
#endif
    c->params_stale = 0;
}

#ifndef FMU_HAS_ACCELERATIONS
/*
 * qdd = M^-1 (r - K q) by a dense L D L^T of M in place (lower triangle); 0, or 1 + the first
 * pivot that is not positive (NaN included).
 */
static int fmu_solve(fmu_instance *c, const double *q, double *qdd) {
    double (*m)[FMU_N] = c->mass;
    double *b = c->rhs;
    int i, j, k;
    for (i = 0; i < FMU_N; i++) {
        double kq = 0.0;
        for (j = 0; j < FMU_N; j++) {
            kq += c->stiffness[i][j] * q[j];
        }
        b[i] -= kq;
    }
    for (j = 0; j < FMU_N; j++) {
        double d = m[j][j];
        for (k = 0; k < j; k++) {
            d -= m[j][k] * m[j][k] * m[k][k];
        }
        if (!(d > 0.0)) {
            return j + 1;
        }
        m[j][j] = d;
        for (i = j + 1; i < FMU_N; i++) {
            double s = m[i][j];
            for (k = 0; k < j; k++) {
                s -= m[i][k] * m[j][k] * m[k][k];
            }
            m[i][j] = s / d;
        }
    }
    for (i = 0; i < FMU_N; i++) {
        for (k = 0; k < i; k++) {
            b[i] -= m[i][k] * b[k];
        }
    }
    for (i = FMU_N - 1; i >= 0; i--) {
        b[i] /= m[i][i];
        for (k = i + 1; k < FMU_N; k++) {
            b[i] -= m[k][i] * b[k];
        }
    }
    for (i = 0; i < FMU_N; i++) {
        qdd[i] = b[i];
    }
    return 0;
}
#endif

/**
 * x' = f(x) at the instance's inputs and parameters; 0, or 1 + the failing pivot of M, or -1
 * when the derivatives are not finite. Logs the failure at time `t` unless `quiet`.
 */
static int fmu_rhs_checked(fmu_instance *c, double t, const double *x, double *xdot, int quiet) {
    int i, pivot;
    fmu_update_params(c);
    for (i = 0; i < FMU_N; i++) {
        xdot[i] = x[FMU_N + i];
    }
#ifdef FMU_HAS_ACCELERATIONS
    pivot = fmu_accelerations_prepared(&c->prepared, x, x + FMU_N, c->v.u, xdot + FMU_N);
#else
    fmu_mass_and_rhs(&c->params, x, x + FMU_N, c->v.u, c->mass, c->rhs);
    pivot = fmu_solve(c, x, xdot + FMU_N);
#endif
    if (pivot != 0) {
        if (quiet) return pivot;
        fmu_logf(c, 3, "logStatusError",
                 "%s: the mass matrix is not positive definite at t = %.17g (pivot %d fails), "
                 "so the accelerations are undefined",
                 c->name, t, pivot - 1);
        return pivot;
    }
    for (i = 0; i < FMU_N; i++) {
        if (!isfinite(xdot[FMU_N + i])) {
            if (quiet) return -1;
            fmu_logf(c, 3, "logStatusError",
                     "%s: the acceleration of `%s` is not finite at t = %.17g", c->name,
                     fmu_variables[FMU_VR_DER_QD0 + i].name, t);
            return -1;
        }
    }
    return 0;
}

/** `fmu_rhs_checked` that logs its failure. */
static int fmu_rhs(fmu_instance *c, double t, const double *x, double *xdot) {
    return fmu_rhs_checked(c, t, x, xdot, 0);
}

/** The derivatives at the current values, cached; 0 or the failure of `fmu_rhs`. */
static int fmu_derivatives(fmu_instance *c) {
    int status;
    if (c->derivatives_valid) {
        return 0;
    }
    status = fmu_rhs(c, c->v.time, c->v.x, c->xdot);
    c->derivatives_valid = status == 0;
    return status;
}

/** The full evaluation at the current values (outputs and energies), cached. */
static void fmu_evaluate(fmu_instance *c) {
    if (c->eval_valid) {
        return;
    }
    fmu_update_params(c);
    fmu_eval(&c->params, c->v.x, c->v.x + FMU_N, c->v.u, &c->eval);
    c->eval_valid = 1;
}

/** The value of variable `vr`; 0, or nonzero when the derivatives fail. */
static int fmu_get(fmu_instance *c, int vr, double *value) {
    const fmu_variable *var = &fmu_variables[vr];
    switch (var->kind) {
    case FMU_PARAMETER: *value = c->v.p[var->index]; return 0;
    case FMU_Q: *value = c->v.x[var->index]; return 0;
    case FMU_QD: *value = c->v.x[FMU_N + var->index]; return 0;
    case FMU_INPUT: *value = c->v.u[var->index]; return 0;
    case FMU_DER_Q: *value = c->v.x[FMU_N + var->index]; return 0;
    case FMU_DER_QD:
        if (fmu_derivatives(c) != 0) {
            return 1;
        }
        *value = c->xdot[FMU_N + var->index];
        return 0;
    case FMU_OUTPUT:
#if FMU_NO > 0
        fmu_evaluate(c);
        *value = c->eval.outputs[var->index];
#endif
        return 0;
    case FMU_KINETIC: fmu_evaluate(c); *value = c->eval.kinetic; return 0;
    case FMU_POTENTIAL: fmu_evaluate(c); *value = c->eval.potential; return 0;
    case FMU_ENERGY:
        fmu_evaluate(c);
        *value = c->eval.kinetic + c->eval.potential;
        return 0;
    case FMU_CS_INTEGRATOR: *value = c->v.integrator; return 0;
    case FMU_CS_TOLERANCE: *value = c->v.tolerance; return 0;
    case FMU_CS_MAX_STEP: *value = c->v.max_step; return 0;
    }
    return 1;
}

/** Sets variable `vr`; 0, or nonzero (logged) for a value it cannot take. */
static int fmu_set(fmu_instance *c, int vr, double value) {
    const fmu_variable *var = &fmu_variables[vr];
    if (!isfinite(value)) {
        fmu_logf(c, 3, "logStatusError", "%s: value of `%s` must be finite, found %g", c->name,
                 var->name, value);
        return 1;
    }
    switch (var->kind) {
    case FMU_PARAMETER:
        c->v.p[var->index] = value;
        c->params_stale = 1;
        break;
    case FMU_Q: c->v.x[var->index] = value; break;
    case FMU_QD: c->v.x[FMU_N + var->index] = value; break;
    case FMU_INPUT: c->v.u[var->index] = value; break;
    case FMU_CS_INTEGRATOR:
        if (value != 0.0 && value != 1.0) {
            fmu_logf(c, 3, "logStatusError",
                     "%s: `%s` is 0 (Dopri5) or 1 (RK4 substeps), found %g", c->name, var->name,
                     value);
            return 1;
        }
        c->v.integrator = (int)value;
        return 0;
    case FMU_CS_TOLERANCE:
    case FMU_CS_MAX_STEP:
        if (!(value > 0.0)) {
            fmu_logf(c, 3, "logStatusError", "%s: `%s` must be positive, found %g", c->name,
                     var->name, value);
            return 1;
        }
        if (var->kind == FMU_CS_TOLERANCE) {
            c->v.tolerance = value;
        } else {
            c->v.max_step = value;
        }
        return 0;
    default:
        fmu_logf(c, 3, "logStatusError", "%s: `%s` is computed by the model and cannot be set",
                 c->name, var->name);
        return 1;
    }
    fmu_values_changed(c);
    return 0;
}

/** Checks a value reference of the expected type; logs and returns nonzero when it is none. */
static int fmu_check_vr(fmu_instance *c, unsigned int vr, int integer) {
    if (vr >= (unsigned int)FMU_NV) {
        fmu_logf(c, 3, "logStatusError", "%s: unknown value reference %u (the model has %d)",
                 c->name, vr, FMU_NV);
        return 1;
    }
    if (fmu_variables[vr].is_integer != integer) {
        fmu_logf(c, 3, "logStatusError", "%s: value reference %u (`%s`) is not of type %s",
                 c->name, vr, fmu_variables[vr].name, integer ? "Integer" : "Real");
        return 1;
    }
    return 0;
}

/*
 * The value loops of the Get and Set functions, shared by FMI 2 and FMI 3: their value
 * references are 32-bit unsigned and their integers 32-bit signed on every target the FMU
 * is built for. Each returns 0, or nonzero (logged) at the first reference it cannot serve.
 */

/** Reads the Real variables `vr` into `values`; `time_vr`, when not negative, is the reference
 * that reads the instance's time (FMI 3's independent variable). */
static int fmu_get_reals(fmu_instance *c, const unsigned int vr[], size_t nvr, double values[],
                         long time_vr) {
    size_t k;
    if (nvr > 0 && (vr == NULL || values == NULL)) return 1;
    for (k = 0; k < nvr; k++) {
        if (time_vr >= 0 && vr[k] == (unsigned long)time_vr) {
            values[k] = c->v.time;
            continue;
        }
        if (fmu_check_vr(c, vr[k], 0) != 0 || fmu_get(c, (int)vr[k], &values[k]) != 0) return 1;
    }
    return 0;
}

/** Sets the Real variables `vr` from `values`. */
static int fmu_set_reals(fmu_instance *c, const unsigned int vr[], size_t nvr,
                         const double values[]) {
    size_t k;
    if (nvr > 0 && (vr == NULL || values == NULL)) return 1;
    for (k = 0; k < nvr; k++) {
        if (fmu_check_vr(c, vr[k], 0) != 0 || fmu_set(c, (int)vr[k], values[k]) != 0) return 1;
    }
    return 0;
}

/** Reads the Integer variables `vr` into `values`. */
static int fmu_get_integers(fmu_instance *c, const unsigned int vr[], size_t nvr, int values[]) {
    size_t k;
    if (nvr > 0 && (vr == NULL || values == NULL)) return 1;
    for (k = 0; k < nvr; k++) {
        double v;
        if (fmu_check_vr(c, vr[k], 1) != 0 || fmu_get(c, (int)vr[k], &v) != 0) return 1;
        values[k] = (int)v;
    }
    return 0;
}

/** Sets the Integer variables `vr` from `values`. */
static int fmu_set_integers(fmu_instance *c, const unsigned int vr[], size_t nvr,
                            const int values[]) {
    size_t k;
    if (nvr > 0 && (vr == NULL || values == NULL)) return 1;
    for (k = 0; k < nvr; k++) {
        if (fmu_check_vr(c, vr[k], 1) != 0 || fmu_set(c, (int)vr[k], (double)values[k]) != 0) {
            return 1;
        }
    }
    return 0;
}

/** One fixed RK4 step of size `h` from the instance's state; 0 or the failure of `fmu_rhs`. */
static int fmu_rk4_step(fmu_instance *c, double h) {
    double *x = c->v.x, *y = c->y;
    double t = c->v.time;
    int i, s;
    if ((s = fmu_rhs(c, t, x, c->k[0])) != 0) return s;
    for (i = 0; i < FMU_NX; i++) y[i] = x[i] + 0.5 * h * c->k[0][i];
    if ((s = fmu_rhs(c, t + 0.5 * h, y, c->k[1])) != 0) return s;
    for (i = 0; i < FMU_NX; i++) y[i] = x[i] + 0.5 * h * c->k[1][i];
    if ((s = fmu_rhs(c, t + 0.5 * h, y, c->k[2])) != 0) return s;
    for (i = 0; i < FMU_NX; i++) y[i] = x[i] + h * c->k[2][i];
    if ((s = fmu_rhs(c, t + h, y, c->k[3])) != 0) return s;
    for (i = 0; i < FMU_NX; i++) {
        x[i] += h / 6.0 * (c->k[0][i] + 2.0 * c->k[1][i] + 2.0 * c->k[2][i] + c->k[3][i]);
    }
    c->v.time = t + h;
    return 0;
}

/* Dormand-Prince 5(4) coefficients. */
static const double fmu_dp_a[6][6] = {
    {1.0 / 5.0, 0, 0, 0, 0, 0},
    {3.0 / 40.0, 9.0 / 40.0, 0, 0, 0, 0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0, 0, 0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0, 0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0},
    /* The fifth-order weights: the last stage is evaluated at the new point (FSAL). */
    {35.0 / 384.0, 0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
};
static const double fmu_dp_c[6] = {1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
/* The fifth-order weights minus the fourth-order ones: the error estimate. */
static const double fmu_dp_e[7] = {71.0 / 57600.0,      0.0, -71.0 / 16695.0, 71.0 / 1920.0,
                                   -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

/** Largest number of internal steps in one communication step before giving up. */
#define FMU_MAX_INTERNAL_STEPS 1000000L

/**
 * Integrates from the instance's time to `t_end` with adaptive Dopri5 (tolerance `tolerance`,
 * relative and absolute); 0 or nonzero (logged).
 */
static int fmu_dopri5(fmu_instance *c, double t_end) {
    double *x = c->v.x;
    double tol = c->v.tolerance;
    double span = t_end - c->v.time;
    double h = c->v.h > 0.0 ? c->v.h : span;
    long steps = 0;
    int i, j, s;
    if (!c->fsal_valid) {
        if ((s = fmu_rhs(c, c->v.time, x, c->k[0])) != 0) return s;
        c->fsal_valid = 1;
    }
    while (c->v.time < t_end) {
        double t = c->v.time, step = h, err = 0.0, sum_sq = 0.0, factor;
        int last = 0;
        if (t + step >= t_end - 1e-14 * fabs(t_end)) {
            step = t_end - t;
            last = 1;
        }
        /* A stage where M fails or f is not finite rejects the step (a trial step too long
           for a stiff beam can leave the mesh); only the accepted state's failure is an error. */
        for (s = 0; s < 6 && err == 0.0; s++) {
            for (i = 0; i < FMU_NX; i++) {
                double sum = 0.0;
                for (j = 0; j <= s; j++) sum += fmu_dp_a[s][j] * c->k[j][i];
                c->y_new[i] = x[i] + step * sum;
            }
            if (fmu_rhs_checked(c, t + (s < 5 ? fmu_dp_c[s] : 1.0) * step, c->y_new, c->k[s + 1],
                                1) != 0) {
                err = HUGE_VAL;
            }
        }
        for (i = 0; i < FMU_NX && err == 0.0; i++) {
            double e = 0.0, scale;
            for (j = 0; j < 7; j++) e += fmu_dp_e[j] * c->k[j][i];
            scale = tol + tol * fmax(fabs(x[i]), fabs(c->y_new[i]));
            e *= step / scale;
            sum_sq += e * e;
        }
        if (err == 0.0) err = sqrt(sum_sq / FMU_NX);
        factor = err > 0.0 ? (isfinite(err) ? 0.9 * pow(err, -0.2) : 0.2) : 5.0;
        if (factor > 5.0) factor = 5.0;
        if (factor < 0.2) factor = 0.2;
        if (err <= 1.0) {
            memcpy(x, c->y_new, sizeof c->y_new);
            memcpy(c->k[0], c->k[6], sizeof c->k[6]);
            c->v.time = last ? t_end : t + step;
            /* The last step was shortened to land on t_end: keep the free step size. */
            if (!last || step >= h) h = step * factor;
        } else {
            if (factor > 1.0) factor = 1.0;
            h = step * factor;
        }
        if (h < 1e-14 * fmax(1.0, fabs(t)) || ++steps > FMU_MAX_INTERNAL_STEPS) {
            fmu_logf(c, 3, "logStatusError",
                     "%s: Dopri5 cannot meet the tolerance %g at t = %.17g (step %g after %ld "
                     "steps)",
                     c->name, tol, t, h, steps);
            return 1;
        }
    }
    c->v.h = h;
    return 0;
}

/** One communication step of size `h` > 0 with the chosen integrator; 0 or nonzero (logged). */
static int fmu_do_step(fmu_instance *c, double h) {
    double t_end = c->v.time + h;
    int status;
    if (!(h > 0.0) || !isfinite(h)) {
        fmu_logf(c, 3, "logStatusError", "%s: the communication step must be positive, found %g",
                 c->name, h);
        return 1;
    }
    if (c->v.integrator == 1) {
        long n = (long)ceil(h / c->v.max_step - 1e-9), i;
        double dt;
        if (n < 1) n = 1;
        dt = h / (double)n;
        for (i = 0; i < n; i++) {
            if ((status = fmu_rk4_step(c, dt)) != 0) return status;
        }
        c->v.time = t_end;
        c->fsal_valid = 0;
    } else {
        if ((status = fmu_dopri5(c, t_end)) != 0) return status;
    }
    c->derivatives_valid = 0;
    c->eval_valid = 0;
    return 0;
}

#endif /* FLEXLINK_FMU_H */
