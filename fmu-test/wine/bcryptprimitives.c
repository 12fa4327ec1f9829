/* For the Wine tests only, never packaged: Wine 8 has no bcryptprimitives.dll,
   from which Rust's standard library (1.78 and later) imports ProcessPrng, the
   random source of its hash maps, on Windows 10 and later. This stand-in
   fills the buffer from RtlGenRandom (advapi32's SystemFunction036), which
   Wine has; it is put beside the test's importer, where the loader looks
   first. */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!RtlGenRandom(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
