/*
 * The FMI 2.0 interface (Model Exchange and Co-Simulation) of a flexlink FMU, over the
 * model-independent instance of `flexlink_fmu.h`. The types and functions below are declared
 * from the text of the FMI 2.0 standard (section 2.1); no header of the standard is needed.
 */
#include "flexlink_fmu.h"

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

#if defined(_WIN32)
#define FMI2_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define FMI2_EXPORT __attribute__((visibility("default")))
#else
#define FMI2_EXPORT
#endif

/** The FMI 2 instance: the model-independent one first, so a pointer to either is both. */
typedef struct {
    fmu_instance base;
    fmi2CallbackLogger logger;
    fmi2CallbackFreeMemory free_memory;
    fmi2ComponentEnvironment environment;
} fmi2_instance;

static void fmi2_log(void *instance, int status, const char *category, const char *message) {
    fmi2_instance *c = (fmi2_instance *)instance;
    c->logger(c->environment, c->base.name, (fmi2Status)status, category, message);
}

/** The instance of `c`, or NULL (nothing to log to) for a null component. */
#define FMI2_INSTANCE(c) ((fmu_instance *)(c))

/** Returns fmi2Error from the calling function when `c` is null. */
#define FMI2_REQUIRE(c)                                                                          \
    do {                                                                                         \
        if ((c) == NULL) return fmi2Error;                                                       \
    } while (0)

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }

FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn,
                                           size_t nCategories, const fmi2String categories[]) {
    (void)nCategories;
    (void)categories;
    FMI2_REQUIRE(c);
    FMI2_INSTANCE(c)->logging = loggingOn != fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn) {
    fmi2_instance *c;
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->logger == NULL) {
        return NULL;
    }
    if (instanceName == NULL) {
        instanceName = "";
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, FMU_GUID) != 0) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                          "logStatusError",
                          FMU_MODEL_NAME ": the GUID does not match this FMU's " FMU_GUID);
        return NULL;
    }
    if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                          "logStatusError", FMU_MODEL_NAME ": unknown FMU type");
        return NULL;
    }
    c = functions->allocateMemory != NULL
            ? (fmi2_instance *)functions->allocateMemory(1, sizeof(fmi2_instance))
            : (fmi2_instance *)calloc(1, sizeof(fmi2_instance));
    if (c == NULL) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                          "logStatusError", FMU_MODEL_NAME ": out of memory");
        return NULL;
    }
    memset(c, 0, sizeof *c);
    c->logger = functions->logger;
    c->free_memory = functions->allocateMemory != NULL ? functions->freeMemory : free;
    c->environment = functions->componentEnvironment;
    c->base.log = fmi2_log;
    c->base.logging = loggingOn != fmi2False;
    c->base.is_cosimulation = fmuType == fmi2CoSimulation;
    strncpy(c->base.name, instanceName, sizeof c->base.name - 1);
    fmu_reset_values(&c->base);
    return c;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
    fmi2_instance *instance = (fmi2_instance *)c;
    if (instance != NULL && instance->free_memory != NULL) {
        instance->free_memory(instance);
    }
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    fmu_instance *i = FMI2_INSTANCE(c);
    (void)stopTimeDefined;
    (void)stopTime;
    FMI2_REQUIRE(c);
    if (!isfinite(startTime)) {
        fmu_logf(i, fmi2Error, "logStatusError", "%s: the start time must be finite", i->name);
        return fmi2Error;
    }
    if (toleranceDefined && i->is_cosimulation) {
        if (!(tolerance > 0.0) || !isfinite(tolerance)) {
            fmu_logf(i, fmi2Error, "logStatusError", "%s: the tolerance must be positive, found %g",
                     i->name, tolerance);
            return fmi2Error;
        }
        i->v.tolerance = tolerance;
    }
    i->v.time = startTime;
    fmu_values_changed(i);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    FMI2_REQUIRE(c);
    FMI2_INSTANCE(c)->phase = FMU_INITIALIZING;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    FMI2_REQUIRE(c);
    FMI2_INSTANCE(c)->phase = FMU_RUNNING;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    FMI2_REQUIRE(c);
    FMI2_INSTANCE(c)->phase = FMU_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    FMI2_REQUIRE(c);
    fmu_reset_values(FMI2_INSTANCE(c));
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]) {
    FMI2_REQUIRE(c);
    return fmu_get_reals(FMI2_INSTANCE(c), vr, nvr, value, -1) == 0 ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]) {
    FMI2_REQUIRE(c);
    return fmu_get_integers(FMI2_INSTANCE(c), vr, nvr, value) == 0 ? fmi2OK : fmi2Error;
}

