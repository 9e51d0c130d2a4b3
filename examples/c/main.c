/* The rotating beam with a sliding particle in C: the generated fused accelerations
 * (M, r - K q and an L D L^T solve in one function), then RK4. Build: examples/c/README.md. */
#include <stdio.h>
#include "beam_particle.h"

enum { N = BEAM_PARTICLE_N };

/* x = (q, q'), dx = (q', q''); nonzero when the mass matrix is not positive definite. */
static int derivative(const beam_particle_params *p, const double *x, double *dx) {
    const double u[BEAM_PARTICLE_NU] = {0.2, 0.0}; /* hub torque tau, axial force f */
    for (int i = 0; i < N; i++) dx[i] = x[N + i];
    return beam_particle_accelerations(p, x, x + N, u, dx + N);
}

int main(void) {
    const double values[BEAM_PARTICLE_NP] = {0.5, 20.0, 1.0, 0.1, 9.81}; /* rho_a ei l m g */
    const beam_particle_params p = beam_particle_params_from_array(values);
    double x[2 * N] = {0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0}, k[4][2 * N], y[2 * N];
    const double h = 1e-3, c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int step = 0; step < 200; step++) {
        for (int s = 0; s < 4; s++) {
            for (int i = 0; i < 2 * N; i++) y[i] = s == 0 ? x[i] : x[i] + c[s] * h * k[s - 1][i];
            if (derivative(&p, y, k[s]) != 0) return 1;
        }
        for (int i = 0; i < 2 * N; i++) x[i] += h / 6.0 * (k[0][i] + 2.0 * (k[1][i] + k[2][i]) + k[3][i]);
    }
    for (int i = 0; i < 2 * N; i++) printf("%.17g\n", x[i]);
    return 0;
}
