/* The FMI 2.0 functions (Model Exchange and Co-Simulation) of a source-code FMU, around
 * the C source model! prints for a model. Model-independent: model_config.h (written
 * by model-fmu's packager for each model) includes the model's header and names its
 * functions, sizes and GUID as M_* macros. The value references are those of the
 * binary FMU (model-fmu's layout): parameters, states, derivatives, inputs, outputs.
 *
 * Memory comes from the importer's allocateMemory/freeMemory; nothing is global. The
 * fmi2*.h headers are the importer's (FMI 2.0: they are not part of the FMU). */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model_config.h"

#define VR_STATES (M_NP)
#define VR_DERIVATIVES (VR_STATES + M_NX)
#define VR_INPUTS (VR_DERIVATIVES + M_NX)
#define VR_OUTPUTS (VR_INPUTS + M_NU)
#define VR_COUNT (VR_OUTPUTS + M_NY)
#define AT_LEAST_ONE(n) ((n) > 0 ? (n) : 1)

typedef enum { INSTANTIATED, INITIALIZATION, EVENT, CONTINUOUS, STEP_COMPLETE, TERMINATED } Mode;

typedef struct {
    fmi2CallbackFunctions callbacks;
    char *name;
    fmi2Type type;
    int logging;
    Mode mode;
    double params[AT_LEAST_ONE(M_NP)];
    MModel model;
    double time;
    double x[M_NX];
    double u[AT_LEAST_ONE(M_NU)];
    double internal_step;
    /* scratch for the Jacobians of fmi2GetDirectionalDerivative */
    double jx[M_NX * M_NX];
    double ju[AT_LEAST_ONE(M_NX * M_NU)];
    double yx[AT_LEAST_ONE(M_NY * M_NX)];
    double yu[AT_LEAST_ONE(M_NY * M_NU)];
} Instance;

static const int choice_counts[AT_LEAST_ONE(M_NP)] = M_CHOICE_COUNTS;

/* Logs the formatted message through the importer's logger, with '%' doubled: the
 * logger's message is itself a format (importers such as FMPy print it as given). */
static void logf_(Instance *inst, fmi2Status status, const char *category, const char *format, ...) {
    char message[512], escaped[1024];
    size_t k = 0;
    va_list args;
    if (inst == NULL || inst->callbacks.logger == NULL) {
        return;
    }
    if (status != fmi2Error && !inst->logging) {
        return;
    }
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    for (const char *c = message; *c != '\0' && k + 2 < sizeof escaped; ++c) {
        if (*c == '%') {
            escaped[k++] = '%';
        }
        escaped[k++] = *c;
    }
    escaped[k] = '\0';
    inst->callbacks.logger(inst->callbacks.componentEnvironment, inst->name, status, category, escaped);
}

#define REFUSE(inst, ...)                                     \
    do {                                                      \
        logf_((inst), fmi2Error, "logStatusError", __VA_ARGS__); \
        return fmi2Error;                                     \
    } while (0)

static const char *variable_name(unsigned int vr) {
    if (vr < VR_STATES) {
        return M_PARAM_NAMES[vr];
    }
    if (vr < VR_DERIVATIVES) {
        return M_STATE_NAMES[vr - VR_STATES];
    }
    if (vr < VR_INPUTS) {
        return "a state derivative";
    }
    if (vr < VR_OUTPUTS) {
        return M_INPUT_NAMES[vr - VR_INPUTS];
    }
    return M_OUTPUT_NAMES[vr - VR_OUTPUTS];
}

/* Sets the parameters to params (checked by the model's own check). */
static fmi2Status apply_params(Instance *inst, const double *params) {
    MParams struct_params;
    int refused;
    memcpy(&struct_params, params, sizeof struct_params);
    refused = M_INIT(&inst->model, &struct_params);
    if (refused >= 0) {
        REFUSE(inst, "parameter `%s` = %g is not allowed (finite, in [%g, %g]%s)", M_PARAM_NAMES[refused],
               params[refused], M_PARAM_MIN[refused], M_PARAM_MAX[refused],
               choice_counts[refused] > 0 ? ", the index of a choice" : "");
    }
    memcpy(inst->params, params, sizeof struct_params);
    return fmi2OK;
}

