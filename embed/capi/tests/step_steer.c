/* C client of hmmwv-capi, compiled and run by tests/c_api.rs: checks the error codes
 * for null pointers, wrong lengths, unknown names, parameters outside their ranges and
 * time steps that are not positive or too large, the Jacobian's row-major layout
 * and sparsity pattern against central differences of the rhs, then runs a 2 s handwheel step
 * (-90 degrees at t = 0, 120 km/h, coasting) with RK4 at 1 ms and prints the final
 * state, one value per line, for the Rust side to compare. Exit code 1 on any failed
 * check. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hmmwv.h"

static int failures = 0;

static void expect(int condition, const char *what) {
    if (!condition) {
        fprintf(stderr, "check failed: %s\n", what);
        failures++;
    }
}

/* Index of `name` in table `table`, or -1. */
static long find(uint32_t table, const char *name) {
    for (size_t i = 0; i < hmmwv_name_count(table); i++) {
        if (strcmp(hmmwv_name(table, i), name) == 0) {
            return (long)i;
        }
    }
    return -1;
}

/* The range hmmwv_param_range reports is the one hmmwv_set_param enforces. */
static void check_ranges(HmmwvModel *model) {
    double low = 0.0, high = 0.0;
    const char *names[3] = {"ms", "kt", "steering_ratio"};
    expect(hmmwv_param_range("no_such_param", &low, &high) == HMMWV_STATUS_UNKNOWN_PARAMETER, "range of no parameter");
    expect(hmmwv_param_range("ms", NULL, &high) == HMMWV_STATUS_NULL_POINTER, "range into null");
    for (int i = 0; i < 3; i++) {
        double original = 0.0;
        expect(hmmwv_param_range(names[i], &low, &high) == HMMWV_STATUS_OK, names[i]);
        expect(hmmwv_get_param(model, names[i], &original) == HMMWV_STATUS_OK, names[i]);
        expect(isfinite(low) && isfinite(high) && low <= original && original <= high, "default inside its range");
        expect(hmmwv_set_param(model, names[i], low) == HMMWV_STATUS_OK, "the range's low end is allowed");
        expect(hmmwv_set_param(model, names[i], high) == HMMWV_STATUS_OK, "the range's high end is allowed");
        expect(hmmwv_set_param(model, names[i], high * 1.01) == HMMWV_STATUS_OUT_OF_RANGE, "just above the range");
        expect(hmmwv_set_param(model, names[i], low * 0.99) == HMMWV_STATUS_OUT_OF_RANGE, "just below the range");
        expect(hmmwv_set_param(model, names[i], original) == HMMWV_STATUS_OK, "restore");
    }
    expect(hmmwv_param_range("ms", &low, &high) == HMMWV_STATUS_OK && low > -2000.0, "ms range excludes -2000");
}

