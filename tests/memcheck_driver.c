/* The FMU binary's life cycles, for valgrind's memcheck and for the resident-memory check
 * (scripts/test.sh builds and runs it; a C program, so that nothing but the FMU allocates).
 *
 *   memcheck_driver RailDrive.so GUID TOKEN CYCLES [MAX_RSS_GROWTH_KB]
 *
 * dlopen()s the binary as an importer does and runs CYCLES cycles, each of them once through
 * FMI 2.0 (GUID) and once through FMI 3.0 (TOKEN, the instantiation token) of: instantiate,
 * set up, set parameters (and in FMI 2.0 input ramps), step and read outputs; take an FMU
 * state, serialize, deserialize and restore it, step again; refused calls (their messages are
 * allocated and logged); every tenth cycle a discarded step and its recovery; reset, run
 * again, terminate, free. The FMI 3.0 cycles allow early return, use Event Mode in every
 * other cycle (entering it, setting an input and updating at every event) and the
 * intermediate-update callback in every fourth pair (reading an output from inside it, and
 * asking for an early return), on a slippery rail so that the wheels slip at once. And
 * each cycle once through FMI 2.0 and once through FMI 3.0 model exchange: instantiate for
 * model exchange, initialize, the event iteration, forward-Euler continuous-time evaluations
 * (time, states, derivatives, event indicators, completed steps, an event iteration at every
 * indicator sign change), nominals and a directional derivative, an FMU state taken,
 * serialized, deserialized and restored, refused calls, free. Any
 * unexpected status fails. With MAX_RSS_GROWTH_KB, a tenth of the cycles (at least 100) warm
 * up first, then the resident set size must not grow by more than that over the CYCLES
 * cycles. The value references are the FMU's (README "Variables").
 *
 *   memcheck_driver --vehicle TRACK VRS RailVehicle.so GUID TOKEN CYCLES [MAX_RSS_GROWTH_KB]
 *
 * runs RailVehicle's cycles instead, with the value references VRS its model description
 * gives (track, kv, motor.a, then every Real output): FMI 2.0 co-simulation over TRACK
 * through lift-offs and touch-downs, an FMU state taken, serialized, deserialized and
 * restored, refused calls (a String set after initialization, a missing track file, kv < 0),
 * resets and the perfect track; and FMI 3.0 co-simulation with early return at every event
 * and an FMU state. */

#include <dlfcn.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference, fmi2Status;
enum { OK = 0, DISCARD = 2, ERROR = 3 };

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static struct {
    fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                 const fmi2CallbackFunctions *, int, int);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, int *);
    fmi2Status (*SetRealInputDerivatives)(fmi2Component, const fmi2ValueReference *, size_t,
                                          const int *, const double *);
    fmi2Status (*DoStep)(fmi2Component, double, double, int);
    fmi2Status (*GetRealStatus)(fmi2Component, int, double *);
    fmi2Status (*SetString)(fmi2Component, const fmi2ValueReference *, size_t, const char *const *);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, char *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const char *, size_t, fmi2FMUstate *);
    /* model exchange */
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, void *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*CompletedIntegratorStep)(fmi2Component, int, int *, int *);
    fmi2Status (*SetTime)(fmi2Component, double);
    fmi2Status (*SetContinuousStates)(fmi2Component, const double *, size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, double *, size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, double *, size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, double *, size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi2Component, double *, size_t);
    fmi2Status (*GetDirectionalDerivative)(fmi2Component, const fmi2ValueReference *, size_t,
                                           const fmi2ValueReference *, size_t, const double *,
                                           double *);
} fmi;

/* fmi2EventInfo */
typedef struct {
    int newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined;
    double nextEventTime;
} fmi2EventInfo;

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef void (*fmi3LogMessageCallback)(void *, fmi2Status, const char *, const char *);
typedef void (*fmi3IntermediateUpdateCallback)(void *, double, bool, bool, bool, bool, bool *,
                                               double *);