/** The model has no Boolean or String variables: any value reference is unknown. */
static fmi2Status fmi2_none(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                            const char *type) {
    fmu_instance *i = FMI2_INSTANCE(c);
    FMI2_REQUIRE(c);
    if (nvr == 0) return fmi2OK;
    fmu_logf(i, fmi2Error, "logStatusError", "%s: unknown value reference %u (no %s variables)",
             i->name, vr != NULL ? vr[0] : 0u, type);
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[]) {
    (void)value;
    return fmi2_none(c, vr, nvr, "Boolean");
}

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[]) {
    (void)value;
    return fmi2_none(c, vr, nvr, "String");
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]) {
    FMI2_REQUIRE(c);
    return fmu_set_reals(FMI2_INSTANCE(c), vr, nvr, value) == 0 ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]) {
    FMI2_REQUIRE(c);
    return fmu_set_integers(FMI2_INSTANCE(c), vr, nvr, value) == 0 ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[]) {
    (void)value;
    return fmi2_none(c, vr, nvr, "Boolean");
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[]) {
    (void)value;
    return fmi2_none(c, vr, nvr, "String");
}

/* FMU state: a copy of the instance's values (plain data, so serializing is a copy too). */

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    fmu_values *state;
    FMI2_REQUIRE(c);
    if (FMUstate == NULL) return fmi2Error;
    state = (fmu_values *)*FMUstate;
    if (state == NULL) {
        state = (fmu_values *)calloc(1, sizeof(fmu_values));
        if (state == NULL) {
            fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError", "%s: out of memory",
                     FMI2_INSTANCE(c)->name);
            return fmi2Error;
        }
    }
    *state = FMI2_INSTANCE(c)->v;
    *FMUstate = state;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    fmu_instance *i = FMI2_INSTANCE(c);
    FMI2_REQUIRE(c);
    if (FMUstate == NULL) return fmi2Error;
    i->v = *(const fmu_values *)FMUstate;
    i->params_stale = 1;
    fmu_values_changed(i);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    FMI2_REQUIRE(c);
    if (FMUstate != NULL) {
        free(*FMUstate);
        *FMUstate = NULL;
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate,
                                                  size_t *size) {
    (void)FMUstate;
    FMI2_REQUIRE(c);
    if (size == NULL) return fmi2Error;
    *size = sizeof(fmu_values);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                             fmi2Byte serializedState[], size_t size) {
    FMI2_REQUIRE(c);
    if (FMUstate == NULL || serializedState == NULL || size < sizeof(fmu_values)) {
        fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError",
                 "%s: a serialized state needs %u bytes", FMI2_INSTANCE(c)->name,
                 (unsigned)sizeof(fmu_values));
        return fmi2Error;
    }
    memcpy(serializedState, FMUstate, sizeof(fmu_values));
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                               size_t size, fmi2FMUstate *FMUstate) {
    fmu_values *state;
    FMI2_REQUIRE(c);
    if (serializedState == NULL || FMUstate == NULL || size != sizeof(fmu_values)) {
        fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError",
                 "%s: a serialized state of this FMU has %u bytes", FMI2_INSTANCE(c)->name,
                 (unsigned)sizeof(fmu_values));
        return fmi2Error;
    }
    state = (fmu_values *)(*FMUstate != NULL ? *FMUstate : calloc(1, sizeof(fmu_values)));
    if (state == NULL) return fmi2Error;
    memcpy(state, serializedState, sizeof(fmu_values));
    *FMUstate = state;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c,
                                                    const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[],
                                                    fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    FMI2_REQUIRE(c);
    fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError",
             "%s: directional derivatives are not provided", FMI2_INSTANCE(c)->name);
    return fmi2Error;
}

/* Model Exchange. The model has no events: event iteration ends at once. */

FMI2_EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) {
    FMI2_REQUIRE(c);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    FMI2_REQUIRE(c);
    if (info == NULL) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    FMI2_REQUIRE(c);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c,
                                                   fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi2Boolean *enterEventMode,
                                                   fmi2Boolean *terminateSimulation) {
    (void)noSetFMUStatePriorToCurrentPoint;
    FMI2_REQUIRE(c);
    if (enterEventMode != NULL) *enterEventMode = fmi2False;
    if (terminateSimulation != NULL) *terminateSimulation = fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    fmu_instance *i = FMI2_INSTANCE(c);
    FMI2_REQUIRE(c);
    if (!isfinite(time)) {
        fmu_logf(i, fmi2Error, "logStatusError", "%s: the time must be finite", i->name);
        return fmi2Error;
    }
    /* The equations do not depend on time: the derivatives stay valid. */
    i->v.time = time;
    return fmi2OK;
}

