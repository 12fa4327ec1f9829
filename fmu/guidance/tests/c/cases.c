/* The platform importer: a C program on the official FMI 2.0 headers (third_party/fmi2-headers/)
   that loads RocketGuidance's binary from an extracted FMU, with dlopen on
   Linux and LoadLibrary on Windows, and runs what the platform tests compare
   between binaries (fmu-test/test_platforms.py):

     cases LIB GUID RESOURCE_URI run OUTDIR [AERO_TABLE]
         the paper's three cases (T0 = 23, 50, 100 kN), 25 s at H = 1 ms, every
         communication point written to OUTDIR/T<T0>.csv (t, alpha, beta, V, x,
         q, %.17g); for 50 kN the state at 12.5 s is kept, serialized to
         OUTDIR/T50000.state, and restored in-process after the run: the replay
         must end on the same bits. AERO_TABLE, if given, is set as aeroTable.
     cases LIB GUID RESOURCE_URI resume STATE_FILE
         a fresh process: a new instance restores the serialized state and flies
         12.5 s to 25 s; prints the end point as the run's last CSV line.
     cases LIB GUID RESOURCE_URI misuse
         bad call sequences and a bad table on two instances beside a clean
         one; each refused call must answer fmi2Error, and each instance must
         then fly 1 s to the clean one's bits.
     cases LIB GUID RESOURCE_URI system PLANT_LIB PLANT_GUID PLANT_URI OUT_CSV
         the system: RocketGuidance and RocketPlant (loaded from its own
         binary) at 50 kN, coupled as a Jacobi master couples them (the
         plant's beta held at the guidance's beta_hold over each 1-ms step),
         25 s; every point's t, deviation, alpha, V of the plant to OUT_CSV.

   Exit status 0 when every check held, 1 on a failed check (with a FAIL line),
   2 when the library cannot be loaded. */
#define __USE_MINGW_ANSI_STDIO 1 /* mingw: a printf that rounds %.17g correctly */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

#include "library.h"

#include "logger.h"

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* The functions used here, through the standard's function types. */
static fmi2InstantiateTYPE *Instantiate;
static fmi2FreeInstanceTYPE *FreeInstance;
static fmi2SetupExperimentTYPE *SetupExperiment;
static fmi2EnterInitializationModeTYPE *EnterInitializationMode;
static fmi2ExitInitializationModeTYPE *ExitInitializationMode;
static fmi2ResetTYPE *Reset;
static fmi2GetRealTYPE *GetReal;
static fmi2SetRealTYPE *SetReal;
static fmi2SetStringTYPE *SetString;
static fmi2GetFMUstateTYPE *GetFMUstate;
static fmi2SetFMUstateTYPE *SetFMUstate;
static fmi2FreeFMUstateTYPE *FreeFMUstate;
static fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
static fmi2SerializeFMUstateTYPE *SerializeFMUstate;
static fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
static fmi2DoStepTYPE *DoStep;

/* Looks up fmi2<name> in h into target (a function pointer), or fails. */
#define LOAD_PTR(target, name)                                    \
    do {                                                          \
        void *p_ = lib_symbol(h, "fmi2" #name);                   \
        if (!p_) {                                                \
            printf("missing fmi2%s\n", #name);                    \
            return 0;                                             \
        }                                                         \
        memcpy(&(target), &p_, sizeof p_);                        \
    } while (0)
#define LOAD(f) LOAD_PTR(f, f)

/* The plant's functions (the second library of the system mode). */
static struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2DoStepTYPE *DoStep;
} plant;

#define LOAD_INTO(s, f) LOAD_PTR(s.f, f)

static int load_plant(library h) {
    LOAD_INTO(plant, Instantiate); LOAD_INTO(plant, FreeInstance); LOAD_INTO(plant, SetupExperiment);
    LOAD_INTO(plant, EnterInitializationMode); LOAD_INTO(plant, ExitInitializationMode);
    LOAD_INTO(plant, GetReal); LOAD_INTO(plant, SetReal); LOAD_INTO(plant, DoStep);
    return 1;
}

static int load(library h) {
    LOAD(Instantiate); LOAD(FreeInstance); LOAD(SetupExperiment); LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode); LOAD(Reset); LOAD(GetReal); LOAD(SetReal); LOAD(SetString);
    LOAD(GetFMUstate); LOAD(SetFMUstate); LOAD(FreeFMUstate); LOAD(SerializedFMUstateSize);
    LOAD(SerializeFMUstate); LOAD(DeSerializeFMUstate); LOAD(DoStep);
    return 1;
}

