/* The golden scene of tests/golden.rs (frictional_ab2_walls) through the C API: 300 frictional
 * discs in a 50 x 50 shear cell between bumpy walls, the thesis's parameters, Adams-Bashforth-2,
 * seed 2006, temperature 1, 2,000 steps of t_c/50. Prints the state hash, which must equal the
 * constant pinned there (capi/run.sh checks it), and checks a few error paths. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "granshear.h"

static int check(int code, const char *what) {
    if (code != GS_OK) {
        char msg[256];
        gs_last_error_message(msg, sizeof msg);
        fprintf(stderr, "%s failed: %d (%s): %s\n", what, code, gs_error_message(code), msg);
        exit(1);
    }
    return code;
}

static void expect(int got, int want, const char *what) {
    if (got != want) {
        fprintf(stderr, "%s: expected %d, got %d\n", what, want, got);
        exit(1);
    }
}

int main(void) {
    GsScene scene;
    check(gs_scene_thesis(&scene), "gs_scene_thesis");
    scene.particles = 300;
    scene.width = 50.0;
    scene.height = 50.0;
    scene.integrator = GS_AB2;
    scene.seed = 2006;
    scene.temperature = 1.0;

    GsSim *sim = NULL;
    check(gs_new(&scene, &sim), "gs_new");
    check(gs_step(sim, 2000), "gs_step");

    size_t n = gs_particle_count(sim);
    double *xy = malloc(2 * n * sizeof *xy);
    if (xy == NULL) {
        return 1;
    }
    check(gs_positions(sim, xy, 2 * n), "gs_positions");
    GsEnergy e;
    check(gs_energy(sim, &e), "gs_energy");

    /* Error paths: NULL pointers and short buffers are codes, not crashes. */
    GsSim *none = sim; /* gs_new overwrites it with NULL on failure */
    expect(gs_new(NULL, &none), GS_ERR_NULL, "gs_new(NULL scene)");
    expect(none == NULL, 1, "gs_new sets *out to NULL on failure");
    expect(gs_new(&scene, NULL), GS_ERR_NULL, "gs_new(NULL out)");
    expect(gs_step(NULL, 1), GS_ERR_NULL, "gs_step(NULL)");
    expect(gs_positions(sim, xy, 2 * n - 1), GS_ERR_BUFFER, "gs_positions(short)");
    expect(gs_velocities(sim, NULL, 2 * n), GS_ERR_NULL, "gs_velocities(NULL)");
    GsScene bad = scene;
    bad.model = 7;
    none = sim;
    expect(gs_new(&bad, &none), GS_ERR_PARAM, "gs_new(bad model)");
    expect(none == NULL, 1, "gs_new sets *out to NULL on failure");

    printf("discs %zu, t = %.6f, E_trans = %.6f, disc 0 at (%.6f, %.6f)\n", n, gs_time(sim),
           e.translational, xy[0], xy[1]);
    printf("state hash %#018" PRIx64 "\n", gs_state_hash(sim));
    free(xy);
    gs_free(sim);
    return 0;
}