static struct {
    fmi3Instance (*InstantiateCoSimulation)(const char *, const char *, const char *, bool, bool,
                                            bool, bool, const fmi2ValueReference *, size_t,
                                            void *, fmi3LogMessageCallback,
                                            fmi3IntermediateUpdateCallback);
    void (*FreeInstance)(fmi3Instance);
    fmi2Status (*EnterInitializationMode)(fmi3Instance, bool, double, double, bool, double);
    fmi2Status (*ExitInitializationMode)(fmi3Instance);
    fmi2Status (*EnterEventMode)(fmi3Instance);
    fmi2Status (*UpdateDiscreteStates)(fmi3Instance, bool *, bool *, bool *, bool *, bool *,
                                       double *);
    fmi2Status (*EnterStepMode)(fmi3Instance);
    fmi2Status (*DoStep)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
    fmi2Status (*Terminate)(fmi3Instance);
    fmi2Status (*Reset)(fmi3Instance);
    fmi2Status (*SetFloat64)(fmi3Instance, const fmi2ValueReference *, size_t, const double *,
                             size_t);
    fmi2Status (*GetFloat64)(fmi3Instance, const fmi2ValueReference *, size_t, double *, size_t);
    fmi2Status (*GetInt32)(fmi3Instance, const fmi2ValueReference *, size_t, int *, size_t);
    fmi2Status (*SetString)(fmi3Instance, const fmi2ValueReference *, size_t, const char *const *,
                            size_t);
    fmi2Status (*GetFMUState)(fmi3Instance, fmi3FMUState *);
    fmi2Status (*SetFMUState)(fmi3Instance, fmi3FMUState);
    fmi2Status (*FreeFMUState)(fmi3Instance, fmi3FMUState *);
    fmi2Status (*SerializedFMUStateSize)(fmi3Instance, fmi3FMUState, size_t *);
    fmi2Status (*SerializeFMUState)(fmi3Instance, fmi3FMUState, unsigned char *, size_t);
    fmi2Status (*DeserializeFMUState)(fmi3Instance, const unsigned char *, size_t,
                                      fmi3FMUState *);
    /* model exchange */
    fmi3Instance (*InstantiateModelExchange)(const char *, const char *, const char *, bool,
                                             bool, void *, fmi3LogMessageCallback);
    fmi2Status (*EnterContinuousTimeMode)(fmi3Instance);
    fmi2Status (*CompletedIntegratorStep)(fmi3Instance, bool, bool *, bool *);
    fmi2Status (*SetTime)(fmi3Instance, double);
    fmi2Status (*SetContinuousStates)(fmi3Instance, const double *, size_t);
    fmi2Status (*GetContinuousStateDerivatives)(fmi3Instance, double *, size_t);
    fmi2Status (*GetEventIndicators)(fmi3Instance, double *, size_t);
    fmi2Status (*GetContinuousStates)(fmi3Instance, double *, size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi3Instance, double *, size_t);
    fmi2Status (*GetDirectionalDerivative)(fmi3Instance, const fmi2ValueReference *, size_t,
                                           const fmi2ValueReference *, size_t, const double *,
                                           size_t, double *, size_t);
} fmi3;

/* Model exchange: 14 continuous states, 8 event indicators; der(w2) = 56, e2 = 51. */
enum { NX = 14, NZ = 8, DER_W2 = 56, E2 = 51 };

/* Value references: parameters J1 = 1, r3 = 11; inputs tau_ext = 15, P2 = 18; the Real
 * outputs M12 .. M_motor are 20 .. 31, mode_2 and mode_3 are 32 and 33. */
enum { J1 = 1, R3 = 11, TAU_EXT = 15, F0_2 = 16, P2 = 18, FIRST_REAL_OUTPUT = 20, REAL_OUTPUTS = 12, MODE_2 = 32 };

static unsigned long messages;

static void logger(void *env, const char *instance, fmi2Status status, const char *category,
                   const char *format, ...) {
    char text[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    (void)env, (void)instance, (void)status, (void)category;
    messages++;
}

static const char *guid, *token;
static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

#define EXPECT(call, want)                                                                   \
    do {                                                                                     \
        fmi2Status got_ = (call);                                                            \
        if (got_ != (want)) {                                                                \
            fprintf(stderr, "%s:%d: %s returned %u, not %u\n", __FILE__, __LINE__, #call,    \
                    got_, (unsigned)(want));                                                 \
            exit(1);                                                                         \
        }                                                                                    \
    } while (0)

/* Steps n times by h from *t, reading every Real output and the modes after each. */
static void steps(fmi2Component c, double *t, int n, double h) {
    fmi2ValueReference reals[REAL_OUTPUTS], modes[2] = {MODE_2, MODE_2 + 1};
    double values[REAL_OUTPUTS];
    int mode[2];
    for (int i = 0; i < REAL_OUTPUTS; i++) reals[i] = FIRST_REAL_OUTPUT + i;
    for (int k = 0; k < n; k++, *t += h) {
        EXPECT(fmi.DoStep(c, *t, h, 1), OK);
        EXPECT(fmi.GetReal(c, reals, REAL_OUTPUTS, values), OK);
        EXPECT(fmi.GetInteger(c, modes, 2, mode), OK);
    }
}

/* The FMI 2.0 FMU state of a co-simulation instance: taken (twice, the second in place),
 * serialized, deserialized (a truncated copy refused), n steps of h with `step`, the copy
 * restored and the same n steps again; both states freed. */
static void state_round_trip(fmi2Component c, double *t, int n, double h,
                             void (*step)(fmi2Component, double *, int, double)) {
    fmi2FMUstate state = NULL, copy = NULL;
    size_t size = 0;
    EXPECT(fmi.GetFMUstate(c, &state), OK);
    EXPECT(fmi.GetFMUstate(c, &state), OK); /* in place */
    EXPECT(fmi.SerializedFMUstateSize(c, state, &size), OK);
    char *blob = malloc(size);
    EXPECT(fmi.SerializeFMUstate(c, state, blob, size), OK);
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size, &copy), OK);
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size / 2, &copy), ERROR);
    free(blob);
    step(c, t, n, h);
    EXPECT(fmi.SetFMUstate(c, copy), OK);
    *t -= n * h;
    step(c, t, n, h);
    EXPECT(fmi.FreeFMUstate(c, &state), OK);
    EXPECT(fmi.FreeFMUstate(c, &copy), OK);
}

