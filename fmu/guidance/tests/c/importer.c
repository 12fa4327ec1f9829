/* A C importer compiled against the official FMI 2.0 headers (third_party/fmi2-headers/): it
   loads the unit with dlopen, takes every one of the 34 functions through the
   standard's own function types (fmi2...TYPE) and runs a short simulation,
   so that a Rust export whose signature differs from the standard's shows as
   wrong numbers or a crash here. Usage: importer UNIT.so GUID RESOURCE_URI */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "fmi2Functions.h"

_Static_assert(sizeof(fmi2CallbackFunctions) == 5 * sizeof(void *), "fmi2CallbackFunctions layout");
_Static_assert(sizeof(fmi2Boolean) == 4 && sizeof(fmi2ValueReference) == 4 && sizeof(fmi2Real) == 8, "scalar types");
_Static_assert(fmi2OK == 0 && fmi2Warning == 1 && fmi2Discard == 2 && fmi2Error == 3 && fmi2Fatal == 4 && fmi2Pending == 5, "fmi2Status");
_Static_assert(fmi2CoSimulation == 1 && fmi2LastSuccessfulTime == 2 && fmi2Terminated == 3, "enums");

#include "logger.h"

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(h, #f); if (!f) { printf("missing %s\n", #f); return 2; } n_loaded++;
#define CHECK(call, want) do { fmi2Status s_ = (call); if (s_ != (want)) { printf("FAIL %s returned %d, expected %d\n", #call, (int)s_, (int)(want)); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc != 4) return 2;
    void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) { printf("dlopen: %s\n", dlerror()); return 2; }
    int n_loaded = 0;
    LOAD(fmi2GetTypesPlatform) LOAD(fmi2GetVersion) LOAD(fmi2SetDebugLogging) LOAD(fmi2Instantiate)
    LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2Terminate) LOAD(fmi2Reset) LOAD(fmi2GetReal)
    LOAD(fmi2GetInteger) LOAD(fmi2GetBoolean) LOAD(fmi2GetString) LOAD(fmi2SetReal) LOAD(fmi2SetInteger)
    LOAD(fmi2SetBoolean) LOAD(fmi2SetString) LOAD(fmi2GetFMUstate) LOAD(fmi2SetFMUstate)
    LOAD(fmi2FreeFMUstate) LOAD(fmi2SerializedFMUstateSize) LOAD(fmi2SerializeFMUstate)
    LOAD(fmi2DeSerializeFMUstate) LOAD(fmi2GetDirectionalDerivative) LOAD(fmi2SetRealInputDerivatives)
    LOAD(fmi2GetRealOutputDerivatives) LOAD(fmi2DoStep) LOAD(fmi2CancelStep) LOAD(fmi2GetStatus)
    LOAD(fmi2GetRealStatus) LOAD(fmi2GetIntegerStatus) LOAD(fmi2GetBooleanStatus) LOAD(fmi2GetStringStatus)

    if (strcmp(fmi2GetVersion(), "2.0") || strcmp(fmi2GetTypesPlatform(), "default")) { printf("FAIL version\n"); return 1; }
    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    fmi2Component c = fmi2Instantiate("c-importer", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, fmi2False);
    if (!c) { printf("FAIL instantiate\n"); return 1; }
    fmi2String cats[] = { "logStatusError", "logStatusWarning" };
    CHECK(fmi2SetDebugLogging(c, fmi2True, 2, cats), fmi2OK);
    const fmi2ValueReference t0 = 7, atmosphere = 101;
    const fmi2Real thrust = 50000.0;
    const fmi2Integer paper = 1;
    CHECK(fmi2SetReal(c, &t0, 1, &thrust), fmi2OK);
    CHECK(fmi2SetInteger(c, &atmosphere, 1, &paper), fmi2OK);
    fmi2Boolean b = 0;
    CHECK(fmi2SetBoolean(c, &t0, 0, &b), fmi2OK);
    fmi2String aero = "aero.csv";
    const fmi2ValueReference aero_vr = 201;
    CHECK(fmi2SetString(c, &aero_vr, 1, &aero), fmi2OK);
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 2.0), fmi2OK);
    CHECK(fmi2EnterInitializationMode(c), fmi2OK);
    CHECK(fmi2ExitInitializationMode(c), fmi2OK);
    fmi2FMUstate state = NULL;
    for (int k = 0; k < 1000; k++) {
        CHECK(fmi2DoStep(c, k * 1e-3, 1e-3, fmi2True), fmi2OK);
        if (k == 499) CHECK(fmi2GetFMUstate(c, &state), fmi2OK);
    }
    const fmi2ValueReference out[4] = { 30, 31, 32, 33 };
    fmi2Real v[4];
    CHECK(fmi2GetReal(c, out, 4, v), fmi2OK);
    const fmi2ValueReference ints[2] = { 130, 131 };
    fmi2Integer iv[2];
    CHECK(fmi2GetInteger(c, ints, 2, iv), fmi2OK);
    CHECK(fmi2GetBoolean(c, ints, 0, &b), fmi2OK);
    fmi2String s = NULL;
    CHECK(fmi2GetString(c, &aero_vr, 1, &s), fmi2OK);
    fmi2Real last = 0;
    CHECK(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &last), fmi2OK);
    fmi2Boolean term = 1;
    CHECK(fmi2GetBooleanStatus(c, fmi2Terminated, &term), fmi2OK);
    /* Replay the second half from the snapshot, through serialization. */
    size_t size = 0;
    CHECK(fmi2SerializedFMUstateSize(c, state, &size), fmi2OK);
    fmi2Byte *bytes = malloc(size);
    CHECK(fmi2SerializeFMUstate(c, state, bytes, size), fmi2OK);
    fmi2FMUstate restored = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, size, &restored), fmi2OK);
    CHECK(fmi2SetFMUstate(c, restored), fmi2OK);
    for (int k = 500; k < 1000; k++) CHECK(fmi2DoStep(c, k * 1e-3, 1e-3, fmi2True), fmi2OK);
    fmi2Real w[4];
    CHECK(fmi2GetReal(c, out, 4, w), fmi2OK);
    if (memcmp(v, w, sizeof v)) { printf("FAIL replay differs\n"); return 1; }
    CHECK(fmi2FreeFMUstate(c, &state), fmi2OK);
    CHECK(fmi2FreeFMUstate(c, &restored), fmi2OK);
    free(bytes);
    /* The functions that do not apply answer fmi2Error. */
    fmi2Real dv = 0;
    fmi2Integer order = 1;
    fmi2Status st;
    fmi2Integer i0;
    CHECK(fmi2GetDirectionalDerivative(c, out, 1, out, 1, &dv, &dv), fmi2Error);
    CHECK(fmi2SetRealInputDerivatives(c, out, 1, &order, &dv), fmi2Error);
    /* Output derivatives: orders 1 and 2 of an output; order 3 is refused. */
    fmi2Integer orders[2] = {1, 2};
    fmi2ValueReference twice[2] = {out[0], out[0]};
    fmi2Real rates[2] = {NAN, NAN};
    CHECK(fmi2GetRealOutputDerivatives(c, twice, 2, orders, rates), fmi2OK);
    if (!isfinite(rates[0]) || !isfinite(rates[1])) { printf("FAIL output derivatives\n"); return 1; }
    order = 3;
    CHECK(fmi2GetRealOutputDerivatives(c, out, 1, &order, &dv), fmi2Error);
    order = 1;
    CHECK(fmi2CancelStep(c), fmi2Error);
    CHECK(fmi2GetStatus(c, fmi2DoStepStatus, &st), fmi2Discard);
    CHECK(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &i0), fmi2Discard);
    CHECK(fmi2GetStringStatus(c, fmi2PendingStatus, &s), fmi2Discard);
    CHECK(fmi2Terminate(c), fmi2OK);
    CHECK(fmi2Reset(c), fmi2OK);
    fmi2FreeInstance(c);
    printf("loaded=%d alpha=%.17g beta=%.17g V=%.17g x=%.17g iterations=%d stage=%d last=%.17g messages=%d\n",
           n_loaded, v[0], v[1], v[2], v[3], iv[0], iv[1], last, messages);
    return 0;
}