#define CHECK(call, want)                                                                         \
    do {                                                                                          \
        fmi2Status s_ = (call);                                                                   \
        if (s_ != (want)) {                                                                       \
            printf("FAIL line %d: %s returned %d, expected %d\n", __LINE__, #call, (int)s_, (int)(want)); \
            exit(1);                                                                              \
        }                                                                                         \
    } while (0)

static const char *guid, *resources;
static const fmi2ValueReference T0_VR = 7, AERO_VR = 201;
enum { N_OUT = 5 };
static const fmi2ValueReference OUTPUTS[N_OUT] = {30, 31, 32, 33, 36}; /* alpha beta V x q */
static const double H = 1e-3, STOP = 25.0;
static const int STEPS = 25000, HALF = 12500;

static fmi2Component instantiate(const char *name) {
    fmi2Component c = Instantiate(name, fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c) {
        printf("FAIL fmi2Instantiate %s\n", name);
        exit(1);
    }
    return c;
}

static void start(fmi2Component c, double thrust, const char *aero) {
    CHECK(SetReal(c, &T0_VR, 1, &thrust), fmi2OK);
    if (aero) CHECK(SetString(c, &AERO_VR, 1, &aero), fmi2OK);
    CHECK(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, STOP), fmi2OK);
    CHECK(EnterInitializationMode(c), fmi2OK);
    CHECK(ExitInitializationMode(c), fmi2OK);
}

static void row(FILE *f, double t, const double *v) {
    fprintf(f, "%.17g", t);
    for (int i = 0; i < N_OUT; i++) fprintf(f, ",%.17g", v[i]);
    fprintf(f, "\n");
}

/* Steps k = from .. to-1 from t = k H; the outputs at the end into v. */
static void fly(fmi2Component c, int from, int to, FILE *f, double *v) {
    for (int k = from; k < to; k++) {
        CHECK(DoStep(c, k * H, H, fmi2True), fmi2OK);
        CHECK(GetReal(c, OUTPUTS, N_OUT, v), fmi2OK);
        if (f) row(f, (k + 1) * H, v);
    }
}

static int run(const char *outdir, const char *aero) {
    const double thrusts[3] = {23000.0, 50000.0, 100000.0};
    char path[4096];
    for (int i = 0; i < 3; i++) {
        fmi2Component c = instantiate("case");
        start(c, thrusts[i], aero);
        snprintf(path, sizeof path, "%s/T%.0f.csv", outdir, thrusts[i]);
        FILE *f = fopen(path, "wb");
        if (!f) { printf("FAIL cannot write %s\n", path); return 1; }
        fprintf(f, "t,alpha,beta,V,x,q\n");
        double v[N_OUT], w[N_OUT];
        CHECK(GetReal(c, OUTPUTS, N_OUT, v), fmi2OK);
        row(f, 0.0, v);
        int snapshot = thrusts[i] == 50000.0;
        fmi2FMUstate s = NULL;
        fly(c, 0, HALF, f, v);
        if (snapshot) {
            CHECK(GetFMUstate(c, &s), fmi2OK);
            size_t size = 0;
            CHECK(SerializedFMUstateSize(c, s, &size), fmi2OK);
            fmi2Byte *bytes = malloc(size);
            CHECK(SerializeFMUstate(c, s, bytes, size), fmi2OK);
            snprintf(path, sizeof path, "%s/T50000.state", outdir);
            FILE *sf = fopen(path, "wb");
            if (!sf || fwrite(bytes, 1, size, sf) != size || fclose(sf)) { printf("FAIL cannot write %s\n", path); return 1; }
            free(bytes);
        }
        fly(c, HALF, STEPS, f, v);
        fclose(f);
        if (snapshot) {
            CHECK(SetFMUstate(c, s), fmi2OK);
            fly(c, HALF, STEPS, NULL, w);
            if (memcmp(v, w, sizeof v)) { printf("FAIL the replay from the saved state ends elsewhere\n"); return 1; }
            CHECK(FreeFMUstate(c, &s), fmi2OK);
        }
        FreeInstance(c);
        printf("T0=%.0f alpha=%.17g beta=%.17g V=%.17g x=%.17g q=%.17g\n", thrusts[i], v[0], v[1], v[2], v[3], v[4]);
    }
    return 0;
}

