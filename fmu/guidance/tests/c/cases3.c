/* The FMI 3.0 platform importer: a C program on the official FMI 3.0 headers
   (third_party/fmi3-headers/) that loads RocketGuidance's binary from an extracted FMI 3.0 FMU,
   with dlopen on Linux (x86_64 and, under qemu-user, aarch64) and LoadLibrary
   on Windows, and runs what fmu-test/test_fmi3_platforms.py compares between
   binaries. The modes are cases.c's, through the 3.0 functions:

     cases3 LIB TOKEN RESOURCE_DIR run OUTDIR
         the paper's three cases (T0 = 23, 50, 100 kN), 25 s at H = 1 ms, every
         communication point to OUTDIR/T<T0>.csv (t, alpha, beta, V, x, q,
         %.17g), each fmi3DoStep's out-arguments checked; for 50 kN the state
         at 12.5 s is kept, serialized to OUTDIR/T50000.state and restored
         in-process after the run: the replay must end on the same bits.
     cases3 LIB TOKEN RESOURCE_DIR resume STATE_FILE
         a fresh process restores the serialized state and flies 12.5 s to
         25 s; prints the end point as the run's last CSV line.
     cases3 LIB TOKEN RESOURCE_DIR misuse
         refused calls (each must answer fmi3Error) on two instances beside a
         clean one, which then fly 1 s to the clean one's bits.
     cases3 LIB TOKEN RESOURCE_DIR system PLANT_LIB PLANT_TOKEN PLANT_DIR OUT_CSV
         RocketGuidance and RocketPlant (from its own binary) at 50 kN, the
         plant's beta held at the guidance's beta_hold over each 1-ms step,
         25 s; t, deviation, alpha, V of the plant to OUT_CSV.
     cases3 LIB TOKEN RESOURCE_DIR cycles N [plant]
         N instantiate / configure / set the arrays / initialize / step /
         snapshot / serialize / free cycles, for valgrind (of RocketPlant's
         binary with `plant`: no output derivatives, V read instead of beta).

   Exit status 0 when every check held, 1 on a failed check (with a FAIL line),
   2 when the library cannot be loaded. */
#define __USE_MINGW_ANSI_STDIO 1 /* mingw: a printf that rounds %.17g correctly */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3FunctionTypes.h"

#include "library.h"

static int messages = 0, quiet = 0;
static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    messages++;
    if (!quiet) fprintf(stderr, "[%s %d %s] %s\n", env ? (const char *)env : "?", (int)status, category, message);
}

/* One library's functions, through the standard's function types. */
typedef struct {
    fmi3InstantiateCoSimulationTYPE *InstantiateCoSimulation;
    fmi3InstantiateModelExchangeTYPE *InstantiateModelExchange;
    fmi3FreeInstanceTYPE *FreeInstance;
    fmi3EnterInitializationModeTYPE *EnterInitializationMode;
    fmi3ExitInitializationModeTYPE *ExitInitializationMode;
    fmi3EnterConfigurationModeTYPE *EnterConfigurationMode;
    fmi3ExitConfigurationModeTYPE *ExitConfigurationMode;
    fmi3ResetTYPE *Reset;
    fmi3TerminateTYPE *Terminate;
    fmi3GetFloat64TYPE *GetFloat64;
    fmi3SetFloat64TYPE *SetFloat64;
    fmi3GetUInt64TYPE *GetUInt64;
    fmi3SetUInt64TYPE *SetUInt64;
    fmi3SetInt32TYPE *SetInt32;
    fmi3SetStringTYPE *SetString;
    fmi3GetStringTYPE *GetString;
    fmi3GetFMUStateTYPE *GetFMUState;
    fmi3SetFMUStateTYPE *SetFMUState;
    fmi3FreeFMUStateTYPE *FreeFMUState;
    fmi3SerializedFMUStateSizeTYPE *SerializedFMUStateSize;
    fmi3SerializeFMUStateTYPE *SerializeFMUState;
    fmi3DeserializeFMUStateTYPE *DeserializeFMUState;
    fmi3GetOutputDerivativesTYPE *GetOutputDerivatives;
    fmi3DoStepTYPE *DoStep;
    fmi3SetTimeTYPE *SetTime;
    fmi3EnterEventModeTYPE *EnterEventMode;
} api;

