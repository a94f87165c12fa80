/* Resolving an FMU binary's fmi2 functions from C, on Linux (dlopen) and
 * Windows (LoadLibrary), for the test hosts tests/cross/paper_hashes.c and
 * tests/valgrind/host.c.
 *
 *   fmi2_library lib = fmi2_open_library(path);       NULL on failure
 *   FMI2_LOAD(lib, fmi2DoStep, "host")                 declares fmi2DoStep,
 *                                                      returns 2 from the
 *                                                      caller if not exported
 *   FMI2_LOAD_CO_SIMULATION(lib, "host")               the twelve functions of
 *                                                      a simulation run
 *
 * The function pointer types (fmi2DoStepTYPE, ...) come from fmi2_types.h.
 */
#ifndef FMI2_LOADER_H
#define FMI2_LOADER_H

#include <stdio.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE fmi2_library;
static inline fmi2_library fmi2_open_library(const char *path) { return LoadLibraryA(path); }
static inline void *fmi2_symbol(fmi2_library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *fmi2_library;
static inline fmi2_library fmi2_open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static inline void *fmi2_symbol(fmi2_library lib, const char *name) { return dlsym(lib, name); }
#endif

#define FMI2_LOAD(lib, name, prog)                                    \
    name##TYPE name = (name##TYPE)fmi2_symbol(lib, #name);            \
    if (!name) {                                                      \
        fprintf(stderr, "%s: %s not exported\n", prog, #name);        \
        return 2;                                                     \
    }

/* Instantiate, set start values, initialize, step, read outputs, end. */
#define FMI2_LOAD_CO_SIMULATION(lib, prog)                            \
    FMI2_LOAD(lib, fmi2Instantiate, prog)                             \
    FMI2_LOAD(lib, fmi2FreeInstance, prog)                            \
    FMI2_LOAD(lib, fmi2SetupExperiment, prog)                         \
    FMI2_LOAD(lib, fmi2EnterInitializationMode, prog)                 \
    FMI2_LOAD(lib, fmi2ExitInitializationMode, prog)                  \
    FMI2_LOAD(lib, fmi2Terminate, prog)                               \
    FMI2_LOAD(lib, fmi2SetReal, prog)                                 \
    FMI2_LOAD(lib, fmi2SetInteger, prog)                              \
    FMI2_LOAD(lib, fmi2SetBoolean, prog)                              \
    FMI2_LOAD(lib, fmi2GetReal, prog)                                 \
    FMI2_LOAD(lib, fmi2GetInteger, prog)                              \
    FMI2_LOAD(lib, fmi2DoStep, prog)

#endif
