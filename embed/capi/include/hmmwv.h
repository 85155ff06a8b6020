/* C interface of the model Hmmwv14Published (28 states, 17 inputs, 35 outputs, 42 parameters;
 * declaration hash d8563b0a891e45b0), written by model_capi::export!: do not edit. */
#ifndef HMMWV_H
#define HMMWV_H

#include <stddef.h>
#include <stdint.h>

/** Number of states. */
#define HMMWV_NX 28

/** Number of inputs. */
#define HMMWV_NU 17

/** Number of outputs. */
#define HMMWV_NY 35

/** Number of parameters. */
#define HMMWV_NP 42

/** Table of state names (`x`), for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_STATE_NAMES 0

/** Table of state units, for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_STATE_UNITS 1

/** Table of input names (`u`), for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_INPUT_NAMES 2

/** Table of input units, for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_INPUT_UNITS 3

/** Table of output names (`y`), for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_OUTPUT_NAMES 4

/** Table of parameter names, as `hmmwv_set_param` takes them, for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_PARAM_NAMES 5

/** Table of parameter units, for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_PARAM_UNITS 6

/** Table of output units, for `hmmwv_name` and `hmmwv_name_count`. */
#define HMMWV_OUTPUT_UNITS 7

/** The result of every function. */
typedef enum HmmwvStatus {
    /** Success. */
    HMMWV_STATUS_OK = 0,
    /** A required pointer argument was null. */
    HMMWV_STATUS_NULL_POINTER = 1,
    /** An array length differs from what the model needs (`HMMWV_NX`, ...). */
    HMMWV_STATUS_WRONG_LENGTH = 2,
    /** No parameter has that name (or the name is not UTF-8). */
    HMMWV_STATUS_UNKNOWN_PARAMETER = 3,
    /** A value that must be finite was not (a parameter value, a time, a time step, a state or an input). */
    HMMWV_STATUS_NOT_FINITE = 4,
    /** An internal error; no output was written. Never expected. */
    HMMWV_STATUS_PANIC = 5,
    /** A finite value outside what is allowed: a parameter outside the range the model declares (or not one of a choice parameter's indices; the parameter is unchanged), a time step that is not positive. */
    HMMWV_STATUS_OUT_OF_RANGE = 6,
    /** The computation gave a non-finite result (e.g. a time step far too large for the model); no output was written. */
    HMMWV_STATUS_NON_FINITE_RESULT = 7,
} HmmwvStatus;

/** A model with its parameters; opaque. */
typedef struct HmmwvModel HmmwvModel;

#ifdef __cplusplus
extern "C" {
#endif

/** Creates a model with the default parameters and stores it in `*out`; free it with `hmmwv_free`. */
HmmwvStatus hmmwv_new(HmmwvModel **out);

/** Releases a model made by `hmmwv_new`; null is ignored. */
void hmmwv_free(HmmwvModel *model);

/** Sets parameter `name` (as declared) to `value` if the model's parameter table allows it: `HMMWV_STATUS_NOT_FINITE` for NaN or infinity, `HMMWV_STATUS_OUT_OF_RANGE` outside the declared range (or not a choice's index). */
HmmwvStatus hmmwv_set_param(HmmwvModel *model, const char *name, double value);

/** Stores the value of parameter `name` in `*value`. */
HmmwvStatus hmmwv_get_param(const HmmwvModel *model, const char *name, double *value);

/** Stores the smallest and largest value parameter `name` allows in `*min` and `*max` (both included; `-INFINITY`/`INFINITY` for an open end), as `hmmwv_set_param` checks them. A choice parameter's range spans its indices `0, 1, ...`. */
HmmwvStatus hmmwv_param_range(const char *name, double *min, double *max);

/** Writes `xdot = f(t, x, u)` (`HMMWV_NX` values). */
HmmwvStatus hmmwv_rhs(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *xdot, size_t nxdot);

/** Writes `df/dx` (`HMMWV_NX * NX` values), row-major: entry `(i, j)` at `jac[i * HMMWV_NX + j]`. */
HmmwvStatus hmmwv_jacobian_x(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** Writes `df/du` (`HMMWV_NX * NU` values), row-major: entry `(i, j)` at `jac[i * NU + j]`. */
HmmwvStatus hmmwv_jacobian_u(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** Writes `dg/dx` (`HMMWV_NY * NX` values), row-major: entry `(i, j)` at `jac[i * HMMWV_NX + j]`. */
HmmwvStatus hmmwv_output_jacobian_x(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** Writes `dg/du` (`HMMWV_NY * NU` values), row-major: entry `(i, j)` at `jac[i * NU + j]`. */
HmmwvStatus hmmwv_output_jacobian_u(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** Writes the parameter sensitivities `df/dp` (`HMMWV_NX * NP` values, a column per parameter in the order of `HMMWV_PARAM_NAMES`), row-major. */
HmmwvStatus hmmwv_jacobian_p(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** Writes `dg/dp` (`HMMWV_NY * NP` values), row-major. */
HmmwvStatus hmmwv_output_jacobian_p(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *jac, size_t njac);

/** The number of structurally non-zero entries of `df/dx`. */
size_t hmmwv_jacobian_x_nonzeros(void);

/** Writes the row and column of every structurally non-zero entry of `df/dx`, row-major order (`hmmwv_jacobian_x_nonzeros()` values each). */
HmmwvStatus hmmwv_jacobian_x_sparsity(size_t *rows, size_t *cols, size_t n);

/** Writes the outputs `y = g(t, x, u)` (`HMMWV_NY` values). */
HmmwvStatus hmmwv_outputs(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double *y, size_t ny);

/** One classic RK4 step of size `dt` with the inputs held; `x_next` may be `x`. `dt` must be finite (`HMMWV_STATUS_NOT_FINITE`) and positive (`HMMWV_STATUS_OUT_OF_RANGE`); a non-finite result (a `dt` far beyond the model's fastest modes) is `HMMWV_STATUS_NON_FINITE_RESULT`. Nothing is written unless the status is OK. */
HmmwvStatus hmmwv_rk4_step(const HmmwvModel *model, double t, const double *x, size_t nx, const double *u, size_t nu, double dt, double *x_next, size_t nx_next);

/** The number of entries of table `table` (`HMMWV_STATE_NAMES`, ...), 0 for an unknown table. */
size_t hmmwv_name_count(uint32_t table);

/** Entry `index` of table `table`, owned by the library (never free it), or NULL for an unknown table or an index out of range. */
const char *hmmwv_name(uint32_t table, size_t index);

/** This header, owned by the library. */
const char *hmmwv_c_header(void);

#ifdef __cplusplus
}
#endif

#endif /* HMMWV_H */