#define LOAD(f)                                                   \
    do {                                                          \
        void *p_ = lib_symbol(h, "fmi3" #f);                      \
        if (!p_) {                                                \
            printf("missing fmi3%s\n", #f);                       \
            return 0;                                             \
        }                                                         \
        memcpy(&a->f, &p_, sizeof p_);                            \
    } while (0)

static int load(library h, api *a) {
    LOAD(InstantiateCoSimulation); LOAD(InstantiateModelExchange); LOAD(FreeInstance);
    LOAD(EnterInitializationMode); LOAD(ExitInitializationMode); LOAD(EnterConfigurationMode);
    LOAD(ExitConfigurationMode); LOAD(Reset); LOAD(Terminate); LOAD(GetFloat64); LOAD(SetFloat64);
    LOAD(GetUInt64); LOAD(SetUInt64); LOAD(SetInt32); LOAD(SetString); LOAD(GetString); LOAD(GetFMUState);
    LOAD(SetFMUState); LOAD(FreeFMUState); LOAD(SerializedFMUStateSize); LOAD(SerializeFMUState);
    LOAD(DeserializeFMUState); LOAD(GetOutputDerivatives); LOAD(DoStep); LOAD(SetTime); LOAD(EnterEventMode);
    return 1;
}

#define CHECK(call, want)                                                                         \
    do {                                                                                          \
        fmi3Status s_ = (call);                                                                   \
        if (s_ != (want)) {                                                                       \
            printf("FAIL line %d: %s returned %d, expected %d\n", __LINE__, #call, (int)s_, (int)(want)); \
            exit(1);                                                                              \
        }                                                                                         \
    } while (0)

static api G, P;
static const char *token, *resources;
static const fmi3ValueReference T0_VR = 7, AERO_VR = 201, AERO_N_VR = 300, AERO_ARRAYS_VR = 301;
enum { N_OUT = 5 };
static const fmi3ValueReference OUTPUTS[N_OUT] = {30, 31, 32, 33, 36}; /* alpha beta V x q */
static const double H = 1e-3, STOP = 25.0;
static const int STEPS = 25000, HALF = 12500;

static fmi3Instance instantiate(api *a, const char *name, const char *tok, const char *res) {
    fmi3Instance c = a->InstantiateCoSimulation(name, tok, res, fmi3False, fmi3False, fmi3False, fmi3False, NULL,
                                                0, (fmi3InstanceEnvironment)name, logger, NULL);
    if (!c) {
        printf("FAIL fmi3InstantiateCoSimulation %s\n", name);
        exit(1);
    }
    return c;
}

static void start(api *a, fmi3Instance c, double thrust) {
    CHECK(a->SetFloat64(c, &T0_VR, 1, &thrust, 1), fmi3OK);
    CHECK(a->EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, STOP), fmi3OK);
    CHECK(a->ExitInitializationMode(c), fmi3OK);
}

/* One fmi3DoStep from t over h that must succeed, with its out-arguments. */
static void step(api *a, fmi3Instance c, double t, double h) {
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    CHECK(a->DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last), fmi3OK);
    if (event || terminate || early || last != t + h) {
        printf("FAIL fmi3DoStep at %.17g: event %d terminate %d early %d lastSuccessfulTime %.17g\n", t, event,
               terminate, early, last);
        exit(1);
    }
}

static void row(FILE *f, double t, const double *v) {
    fprintf(f, "%.17g", t);
    for (int i = 0; i < N_OUT; i++) fprintf(f, ",%.17g", v[i]);
    fprintf(f, "\n");
}

static void fly(fmi3Instance c, int from, int to, FILE *f, double *v) {
    for (int k = from; k < to; k++) {
        step(&G, c, k * H, H);
        CHECK(G.GetFloat64(c, OUTPUTS, N_OUT, v, N_OUT), fmi3OK);
        if (f) row(f, (k + 1) * H, v);
    }
}

static int run(const char *outdir) {
    const double thrusts[3] = {23000.0, 50000.0, 100000.0};
    char path[4096];
    for (int i = 0; i < 3; i++) {
        fmi3Instance c = instantiate(&G, "case", token, resources);
        start(&G, c, thrusts[i]);
        snprintf(path, sizeof path, "%s/T%.0f.csv", outdir, thrusts[i]);
        FILE *f = fopen(path, "wb");
        if (!f) { printf("FAIL cannot write %s\n", path); return 1; }
        fprintf(f, "t,alpha,beta,V,x,q\n");
        double v[N_OUT], w[N_OUT];
        CHECK(G.GetFloat64(c, OUTPUTS, N_OUT, v, N_OUT), fmi3OK);
        row(f, 0.0, v);
        int snapshot = thrusts[i] == 50000.0;
        fmi3FMUState s = NULL;
        fly(c, 0, HALF, f, v);
        if (snapshot) {
            CHECK(G.GetFMUState(c, &s), fmi3OK);
            size_t size = 0;
            CHECK(G.SerializedFMUStateSize(c, s, &size), fmi3OK);
            fmi3Byte *bytes = malloc(size);
            CHECK(G.SerializeFMUState(c, s, bytes, size), fmi3OK);
            snprintf(path, sizeof path, "%s/T50000.state", outdir);
            FILE *sf = fopen(path, "wb");
            if (!sf || fwrite(bytes, 1, size, sf) != size || fclose(sf)) { printf("FAIL cannot write %s\n", path); return 1; }
            free(bytes);
        }
        fly(c, HALF, STEPS, f, v);
        fclose(f);
        if (snapshot) {
            CHECK(G.SetFMUState(c, s), fmi3OK);
            fly(c, HALF, STEPS, NULL, w);
            if (memcmp(v, w, sizeof v)) { printf("FAIL the replay from the saved state ends elsewhere\n"); return 1; }
            CHECK(G.FreeFMUState(c, &s), fmi3OK);
        }
        CHECK(G.Terminate(c), fmi3OK);
        G.FreeInstance(c);
        printf("T0=%.0f alpha=%.17g beta=%.17g V=%.17g x=%.17g q=%.17g\n", thrusts[i], v[0], v[1], v[2], v[3], v[4]);
    }
    return 0;
}

static int resume(const char *state_file) {
    FILE *sf = fopen(state_file, "rb");
    if (!sf) { printf("FAIL cannot read %s\n", state_file); return 1; }
    static fmi3Byte bytes[1 << 22];
    size_t size = fread(bytes, 1, sizeof bytes, sf);
    fclose(sf);
    if (size == 0 || size == sizeof bytes) { printf("FAIL %s is empty or too large\n", state_file); return 1; }
    fmi3Instance c = instantiate(&G, "resumed", token, resources);
    CHECK(G.EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, STOP), fmi3OK);
    CHECK(G.ExitInitializationMode(c), fmi3OK);
    fmi3FMUState s = NULL;
    CHECK(G.DeserializeFMUState(c, bytes, size, &s), fmi3OK);
    CHECK(G.SetFMUState(c, s), fmi3OK);
    double v[N_OUT];
    fly(c, HALF, STEPS, NULL, v);
    CHECK(G.FreeFMUState(c, &s), fmi3OK);
    G.FreeInstance(c);
    row(stdout, STEPS * H, v);
    return 0;
}

