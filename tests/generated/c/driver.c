/* Calls every function of a generated model's C source on the cases read from standard
 * input and prints the results, for tests/generated/c_source.rs to compare bitwise with
 * the generated Rust. Built per model with -DMODEL_HEADER="<stem>.h" -DP=<stem>
 * -DUP=<STEM> -DCAMEL=<Name>. Every number in and out is the 16 hex digits of its IEEE
 * bits. Input: the number of cases, then per case the parameters, the state, the inputs
 * and t. Output per case: what <stem>_init returned, then rhs, jacobian_x,
 * jacobian_x_values, jacobian_u, jacobian_u_values, outputs, output_jacobian_x,
 * output_jacobian_u and one rk4_step of 1 ms, one line each. */

#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include MODEL_HEADER

#define GLUE(a, b) a##b
#define NAME(a, b) GLUE(a, b)
#define FN(name) NAME(P, _##name)
#define SIZE(name) NAME(UP, _##name)
#define TYPE(name) NAME(CAMEL, name)

#define NX SIZE(NX)
#define NU SIZE(NU)
#define NY SIZE(NY)
#define NP SIZE(NP)
/* arrays of at least one element */
#define AT_LEAST_ONE(n) ((n) > 0 ? (n) : 1)

static double read_double(void) {
    uint64_t bits;
    double value;
    if (scanf("%" SCNx64, &bits) != 1) {
        fprintf(stderr, "driver: expected a number\n");
        exit(2);
    }
    memcpy(&value, &bits, sizeof value);
    return value;
}

static void print_doubles(const double *values, int n) {
    for (int i = 0; i < n; ++i) {
        uint64_t bits;
        memcpy(&bits, &values[i], sizeof bits);
        printf("%s%016" PRIx64, i == 0 ? "" : " ", bits);
    }
    printf("\n");
}

int main(void) {
    int cases;
    if (scanf("%d", &cases) != 1) {
        return 2;
    }
    for (int c = 0; c < cases; ++c) {
        double values[AT_LEAST_ONE(NP)];
        double x[NX], u[AT_LEAST_ONE(NU)];
        double dx[NX], jx[NX * NX], jxv[AT_LEAST_ONE(SIZE(JACOBIAN_X_NNZ))];
        double ju[AT_LEAST_ONE(NX * NU)], juv[AT_LEAST_ONE(SIZE(JACOBIAN_U_NNZ))];
        double y[AT_LEAST_ONE(NY)], yx[AT_LEAST_ONE(NY * NX)], yu[AT_LEAST_ONE(NY * NU)];
        double next[NX];
        TYPE(Params) params;
        TYPE(Model) model;
        for (int i = 0; i < NP; ++i) {
            values[i] = read_double();
        }
        for (int i = 0; i < NX; ++i) {
            x[i] = read_double();
        }
        for (int i = 0; i < NU; ++i) {
            u[i] = read_double();
        }
        const double t = read_double();
        if (sizeof params != NP * sizeof(double)) {
            return 3;
        }
        memcpy(&params, values, sizeof params);
        printf("%d\n", FN(init)(&model, &params));
        FN(rhs)(&model, t, x, u, dx);
        print_doubles(dx, NX);
        FN(jacobian_x)(&model, t, x, u, jx);
        print_doubles(jx, NX * NX);
        FN(jacobian_x_values)(&model, t, x, u, jxv);
        print_doubles(jxv, SIZE(JACOBIAN_X_NNZ));
        FN(jacobian_u)(&model, t, x, u, ju);
        print_doubles(ju, NX * NU);
        FN(jacobian_u_values)(&model, t, x, u, juv);
        print_doubles(juv, SIZE(JACOBIAN_U_NNZ));
        FN(outputs)(&model, t, x, u, y);
        print_doubles(y, NY);
        FN(output_jacobian_x)(&model, t, x, u, yx);
        print_doubles(yx, NY * NX);
        FN(output_jacobian_u)(&model, t, x, u, yu);
        print_doubles(yu, NY * NU);
        FN(rk4_step)(&model, t, x, u, 1e-3, next);
        print_doubles(next, NX);
    }
    return 0;
}