static int resume(const char *state_file) {
    FILE *sf = fopen(state_file, "rb");
    if (!sf) { printf("FAIL cannot read %s\n", state_file); return 1; }
    static fmi2Byte bytes[1 << 22];
    size_t size = fread(bytes, 1, sizeof bytes, sf);
    fclose(sf);
    if (size == 0 || size == sizeof bytes) { printf("FAIL %s is empty or too large\n", state_file); return 1; }
    /* A fresh instance at the default thrust: the state carries the case. */
    fmi2Component c = instantiate("resumed");
    CHECK(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, STOP), fmi2OK);
    CHECK(EnterInitializationMode(c), fmi2OK);
    CHECK(ExitInitializationMode(c), fmi2OK);
    fmi2FMUstate s = NULL;
    CHECK(DeSerializeFMUstate(c, bytes, size, &s), fmi2OK);
    CHECK(SetFMUstate(c, s), fmi2OK);
    double v[N_OUT];
    fly(c, HALF, STEPS, NULL, v);
    CHECK(FreeFMUstate(c, &s), fmi2OK);
    FreeInstance(c);
    row(stdout, STEPS * H, v);
    return 0;
}

static int misuse(void) {
    const double thrust = 50000.0, wrong = 1.0;
    double ref[N_OUT], v[N_OUT];
    /* The clean instance, first alone. */
    fmi2Component r = instantiate("clean");
    start(r, thrust, NULL);
    fly(r, 0, 1000, NULL, ref);
    CHECK(Reset(r), fmi2OK);

    /* A: refused calls at every stage; each changes nothing. */
    fmi2Component a = instantiate("misused");
    CHECK(DoStep(a, 0.0, H, fmi2True), fmi2Error);            /* before initialization */
    CHECK(ExitInitializationMode(a), fmi2Error);              /* not in initialization mode */
    start(a, thrust, NULL);
    CHECK(SetReal(a, &T0_VR, 1, &wrong), fmi2Error);          /* a fixed parameter after initialization */
    const fmi2ValueReference bad = 9999;
    CHECK(GetReal(a, &bad, 1, v), fmi2Error);                 /* no such variable */
    CHECK(DoStep(a, 1.0, H, fmi2True), fmi2Error);            /* not the current time */
    CHECK(DoStep(a, 0.0, -H, fmi2True), fmi2Error);           /* a negative step */
    CHECK(DoStep(NULL, 0.0, H, fmi2True), fmi2Error);         /* no instance */

    /* B: a table that does not exist, then fmi2Reset and a good one. */
    fmi2Component b = instantiate("bad table");
    const char *missing = "no-such-table.csv";
    CHECK(SetString(b, &AERO_VR, 1, &missing), fmi2OK);
    CHECK(SetupExperiment(b, fmi2False, 0.0, 0.0, fmi2True, STOP), fmi2OK);
    CHECK(EnterInitializationMode(b), fmi2OK);
    CHECK(ExitInitializationMode(b), fmi2Error);
    CHECK(DoStep(b, 0.0, H, fmi2True), fmi2Error);            /* in the error state */
    CHECK(Reset(b), fmi2OK);
    start(b, thrust, "aero.csv");

    /* The three fly 1 s interleaved: A and B must land on the clean bits. */
    start(r, thrust, NULL);
    double va[N_OUT], vb[N_OUT];
    for (int k = 0; k < 1000; k++) {
        fly(a, k, k + 1, NULL, va);
        fly(b, k, k + 1, NULL, vb);
        fly(r, k, k + 1, NULL, v);
    }
    if (memcmp(ref, v, sizeof v) || memcmp(ref, va, sizeof v) || memcmp(ref, vb, sizeof v)) {
        printf("FAIL an instance left the clean trajectory after refused calls\n");
        return 1;
    }
    FreeInstance(a);
    FreeInstance(b);
    FreeInstance(r);
    FreeInstance(NULL);
    printf("misuse: every refused call answered fmi2Error; the instances flew on to the clean bits\n");
    return 0;
}