static int misuse(void) {
    const double thrust = 50000.0, wrong = 1.0;
    double ref[N_OUT], v[N_OUT];
    fmi3Instance r = instantiate(&G, "clean", token, resources);
    start(&G, r, thrust);
    fly(r, 0, 1000, NULL, ref);
    CHECK(G.Reset(r), fmi3OK);

    fmi3Instance a = instantiate(&G, "misused", token, resources);
    fmi3Boolean e, t, early;
    fmi3Float64 last;
    CHECK(G.DoStep(a, 0.0, H, fmi3True, &e, &t, &early, &last), fmi3Error); /* before initialization */
    CHECK(G.ExitInitializationMode(a), fmi3Error);                          /* not in initialization mode */
    CHECK(G.SetTime(a, 1.0), fmi3Error);                                    /* Model Exchange only */
    CHECK(G.EnterEventMode(a), fmi3Error);                                  /* no event mode */
    const fmi3Int32 one = 1;
    CHECK(G.SetInt32(a, &T0_VR, 1, &one, 1), fmi3Error);                    /* a Float64 as an Int32 */
    const fmi3UInt64 n = 10;
    CHECK(G.SetUInt64(a, &AERO_N_VR, 1, &n, 1), fmi3Error);                 /* outside configuration mode */
    start(&G, a, thrust);
    CHECK(G.SetFloat64(a, &T0_VR, 1, &wrong, 1), fmi3Error);               /* fixed after initialization */
    const fmi3ValueReference bad = 9999;
    CHECK(G.GetFloat64(a, &bad, 1, v, 1), fmi3Error);                       /* no such variable */
    CHECK(G.GetFloat64(a, OUTPUTS, N_OUT, v, N_OUT + 1), fmi3Error);        /* nValues wrong */
    CHECK(G.DoStep(a, 1.0, H, fmi3True, &e, &t, &early, &last), fmi3Error); /* not the current time */
    CHECK(G.DoStep(a, 0.0, -H, fmi3True, &e, &t, &early, &last), fmi3Error); /* a negative step */
    CHECK(G.DoStep(a, 0.0, H, fmi3True, NULL, &t, &early, &last), fmi3Error); /* a NULL out-argument */
    CHECK(G.DoStep(NULL, 0.0, H, fmi3True, &e, &t, &early, &last), fmi3Error); /* no instance */
    CHECK(G.EnterConfigurationMode(a), fmi3Error);                          /* no tunable structural parameter */

    fmi3Instance b = instantiate(&G, "bad table", token, resources);
    const char *missing = "no-such-table.csv";
    CHECK(G.SetString(b, &AERO_VR, 1, &missing, 1), fmi3OK);
    CHECK(G.EnterInitializationMode(b, fmi3False, 0.0, 0.0, fmi3True, STOP), fmi3OK);
    CHECK(G.ExitInitializationMode(b), fmi3Error);
    CHECK(G.DoStep(b, 0.0, H, fmi3True, &e, &t, &early, &last), fmi3Error); /* in the error state */
    CHECK(G.Reset(b), fmi3OK);
    const char *bundled = "aero.csv";
    CHECK(G.SetString(b, &AERO_VR, 1, &bundled, 1), fmi3OK);
    start(&G, b, thrust);

    if (G.InstantiateModelExchange("me", token, resources, fmi3False, fmi3False, "me", logger)) {
        printf("FAIL a Model Exchange instance was made\n");
        return 1;
    }
    start(&G, r, thrust);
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
    G.FreeInstance(a);
    G.FreeInstance(b);
    G.FreeInstance(r);
    G.FreeInstance(NULL);
    printf("misuse: every refused call answered fmi3Error; the instances flew on to the clean bits\n");
    return 0;
}