static void cycle(int i) {
    fmi2Component c = fmi.Instantiate("memcheck", 1, guid, "", &callbacks, 0, i % 2);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        exit(1);
    }
    double t = 0.0, r3 = 0.5011 + 1e-5 * (i % 7), slope = 100.0, bad = 0.0 / 0.0;
    fmi2ValueReference r3_ref = R3, tau = TAU_EXT, j1 = J1, p2 = P2;
    int first = 1;
    EXPECT(fmi.SetupExperiment(c, 1, 1e-6, 0.0, 1, 100.0), OK);
    EXPECT(fmi.EnterInitializationMode(c), OK);
    EXPECT(fmi.SetReal(c, &r3_ref, 1, &r3), OK);
    EXPECT(fmi.SetRealInputDerivatives(c, &tau, 1, &first, &slope), OK);
    EXPECT(fmi.ExitInitializationMode(c), OK);
    steps(c, &t, 4, 0.05);

    state_round_trip(c, &t, 2, 0.05, steps);

    EXPECT(fmi.SetReal(c, &p2, 1, &bad), ERROR);
    EXPECT(fmi.SetReal(c, &j1, 1, &r3), ERROR); /* a parameter after initialization */
    EXPECT(fmi.DoStep(c, t + 1.0, 0.1, 1), ERROR);

    if (i % 10 == 0) {
        double huge = 1e300, reached = 0.0;
        EXPECT(fmi.Reset(c), OK);
        EXPECT(fmi.EnterInitializationMode(c), OK);
        EXPECT(fmi.SetReal(c, &tau, 1, &huge), OK);
        EXPECT(fmi.ExitInitializationMode(c), OK);
        EXPECT(fmi.DoStep(c, 0.0, 1.0, 1), DISCARD);
        EXPECT(fmi.GetRealStatus(c, 2, &reached), OK);
    }
    EXPECT(fmi.Reset(c), OK);
    EXPECT(fmi.EnterInitializationMode(c), OK);
    EXPECT(fmi.ExitInitializationMode(c), OK);
    t = 0.0;
    steps(c, &t, 2, 0.05);
    EXPECT(fmi.Terminate(c), OK);
    fmi.FreeInstance(c);
}

/* FMI 3.0 */

static void log3(void *env, fmi2Status status, const char *category, const char *message) {
    (void)env, (void)status, (void)category, (void)message;
    messages++;
}

/* The intermediate-update callback: reads M12 from inside it, and asks for an early return
 * at every other update. Its environment is the instance's slot. */
static unsigned long updates, early_returns;

static void update3(void *env, double time, bool set_requested, bool get_allowed,
                    bool step_finished, bool can_return_early, bool *early_return_requested,
                    double *early_return_time) {
    fmi2ValueReference m12 = FIRST_REAL_OUTPUT;
    double value;
    (void)set_requested, (void)step_finished;
    if (get_allowed) EXPECT(fmi3.GetFloat64(*(fmi3Instance *)env, &m12, 1, &value, 1), OK);
    if (can_return_early && updates++ % 2 == 0) {
        *early_return_requested = true;
        *early_return_time = time;
    }
}

/* Event Mode at an event: an input set at the event, the discrete states updated. */
static void handle_event(fmi3Instance c, double tau) {
    bool b[5];
    double next;
    fmi2ValueReference ref = TAU_EXT;
    EXPECT(fmi3.EnterEventMode(c), OK);
    EXPECT(fmi3.SetFloat64(c, &ref, 1, &tau, 1), OK);
    EXPECT(fmi3.UpdateDiscreteStates(c, &b[0], &b[1], &b[2], &b[3], &b[4], &next), OK);
    EXPECT(fmi3.EnterStepMode(c), OK);
}

/* Steps n times by h from *t (going on from every early return, through Event Mode where it
 * is asked for), reading every Real output and the modes after each return. */
