/* The FMU binary's life cycles, for valgrind's memcheck and for the resident-memory check
 * (scripts/test.sh builds and runs it; a C program, so that nothing but the FMU allocates).
 *
 *   memcheck_driver RailDrive.so GUID CYCLES [MAX_RSS_GROWTH_KB]
 *
 * dlopen()s the binary as an importer does and runs CYCLES cycles of: instantiate, set up,
 * set parameters and input ramps, step and read outputs; take an FMU state, serialize,
 * deserialize and restore it, step again; refused calls (their messages are allocated and
 * logged); every tenth cycle a discarded step and its recovery; reset, run again, terminate,
 * free. Any unexpected status fails. With MAX_RSS_GROWTH_KB, a tenth of the cycles (at least
 * 100) warm up first, then the resident set size must not grow by more than that over the
 * CYCLES cycles. The value references are the FMU's (README "Variables"). */

#include <dlfcn.h>
#include <stdarg.h>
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
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, char *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const char *, size_t, fmi2FMUstate *);
} fmi;

/* Value references: parameters J1 = 1, r3 = 11; inputs tau_ext = 15, P2 = 18; the Real
 * outputs M12 .. M_motor are 20 .. 31, mode_2 and mode_3 are 32 and 33. */
enum { J1 = 1, R3 = 11, TAU_EXT = 15, P2 = 18, FIRST_REAL_OUTPUT = 20, REAL_OUTPUTS = 12, MODE_2 = 32 };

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

static const char *guid;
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
    steps(c, &t, 2, 0.05);
    EXPECT(fmi.SetFMUstate(c, copy), OK);
    t -= 0.1;
    steps(c, &t, 2, 0.05);
    EXPECT(fmi.FreeFMUstate(c, &state), OK);
    EXPECT(fmi.FreeFMUstate(c, &copy), OK);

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

int main(int argc, char **argv) {
    if (argc != 4 && argc != 5) {
        fprintf(stderr, "usage: %s RailDrive.so GUID CYCLES [MAX_RSS_GROWTH_KB]\n", argv[0]);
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
    };
    for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++) {
        if (!(*symbols[i].slot = dlsym(so, symbols[i].name))) {
            fprintf(stderr, "dlsym %s: %s\n", symbols[i].name, dlerror());
            return 1;
        }
    }
    guid = argv[2];
    int cycles = atoi(argv[3]);
    long before = 0;
    if (argc == 5) {
        int warm_up = cycles / 10 > 100 ? cycles / 10 : 100;
        for (int i = 0; i < warm_up; i++) cycle(i);
        before = resident_kb();
    }
    for (int i = 0; i < cycles; i++) cycle(i);
    printf("%d cycles, %lu messages logged\n", cycles, messages);
    if (argc == 5) {
        long after = resident_kb(), limit = atol(argv[4]);
        printf("resident set: %ld kB after the warm-up, %ld kB after %d cycles (growth %ld kB, "
               "limit %ld kB)\n", before, after, cycles, after - before, limit);
        if (after - before > limit) return 1;
    }
    return 0;
}