static int system_run(const char *plant_lib, const char *plant_token, const char *plant_dir, const char *out) {
    library h = lib_open(plant_lib);
    if (!h) { lib_error(); return 2; }
    if (!load(h, &P)) return 2;
    const double thrust = 50000.0;
    const fmi3ValueReference BETA_HOLD = 53, PLANT_BETA = 20, PLANT_OUT[3] = {36, 34, 31}; /* deviation alpha V */
    fmi3Instance g = instantiate(&G, "guidance", token, resources);
    start(&G, g, thrust);
    fmi3Instance p = instantiate(&P, "plant", plant_token, plant_dir);
    start(&P, p, thrust);
    FILE *f = fopen(out, "wb");
    if (!f) { printf("FAIL cannot write %s\n", out); return 1; }
    fprintf(f, "t,deviation,alpha,V\n");
    double beta, w[3];
    for (int k = 0; k < STEPS; k++) {
        CHECK(G.GetFloat64(g, &BETA_HOLD, 1, &beta, 1), fmi3OK);
        CHECK(P.SetFloat64(p, &PLANT_BETA, 1, &beta, 1), fmi3OK);
        step(&G, g, k * H, H);
        step(&P, p, k * H, H);
        CHECK(P.GetFloat64(p, PLANT_OUT, 3, w, 3), fmi3OK);
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", (k + 1) * H, w[0], w[1], w[2]);
    }
    fclose(f);
    G.FreeInstance(g);
    P.FreeInstance(p);
    printf("system: deviation at 25 s %.17g m\n", w[0]);
    return 0;
}