static void steps3(fmi3Instance c, double *t, int n, double h) {
    fmi2ValueReference reals[REAL_OUTPUTS], modes[2] = {MODE_2, MODE_2 + 1};
    double values[REAL_OUTPUTS];
    int mode[2];
    for (int i = 0; i < REAL_OUTPUTS; i++) reals[i] = FIRST_REAL_OUTPUT + i;
    for (int k = 0; k < n; k++) {
        double end = *t + h;
        bool event, terminate, early = true;
        while (early) {
            EXPECT(fmi3.DoStep(c, *t, end - *t, true, &event, &terminate, &early, t), OK);
            EXPECT(fmi3.GetFloat64(c, reals, REAL_OUTPUTS, values, REAL_OUTPUTS), OK);
            EXPECT(fmi3.GetInt32(c, modes, 2, mode, 2), OK);
            if (event) handle_event(c, 100.0 * k);
            early_returns += early;
        }
    }
}

/* Initialization on a slippery rail (the wheels slip at once), then Step Mode. */
static void start3(fmi3Instance c, bool event_mode, double r3) {
    fmi2ValueReference r3_ref = R3, f0_ref = F0_2;
    double f0 = 0.01;
    bool b[5];
    double next;
    EXPECT(fmi3.EnterInitializationMode(c, true, 1e-6, 0.0, true, 100.0), OK);
    EXPECT(fmi3.SetFloat64(c, &r3_ref, 1, &r3, 1), OK);
    EXPECT(fmi3.SetFloat64(c, &f0_ref, 1, &f0, 1), OK);
    EXPECT(fmi3.ExitInitializationMode(c), OK);
    if (event_mode) {
        EXPECT(fmi3.UpdateDiscreteStates(c, &b[0], &b[1], &b[2], &b[3], &b[4], &next), OK);
        EXPECT(fmi3.EnterStepMode(c), OK);
    }
}

static void cycle3(int i) {
    bool event_mode = i % 2 == 1, callback = i % 4 < 2;
    static fmi3Instance slot;
    fmi3Instance c = fmi3.InstantiateCoSimulation("memcheck3", token, "", false, i % 3 == 0,
                                                  event_mode, true, NULL, 0, &slot, log3,
                                                  callback ? update3 : NULL);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation failed\n");
        exit(1);
    }
    slot = c;
    double t = 0.0, r3 = 0.5011 + 1e-5 * (i % 7), bad = 0.0 / 0.0;
    fmi2ValueReference j1 = J1, p2 = P2, tau = TAU_EXT;
    start3(c, event_mode, r3);
    steps3(c, &t, 4, 0.05);

    fmi3FMUState state = NULL, copy = NULL;
    size_t size = 0;
    EXPECT(fmi3.GetFMUState(c, &state), OK);
    EXPECT(fmi3.GetFMUState(c, &state), OK); /* in place */
    EXPECT(fmi3.SerializedFMUStateSize(c, state, &size), OK);
    unsigned char *blob = malloc(size);
    EXPECT(fmi3.SerializeFMUState(c, state, blob, size), OK);
    EXPECT(fmi3.DeserializeFMUState(c, blob, size, &copy), OK);
    EXPECT(fmi3.DeserializeFMUState(c, blob, size / 2, &copy), ERROR);
    free(blob);
    double saved = t;
    steps3(c, &t, 2, 0.05);
    EXPECT(fmi3.SetFMUState(c, copy), OK);
    t = saved;
    steps3(c, &t, 2, 0.05);
    EXPECT(fmi3.FreeFMUState(c, &state), OK);
    EXPECT(fmi3.FreeFMUState(c, &copy), OK);

    bool b[3];
    EXPECT(fmi3.SetFloat64(c, &p2, 1, &bad, 1), ERROR);
    EXPECT(fmi3.SetFloat64(c, &j1, 1, &r3, 1), ERROR); /* a parameter after initialization */
    EXPECT(fmi3.DoStep(c, t + 1.0, 0.1, true, &b[0], &b[1], &b[2], &saved), ERROR);
    if (!event_mode) EXPECT(fmi3.EnterEventMode(c), ERROR);

    if (i % 10 == 0) {
        double huge = 1e300;
        EXPECT(fmi3.Reset(c), OK);
        EXPECT(fmi3.EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), OK);
        EXPECT(fmi3.SetFloat64(c, &tau, 1, &huge, 1), OK);
        EXPECT(fmi3.ExitInitializationMode(c), OK);
        if (event_mode) {
            bool u[5];
            double next;
            EXPECT(fmi3.UpdateDiscreteStates(c, &u[0], &u[1], &u[2], &u[3], &u[4], &next), OK);
            EXPECT(fmi3.EnterStepMode(c), OK);
        }
        EXPECT(fmi3.DoStep(c, 0.0, 1.0, true, &b[0], &b[1], &b[2], &saved), DISCARD);
    }
    EXPECT(fmi3.Reset(c), OK);
    start3(c, event_mode, r3);
    t = 0.0;
    steps3(c, &t, 2, 0.05);
    EXPECT(fmi3.Terminate(c), OK);
    fmi3.FreeInstance(c);
}

/* FMI 2.0 model exchange */

