/* The importer's fmi2CallbackLogger. C-variadic functions cannot be defined in
   stable Rust, so this one formats the message with vsnprintf and hands the
   text to the Rust sink. */
#include <stdarg.h>
#include <stdio.h>

void fmi2_host_sink(void *env, const char *name, int status, const char *category, const char *text);

void fmi2_host_logger(void *env, const char *name, int status, const char *category, const char *message, ...) {
    char buf[8192];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    fmi2_host_sink(env, name, status, category, buf);
}
