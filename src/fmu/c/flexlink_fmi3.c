/*
 * The FMI 3.0 interface (Model Exchange and Co-Simulation) of a flexlink FMU, over the
 * model-independent instance of `flexlink_fmu.h`. The types and functions below are declared
 * from the text of the FMI 3.0 standard (section 2.2); no header of the standard is needed.
 * The model has Float64 variables and one Int32 (the Co-Simulation integrator); the
 * independent variable `time` takes the value reference after the table's.
 */
#include <stdbool.h>
#include <stdint.h>

#include "flexlink_fmu.h"

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char *fmi3String;
typedef uint8_t fmi3Byte;
typedef const fmi3Byte *fmi3Binary;
typedef bool fmi3Clock;

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef enum {
    fmi3Independent,
    fmi3Constant,
    fmi3Fixed,
    fmi3Tunable,
    fmi3Discrete,
    fmi3Dependent
} fmi3DependencyKind;
typedef enum {
    fmi3IntervalNotYetKnown,
    fmi3IntervalUnchanged,
    fmi3IntervalChanged
} fmi3IntervalQualifier;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String,
                                       fmi3String);
typedef void (*fmi3IntermediateUpdateCallback)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean,
                                               fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                               fmi3Boolean *, fmi3Float64 *);
typedef void (*fmi3ClockUpdateCallback)(fmi3InstanceEnvironment);
typedef void (*fmi3LockPreemptionCallback)(void);
typedef void (*fmi3UnlockPreemptionCallback)(void);

#if defined(_WIN32)
#define FMI3_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define FMI3_EXPORT __attribute__((visibility("default")))
#else
#define FMI3_EXPORT
#endif

/** The value reference of the independent variable `time`. */
#define FMI3_VR_TIME ((fmi3ValueReference)FMU_NV)

/** The FMI 3 instance: the model-independent one first, so a pointer to either is both. */
typedef struct {
    fmu_instance base;
    fmi3LogMessageCallback log_message;
    fmi3InstanceEnvironment environment;
} fmi3_instance;

#define FMI3_INSTANCE(c) ((fmu_instance *)(c))
#define FMI3_REQUIRE(c)                                                                          \
    do {                                                                                         \
        if ((c) == NULL) return fmi3Error;                                                       \
    } while (0)

static void fmi3_log(void *instance, int status, const char *category, const char *message) {
    fmi3_instance *c = (fmi3_instance *)instance;
    c->log_message(c->environment, (fmi3Status)status, category, message);
}

static fmi3Instance fmi3_instantiate(fmi3String instanceName, fmi3String token,
                                     fmi3Boolean loggingOn, fmi3InstanceEnvironment environment,
                                     fmi3LogMessageCallback logMessage, int cosimulation) {
    fmi3_instance *c;
    if (logMessage == NULL) return NULL;
    if (instanceName == NULL) instanceName = "";
    if (token == NULL || strcmp(token, FMU_GUID) != 0) {
        logMessage(environment, fmi3Error, "logStatusError",
                   FMU_MODEL_NAME ": the instantiation token does not match this FMU's " FMU_GUID);
        return NULL;
    }
    c = (fmi3_instance *)calloc(1, sizeof(fmi3_instance));
    if (c == NULL) {
        logMessage(environment, fmi3Error, "logStatusError", FMU_MODEL_NAME ": out of memory");
        return NULL;
    }
    c->log_message = logMessage;
    c->environment = environment;
    c->base.log = fmi3_log;
    c->base.logging = loggingOn;
    c->base.is_cosimulation = cosimulation;
    strncpy(c->base.name, instanceName, sizeof c->base.name - 1);
    fmu_reset_values(&c->base);
    return c;
}

FMI3_EXPORT const char *fmi3GetVersion(void) { return "3.0"; }

FMI3_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn,
                                           size_t nCategories, const fmi3String categories[]) {
    (void)nCategories;
    (void)categories;
    FMI3_REQUIRE(instance);
    FMI3_INSTANCE(instance)->logging = loggingOn;
    return fmi3OK;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName,
                                                      fmi3String instantiationToken,
                                                      fmi3String resourcePath,
                                                      fmi3Boolean visible, fmi3Boolean loggingOn,
                                                      fmi3InstanceEnvironment instanceEnvironment,
                                                      fmi3LogMessageCallback logMessage) {
    (void)resourcePath;
    (void)visible;
    return fmi3_instantiate(instanceName, instantiationToken, loggingOn, instanceEnvironment,
                            logMessage, 0);
}