static void event_iteration(fmi2Component c) {
    fmi2EventInfo info;
    int k = 0;
    do {
        EXPECT(fmi.NewDiscreteStates(c, &info), OK);
    } while (info.newDiscreteStatesNeeded && ++k < 100);
}

static void cycle_me(int i) {
    fmi2Component c = fmi.Instantiate("memcheck me", 0, guid, "", &callbacks, 0, i % 2);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate (model exchange) failed\n");
        exit(1);
    }
    fmi2ValueReference f0_ref = F0_2, der = DER_W2, e2 = E2;
    double f0 = 0.01, x[NX], dx[NX], z[NZ], before[NZ], n[NX], t = 0.0, seed = 1.0, dv, bad = 0.0 / 0.0;
    int enter, terminate;
    EXPECT(fmi.GetNominalsOfContinuousStates(c, n, NX), OK);
    EXPECT(fmi.SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
    EXPECT(fmi.EnterInitializationMode(c), OK);
    EXPECT(fmi.SetReal(c, &f0_ref, 1, &f0), OK);
    EXPECT(fmi.ExitInitializationMode(c), OK);
    event_iteration(c);
    EXPECT(fmi.EnterContinuousTimeMode(c), OK);
    EXPECT(fmi.GetContinuousStates(c, x, NX), OK);
    EXPECT(fmi.GetEventIndicators(c, before, NZ), OK);
    for (int k = 0; k < 60 + i % 5; k++) {
        EXPECT(fmi.GetDerivatives(c, dx, NX), OK);
        for (int j = 0; j < NX; j++) x[j] += 1e-3 * dx[j];
        t += 1e-3;
        EXPECT(fmi.SetTime(c, t), OK);
        EXPECT(fmi.SetContinuousStates(c, x, NX), OK);
        EXPECT(fmi.GetEventIndicators(c, z, NZ), OK);
        EXPECT(fmi.CompletedIntegratorStep(c, 1, &enter, &terminate), OK);
        int crossed = 0;
        for (int j = 0; j < NZ; j++) crossed |= (before[j] > 0) != (z[j] > 0);
        if (crossed || k == 30) {
            EXPECT(fmi.EnterEventMode(c), OK);
            event_iteration(c);
            EXPECT(fmi.EnterContinuousTimeMode(c), OK);
            EXPECT(fmi.GetContinuousStates(c, x, NX), OK);
            EXPECT(fmi.GetEventIndicators(c, z, NZ), OK);
        }
        memcpy(before, z, sizeof z);
    }
    EXPECT(fmi.GetNominalsOfContinuousStates(c, n, NX), OK);
    EXPECT(fmi.GetDirectionalDerivative(c, &der, 1, &e2, 1, &seed, &dv), OK);

    fmi2FMUstate state = NULL, copy = NULL;
    size_t size = 0;
    EXPECT(fmi.GetFMUstate(c, &state), OK);
    EXPECT(fmi.SerializedFMUstateSize(c, state, &size), OK);
    char *blob = malloc(size);
    EXPECT(fmi.SerializeFMUstate(c, state, blob, size), OK);
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size, &copy), OK);
    free(blob);
    EXPECT(fmi.SetFMUstate(c, copy), OK);
    EXPECT(fmi.GetDerivatives(c, dx, NX), OK);
    EXPECT(fmi.FreeFMUstate(c, &state), OK);
    EXPECT(fmi.FreeFMUstate(c, &copy), OK);

    x[3] = bad;
    EXPECT(fmi.SetContinuousStates(c, x, NX), ERROR);
    EXPECT(fmi.GetDerivatives(c, dx, NX - 1), ERROR);
    EXPECT(fmi.DoStep(c, t, 0.1, 1), ERROR);
    EXPECT(fmi.GetDirectionalDerivative(c, &e2, 1, &e2, 1, &seed, &dv), ERROR);
    EXPECT(fmi.Terminate(c), OK);
    fmi.FreeInstance(c);
}

/* FMI 3.0 model exchange */

static void event_iteration3(fmi3Instance c) {
    bool b[5];
    double next;
    int k = 0;
    do {
        EXPECT(fmi3.UpdateDiscreteStates(c, &b[0], &b[1], &b[2], &b[3], &b[4], &next), OK);
    } while (b[0] && ++k < 100);
}

