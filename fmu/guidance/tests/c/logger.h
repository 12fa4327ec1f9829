/* The importers' logger: the message formatted, written to stderr with the
   instance name, status and category, and counted. */
#include <stdarg.h>
#include <stdio.h>
#include "fmi2Functions.h"

static int messages = 0;
static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    messages++;
    fprintf(stderr, "[%s %d %s] %s\n", name, (int)status, category, buf);
}
