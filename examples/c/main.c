/* The rotating beam with a sliding particle in C: accelerations from the generated kernel
 * (M q'' = r - K q, solved by Cholesky), then RK4. Build: see examples/c/README.md. */
#include <math.h>
#include <stdio.h>
#include "beam_particle.h"

enum { N = BEAM_PARTICLE_N };

static void derivative(const beam_particle_params *p, const double *x, double *dx) {
    const double u[BEAM_PARTICLE_NU] = {0.2, 0.0}, *q = x, *qd = x + N; /* tau, f */
    beam_particle_output o;
    beam_particle_eval(p, q, qd, u, &o);
    double (*m)[N] = o.mass, *b = dx + N;
    for (int i = 0; i < N; i++) {
        b[i] = o.rhs[i];
        for (int j = 0; j < N; j++) b[i] -= o.stiffness[i][j] * q[j];
        for (int k = 0; k < i; k++) m[i][i] -= m[i][k] * m[i][k];
        m[i][i] = sqrt(m[i][i]); /* column i of L below the diagonal: */
        for (int r = i + 1; r < N; r++) {
            for (int k = 0; k < i; k++) m[r][i] -= m[r][k] * m[i][k];
            m[r][i] /= m[i][i];
        }
    }
    for (int i = 0; i < N; i++) { for (int k = 0; k < i; k++) b[i] -= m[i][k] * b[k]; b[i] /= m[i][i]; }
    for (int i = N - 1; i >= 0; i--) { for (int k = i + 1; k < N; k++) b[i] -= m[k][i] * b[k]; b[i] /= m[i][i]; }
    for (int i = 0; i < N; i++) dx[i] = qd[i];
}

int main(void) {
    const double values[BEAM_PARTICLE_NP] = {0.5, 20.0, 1.0, 0.1, 9.81}; /* rho_a ei l m g */
    const beam_particle_params p = beam_particle_params_from_array(values);
    double x[2 * N] = {0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0}, k[4][2 * N], y[2 * N];
    const double h = 1e-3, c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int step = 0; step < 200; step++) {
        for (int s = 0; s < 4; s++) {
            for (int i = 0; i < 2 * N; i++) y[i] = s == 0 ? x[i] : x[i] + c[s] * h * k[s - 1][i];
            derivative(&p, y, k[s]);
        }
        for (int i = 0; i < 2 * N; i++) x[i] += h / 6.0 * (k[0][i] + 2.0 * (k[1][i] + k[2][i]) + k[3][i]);
    }
    for (int i = 0; i < 2 * N; i++) printf("%.17g\n", x[i]);
    return 0;
}