static void cycle_me3(int i) {
    fmi3Instance c = fmi3.InstantiateModelExchange("memcheck me3", token, "", false, i % 3 == 0,
                                                   NULL, log3);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateModelExchange failed\n");
        exit(1);
    }
    fmi2ValueReference f0_ref = F0_2, der = DER_W2, e2 = E2;
    double f0 = 0.01, x[NX], dx[NX], z[NZ], before[NZ], n[NX], t = 0.0, seed = 1.0, dv, bad = 0.0 / 0.0;
    bool enter, terminate;
    EXPECT(fmi3.GetNominalsOfContinuousStates(c, n, NX), OK);
    EXPECT(fmi3.EnterInitializationMode(c, true, 1e-6, 0.0, false, 0.0), OK);
    EXPECT(fmi3.SetFloat64(c, &f0_ref, 1, &f0, 1), OK);
    EXPECT(fmi3.ExitInitializationMode(c), OK);
    event_iteration3(c);
    EXPECT(fmi3.EnterContinuousTimeMode(c), OK);
    EXPECT(fmi3.GetContinuousStates(c, x, NX), OK);
    EXPECT(fmi3.GetEventIndicators(c, before, NZ), OK);
    for (int k = 0; k < 60 + i % 5; k++) {
        EXPECT(fmi3.GetContinuousStateDerivatives(c, dx, NX), OK);
        for (int j = 0; j < NX; j++) x[j] += 1e-3 * dx[j];
        t += 1e-3;
        EXPECT(fmi3.SetTime(c, t), OK);
        EXPECT(fmi3.SetContinuousStates(c, x, NX), OK);
        EXPECT(fmi3.GetEventIndicators(c, z, NZ), OK);
        EXPECT(fmi3.CompletedIntegratorStep(c, true, &enter, &terminate), OK);
        int crossed = 0;
        for (int j = 0; j < NZ; j++) crossed |= (before[j] > 0) != (z[j] > 0);
        if (crossed || k == 30) {
            EXPECT(fmi3.EnterEventMode(c), OK);
            event_iteration3(c);
            EXPECT(fmi3.EnterContinuousTimeMode(c), OK);
            EXPECT(fmi3.GetContinuousStates(c, x, NX), OK);
            EXPECT(fmi3.GetEventIndicators(c, z, NZ), OK);
        }
        memcpy(before, z, sizeof z);
    }
    EXPECT(fmi3.GetNominalsOfContinuousStates(c, n, NX), OK);
    EXPECT(fmi3.GetDirectionalDerivative(c, &der, 1, &e2, 1, &seed, 1, &dv, 1), OK);

    fmi3FMUState state = NULL, copy = NULL;
    size_t size = 0;
    EXPECT(fmi3.GetFMUState(c, &state), OK);
    EXPECT(fmi3.SerializedFMUStateSize(c, state, &size), OK);
    unsigned char *blob = malloc(size);
    EXPECT(fmi3.SerializeFMUState(c, state, blob, size), OK);
    EXPECT(fmi3.DeserializeFMUState(c, blob, size, &copy), OK);
    free(blob);
    EXPECT(fmi3.SetFMUState(c, copy), OK);
    EXPECT(fmi3.GetContinuousStateDerivatives(c, dx, NX), OK);
    EXPECT(fmi3.FreeFMUState(c, &state), OK);
    EXPECT(fmi3.FreeFMUState(c, &copy), OK);

    x[3] = bad;
    EXPECT(fmi3.SetContinuousStates(c, x, NX), ERROR);
    EXPECT(fmi3.GetContinuousStateDerivatives(c, dx, NX - 1), ERROR);
    EXPECT(fmi3.EnterStepMode(c), ERROR);
    EXPECT(fmi3.GetDirectionalDerivative(c, &e2, 1, &e2, 1, &seed, 1, &dv, 1), ERROR);
    EXPECT(fmi3.Terminate(c), OK);
    fmi3.FreeInstance(c);
}

/* RailVehicle (--vehicle TRACK VRS): the value references come from its model description,
 * VRS = "track,kv,motor.a,REAL_OUTPUT,...". The vehicle with the fast motor (motor.a 40 kN m)
 * runs over TRACK (a drop under one rail) far enough for lift-offs and touch-downs. */

#define MAX_VEHICLE_REALS 128
static const char *vehicle_track;
static fmi2ValueReference vehicle_track_vr, vehicle_kv_vr, vehicle_motor_vr;
static fmi2ValueReference vehicle_reals[MAX_VEHICLE_REALS];
static size_t vehicle_nreals;

static void parse_vehicle_vrs(const char *list) {
    fmi2ValueReference vrs[MAX_VEHICLE_REALS + 3];
    size_t n = 0;
    for (const char *p = list; *p && n < sizeof vrs / sizeof vrs[0]; n++) {
        char *end;
        vrs[n] = (fmi2ValueReference)strtoul(p, &end, 10);
        if (end == p || (*end && *end != ',')) {
            fprintf(stderr, "VRS: not a comma-separated list of value references: %s\n", list);
            exit(2);
        }
        p = *end ? end + 1 : end;
    }
    if (n < 4) {
        fprintf(stderr, "VRS: track, kv, motor.a and at least one Real output\n");
        exit(2);
    }
    vehicle_track_vr = vrs[0], vehicle_kv_vr = vrs[1], vehicle_motor_vr = vrs[2];
    vehicle_nreals = n - 3;
    memcpy(vehicle_reals, vrs + 3, vehicle_nreals * sizeof vrs[0]);
}