FMI3_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate) {
    (void)resourcePath;
    (void)visible;
    (void)eventModeUsed;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)nRequiredIntermediateVariables;
    (void)intermediateUpdate;
    return fmi3_instantiate(instanceName, instantiationToken, loggingOn, instanceEnvironment,
                            logMessage, 1);
}

FMI3_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
    fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption) {
    (void)instanceName;
    (void)instantiationToken;
    (void)resourcePath;
    (void)visible;
    (void)loggingOn;
    (void)clockUpdate;
    (void)lockPreemption;
    (void)unlockPreemption;
    if (logMessage != NULL) {
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   FMU_MODEL_NAME ": scheduled execution is not supported");
    }
    return NULL;
}

FMI3_EXPORT void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

FMI3_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance instance,
                                                   fmi3Boolean toleranceDefined,
                                                   fmi3Float64 tolerance, fmi3Float64 startTime,
                                                   fmi3Boolean stopTimeDefined,
                                                   fmi3Float64 stopTime) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    (void)stopTimeDefined;
    (void)stopTime;
    FMI3_REQUIRE(instance);
    if (!isfinite(startTime)) {
        fmu_logf(i, fmi3Error, "logStatusError", "%s: the start time must be finite", i->name);
        return fmi3Error;
    }
    if (toleranceDefined && i->is_cosimulation) {
        if (!(tolerance > 0.0) || !isfinite(tolerance)) {
            fmu_logf(i, fmi3Error, "logStatusError", "%s: the tolerance must be positive, found %g",
                     i->name, tolerance);
            return fmi3Error;
        }
        i->v.tolerance = tolerance;
    }
    i->v.time = startTime;
    i->phase = FMU_INITIALIZING;
    fmu_values_changed(i);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    FMI3_INSTANCE(instance)->phase = FMU_RUNNING;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Terminate(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    FMI3_INSTANCE(instance)->phase = FMU_TERMINATED;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Reset(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    fmu_reset_values(FMI3_INSTANCE(instance));
    return fmi3OK;
}

/** Checks `nValues` against `nvr` (every variable is a scalar). */
static int fmi3_check_counts(fmu_instance *i, size_t nvr, size_t nValues) {
    if (nvr != nValues) {
        fmu_logf(i, fmi3Error, "logStatusError",
                 "%s: %u values for %u scalar variables", i->name, (unsigned)nValues,
                 (unsigned)nvr);
        return 1;
    }
    return 0;
}

FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[],
                                      size_t nvr, fmi3Float64 values[], size_t nValues) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_counts(i, nvr, nValues) != 0) return fmi3Error;
    return fmu_get_reals(i, vr, nvr, values, (long)FMI3_VR_TIME) == 0 ? fmi3OK : fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[],
                                      size_t nvr, const fmi3Float64 values[], size_t nValues) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_counts(i, nvr, nValues) != 0) return fmi3Error;
    return fmu_set_reals(i, vr, nvr, values) == 0 ? fmi3OK : fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[],
                                    size_t nvr, fmi3Int32 values[], size_t nValues) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_counts(i, nvr, nValues) != 0) return fmi3Error;
    return fmu_get_integers(i, vr, nvr, values) == 0 ? fmi3OK : fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[],
                                    size_t nvr, const fmi3Int32 values[], size_t nValues) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_counts(i, nvr, nValues) != 0) return fmi3Error;
    return fmu_set_integers(i, vr, nvr, values) == 0 ? fmi3OK : fmi3Error;
}

/** The model has no variables of the other types: any value reference is unknown. */
static fmi3Status fmi3_none(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                            const char *type) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (nvr == 0) return fmi3OK;
    fmu_logf(i, fmi3Error, "logStatusError", "%s: unknown value reference %u (no %s variables)",
             i->name, vr != NULL ? (unsigned)vr[0] : 0u, type);
    return fmi3Error;
}

#define FMI3_NO_VARIABLES(T)                                                                     \
    FMI3_EXPORT fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[],     \
                                      size_t nvr, fmi3##T values[], size_t nValues) {           \
        (void)values;                                                                            \
        (void)nValues;                                                                           \
        return fmi3_none(instance, vr, nvr, #T);                                                 \
    }                                                                                            \
    FMI3_EXPORT fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[],     \
                                      size_t nvr, const fmi3##T values[], size_t nValues) {     \
        (void)values;                                                                            \
        (void)nValues;                                                                           \
        return fmi3_none(instance, vr, nvr, #T);                                                 \
    }

FMI3_NO_VARIABLES(Float32)
FMI3_NO_VARIABLES(Int8)
FMI3_NO_VARIABLES(UInt8)
FMI3_NO_VARIABLES(Int16)
FMI3_NO_VARIABLES(UInt16)
FMI3_NO_VARIABLES(UInt32)
FMI3_NO_VARIABLES(Int64)
FMI3_NO_VARIABLES(UInt64)
FMI3_NO_VARIABLES(Boolean)
FMI3_NO_VARIABLES(String)