static void check_errors(HmmwvModel *model) {
    double x[HMMWV_NX] = {0};
    double u[HMMWV_NU] = {0};
    double out[HMMWV_NX];
    double jac[HMMWV_NX * HMMWV_NX];
    double value = 0.0;
    expect(hmmwv_new(NULL) == HMMWV_STATUS_NULL_POINTER, "hmmwv_new(NULL)");
    expect(hmmwv_rhs(NULL, 0.0, x, HMMWV_NX, u, HMMWV_NU, out, HMMWV_NX) == HMMWV_STATUS_NULL_POINTER,
           "rhs with a null model");
    expect(hmmwv_rhs(model, 0.0, NULL, HMMWV_NX, u, HMMWV_NU, out, HMMWV_NX) == HMMWV_STATUS_NULL_POINTER,
           "rhs with a null state");
    expect(hmmwv_rhs(model, 0.0, x, HMMWV_NX - 1, u, HMMWV_NU, out, HMMWV_NX) == HMMWV_STATUS_WRONG_LENGTH,
           "rhs with a short state");
    expect(hmmwv_outputs(model, 0.0, x, HMMWV_NX, u, HMMWV_NU + 1, out, HMMWV_NY) == HMMWV_STATUS_WRONG_LENGTH,
           "outputs with a long input");
    expect(hmmwv_jacobian_x(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, jac, HMMWV_NX) == HMMWV_STATUS_WRONG_LENGTH,
           "jacobian into a short buffer");
    expect(hmmwv_rk4_step(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, NAN, out, HMMWV_NX) == HMMWV_STATUS_NOT_FINITE,
           "rk4 step with a NaN step");
    expect(hmmwv_rk4_step(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, INFINITY, out, HMMWV_NX) ==
               HMMWV_STATUS_NOT_FINITE,
           "rk4 step with an infinite step");
    expect(hmmwv_rk4_step(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, -1e-3, out, HMMWV_NX) == HMMWV_STATUS_OUT_OF_RANGE,
           "rk4 step with a negative step");
    expect(hmmwv_rk4_step(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, 0.0, out, HMMWV_NX) == HMMWV_STATUS_OUT_OF_RANGE,
           "rk4 step with a zero step");
    expect(hmmwv_rk4_step(model, NAN, x, HMMWV_NX, u, HMMWV_NU, 1e-3, out, HMMWV_NX) == HMMWV_STATUS_NOT_FINITE,
           "rk4 step at a NaN time");
    x[0] = NAN;
    expect(hmmwv_rhs(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, out, HMMWV_NX) == HMMWV_STATUS_NOT_FINITE,
           "rhs of a NaN state");
    x[0] = 0.0;
    u[0] = INFINITY;
    expect(hmmwv_outputs(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, out, HMMWV_NY) == HMMWV_STATUS_NOT_FINITE,
           "outputs of an infinite input");
    expect(hmmwv_jacobian_x(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, jac, HMMWV_NX * HMMWV_NX) ==
               HMMWV_STATUS_NOT_FINITE,
           "jacobian of an infinite input");
    u[0] = 0.0;
    expect(hmmwv_set_param(model, "no_such_param", 1.0) == HMMWV_STATUS_UNKNOWN_PARAMETER,
           "set an unknown parameter");
    expect(hmmwv_set_param(model, "ms", INFINITY) == HMMWV_STATUS_NOT_FINITE, "set ms to infinity");
    expect(hmmwv_set_param(model, "ms", -2000.0) == HMMWV_STATUS_OUT_OF_RANGE, "set ms to -2000 kg");
    expect(hmmwv_set_param(model, "kt", 0.0) == HMMWV_STATUS_OUT_OF_RANGE, "set kt to 0");
    expect(hmmwv_set_param(model, "tire_law", 0.3) == HMMWV_STATUS_OUT_OF_RANGE, "set tire_law to 0.3");
    expect(hmmwv_get_param(model, "ms", &value) == HMMWV_STATUS_OK && value == 2086.5,
           "a refused value leaves ms as it was");
    check_ranges(model);
    expect(hmmwv_get_param(model, NULL, &value) == HMMWV_STATUS_NULL_POINTER, "get with a null name");
    expect(hmmwv_name(HMMWV_STATE_NAMES, HMMWV_NX) == NULL, "state name past the end");
    expect(hmmwv_name(99, 0) == NULL, "name from an unknown table");
    expect(hmmwv_name_count(HMMWV_STATE_NAMES) == HMMWV_NX, "state name count");
    expect(hmmwv_name_count(HMMWV_STATE_UNITS) == HMMWV_NX, "state unit count");
    expect(hmmwv_name_count(HMMWV_INPUT_NAMES) == HMMWV_NU, "input name count");
    expect(hmmwv_name_count(HMMWV_OUTPUT_NAMES) == HMMWV_NY, "output name count");
    expect(hmmwv_set_param(model, "ms", 2000.0) == HMMWV_STATUS_OK, "set ms");
    expect(hmmwv_get_param(model, "ms", &value) == HMMWV_STATUS_OK && value == 2000.0, "get ms back");
    expect(hmmwv_set_param(model, "ms", 2086.5) == HMMWV_STATUS_OK, "restore ms");
}

/* A step far too large for the model from the moving state `x`, and derivatives that
 * overflow: an error status, and neither the output array nor `x` (stepped in place)
 * is touched. */
static void check_huge_step(HmmwvModel *model, const double *x, const double *u) {
    double before[HMMWV_NX], in_place[HMMWV_NX], out[HMMWV_NX];
    memcpy(before, x, sizeof before);
    memcpy(in_place, x, sizeof in_place);
    for (size_t i = 0; i < HMMWV_NX; i++) {
        out[i] = 42.0;
    }
    expect(hmmwv_rk4_step(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, 1e300, out, HMMWV_NX) ==
               HMMWV_STATUS_NON_FINITE_RESULT,
           "rk4 step of 1e300 s");
    expect(hmmwv_rk4_step(model, 0.0, in_place, HMMWV_NX, u, HMMWV_NU, 1e300, in_place, HMMWV_NX) ==
               HMMWV_STATUS_NON_FINITE_RESULT,
           "rk4 step of 1e300 s in place");
    for (size_t i = 0; i < HMMWV_NX; i++) {
        expect(out[i] == 42.0, "output untouched by a failed step");
        expect(in_place[i] == before[i], "state untouched by a failed step in place");
    }
    /* a finite state whose derivatives overflow */
    for (size_t i = 0; i < HMMWV_NX; i++) {
        in_place[i] = 1e200;
    }
    expect(hmmwv_rhs(model, 0.0, in_place, HMMWV_NX, u, HMMWV_NU, out, HMMWV_NX) == HMMWV_STATUS_NON_FINITE_RESULT,
           "rhs that overflows");
    for (size_t i = 0; i < HMMWV_NX; i++) {
        expect(out[i] == 42.0, "output untouched by a failed rhs");
    }
}