static void vehicle_steps(fmi2Component c, double *t, int n, double h) {
    double values[MAX_VEHICLE_REALS];
    for (int k = 0; k < n; k++, *t += h) {
        EXPECT(fmi.DoStep(c, *t, h, 1), OK);
        EXPECT(fmi.GetReal(c, vehicle_reals, vehicle_nreals, values), OK);
    }
}

/* Initialization with `track` and the fast motor; `want` is the status of the exit. */
static void vehicle_start(fmi2Component c, const char *track, fmi2Status want) {
    double fast = 40000.0;
    EXPECT(fmi.SetupExperiment(c, 1, 1e-8, 0.0, 1, 100.0), OK);
    EXPECT(fmi.EnterInitializationMode(c), OK);
    EXPECT(fmi.SetString(c, &vehicle_track_vr, 1, &track), OK);
    EXPECT(fmi.SetReal(c, &vehicle_motor_vr, 1, &fast), OK);
    EXPECT(fmi.ExitInitializationMode(c), want);
}

static void cycle_vehicle(int i) {
    fmi2Component c = fmi.Instantiate("memcheck vehicle", 1, guid, "", &callbacks, 0, i % 2);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        exit(1);
    }
    double t = 0.0, negative = -1.0;
    const char *missing = "/nonexistent/track.csv";
    vehicle_start(c, vehicle_track, OK);
    vehicle_steps(c, &t, 12, 0.1); /* through the drop's lift-offs and touch-downs */

    state_round_trip(c, &t, 3, 0.1, vehicle_steps);
    EXPECT(fmi.SetString(c, &vehicle_track_vr, 1, &missing), ERROR); /* after initialization */

    EXPECT(fmi.Reset(c), OK);
    vehicle_start(c, missing, ERROR); /* the track file is read, and refused, here */
    EXPECT(fmi.Reset(c), OK);
    EXPECT(fmi.EnterInitializationMode(c), OK);
    /* kv < 0 is refused where it is set or at the exit of initialization */
    if (fmi.SetReal(c, &vehicle_kv_vr, 1, &negative) == OK)
        EXPECT(fmi.ExitInitializationMode(c), ERROR);
    EXPECT(fmi.Reset(c), OK);
    vehicle_start(c, "", OK); /* the perfect track */
    t = 0.0;
    vehicle_steps(c, &t, 2, 0.05);
    EXPECT(fmi.Terminate(c), OK);
    fmi.FreeInstance(c);
}

/* FMI 3.0 co-simulation of RailVehicle with early return at every event. */
static void cycle_vehicle3(int i) {
    fmi3Instance c = fmi3.InstantiateCoSimulation("memcheck vehicle3", token, "", false,
                                                  i % 3 == 0, false, true, NULL, 0, NULL, log3,
                                                  NULL);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation failed\n");
        exit(1);
    }
    double t = 0.0, fast = 40000.0, values[MAX_VEHICLE_REALS];
    EXPECT(fmi3.EnterInitializationMode(c, true, 1e-8, 0.0, true, 100.0), OK);
    EXPECT(fmi3.SetString(c, &vehicle_track_vr, 1, &vehicle_track, 1), OK);
    EXPECT(fmi3.SetFloat64(c, &vehicle_motor_vr, 1, &fast, 1), OK);
    EXPECT(fmi3.ExitInitializationMode(c), OK);
    while (t < 1.4) {
        bool event, terminate, early;
        EXPECT(fmi3.DoStep(c, t, 0.1, true, &event, &terminate, &early, &t), OK);
        EXPECT(fmi3.GetFloat64(c, vehicle_reals, vehicle_nreals, values, vehicle_nreals), OK);
        early_returns += early;
    }
    fmi3FMUState state = NULL;
    EXPECT(fmi3.GetFMUState(c, &state), OK);
    EXPECT(fmi3.SetFMUState(c, state), OK);
    EXPECT(fmi3.FreeFMUState(c, &state), OK);
    EXPECT(fmi3.Terminate(c), OK);
    fmi3.FreeInstance(c);
}

static long resident_kb(void) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &pages, &resident) != 2) {
        fprintf(stderr, "cannot read /proc/self/statm\n");
        exit(1);
    }
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* One cycle of every version and interface the run covers. */
static void run_cycle(bool vehicle, int i) {
    if (vehicle) {
        cycle_vehicle(i), cycle_vehicle3(i);
    } else {
        cycle(i), cycle3(i), cycle_me(i), cycle_me3(i);
    }
}