FMI3_EXPORT fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[],
                                     size_t nvr, size_t valueSizes[], fmi3Binary values[],
                                     size_t nValues) {
    (void)valueSizes;
    (void)values;
    (void)nValues;
    return fmi3_none(instance, vr, nvr, "Binary");
}

FMI3_EXPORT fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[],
                                     size_t nvr, const size_t valueSizes[],
                                     const fmi3Binary values[], size_t nValues) {
    (void)valueSizes;
    (void)values;
    (void)nValues;
    return fmi3_none(instance, vr, nvr, "Binary");
}

FMI3_EXPORT fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[],
                                    size_t nvr, fmi3Clock values[]) {
    (void)values;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[],
                                    size_t nvr, const fmi3Clock values[]) {
    (void)values;
    return fmi3_none(instance, vr, nvr, "Clock");
}

/* Dependencies: the description lists none, so every unknown depends on every known. */

FMI3_EXPORT fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance,
                                                           fmi3ValueReference valueReference,
                                                           size_t *nDependencies) {
    (void)valueReference;
    FMI3_REQUIRE(instance);
    if (nDependencies == NULL) return fmi3Error;
    *nDependencies = 0;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetVariableDependencies(
    fmi3Instance instance, fmi3ValueReference dependent, size_t elementIndicesOfDependent[],
    fmi3ValueReference independents[], size_t elementIndicesOfIndependents[],
    fmi3DependencyKind dependencyKinds[], size_t nDependencies) {
    (void)dependent;
    (void)elementIndicesOfDependent;
    (void)independents;
    (void)elementIndicesOfIndependents;
    (void)dependencyKinds;
    FMI3_REQUIRE(instance);
    return nDependencies == 0 ? fmi3OK : fmi3Error;
}

/* FMU state: a copy of the instance's values, as in FMI 2. */

FMI3_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    fmu_values *state;
    FMI3_REQUIRE(instance);
    if (FMUState == NULL) return fmi3Error;
    state = (fmu_values *)(*FMUState != NULL ? *FMUState : calloc(1, sizeof(fmu_values)));
    if (state == NULL) return fmi3Error;
    *state = FMI3_INSTANCE(instance)->v;
    *FMUState = state;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (FMUState == NULL) return fmi3Error;
    i->v = *(const fmu_values *)FMUState;
    i->params_stale = 1;
    fmu_values_changed(i);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    FMI3_REQUIRE(instance);
    if (FMUState != NULL) {
        free(*FMUState);
        *FMUState = NULL;
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState,
                                                  size_t *size) {
    (void)FMUState;
    FMI3_REQUIRE(instance);
    if (size == NULL) return fmi3Error;
    *size = sizeof(fmu_values);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState,
                                             fmi3Byte serializedState[], size_t size) {
    FMI3_REQUIRE(instance);
    if (FMUState == NULL || serializedState == NULL || size < sizeof(fmu_values)) return fmi3Error;
    memcpy(serializedState, FMUState, sizeof(fmu_values));
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance instance,
                                               const fmi3Byte serializedState[], size_t size,
                                               fmi3FMUState *FMUState) {
    fmu_values *state;
    FMI3_REQUIRE(instance);
    if (serializedState == NULL || FMUState == NULL || size != sizeof(fmu_values)) {
        fmu_logf(FMI3_INSTANCE(instance), fmi3Error, "logStatusError",
                 "%s: a serialized state of this FMU has %u bytes", FMI3_INSTANCE(instance)->name,
                 (unsigned)sizeof(fmu_values));
        return fmi3Error;
    }
    state = (fmu_values *)(*FMUState != NULL ? *FMUState : calloc(1, sizeof(fmu_values)));
    if (state == NULL) return fmi3Error;
    memcpy(state, serializedState, sizeof(fmu_values));
    *FMUState = state;
    return fmi3OK;
}

/** Derivatives of the outputs are not provided (the description says so). */
static fmi3Status fmi3_no_derivatives(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    fmu_logf(FMI3_INSTANCE(instance), fmi3Error, "logStatusError",
             "%s: directional and adjoint derivatives are not provided",
             FMI3_INSTANCE(instance)->name);
    return fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3GetDirectionalDerivative(
    fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
    fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns;
    (void)nUnknowns;
    (void)knowns;
    (void)nKnowns;
    (void)seed;
    (void)nSeed;
    (void)sensitivity;
    (void)nSensitivity;
    return fmi3_no_derivatives(instance);
}

FMI3_EXPORT fmi3Status fmi3GetAdjointDerivative(
    fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
    fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns;
    (void)nUnknowns;
    (void)knowns;
    (void)nKnowns;
    (void)seed;
    (void)nSeed;
    (void)sensitivity;
    (void)nSensitivity;
    return fmi3_no_derivatives(instance);
}

/* Configuration mode and clocks: the model has no structural parameters and no clocks. */

static fmi3Status fmi3_unsupported(fmi3Instance instance, const char *what) {
    FMI3_REQUIRE(instance);
    fmu_logf(FMI3_INSTANCE(instance), fmi3Error, "logStatusError", "%s: %s is not supported",
             FMI3_INSTANCE(instance)->name, what);
    return fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return fmi3_unsupported(instance, "configuration mode");
}

FMI3_EXPORT fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return fmi3_unsupported(instance, "configuration mode");
}

FMI3_EXPORT fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance,
                                              const fmi3ValueReference vr[], size_t nvr,
                                              fmi3Float64 intervals[],
                                              fmi3IntervalQualifier qualifiers[]) {
    (void)intervals;
    (void)qualifiers;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3GetIntervalFraction(fmi3Instance instance,
                                               const fmi3ValueReference vr[], size_t nvr,
                                               fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                               fmi3IntervalQualifier qualifiers[]) {
    (void)counters;
    (void)resolutions;
    (void)qualifiers;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[],
                                           size_t nvr, fmi3Float64 shifts[]) {
    (void)shifts;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[],
                                            size_t nvr, fmi3UInt64 counters[],
                                            fmi3UInt64 resolutions[]) {
    (void)counters;
    (void)resolutions;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance,
                                              const fmi3ValueReference vr[], size_t nvr,
                                              const fmi3Float64 intervals[]) {
    (void)intervals;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3SetIntervalFraction(fmi3Instance instance,
                                               const fmi3ValueReference vr[], size_t nvr,
                                               const fmi3UInt64 counters[],
                                               const fmi3UInt64 resolutions[]) {
    (void)counters;
    (void)resolutions;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[],
                                           size_t nvr, const fmi3Float64 shifts[]) {
    (void)shifts;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[],
                                            size_t nvr, const fmi3UInt64 counters[],
                                            const fmi3UInt64 resolutions[]) {
    (void)counters;
    (void)resolutions;
    return fmi3_none(instance, vr, nvr, "Clock");
}

FMI3_EXPORT fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance,
                                                fmi3Boolean *discreteStatesNeedUpdate,
                                                fmi3Boolean *terminateSimulation,
                                                fmi3Boolean *nominalsOfContinuousStatesChanged,
                                                fmi3Boolean *valuesOfContinuousStatesChanged,
                                                fmi3Boolean *nextEventTimeDefined,
                                                fmi3Float64 *nextEventTime) {
    FMI3_REQUIRE(instance);
    if (discreteStatesNeedUpdate != NULL) *discreteStatesNeedUpdate = false;
    if (terminateSimulation != NULL) *terminateSimulation = false;
    if (nominalsOfContinuousStatesChanged != NULL) *nominalsOfContinuousStatesChanged = false;
    if (valuesOfContinuousStatesChanged != NULL) *valuesOfContinuousStatesChanged = false;
    if (nextEventTimeDefined != NULL) *nextEventTimeDefined = false;
    if (nextEventTime != NULL) *nextEventTime = 0.0;
    return fmi3OK;
}

/* Model Exchange. */

FMI3_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance,
                                                   fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi3Boolean *enterEventMode,
                                                   fmi3Boolean *terminateSimulation) {
    (void)noSetFMUStatePriorToCurrentPoint;
    FMI3_REQUIRE(instance);
    if (enterEventMode != NULL) *enterEventMode = false;
    if (terminateSimulation != NULL) *terminateSimulation = false;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (!isfinite(time)) {
        fmu_logf(i, fmi3Error, "logStatusError", "%s: the time must be finite", i->name);
        return fmi3Error;
    }
    i->v.time = time;
    return fmi3OK;
}

