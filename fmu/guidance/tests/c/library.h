/* Loading a unit's binary, as the platform importers (cases.c, cases3.c) do
   it: dlopen on Linux, LoadLibrary on Windows. */
#include <stdio.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library;
static library lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_symbol(library h, const char *name) {
    FARPROC f = GetProcAddress(h, name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
static void lib_error(void) { printf("LoadLibrary: error %lu\n", (unsigned long)GetLastError()); }
#else
#include <dlfcn.h>
typedef void *library;
static library lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_symbol(library h, const char *name) { return dlsym(h, name); }
static void lib_error(void) { printf("dlopen: %s\n", dlerror()); }
#endif
