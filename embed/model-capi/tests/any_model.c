/* C client of any library made by model_capi::export!, compiled by
 * embed/fmu/tests/check-fmu.sh once per model against the header the library wrote:
 *
 *     cc -DMODEL_HEADER='"bicycle.h"' -DPREFIX=bicycle -DUPPER=BICYCLE -DCAMEL=Bicycle \
 *        any_model.c libbicycle_embed.a -lm -lpthread -ldl
 *
 * Checks the error codes (null pointers, wrong lengths, unknown names, every parameter
 * with a declared bound set beyond it and to NaN, time steps that are not finite or
 * positive), the name tables' sizes, and that df/dx is zero outside its sparsity pattern.
 * Then reads a start state (NX values), held inputs (NU values), a step and a number of
 * steps from standard input, runs RK4 and prints the final state, one value per line,
 * for the driver to compare with the native run. Exit code 1 on any failed check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include MODEL_HEADER

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define F(name) CAT(PREFIX, CAT(_, name))
#define C(name) CAT(UPPER, CAT(_, name))
#define STATUS(name) CAT(UPPER, CAT(_STATUS_, name))
typedef CAT(CAMEL, Model) Model;

static int failures = 0;

static void expect(int condition, const char *what) {
    if (!condition) {
        fprintf(stderr, "check failed: %s\n", what);
        failures++;
    }
}

static void check_tables(void) {
    expect(F(name_count)(C(STATE_NAMES)) == C(NX), "state name count");
    expect(F(name_count)(C(STATE_UNITS)) == C(NX), "state unit count");
    expect(F(name_count)(C(INPUT_NAMES)) == C(NU), "input name count");
    expect(F(name_count)(C(OUTPUT_NAMES)) == C(NY), "output name count");
    expect(F(name_count)(C(OUTPUT_UNITS)) == C(NY), "output unit count");
    expect(F(name_count)(C(PARAM_NAMES)) == C(NP), "parameter name count");
    expect(F(name_count)(99) == 0, "unknown table count");
    expect(F(name)(C(STATE_NAMES), C(NX)) == NULL, "state name past the end");
    expect(F(name)(99, 0) == NULL, "name from an unknown table");
}

static void check_params(Model *model) {
    double value = 0.0, before = 0.0, min = 0.0, max = 0.0;
    expect(F(set_param)(model, "no_such_param", 1.0) == STATUS(UNKNOWN_PARAMETER), "set an unknown parameter");
    expect(F(get_param)(model, NULL, &value) == STATUS(NULL_POINTER), "get with a null name");
    expect(F(param_range)("no_such_param", &min, &max) == STATUS(UNKNOWN_PARAMETER), "range of an unknown parameter");
    for (size_t i = 0; i < C(NP); i++) {
        const char *name = F(name)(C(PARAM_NAMES), i);
        expect(F(param_range)(name, &min, &max) == STATUS(OK), "parameter range");
        expect(F(get_param)(model, name, &before) == STATUS(OK), "get a parameter");
        expect(min <= before && before <= max, "the default is inside the declared range");
        expect(F(set_param)(model, name, NAN) == STATUS(NOT_FINITE), "set a parameter to NaN");
        if (isfinite(min)) {
            expect(F(set_param)(model, name, min - fabs(min) - 1.0) == STATUS(OUT_OF_RANGE),
                   "set a parameter below its range");
        }
        if (isfinite(max)) {
            expect(F(set_param)(model, name, max + fabs(max) + 1.0) == STATUS(OUT_OF_RANGE),
                   "set a parameter above its range");
        }
        expect(F(get_param)(model, name, &value) == STATUS(OK) && value == before,
               "a refused value leaves the parameter as it was");
        expect(F(set_param)(model, name, before) == STATUS(OK), "set a parameter to its default");
    }
}

static void check_errors(Model *model) {
    double x[C(NX)] = {0};
    double u[C(NU) + 1];
    double out[C(NX) + C(NY)];
    memset(u, 0, sizeof u);
    expect(F(new)(NULL) == STATUS(NULL_POINTER), "new(NULL)");
    expect(F(rhs)(NULL, 0.0, x, C(NX), u, C(NU), out, C(NX)) == STATUS(NULL_POINTER), "rhs with a null model");
    expect(F(rhs)(model, 0.0, NULL, C(NX), u, C(NU), out, C(NX)) == STATUS(NULL_POINTER), "rhs with a null state");
    expect(F(rhs)(model, 0.0, x, C(NX) - 1, u, C(NU), out, C(NX)) == STATUS(WRONG_LENGTH), "rhs with a short state");
    expect(F(outputs)(model, 0.0, x, C(NX), u, C(NU) + 1, out, C(NY)) == STATUS(WRONG_LENGTH),
           "outputs with a long input");
    expect(F(rk4_step)(model, 0.0, x, C(NX), u, C(NU), NAN, out, C(NX)) == STATUS(NOT_FINITE), "rk4 NaN step");
    expect(F(rk4_step)(model, 0.0, x, C(NX), u, C(NU), INFINITY, out, C(NX)) == STATUS(NOT_FINITE),
           "rk4 infinite step");
    expect(F(rk4_step)(model, 0.0, x, C(NX), u, C(NU), 0.0, out, C(NX)) == STATUS(OUT_OF_RANGE), "rk4 zero step");
    expect(F(rk4_step)(model, 0.0, x, C(NX), u, C(NU), -1e-3, out, C(NX)) == STATUS(OUT_OF_RANGE),
           "rk4 negative step");
    x[0] = NAN;
    expect(F(rhs)(model, 0.0, x, C(NX), u, C(NU), out, C(NX)) == STATUS(NOT_FINITE), "rhs of a NaN state");
}

static void check_sparsity(Model *model, const double *x, const double *u) {
    size_t n = F(jacobian_x_nonzeros)();
    size_t *rows = calloc(n + 1, sizeof *rows);
    size_t *cols = calloc(n + 1, sizeof *cols);
    double *jac = calloc(C(NX) * C(NX), sizeof *jac);
    char *structural = calloc(C(NX) * C(NX), 1);
    expect(F(jacobian_x_sparsity)(rows, cols, n + 1) == STATUS(WRONG_LENGTH), "sparsity, wrong length");
    expect(F(jacobian_x_sparsity)(rows, cols, n) == STATUS(OK), "sparsity");
    for (size_t k = 0; k < n; k++) {
        structural[rows[k] * C(NX) + cols[k]] = 1;
    }
    expect(F(jacobian_x)(model, 0.0, x, C(NX), u, C(NU), jac, C(NX) * C(NX)) == STATUS(OK), "jacobian");
    for (size_t k = 0; k < (size_t)C(NX) * C(NX); k++) {
        if (!structural[k] && jac[k] != 0.0) {
            fprintf(stderr, "jacobian entry %zu = %g outside the sparsity pattern\n", k, jac[k]);
            failures++;
        }
    }
    free(rows);
    free(cols);
    free(jac);
    free(structural);
}

int main(void) {
    Model *model = NULL;
    double x[C(NX)], u[C(NU) + 1], dt = 0.0;
    long steps = 0;
    expect(F(new)(&model) == STATUS(OK) && model != NULL, "new");
    if (model == NULL) {
        return 1;
    }
    check_tables();
    check_params(model);
    check_errors(model);
    for (size_t i = 0; i < C(NX); i++) {
        if (scanf("%lf", &x[i]) != 1) {
            fprintf(stderr, "expected %d start values\n", C(NX));
            return 1;
        }
    }
    for (size_t i = 0; i < C(NU); i++) {
        if (scanf("%lf", &u[i]) != 1) {
            fprintf(stderr, "expected %d inputs\n", C(NU));
            return 1;
        }
    }
    if (scanf("%lf %ld", &dt, &steps) != 2) {
        fprintf(stderr, "expected a step and a number of steps\n");
        return 1;
    }
    check_sparsity(model, x, u);
    for (long k = 0; k < steps; k++) {
        if (F(rk4_step)(model, k * dt, x, C(NX), u, C(NU), dt, x, C(NX)) != STATUS(OK)) {
            fprintf(stderr, "rk4 step %ld failed\n", k);
            failures++;
            break;
        }
    }
    for (size_t i = 0; i < C(NX); i++) {
        printf("%.17g\n", x[i]);
    }
    F(free)(model);
    return failures == 0 ? 0 : 1;
}