static int fmi3_check_nx(fmu_instance *i, size_t nx, const void *array) {
    if (array == NULL || nx != (size_t)FMU_NX) {
        fmu_logf(i, fmi3Error, "logStatusError", "%s: the model has %d continuous states, not %u",
                 i->name, FMU_NX, (unsigned)nx);
        return 1;
    }
    return 0;
}

FMI3_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance instance,
                                               const fmi3Float64 continuousStates[],
                                               size_t nContinuousStates) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    size_t k;
    FMI3_REQUIRE(instance);
    if (fmi3_check_nx(i, nContinuousStates, continuousStates) != 0) return fmi3Error;
    for (k = 0; k < nContinuousStates; k++) {
        if (!isfinite(continuousStates[k])) {
            fmu_logf(i, fmi3Error, "logStatusError", "%s: state `%s` must be finite, found %g",
                     i->name, fmu_variables[FMU_VR_Q0 + (int)k].name, continuousStates[k]);
            return fmi3Error;
        }
    }
    memcpy(i->v.x, continuousStates, sizeof i->v.x);
    fmu_values_changed(i);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance,
                                                         fmi3Float64 derivatives[],
                                                         size_t nContinuousStates) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_nx(i, nContinuousStates, derivatives) != 0) return fmi3Error;
    if (fmu_derivatives(i) != 0) return fmi3Error;
    memcpy(derivatives, i->xdot, sizeof i->xdot);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance instance,
                                              fmi3Float64 eventIndicators[],
                                              size_t nEventIndicators) {
    (void)eventIndicators;
    FMI3_REQUIRE(instance);
    return nEventIndicators == 0 ? fmi3OK : fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance instance,
                                               fmi3Float64 continuousStates[],
                                               size_t nContinuousStates) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    FMI3_REQUIRE(instance);
    if (fmi3_check_nx(i, nContinuousStates, continuousStates) != 0) return fmi3Error;
    memcpy(continuousStates, i->v.x, sizeof i->v.x);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance,
                                                         fmi3Float64 nominals[],
                                                         size_t nContinuousStates) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    size_t k;
    FMI3_REQUIRE(instance);
    if (fmi3_check_nx(i, nContinuousStates, nominals) != 0) return fmi3Error;
    for (k = 0; k < nContinuousStates; k++) nominals[k] = 1.0;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance,
                                                      size_t *nEventIndicators) {
    FMI3_REQUIRE(instance);
    if (nEventIndicators == NULL) return fmi3Error;
    *nEventIndicators = 0;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance,
                                                       size_t *nContinuousStates) {
    FMI3_REQUIRE(instance);
    if (nContinuousStates == NULL) return fmi3Error;
    *nContinuousStates = FMU_NX;
    return fmi3OK;
}

