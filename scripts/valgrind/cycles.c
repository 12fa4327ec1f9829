/* N cycles of instantiate / initialize / step / snapshot / free of a unit,
   for valgrind memcheck. Usage: cycles UNIT.so GUID RESOURCE_URI N */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2Functions.h"

static void logger(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c, fmi2String m, ...) {
    (void)e; (void)n; (void)s; (void)c; (void)m;
}

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(h, #f); if (!f) { printf("missing %s\n", #f); return 2; }

int main(int argc, char **argv) {
    if (argc != 5) return 2;
    void *h = dlopen(argv[1], RTLD_NOW);
    if (!h) { printf("%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep) LOAD(fmi2GetReal) LOAD(fmi2SetReal) LOAD(fmi2GetFMUstate)
    LOAD(fmi2SetFMUstate) LOAD(fmi2FreeFMUstate) LOAD(fmi2SerializedFMUstateSize) LOAD(fmi2SerializeFMUstate)
    LOAD(fmi2DeSerializeFMUstate) LOAD(fmi2Terminate) LOAD(fmi2Reset) LOAD(fmi2GetString)
    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    int n = atoi(argv[4]);
    double sum = 0;
    for (int k = 0; k < n; k++) {
        fmi2Component c = fmi2Instantiate("cycle", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, k % 2);
        if (!c) { printf("instantiate failed at %d\n", k); return 1; }
        const fmi2ValueReference t0 = 7;
        const fmi2Real thrust = 23000.0 + 100.0 * (k % 50);
        fmi2SetReal(c, &t0, 1, &thrust);
        fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
        fmi2EnterInitializationMode(c);
        if (fmi2ExitInitializationMode(c) != fmi2OK) { printf("init failed at %d\n", k); return 1; }
        fmi2FMUstate s = NULL;
        for (int i = 0; i < 10; i++) {
            fmi2DoStep(c, i * 1e-3, 1e-3, fmi2True);
            if (i == 4) fmi2GetFMUstate(c, &s);
        }
        size_t size = 0;
        fmi2SerializedFMUstateSize(c, s, &size);
        fmi2Byte *b = malloc(size);
        fmi2SerializeFMUstate(c, s, b, size);
        fmi2FMUstate r = NULL;
        fmi2DeSerializeFMUstate(c, b, size, &r);
        fmi2SetFMUstate(c, r);
        free(b);
        fmi2FreeFMUstate(c, &s);
        fmi2FreeFMUstate(c, &r);
        const fmi2ValueReference out = 31, str = 201; /* beta, aeroTable */
        fmi2Real beta;
        fmi2GetReal(c, &out, 1, &beta);
        fmi2String name;
        fmi2GetString(c, &str, 1, &name);
        sum += beta;
        if (k % 3 == 0) { fmi2Terminate(c); fmi2Reset(c); }
        fmi2FreeInstance(c);
    }
    dlclose(h);
    printf("cycles=%d checksum=%.6f\n", n, sum);
    return 0;
}
