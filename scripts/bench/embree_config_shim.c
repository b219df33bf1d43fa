/* LD_PRELOAD shim for the side-by-side benchmark (scripts/bench-mitsuba.sh --isa): appends
 * $EMBREE_SHIM_CONFIG (e.g. "isa=avx2") to the configuration string of every rtcNewDevice call,
 * so that tessera's Embree (Debian's libembree3) and Mitsuba's (bundled, its symbols in C++
 * namespace mitsuba) run the same instruction set. Embree 3 reads no configuration file here, so
 * the calls themselves are wrapped. Not part of tessera: a measuring tool.
 *
 *   cc -shared -fPIC -O2 -o embree_config_shim.so embree_config_shim.c -ldl
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stdio.h>
#include <stdlib.h>

typedef void* Device;
typedef Device (*NewDevice)(const char*);

struct Search {
    const char* symbol;
    void* self;
    void* found;
};

/* A library loaded with RTLD_LOCAL (Python's extension modules and what they pull in) is not in
 * RTLD_NEXT's scope: look through every loaded object for the symbol instead. */
static int Visit(struct dl_phdr_info* info, size_t size, void* data) {
    (void)size;
    struct Search* s = (struct Search*)data;
    if (!info->dlpi_name || !*info->dlpi_name) return 0;
    void* h = dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD);
    if (!h) return 0;
    void* f = dlsym(h, s->symbol);
    dlclose(h);
    if (f && f != s->self) {
        s->found = f;
        return 1;
    }
    return 0;
}

static Device Forward(const char* symbol, void* self, const char* config) {
    NewDevice next = (NewDevice)dlsym(RTLD_NEXT, symbol);
    if (!next) {
        struct Search s = {symbol, self, NULL};
        dl_iterate_phdr(Visit, &s);
        next = (NewDevice)s.found;
    }
    if (!next) {
        fprintf(stderr, "embree_config_shim: %s not found in any loaded library\n", symbol);
        exit(1);
    }
    const char* extra = getenv("EMBREE_SHIM_CONFIG");
    if (!extra || !*extra) return next(config);
    static char merged[4096];  // rtcNewDevice copies what it needs; one device at a time here
    snprintf(merged, sizeof merged, "%s%s%s", config ? config : "", config && *config ? "," : "",
             extra);
    return next(merged);
}

/* Embree's C API (Debian's libembree3, used by tessera). */
Device rtcNewDevice(const char* config) {
    return Forward("rtcNewDevice", (void*)&rtcNewDevice, config);
}

/* mitsuba::rtcNewDevice(char const*): the bundled Embree of the Mitsuba 3 wheel. */
Device _ZN7mitsuba12rtcNewDeviceEPKc(const char* config) {
    return Forward("_ZN7mitsuba12rtcNewDeviceEPKc", (void*)&_ZN7mitsuba12rtcNewDeviceEPKc, config);
}
