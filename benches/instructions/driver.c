/* A minimal FMI 2.0 master whose calls valgrind's callgrind counts instructions of
 * (compare.sh): instruction counts do not depend on the machine's load, so two builds can be
 * compared on a busy machine, where criterion's times cannot.
 *
 *   driver RailDrive.so GUID WHAT N VR,VR,...
 *
 * dlopen()s the binary, instantiates and initializes it (default experiment, stop 60 s) and
 * runs WHAT N times: `loop` (fmi2DoStep by 1 ms + fmi2GetReal of the value references VR),
 * or, after 30 s of such steps, `get` (fmi2GetFMUstate into one state), `set`
 * (fmi2SetFMUstate), `serialize` (fmi2SerializeFMUstate), `deserialize`
 * (fmi2DeSerializeFMUstate + fmi2FreeFMUstate). Any failing call exits with status 1. Run
 * natively, the time per call of WHAT goes to stderr (the figures "through the .so" in
 * BENCHMARKS.md: best of several runs). With TRACK and TRACK_VR set in the environment, the
 * string parameter of value reference TRACK_VR is set to TRACK first (RailVehicle's track
 * file: `TRACK=validation/tracks/dip_left.csv TRACK_VR=30`). */

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef struct {
    void *logger, *allocateMemory, *freeMemory, *stepFinished, *componentEnvironment;
} fmi2CallbackFunctions;

static void *lib;

static void *function(const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "%s is not exported\n", name);
        exit(1);
    }
    return f;
}

#define CHECK(call)                                                                          \
    do {                                                                                     \
        if ((call) != 0) {                                                                   \
            fprintf(stderr, "%s failed\n", #call);                                           \
            exit(1);                                                                         \
        }                                                                                    \
    } while (0)

static double seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: %s BINARY GUID loop|get|set|serialize|deserialize N VRS\n",
                argv[0]);
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    const char *what = argv[3];
    long n = atol(argv[4]);
    fmi2ValueReference vrs[64];
    size_t nvr = 0;
    for (char *v = strtok(argv[5], ","); v && nvr < 64; v = strtok(NULL, ","))
        vrs[nvr++] = (fmi2ValueReference)atoi(v);

    fmi2Component (*instantiate)(const char *, int, const char *, const char *,
                                 const fmi2CallbackFunctions *, int, int) =
        function("fmi2Instantiate");
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double) =
        function("fmi2SetupExperiment");
    fmi2Status (*enter)(fmi2Component) = function("fmi2EnterInitializationMode");
    fmi2Status (*exit_init)(fmi2Component) = function("fmi2ExitInitializationMode");
    fmi2Status (*step)(fmi2Component, double, double, int) = function("fmi2DoStep");
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, double *) =
        function("fmi2GetReal");
    fmi2Status (*get_state)(fmi2Component, fmi2FMUstate *) = function("fmi2GetFMUstate");
    fmi2Status (*set_state)(fmi2Component, fmi2FMUstate) = function("fmi2SetFMUstate");
    fmi2Status (*free_state)(fmi2Component, fmi2FMUstate *) = function("fmi2FreeFMUstate");
    fmi2Status (*size_of)(fmi2Component, fmi2FMUstate, size_t *) =
        function("fmi2SerializedFMUstateSize");
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, char *, size_t) =
        function("fmi2SerializeFMUstate");
    fmi2Status (*deserialize)(fmi2Component, const char *, size_t, fmi2FMUstate *) =
        function("fmi2DeSerializeFMUstate");
    void (*free_instance)(fmi2Component) = function("fmi2FreeInstance");

    const fmi2CallbackFunctions callbacks = {0};
    fmi2Component c = instantiate("instructions", 1, argv[2], "", &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed (is the GUID the binary's?)\n");
        return 1;
    }
    if (getenv("TRACK") && getenv("TRACK_VR")) {
        fmi2Status (*set_string)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const char **) = function("fmi2SetString");
        fmi2ValueReference vr = (fmi2ValueReference)atoi(getenv("TRACK_VR"));
        const char *path = getenv("TRACK");
        CHECK(set_string(c, &vr, 1, &path));
    }
    CHECK(setup(c, 0, 0.0, 0.0, 1, 60.0));
    CHECK(enter(c));
    CHECK(exit_init(c));
    double out[64], sum = 0.0, start = seconds();
    int loop = strcmp(what, "loop") == 0;
    long steps = loop ? n : 30000;
    for (long k = 0; k < steps; k++) {
        CHECK(step(c, k * 1e-3, 1e-3, 1));
        CHECK(get_real(c, vrs, nvr, out));
        sum += out[0];
    }
    fmi2FMUstate state = NULL;
    CHECK(get_state(c, &state));
    size_t size = 0;
    CHECK(size_of(c, state, &size));
    char *blob = malloc(size);
    CHECK(serialize(c, state, blob, size));
    if (!loop) start = seconds();
    for (long k = 0; !loop && k < n; k++) {
        if (strcmp(what, "get") == 0) {
            CHECK(get_state(c, &state));
        } else if (strcmp(what, "set") == 0) {
            CHECK(set_state(c, state));
        } else if (strcmp(what, "serialize") == 0) {
            CHECK(serialize(c, state, blob, size));
        } else if (strcmp(what, "deserialize") == 0) {
            fmi2FMUstate copy = NULL;
            CHECK(deserialize(c, blob, size, &copy));
            CHECK(free_state(c, &copy));
        } else {
            fprintf(stderr, "unknown WHAT %s\n", what);
            return 2;
        }
    }
    fprintf(stderr, "%s: %.1f ns per call\n", what, (seconds() - start) / n * 1e9);
    free(blob);
    CHECK(free_state(c, &state));
    free_instance(c);
    printf("%.17g\n", sum);
    return 0;
}