static int system_run(const char *plant_lib, const char *plant_guid, const char *plant_uri, const char *out) {
    library h = lib_open(plant_lib);
    if (!h) { lib_error(); return 2; }
    if (!load_plant(h)) return 2;
    const double thrust = 50000.0;
    const fmi2ValueReference BETA_HOLD = 53, PLANT_BETA = 20, PLANT_OUT[3] = {36, 34, 31}; /* deviation alpha V */
    fmi2Component g = instantiate("guidance");
    start(g, thrust, NULL);
    fmi2Component p = plant.Instantiate("plant", fmi2CoSimulation, plant_guid, plant_uri, &callbacks, fmi2False, fmi2False);
    if (!p) { printf("FAIL fmi2Instantiate plant\n"); return 1; }
    CHECK(plant.SetReal(p, &T0_VR, 1, &thrust), fmi2OK);
    CHECK(plant.SetupExperiment(p, fmi2False, 0.0, 0.0, fmi2True, STOP), fmi2OK);
    CHECK(plant.EnterInitializationMode(p), fmi2OK);
    CHECK(plant.ExitInitializationMode(p), fmi2OK);
    FILE *f = fopen(out, "wb");
    if (!f) { printf("FAIL cannot write %s\n", out); return 1; }
    fprintf(f, "t,deviation,alpha,V\n");
    double beta, w[3];
    for (int k = 0; k < STEPS; k++) {
        CHECK(GetReal(g, &BETA_HOLD, 1, &beta), fmi2OK);
        CHECK(plant.SetReal(p, &PLANT_BETA, 1, &beta), fmi2OK);
        CHECK(DoStep(g, k * H, H, fmi2True), fmi2OK);
        CHECK(plant.DoStep(p, k * H, H, fmi2True), fmi2OK);
        CHECK(plant.GetReal(p, PLANT_OUT, 3, w), fmi2OK);
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", (k + 1) * H, w[0], w[1], w[2]);
    }
    fclose(f);
    FreeInstance(g);
    plant.FreeInstance(p);
    printf("system: deviation at 25 s %.17g m\n", w[0]);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 5) {
        printf("usage: cases LIB GUID RESOURCE_URI run OUTDIR [AERO_TABLE] | resume STATE_FILE | misuse"
               " | system PLANT_LIB PLANT_GUID PLANT_URI OUT_CSV\n");
        return 2;
    }
    library h = lib_open(argv[1]);
    if (!h) { lib_error(); return 2; }
    if (!load(h)) return 2;
    guid = argv[2];
    resources = argv[3];
    if (!strcmp(argv[4], "run") && (argc == 6 || argc == 7)) return run(argv[5], argc == 7 ? argv[6] : NULL);
    if (!strcmp(argv[4], "resume") && argc == 6) return resume(argv[5]);
    if (!strcmp(argv[4], "misuse") && argc == 5) return misuse();
    if (!strcmp(argv[4], "system") && argc == 9) return system_run(argv[5], argv[6], argv[7], argv[8]);
    printf("unknown mode %s\n", argv[4]);
    return 2;
}