static void reset(Instance *inst) {
    memcpy(inst->params, &M_DEFAULT_PARAMS, sizeof(MParams));
    (void)M_INIT(&inst->model, &M_DEFAULT_PARAMS);
    inst->time = 0.0;
    memset(inst->x, 0, sizeof inst->x);
    memset(inst->u, 0, sizeof inst->u);
    inst->mode = INSTANTIATED;
    inst->internal_step = M_MAX_INTERNAL_STEP;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    Instance *inst = (Instance *)c;
    (void)nCategories;
    (void)categories;
    if (inst == NULL) {
        return fmi2Error;
    }
    inst->logging = loggingOn ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    Instance *inst;
    size_t length;
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL) {
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, M_GUID) != 0) {
        if (functions->logger != NULL) {
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "the GUID given is not this FMU's " M_GUID);
        }
        return NULL;
    }
    inst = (Instance *)functions->allocateMemory(1, sizeof(Instance));
    if (inst == NULL) {
        return NULL;
    }
    length = instanceName ? strlen(instanceName) : 0;
    inst->name = (char *)functions->allocateMemory(length + 1, 1);
    if (inst->name == NULL) {
        functions->freeMemory(inst);
        return NULL;
    }
    if (length > 0) {
        memcpy(inst->name, instanceName, length);
    }
    inst->name[length] = '\0';
    inst->callbacks = *functions;
    inst->type = fmuType;
    inst->logging = loggingOn ? 1 : 0;
    reset(inst);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return;
    }
    inst->callbacks.freeMemory(inst->name);
    inst->callbacks.freeMemory(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *inst = (Instance *)c;
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (inst == NULL) {
        return fmi2Error;
    }
    if (inst->mode != INSTANTIATED) {
        REFUSE(inst, "fmi2SetupExperiment is only allowed in Instantiated");
    }
    inst->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    if (inst->mode != INSTANTIATED) {
        REFUSE(inst, "fmi2EnterInitializationMode is only allowed in Instantiated");
    }
    inst->mode = INITIALIZATION;
    return fmi2OK;
}

/* The magnitude of the eigenvalue of d(dx/dt)/dx of largest magnitude, estimated by
 * the growth rate of power iteration from a vector of ones (the binary FMU computes all
 * eigenvalues; the internal steps agree where the number of substeps does). -1 when the
 * Jacobian is not finite. */
