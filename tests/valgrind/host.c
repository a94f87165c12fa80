/* Leak and memory-error check host for the ArmouredVehicle FMU binary.
 *
 * usage: host LIBRARY.so GUID [INSTANCES]
 *
 * dlopens the FMU's shared library and, INSTANCES times (default 20):
 * instantiate -> setup -> start values -> init -> 5000 steps of 1 ms with a
 * shot (trigger held 1.5 s .. 1.6 s) -> get/serialize/deserialize/free an
 * FMU state -> terminate -> free. Run under
 *   valgrind --leak-check=full --error-exitcode=1 --errors-for-leak-kinds=definite,indirect
 * by ./run-tests. Exits non-zero on any FMI error or implausible result.
 *
 * Value references come from examples/c_host/ArmouredVehicle_vr.h, generated
 * from the variable table; the fmi2 types from examples/c_host/fmi2_types.h.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../examples/c_host/ArmouredVehicle_vr.h"
#include "../../examples/c_host/fmi2_types.h"
#include "../../examples/c_host/fmi2_loader.h"

static int errors_logged = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    if (status >= fmi2Error) {
        errors_logged++;
        fprintf(stderr, "[%s] %s: ", category ? category : "?", name ? name : "?");
        va_list ap;
        va_start(ap, message);
        vfprintf(stderr, message ? message : "", ap);
        va_end(ap);
        fputc('\n', stderr);
    }
}

#define CHECK(call)                                                          \
    do {                                                                     \
        fmi2Status s_ = (call);                                              \
        if (s_ > fmi2Warning) {                                              \
            fprintf(stderr, "host: %s returned %d (instance %d)\n", #call, (int)s_, i); \
            return 3;                                                        \
        }                                                                    \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s LIBRARY.so GUID [INSTANCES]\n", argv[0]);
        return 2;
    }
    int instances = argc > 3 ? atoi(argv[3]) : 20;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "host: %s\n", dlerror());
        return 2;
    }
    FMI2_LOAD_CO_SIMULATION(lib, "host")
    FMI2_LOAD(lib, fmi2GetFMUstate, "host")
    FMI2_LOAD(lib, fmi2SetFMUstate, "host")
    FMI2_LOAD(lib, fmi2FreeFMUstate, "host")
    FMI2_LOAD(lib, fmi2SerializedFMUstateSize, "host")
    FMI2_LOAD(lib, fmi2SerializeFMUstate, "host")
    FMI2_LOAD(lib, fmi2DeSerializeFMUstate, "host")

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    double first_peak = -1.0;
    for (int i = 0; i < instances; i++) {
        char name[32];
        snprintf(name, sizeof name, "leakcheck%d", i);
        fmi2Component c = fmi2Instantiate(name, fmi2CoSimulation, argv[2], "file:///nonexistent/resources", &cb, 0, 0);
        if (!c) {
            fprintf(stderr, "host: fmi2Instantiate returned NULL\n");
            return 3;
        }
        const fmi2ValueReference start_vr[] = {VR_INITIAL_SPEED, VR_TURRET_BEARING};
        const fmi2Real start[] = {60.0 / 3.6, M_PI / 2};
        const fmi2ValueReference ammo_vr[] = {VR_AMMUNITION};
        const fmi2Integer ammo[] = {2};
        CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 5.0));
        CHECK(fmi2SetReal(c, start_vr, 2, start));
        CHECK(fmi2SetInteger(c, ammo_vr, 1, ammo));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        const fmi2ValueReference out_vr[] = {VR_YAW_RATE, VR_LATERAL_DISPLACEMENT};
        const fmi2ValueReference fire_vr[] = {VR_FIRE_TRIGGER};
        double peak = 0.0;
        fmi2FMUstate saved = NULL;
        for (int k = 0; k < 5000; k++) {
            fmi2Boolean fire = k >= 1500 && k < 1600;
            fmi2Real out[2];
            CHECK(fmi2SetBoolean(c, fire_vr, 1, &fire));
            CHECK(fmi2DoStep(c, k * 1e-3, 1e-3, 1));
            CHECK(fmi2GetReal(c, out_vr, 2, out));
            if (fabs(out[0]) > peak) peak = fabs(out[0]);
            if (k == 2000) {
                /* state: get, serialize, deserialize into a second state, restore it */
                size_t size = 0;
                fmi2FMUstate copy = NULL;
                CHECK(fmi2GetFMUstate(c, &saved));
                CHECK(fmi2SerializedFMUstateSize(c, saved, &size));
                fmi2Byte *buf = malloc(size);
                CHECK(fmi2SerializeFMUstate(c, saved, buf, size));
                CHECK(fmi2DeSerializeFMUstate(c, buf, size, &copy));
                free(buf);
                CHECK(fmi2SetFMUstate(c, copy));
                CHECK(fmi2FreeFMUstate(c, &copy));
                /* update the saved state in place (FMI 2.0 allows reuse) */
                CHECK(fmi2GetFMUstate(c, &saved));
            }
        }
        const fmi2ValueReference shots_vr[] = {VR_SHOTS_FIRED};
        fmi2Integer shots = 0;
        CHECK(fmi2GetInteger(c, shots_vr, 1, &shots));
        CHECK(fmi2FreeFMUstate(c, &saved));
        CHECK(fmi2Terminate(c));
        fmi2FreeInstance(c);
        if (shots != 1 || !(peak > 0.01)) {
            fprintf(stderr, "host: implausible run %d: %d shots, peak yaw rate %g rad/s\n", i, shots, peak);
            return 4;
        }
        if (first_peak < 0) first_peak = peak;
        if (peak != first_peak) {
            fprintf(stderr, "host: run %d differs from run 0 (%.17g vs %.17g)\n", i, peak, first_peak);
            return 4;
        }
    }
    dlclose(lib);
    if (errors_logged) {
        fprintf(stderr, "host: %d error messages logged\n", errors_logged);
        return 5;
    }
    printf("host: %d instances, peak yaw rate %.6f rad/s each: ok\n", instances, first_peak);
    return 0;
}