/* Co-Simulation. Inputs are held constant over a step. */

FMI3_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    FMI3_REQUIRE(instance);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance,
                                                const fmi3ValueReference vr[], size_t nvr,
                                                const fmi3Int32 orders[], fmi3Float64 values[],
                                                size_t nValues) {
    (void)vr;
    (void)orders;
    (void)values;
    (void)nValues;
    FMI3_REQUIRE(instance);
    if (nvr == 0) return fmi3OK;
    return fmi3_no_derivatives(instance);
}

FMI3_EXPORT fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                                  fmi3Float64 communicationStepSize,
                                  fmi3Boolean noSetFMUStatePriorToCurrentCommunicationPoint,
                                  fmi3Boolean *eventHandlingNeeded,
                                  fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                                  fmi3Float64 *lastSuccessfulTime) {
    fmu_instance *i = FMI3_INSTANCE(instance);
    int status;
    (void)noSetFMUStatePriorToCurrentCommunicationPoint;
    FMI3_REQUIRE(instance);
    if (eventHandlingNeeded != NULL) *eventHandlingNeeded = false;
    if (terminateSimulation != NULL) *terminateSimulation = false;
    if (earlyReturn != NULL) *earlyReturn = false;
    if (!i->is_cosimulation) {
        fmu_logf(i, fmi3Error, "logStatusError",
                 "%s: fmi3DoStep needs an instance made by fmi3InstantiateCoSimulation", i->name);
        return fmi3Error;
    }
    if (!isfinite(currentCommunicationPoint)) {
        fmu_logf(i, fmi3Error, "logStatusError", "%s: the communication point must be finite",
                 i->name);
        return fmi3Error;
    }
    i->v.time = currentCommunicationPoint;
    status = fmu_do_step(i, communicationStepSize);
    if (lastSuccessfulTime != NULL) *lastSuccessfulTime = i->v.time;
    return status == 0 ? fmi3OK : fmi3Error;
}

/* Scheduled Execution is not supported (fmi3InstantiateScheduledExecution returns NULL). */

FMI3_EXPORT fmi3Status fmi3ActivateModelPartition(fmi3Instance instance,
                                                  fmi3ValueReference clockReference,
                                                  fmi3Float64 activationTime) {
    (void)clockReference;
    (void)activationTime;
    return fmi3_unsupported(instance, "scheduled execution");
}