int main(int argc, char **argv) {
    bool vehicle = argc > 1 && strcmp(argv[1], "--vehicle") == 0;
    if (vehicle) {
        if (argc < 4) argc = 0;
        else {
            vehicle_track = argv[2];
            parse_vehicle_vrs(argv[3]);
            argc -= 3, argv += 3;
        }
    }
    if (argc != 5 && argc != 6) {
        fprintf(stderr, "usage: %s [--vehicle TRACK VRS] FMU.so GUID TOKEN CYCLES "
                "[MAX_RSS_GROWTH_KB]\n", argv[0]);
        return 2;
    }
    void *so = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!so) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    struct { const char *name; void **slot; } symbols[] = {
#define SYMBOL(f) {"fmi2" #f, (void **)&fmi.f}
        SYMBOL(Instantiate), SYMBOL(FreeInstance), SYMBOL(SetupExperiment),
        SYMBOL(EnterInitializationMode), SYMBOL(ExitInitializationMode), SYMBOL(Terminate),
        SYMBOL(Reset), SYMBOL(SetReal), SYMBOL(GetReal), SYMBOL(GetInteger),
        SYMBOL(SetRealInputDerivatives), SYMBOL(DoStep), SYMBOL(GetRealStatus),
        SYMBOL(GetFMUstate), SYMBOL(SetFMUstate), SYMBOL(FreeFMUstate),
        SYMBOL(SerializedFMUstateSize), SYMBOL(SerializeFMUstate), SYMBOL(DeSerializeFMUstate),
        SYMBOL(EnterEventMode), SYMBOL(NewDiscreteStates), SYMBOL(EnterContinuousTimeMode),
        SYMBOL(CompletedIntegratorStep), SYMBOL(SetTime), SYMBOL(SetContinuousStates),
        SYMBOL(GetDerivatives), SYMBOL(GetEventIndicators), SYMBOL(GetContinuousStates),
        SYMBOL(GetNominalsOfContinuousStates), SYMBOL(GetDirectionalDerivative),
        SYMBOL(SetString),
    };
    struct { const char *name; void **slot; } symbols3[] = {
#define SYMBOL3(f) {"fmi3" #f, (void **)&fmi3.f}
        SYMBOL3(InstantiateCoSimulation), SYMBOL3(FreeInstance),
        SYMBOL3(EnterInitializationMode), SYMBOL3(ExitInitializationMode),
        SYMBOL3(EnterEventMode), SYMBOL3(UpdateDiscreteStates), SYMBOL3(EnterStepMode),
        SYMBOL3(DoStep), SYMBOL3(Terminate), SYMBOL3(Reset), SYMBOL3(SetFloat64),
        SYMBOL3(GetFloat64), SYMBOL3(GetInt32), SYMBOL3(GetFMUState), SYMBOL3(SetFMUState),
        SYMBOL3(FreeFMUState), SYMBOL3(SerializedFMUStateSize), SYMBOL3(SerializeFMUState),
        SYMBOL3(DeserializeFMUState), SYMBOL3(InstantiateModelExchange),
        SYMBOL3(EnterContinuousTimeMode), SYMBOL3(CompletedIntegratorStep), SYMBOL3(SetTime),
        SYMBOL3(SetContinuousStates), SYMBOL3(GetContinuousStateDerivatives),
        SYMBOL3(GetEventIndicators), SYMBOL3(GetContinuousStates),
        SYMBOL3(GetNominalsOfContinuousStates), SYMBOL3(GetDirectionalDerivative),
        SYMBOL3(SetString),
    };
    for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++) {
        if (!(*symbols[i].slot = dlsym(so, symbols[i].name))) {
            fprintf(stderr, "dlsym %s: %s\n", symbols[i].name, dlerror());
            return 1;
        }
    }
    for (size_t i = 0; i < sizeof symbols3 / sizeof symbols3[0]; i++) {
        if (!(*symbols3[i].slot = dlsym(so, symbols3[i].name))) {
            fprintf(stderr, "dlsym %s: %s\n", symbols3[i].name, dlerror());
            return 1;
        }
    }
    guid = argv[2];
    token = argv[3];
    int cycles = atoi(argv[4]);
    long before = 0;
    if (argc == 6) {
        int warm_up = cycles / 10 > 100 ? cycles / 10 : 100;
        for (int i = 0; i < warm_up; i++) run_cycle(vehicle, i);
        before = resident_kb();
    }
    for (int i = 0; i < cycles; i++) run_cycle(vehicle, i);
    printf("%d cycles of each version and interface, %lu messages logged, %lu intermediate "
           "updates, %lu early returns\n", cycles, messages, updates, early_returns);
    if (!early_returns || (!vehicle && !updates)) {
        fprintf(stderr, "the FMI 3.0 cycles met no event\n");
        return 1;
    }
    if (argc == 6) {
        long after = resident_kb(), limit = atol(argv[5]);
        printf("resident set: %ld kB after the warm-up, %ld kB after %d cycles (growth %ld kB, "
               "limit %ld kB)\n", before, after, cycles, after - before, limit);
        if (after - before > limit) return 1;
    }
    return 0;
}