static double stiffest_mode(Instance *inst) {
    double v[M_NX], w[M_NX];
    double log_growth = 0.0;
    const int warm_up = 500, measured = 1500;
    M_JACOBIAN_X(&inst->model, inst->time, inst->x, inst->u, inst->jx);
    for (int i = 0; i < M_NX * M_NX; ++i) {
        if (!isfinite(inst->jx[i])) {
            return -1.0;
        }
    }
    for (int i = 0; i < M_NX; ++i) {
        v[i] = 1.0 / sqrt((double)M_NX);
    }
    for (int k = 0; k < warm_up + measured; ++k) {
        double norm = 0.0;
        for (int i = 0; i < M_NX; ++i) {
            double sum = 0.0;
            for (int j = 0; j < M_NX; ++j) {
                sum += inst->jx[i * M_NX + j] * v[j];
            }
            w[i] = sum;
            norm += sum * sum;
        }
        norm = sqrt(norm);
        if (!(norm > 0.0)) {
            return 0.0;
        }
        if (k >= warm_up) {
            log_growth += log(norm);
        }
        for (int i = 0; i < M_NX; ++i) {
            v[i] = w[i] / norm;
        }
    }
    return exp(log_growth / measured);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    if (inst->mode != INITIALIZATION) {
        REFUSE(inst, "fmi2ExitInitializationMode is only allowed in Initialization Mode");
    }
    if (inst->type == fmi2CoSimulation) {
        const double lambda = stiffest_mode(inst);
        double step = M_MAX_INTERNAL_STEP;
        if (lambda < 0.0) {
            REFUSE(inst, "d(dx/dt)/dx is not finite at the start: no internal step can be chosen");
        }
        if (lambda > 0.0) {
            step = M_STEP_PER_TIME_CONSTANT / lambda;
            step = step < M_MIN_INTERNAL_STEP ? M_MIN_INTERNAL_STEP : step;
            step = step > M_MAX_INTERNAL_STEP ? M_MAX_INTERNAL_STEP : step;
        }
        inst->internal_step = step;
        logf_(inst, fmi2OK, "logAll", "Co-Simulation steps with RK4 at %.17g s (stiffest mode %.6g 1/s)", step,
              lambda);
        inst->mode = STEP_COMPLETE;
    } else {
        inst->mode = EVENT;
    }
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    inst->mode = TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    reset(inst);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *inst = (Instance *)c;
    double dx[M_NX], y[AT_LEAST_ONE(M_NY)];
    if (inst == NULL || (nvr > 0 && (vr == NULL || value == NULL))) {
        return fmi2Error;
    }
    M_RHS(&inst->model, inst->time, inst->x, inst->u, dx);
    M_OUTPUTS(&inst->model, inst->time, inst->x, inst->u, y);
    for (size_t k = 0; k < nvr; ++k) {
        const unsigned int r = vr[k];
        if (r >= VR_COUNT) {
            REFUSE(inst, "unknown value reference %u", r);
        }
        if (r < VR_STATES) {
            value[k] = inst->params[r];
        } else if (r < VR_DERIVATIVES) {
            value[k] = inst->x[r - VR_STATES];
        } else if (r < VR_INPUTS) {
            value[k] = dx[r - VR_DERIVATIVES];
        } else if (r < VR_OUTPUTS) {
            value[k] = inst->u[r - VR_INPUTS];
        } else {
            value[k] = y[r - VR_OUTPUTS];
        }
        if (!isfinite(value[k])) {
            REFUSE(inst, "`%s` (value reference %u) is not finite at t = %g", variable_name(r), r, inst->time);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *inst = (Instance *)c;
    double params[AT_LEAST_ONE(M_NP)];
    int params_changed = 0;
    if (inst == NULL || (nvr > 0 && (vr == NULL || value == NULL))) {
        return fmi2Error;
    }
    memcpy(params, inst->params, sizeof params);
    for (size_t k = 0; k < nvr; ++k) {
        const unsigned int r = vr[k];
        if (r >= VR_COUNT) {
            REFUSE(inst, "unknown value reference %u", r);
        }
        if (r < VR_STATES) {
            if (choice_counts[r] > 0) {
                REFUSE(inst, "`%s` is a choice: set it with fmi2SetInteger", M_PARAM_NAMES[r]);
            }
            params[r] = value[k];
            params_changed = 1;
        } else if (r < VR_DERIVATIVES) {
            if (inst->mode != INITIALIZATION && inst->mode != INSTANTIATED && inst->mode != CONTINUOUS &&
                inst->mode != EVENT) {
                REFUSE(inst, "state `%s` cannot be set now", variable_name(r));
            }
            if (!isfinite(value[k])) {
                REFUSE(inst, "state `%s` = %g is not finite", variable_name(r), value[k]);
            }
        } else if (r < VR_INPUTS || r >= VR_OUTPUTS) {
            REFUSE(inst, "`%s` (value reference %u) is calculated and cannot be set", variable_name(r), r);
        } else if (!isfinite(value[k])) {
            REFUSE(inst, "input `%s` = %g is not finite", variable_name(r), value[k]);
        }
    }
    if (params_changed && apply_params(inst, params) != fmi2OK) {
        return fmi2Error;
    }
    for (size_t k = 0; k < nvr; ++k) {
        const unsigned int r = vr[k];
        if (r >= VR_STATES && r < VR_DERIVATIVES) {
            inst->x[r - VR_STATES] = value[k];
        } else if (r >= VR_INPUTS && r < VR_OUTPUTS) {
            inst->u[r - VR_INPUTS] = value[k];
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    Instance *inst = (Instance *)c;
    if (inst == NULL || (nvr > 0 && (vr == NULL || value == NULL))) {
        return fmi2Error;
    }
    for (size_t k = 0; k < nvr; ++k) {
        if (vr[k] >= VR_STATES || choice_counts[vr[k]] == 0) {
            REFUSE(inst, "value reference %u is not a choice parameter", vr[k]);
        }
        value[k] = (fmi2Integer)inst->params[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    Instance *inst = (Instance *)c;
    double params[AT_LEAST_ONE(M_NP)];
    if (inst == NULL || (nvr > 0 && (vr == NULL || value == NULL))) {
        return fmi2Error;
    }
    memcpy(params, inst->params, sizeof params);
    for (size_t k = 0; k < nvr; ++k) {
        if (vr[k] >= VR_STATES || choice_counts[vr[k]] == 0) {
            REFUSE(inst, "value reference %u is not a choice parameter", vr[k]);
        }
        params[vr[k]] = (double)value[k];
    }
    return nvr > 0 ? apply_params(inst, params) : fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    (void)vr;
    (void)value;
    if (nvr > 0) {
        REFUSE((Instance *)c, "the model has no Boolean variables");
    }
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)vr;
    (void)value;
    if (nvr > 0) {
        REFUSE((Instance *)c, "the model has no Boolean variables");
    }
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr;
    (void)value;
    if (nvr > 0) {
        REFUSE((Instance *)c, "the model has no String variables");
    }
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr;
    (void)value;
    if (nvr > 0) {
        REFUSE((Instance *)c, "the model has no String variables");
    }
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    (void)state;
    REFUSE((Instance *)c, "FMU states are not supported (canGetAndSetFMUstate is false)");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    (void)state;
    REFUSE((Instance *)c, "FMU states are not supported (canGetAndSetFMUstate is false)");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    (void)state;
    REFUSE((Instance *)c, "FMU states are not supported (canGetAndSetFMUstate is false)");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size) {
    (void)state;
    (void)size;
    REFUSE((Instance *)c, "FMU states are not supported (canSerializeFMUstate is false)");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serialized[], size_t size) {
    (void)state;
    (void)serialized;
    (void)size;
    REFUSE((Instance *)c, "FMU states are not supported (canSerializeFMUstate is false)");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serialized[], size_t size,
                                   fmi2FMUstate *state) {
    (void)state;
    (void)serialized;
    (void)size;
    REFUSE((Instance *)c, "FMU states are not supported (canSerializeFMUstate is false)");
}

/* One entry of the derivative or output Jacobians: d(unknown)/d(known). */
static int jacobian_entry(const Instance *inst, unsigned int unknown, unsigned int known, double *entry) {
    int column;
    const double *by_state, *by_input;
    int row;
    if (unknown >= VR_DERIVATIVES && unknown < VR_INPUTS) {
        row = (int)(unknown - VR_DERIVATIVES);
        by_state = inst->jx + row * M_NX;
        by_input = inst->ju + row * M_NU;
    } else if (unknown >= VR_OUTPUTS && unknown < VR_COUNT) {
        row = (int)(unknown - VR_OUTPUTS);
        by_state = inst->yx + row * M_NX;
        by_input = inst->yu + row * M_NU;
    } else {
        return 0;
    }
    if (known >= VR_STATES && known < VR_DERIVATIVES) {
        column = (int)(known - VR_STATES);
        *entry = by_state[column];
    } else if (known >= VR_INPUTS && known < VR_OUTPUTS) {
        column = (int)(known - VR_INPUTS);
        *entry = by_input[column];
    } else {
        return 0;
    }
    return 1;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    M_JACOBIAN_X(&inst->model, inst->time, inst->x, inst->u, inst->jx);
    M_JACOBIAN_U(&inst->model, inst->time, inst->x, inst->u, inst->ju);
    M_OUTPUT_JACOBIAN_X(&inst->model, inst->time, inst->x, inst->u, inst->yx);
    M_OUTPUT_JACOBIAN_U(&inst->model, inst->time, inst->x, inst->u, inst->yu);
    for (size_t i = 0; i < nUnknown; ++i) {
        double sum = 0.0;
        for (size_t j = 0; j < nKnown; ++j) {
            double entry;
            if (!jacobian_entry(inst, vUnknown_ref[i], vKnown_ref[j], &entry)) {
                REFUSE(inst, "no directional derivative of value reference %u by %u", vUnknown_ref[i],
                       vKnown_ref[j]);
            }
            sum += entry * dvKnown[j];
        }
        dvUnknown[i] = sum;
    }
    return fmi2OK;
}

fmi2Status fmi2EnterEventMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    inst->mode = EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    if (c == NULL || info == NULL) {
        return fmi2Error;
    }
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    inst->mode = CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    (void)noSetFMUStatePriorToCurrentPoint;
    if (c == NULL || enterEventMode == NULL || terminateSimulation == NULL) {
        return fmi2Error;
    }
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return fmi2Error;
    }
    inst->time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Instance *inst = (Instance *)c;
    if (inst == NULL || (nx > 0 && x == NULL)) {
        return fmi2Error;
    }
    if (nx != M_NX) {
        REFUSE(inst, "%u continuous states given, the model has %d", (unsigned int)nx, M_NX);
    }
    memcpy(inst->x, x, sizeof inst->x);
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    Instance *inst = (Instance *)c;
    if (inst == NULL || (nx > 0 && derivatives == NULL)) {
        return fmi2Error;
    }
    if (nx != M_NX) {
        REFUSE(inst, "%u derivatives asked for, the model has %d", (unsigned int)nx, M_NX);
    }
    M_RHS(&inst->model, inst->time, inst->x, inst->u, derivatives);
    for (int i = 0; i < M_NX; ++i) {
        if (!isfinite(derivatives[i])) {
            REFUSE(inst, "der(%s) is not finite at t = %g", M_STATE_NAMES[i], inst->time);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
    (void)eventIndicators;
    if (ni > 0) {
        REFUSE((Instance *)c, "the model has no event indicators");
    }
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Instance *inst = (Instance *)c;
    if (inst == NULL || (nx > 0 && x == NULL) || nx != M_NX) {
        return fmi2Error;
    }
    memcpy(x, inst->x, sizeof inst->x);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    if (c == NULL || (nx > 0 && x_nominal == NULL)) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nx; ++i) {
        x_nominal[i] = 1.0;
    }
    return fmi2OK;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    REFUSE((Instance *)c, "input derivatives are not supported (canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    REFUSE((Instance *)c, "output derivatives are not supported (maxOutputDerivativeOrder is 0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *inst = (Instance *)c;
    double x[M_NX], next[M_NX];
    double substeps, dt;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (inst == NULL) {
        return fmi2Error;
    }
    if (inst->type != fmi2CoSimulation || inst->mode != STEP_COMPLETE) {
        REFUSE(inst, "fmi2DoStep is only allowed in Co-Simulation's Step Complete");
    }
    if (!(isfinite(communicationStepSize) && communicationStepSize > 0.0)) {
        REFUSE(inst, "communication step %g is not positive and finite", communicationStepSize);
    }
    if (fabs(currentCommunicationPoint - inst->time) > 1e-9 * fmax(fabs(inst->time), 1.0)) {
        REFUSE(inst, "communication point %g is not the instance's time %g", currentCommunicationPoint, inst->time);
    }
    substeps = ceil(communicationStepSize / inst->internal_step - 1e-9);
    substeps = substeps < 1.0 ? 1.0 : substeps;
    if (substeps > (double)M_MAX_SUBSTEPS) {
        REFUSE(inst, "communication step %g s would take %g internal RK4 steps of %g s; one fmi2DoStep takes at most %d",
               communicationStepSize, substeps, inst->internal_step, M_MAX_SUBSTEPS);
    }
    dt = communicationStepSize / substeps;
    memcpy(x, inst->x, sizeof x);
    for (long k = 0; k < (long)substeps; ++k) {
        const double t = currentCommunicationPoint + (double)k * dt;
        M_RK4_STEP(&inst->model, t, x, inst->u, dt, next);
        for (int i = 0; i < M_NX; ++i) {
            if (!isfinite(next[i])) {
                REFUSE(inst, "state `%s` became non-finite at t = %g; the instance stays at t = %g", M_STATE_NAMES[i],
                       t + dt, currentCommunicationPoint);
            }
        }
        memcpy(x, next, sizeof x);
    }
    memcpy(inst->x, x, sizeof x);
    inst->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    REFUSE((Instance *)c, "fmi2DoStep always completes: nothing to cancel");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s;
    (void)value;
    REFUSE((Instance *)c, "fmi2GetStatus: no asynchronous step");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = (Instance *)c;
    if (inst == NULL || value == NULL) {
        return fmi2Error;
    }
    if (s != fmi2LastSuccessfulTime) {
        REFUSE(inst, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    }
    *value = inst->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s;
    (void)value;
    REFUSE((Instance *)c, "fmi2GetIntegerStatus: no integer status");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)s;
    (void)value;
    REFUSE((Instance *)c, "fmi2GetBooleanStatus: no Boolean status");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s;
    (void)value;
    REFUSE((Instance *)c, "fmi2GetStringStatus: no String status");
}