static void check_sparsity(HmmwvModel *model, const double *x, const double *u) {
    size_t n = hmmwv_jacobian_x_nonzeros();
    size_t rows[HMMWV_NX * HMMWV_NX];
    size_t cols[HMMWV_NX * HMMWV_NX];
    double jac[HMMWV_NX * HMMWV_NX];
    int structural[HMMWV_NX * HMMWV_NX] = {0};
    expect(n > 0 && n <= HMMWV_NX * HMMWV_NX, "non-zero count in range");
    expect(hmmwv_jacobian_x_sparsity(rows, cols, n + 1) == HMMWV_STATUS_WRONG_LENGTH, "sparsity, wrong length");
    expect(hmmwv_jacobian_x_sparsity(rows, cols, n) == HMMWV_STATUS_OK, "sparsity");
    expect(hmmwv_jacobian_x(model, 0.0, x, HMMWV_NX, u, HMMWV_NU, jac, HMMWV_NX * HMMWV_NX) == HMMWV_STATUS_OK,
           "jacobian");
    for (size_t k = 0; k < n; k++) {
        structural[rows[k] * HMMWV_NX + cols[k]] = 1;
    }
    for (size_t k = 0; k < HMMWV_NX * HMMWV_NX; k++) {
        if (!structural[k] && jac[k] != 0.0) {
            fprintf(stderr, "jacobian entry (%zu, %zu) = %g outside the sparsity pattern\n", k / HMMWV_NX,
                    k % HMMWV_NX, jac[k]);
            failures++;
        }
    }
    /* row-major: column j of the Jacobian is the central difference of rhs along x_j */
    for (size_t j = 0; j < HMMWV_NX; j++) {
        double up[HMMWV_NX], down[HMMWV_NX], f_up[HMMWV_NX], f_down[HMMWV_NX];
        double h = 1e-6 * (fabs(x[j]) > 1.0 ? fabs(x[j]) : 1.0);
        memcpy(up, x, sizeof up);
        memcpy(down, x, sizeof down);
        up[j] += h;
        down[j] -= h;
        hmmwv_rhs(model, 0.0, up, HMMWV_NX, u, HMMWV_NU, f_up, HMMWV_NX);
        hmmwv_rhs(model, 0.0, down, HMMWV_NX, u, HMMWV_NU, f_down, HMMWV_NX);
        for (size_t i = 0; i < HMMWV_NX; i++) {
            double numeric = (f_up[i] - f_down[i]) / (2.0 * h);
            double exact = jac[i * HMMWV_NX + j];
            if (fabs(numeric - exact) > 1e-5 * (fabs(exact) > 1.0 ? fabs(exact) : 1.0)) {
                fprintf(stderr, "jacobian (%zu, %zu) = %.9g, central difference %.9g\n", i, j, exact, numeric);
                failures++;
            }
        }
    }
}

int main(void) {
    HmmwvModel *model = NULL;
    double x[HMMWV_NX] = {0};
    double u[HMMWV_NU] = {0};
    double re = 0.0;
    const double speed = 120.0 / 3.6;
    const double dt = 1e-3;
    const char *wheels[4] = {"omega_fl", "omega_fr", "omega_rl", "omega_rr"};
    long vx = find(HMMWV_STATE_NAMES, "vx");
    long handwheel = find(HMMWV_INPUT_NAMES, "handwheel");

    if (hmmwv_new(&model) != HMMWV_STATUS_OK || vx < 0 || handwheel < 0) {
        fprintf(stderr, "setup failed\n");
        return 1;
    }
    check_errors(model);
    expect(hmmwv_get_param(model, "re", &re) == HMMWV_STATUS_OK, "get re");
    x[vx] = speed;
    for (int w = 0; w < 4; w++) {
        long index = find(HMMWV_STATE_NAMES, wheels[w]);
        expect(index >= 0, wheels[w]);
        if (index >= 0) {
            x[index] = speed / re;
        }
    }
    u[handwheel] = -90.0 * 3.14159265358979323846 / 180.0;
    check_sparsity(model, x, u);
    check_huge_step(model, x, u);

    for (int k = 0; k < 2000; k++) {
        if (hmmwv_rk4_step(model, k * dt, x, HMMWV_NX, u, HMMWV_NU, dt, x, HMMWV_NX) != HMMWV_STATUS_OK) {
            fprintf(stderr, "step %d failed\n", k);
            return 1;
        }
    }
    for (size_t i = 0; i < HMMWV_NX; i++) {
        printf("%.17g\n", x[i]);
    }
    hmmwv_free(model);
    return failures == 0 ? 0 : 1;
}