static int cycles(int n, int is_plant) {
    quiet = 1;
    double sum = 0;
    for (int k = 0; k < n; k++) {
        fmi3Instance c = G.InstantiateCoSimulation("cycle", token, resources, fmi3False, k % 2, fmi3False,
                                                   fmi3False, NULL, 0, "cycle", logger, NULL);
        if (!c) { printf("FAIL instantiate at %d\n", k); return 1; }
        if (k % 4 == 1) {
            /* The aerodynamic table as arrays: the bundled one, read back. */
            fmi3UInt64 rows = 0;
            CHECK(G.EnterConfigurationMode(c), fmi3OK);
            CHECK(G.ExitConfigurationMode(c), fmi3OK);
            CHECK(G.EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
            CHECK(G.GetUInt64(c, &AERO_N_VR, 1, &rows, 1), fmi3OK);
            CHECK(G.Reset(c), fmi3OK);
            double *values = malloc(9 * rows * sizeof *values);
            fmi3ValueReference vrs[9];
            for (int i = 0; i < 9; i++) vrs[i] = AERO_ARRAYS_VR + i;
            CHECK(G.EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
            CHECK(G.GetFloat64(c, vrs, 9, values, 9 * rows), fmi3OK);
            CHECK(G.Reset(c), fmi3OK);
            CHECK(G.SetFloat64(c, vrs, 9, values, 9 * rows), fmi3OK);
            free(values);
        }
        const fmi3Float64 thrust = 23000.0 + 100.0 * (k % 50);
        CHECK(G.SetFloat64(c, &T0_VR, 1, &thrust, 1), fmi3OK);
        CHECK(G.EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
        CHECK(G.ExitInitializationMode(c), fmi3OK);
        fmi3FMUState s = NULL;
        for (int i = 0; i < 10; i++) {
            step(&G, c, i * 1e-3, 1e-3);
            if (i == 4) CHECK(G.GetFMUState(c, &s), fmi3OK);
        }
        size_t size = 0;
        CHECK(G.SerializedFMUStateSize(c, s, &size), fmi3OK);
        fmi3Byte *b = malloc(size);
        CHECK(G.SerializeFMUState(c, s, b, size), fmi3OK);
        fmi3FMUState r = NULL;
        CHECK(G.DeserializeFMUState(c, b, size, &r), fmi3OK);
        CHECK(G.SetFMUState(c, r), fmi3OK);
        free(b);
        CHECK(G.FreeFMUState(c, &s), fmi3OK);
        CHECK(G.FreeFMUState(c, &r), fmi3OK);
        fmi3Float64 beta, d[2] = {0.0, 0.0};
        const fmi3ValueReference out = 31, dv[2] = {31, 31};
        const fmi3Int32 orders[2] = {1, 2};
        CHECK(G.GetFloat64(c, &out, 1, &beta, 1), fmi3OK);
        CHECK(G.GetOutputDerivatives(c, dv, 2, orders, d, 2), is_plant ? fmi3Error : fmi3OK);
        fmi3String name;
        CHECK(G.GetString(c, &AERO_VR, 1, &name, 1), fmi3OK);
        CHECK(G.SetTime(c, 1.0), fmi3Error);
        sum += beta + d[0] * 1e-3;
        if (k % 3 == 0) { CHECK(G.Terminate(c), fmi3OK); CHECK(G.Reset(c), fmi3OK); }
        G.FreeInstance(c);
    }
    printf("cycles=%d checksum=%.6f messages=%d\n", n, sum, messages);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 5) {
        printf("usage: cases3 LIB TOKEN RESOURCE_DIR run OUTDIR | resume STATE_FILE | misuse"
               " | system PLANT_LIB PLANT_TOKEN PLANT_DIR OUT_CSV | cycles N [plant]\n");
        return 2;
    }
    library h = lib_open(argv[1]);
    if (!h) { lib_error(); return 2; }
    if (!load(h, &G)) return 2;
    token = argv[2];
    resources = argv[3];
    if (!strcmp(argv[4], "run") && argc == 6) return run(argv[5]);
    if (!strcmp(argv[4], "resume") && argc == 6) return resume(argv[5]);
    if (!strcmp(argv[4], "misuse") && argc == 5) return misuse();
    if (!strcmp(argv[4], "system") && argc == 9) return system_run(argv[5], argv[6], argv[7], argv[8]);
    if (!strcmp(argv[4], "cycles") && (argc == 6 || argc == 7)) {
        int r = cycles(atoi(argv[5]), argc == 7 && !strcmp(argv[6], "plant"));
#ifndef _WIN32
        dlclose(h); /* so that valgrind sees everything the library allocated returned */
#endif
        return r;
    }
    printf("unknown mode %s\n", argv[4]);
    return 2;
}