/** Checks that the importer passes exactly the model's number of states. */
static int fmi2_check_nx(fmu_instance *i, size_t nx, const void *array) {
    if (array == NULL || nx != (size_t)FMU_NX) {
        fmu_logf(i, fmi2Error, "logStatusError", "%s: the model has %d continuous states, not %u",
                 i->name, FMU_NX, (unsigned)nx);
        return 1;
    }
    return 0;
}

FMI2_EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    fmu_instance *i = FMI2_INSTANCE(c);
    size_t k;
    FMI2_REQUIRE(c);
    if (fmi2_check_nx(i, nx, x) != 0) return fmi2Error;
    for (k = 0; k < nx; k++) {
        if (!isfinite(x[k])) {
            fmu_logf(i, fmi2Error, "logStatusError", "%s: state `%s` must be finite, found %g",
                     i->name, fmu_variables[FMU_VR_Q0 + (int)k].name, x[k]);
            return fmi2Error;
        }
    }
    memcpy(i->v.x, x, sizeof i->v.x);
    fmu_values_changed(i);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    fmu_instance *i = FMI2_INSTANCE(c);
    FMI2_REQUIRE(c);
    if (fmi2_check_nx(i, nx, derivatives) != 0) return fmi2Error;
    if (fmu_derivatives(i) != 0) return fmi2Error;
    memcpy(derivatives, i->xdot, sizeof i->xdot);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[],
                                              size_t ni) {
    (void)eventIndicators;
    FMI2_REQUIRE(c);
    return ni == 0 ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    fmu_instance *i = FMI2_INSTANCE(c);
    FMI2_REQUIRE(c);
    if (fmi2_check_nx(i, nx, x) != 0) return fmi2Error;
    memcpy(x, i->v.x, sizeof i->v.x);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[],
                                                         size_t nx) {
    fmu_instance *i = FMI2_INSTANCE(c);
    size_t k;
    FMI2_REQUIRE(c);
    if (fmi2_check_nx(i, nx, x_nominal) != 0) return fmi2Error;
    for (k = 0; k < nx; k++) x_nominal[k] = 1.0;
    return fmi2OK;
}

/* Co-Simulation. Inputs are held constant over a step. */

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                                   size_t nvr, const fmi2Integer order[],
                                                   const fmi2Real value[]) {
    (void)vr;
    (void)order;
    (void)value;
    FMI2_REQUIRE(c);
    if (nvr == 0) return fmi2OK;
    fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError",
             "%s: input derivatives are not supported (inputs are held over a step)",
             FMI2_INSTANCE(c)->name);
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c,
                                                    const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[], fmi2Real value[]) {
    (void)vr;
    (void)order;
    (void)value;
    FMI2_REQUIRE(c);
    if (nvr == 0) return fmi2OK;
    fmu_logf(FMI2_INSTANCE(c), fmi2Error, "logStatusError",
             "%s: output derivatives are not provided", FMI2_INSTANCE(c)->name);
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentCommunicationPoint) {
    fmu_instance *i = FMI2_INSTANCE(c);
    (void)noSetFMUStatePriorToCurrentCommunicationPoint;
    FMI2_REQUIRE(c);
    if (!i->is_cosimulation) {
        fmu_logf(i, fmi2Error, "logStatusError",
                 "%s: fmi2DoStep needs an instance of type fmi2CoSimulation", i->name);
        return fmi2Error;
    }
    if (!isfinite(currentCommunicationPoint)) {
        fmu_logf(i, fmi2Error, "logStatusError", "%s: the communication point must be finite",
                 i->name);
        return fmi2Error;
    }
    i->v.time = currentCommunicationPoint;
    return fmu_do_step(i, communicationStepSize) == 0 ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    FMI2_REQUIRE(c);
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    FMI2_REQUIRE(c);
    if (s != fmi2DoStepStatus || value == NULL) return fmi2Discard;
    *value = fmi2OK;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s,
                                         fmi2Real *value) {
    FMI2_REQUIRE(c);
    if (s != fmi2LastSuccessfulTime || value == NULL) return fmi2Discard;
    *value = FMI2_INSTANCE(c)->v.time;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Integer *value) {
    (void)s;
    (void)value;
    FMI2_REQUIRE(c);
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean *value) {
    FMI2_REQUIRE(c);
    if (s != fmi2Terminated || value == NULL) return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s,
                                           fmi2String *value) {
    (void)s;
    (void)value;
    FMI2_REQUIRE(c);
    return fmi2Discard;
}
