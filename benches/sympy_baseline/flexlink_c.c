/* The generated C kernel of beam_particle (`flexlink generate --model model/beam_particle.flex
 * --lang c`) behind the harness's signature: the same translation unit as the kernel, like the
 * SymPy kernels, so the only extra work is packing the upper triangle of M. */
#include "beam_particle.c"

void beam_particle_flexlink(const double *p, const double *q, const double *qd,
                            const double *in, double *m_out, double *r_out) {
    const beam_particle_params params = beam_particle_params_from_array(p);
    double m[BEAM_PARTICLE_N][BEAM_PARTICLE_N];
    beam_particle_mass_and_rhs(&params, q, qd, in, m, r_out);
    int k = 0;
    for (int i = 0; i < BEAM_PARTICLE_N; i++)
        for (int j = i; j < BEAM_PARTICLE_N; j++) m_out[k++] = m[i][j];
}
