/* The paper's eight firing cases through an FMU binary, hashed bit for bit:
 * the C host that tests/cross/run.sh builds for each platform (gcc for
 * Linux x86-64, x86_64-w64-mingw32-gcc for Windows, run under Wine,
 * aarch64-linux-gnu-gcc for Linux aarch64, run under qemu-user).
 *
 * usage: paper_hashes LIBRARY [TRAJECTORY_FILE]
 *
 * For each case (40 and 60 km/h; 75 mm KwK 42 and 57 mm S-60; turret at 45
 * and 90 deg; one shot at 1.5 s; 5 s at 1 ms) it does what the `fmi` half of
 * tests/paper_reference.rs does through the same fmi2 functions: start
 * values set in initialization mode, fire_trigger true at step 1500 only,
 * fmi2DoStep(k * 1 ms, 1 ms), then the outputs of REFERENCE_OUTPUTS read
 * back after every step and fed to FNV-1a 64 as raw bits (a Real's IEEE
 * bits, a Boolean or Integer as its value widened to 64 bits with sign).
 * It prints one line per case in that test's format, so that its output is
 * compared line for line with the `fmi` lines of
 * tests/reference/paper_cases.txt and with the other platforms' runs.
 *
 * With TRAJECTORY_FILE it also writes every hashed value of every step of
 * every case there, as little-endian f64 (cases in the printed order, then
 * steps, then REFERENCE_OUTPUTS), for tests/cross/compare.py to measure how
 * far two platforms' trajectories lie apart where their hashes differ.
 *
 * Exit status: 0 on success, 2 on a load error, 3 on an FMI error.
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../examples/c_host/ArmouredVehicle_vr.h"
#include "../../examples/c_host/fmi2_types.h"
#include "../../examples/c_host/fmi2_loader.h"

#define PI 3.14159265358979323846
#define STEPS 5000      /* 5 s at 1 ms */
#define FIRE_STEP 1500  /* the shot at 1.5 s */
#define STEP_S 1e-3

/* The outputs the reference hashes, in its order (tests/paper_reference.rs,
 * FMI_OUTPUTS): 'R' Real, 'B' Boolean, 'I' Integer. */
static const struct {
    fmi2ValueReference vr;
    char type;
} REFERENCE_OUTPUTS[] = {
    {VR_YAW_RATE, 'R'},       {VR_LATERAL_DISPLACEMENT, 'R'}, {VR_YAW_ANGLE, 'R'},
    {VR_SIDESLIP_ANGLE, 'R'}, {VR_LATERAL_ACCELERATION, 'R'}, {VR_LONGITUDINAL_SPEED, 'R'},
    {VR_LONGITUDINAL_POSITION, 'R'}, {VR_ROLL_ANGLE, 'R'},    {VR_PITCH_ANGLE, 'R'},
    {VR_ROAD_WHEEL_ANGLE, 'R'}, {VR_TURRET_ANGLE, 'R'},       {VR_RECOIL_FORCE, 'R'},
    {VR_NORMAL_LOAD_FL, 'R'}, {VR_NORMAL_LOAD_FR, 'R'},       {VR_NORMAL_LOAD_RL, 'R'},
    {VR_NORMAL_LOAD_RR, 'R'}, {VR_WHEEL_LIFT_OFF, 'B'},       {VR_LATERAL_SPEED, 'R'},
    {VR_LONGITUDINAL_ACCELERATION, 'R'}, {VR_SHOTS_FIRED, 'I'}, {VR_DRIVE_TORQUE, 'R'},
};
#define N_OUTPUTS (sizeof REFERENCE_OUTPUTS / sizeof REFERENCE_OUTPUTS[0])

/* Ammunition enumeration values (modelDescription.xml). */
#define AMMUNITION_S60_57MM 1
#define AMMUNITION_KWK42_75MM 2

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    if (status >= fmi2Warning) {
        va_list ap;
        fprintf(stderr, "paper_hashes: [%s] %s: ", category ? category : "?", name ? name : "?");
        va_start(ap, message);
        vfprintf(stderr, message ? message : "", ap);
        va_end(ap);
        fputc('\n', stderr);
    }
}

static uint64_t fnv_put(uint64_t h, uint64_t bits) {
    for (int i = 0; i < 8; i++) {
        h ^= (bits >> (8 * i)) & 0xff;
        h *= UINT64_C(0x00000100000001b3);
    }
    return h;
}

static uint64_t bits_of(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* Appends x to the trajectory file as 8 little-endian bytes (all three
 * platforms are little-endian: the bytes are written as they are). */
static void record(FILE *f, double x) {
    if (f) fwrite(&x, sizeof x, 1, f);
}

#define CHECK(call)                                                   \
    do {                                                              \
        if ((call) != fmi2OK) {                                       \
            fprintf(stderr, "paper_hashes: %s failed\n", #call);      \
            return 3;                                                 \
        }                                                             \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s LIBRARY [TRAJECTORY_FILE]\n", argv[0]);
        return 2;
    }
    const char *guid = ARMOUREDVEHICLE_GUID;
    FILE *trajectory = NULL;
    if (argc > 2 && !(trajectory = fopen(argv[2], "wb"))) {
        fprintf(stderr, "paper_hashes: cannot write %s\n", argv[2]);
        return 2;
    }
    fmi2_library lib = fmi2_open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "paper_hashes: cannot load %s\n", argv[1]);
        return 2;
    }
    FMI2_LOAD_CO_SIMULATION(lib, "paper_hashes")
    FMI2_LOAD(lib, fmi2GetBoolean, "paper_hashes")

    static const double speeds_km_h[] = {40.0, 60.0};
    static const int calibres_mm[] = {75, 57};
    static const double bearings_deg[] = {45.0, 90.0};
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    for (int si = 0; si < 2; si++)
        for (int ai = 0; ai < 2; ai++)
            for (int bi = 0; bi < 2; bi++) {
                const fmi2ValueReference vr_speed = VR_INITIAL_SPEED, vr_ammo = VR_AMMUNITION,
                                         vr_bearing = VR_TURRET_BEARING, vr_fire = VR_FIRE_TRIGGER;
                const fmi2Real speed_m_s = speeds_km_h[si] / 3.6;
                /* Rust's f64::to_radians: deg * (pi / 180) */
                const fmi2Real bearing_rad = bearings_deg[bi] * (PI / 180.0);
                const fmi2Integer ammo = calibres_mm[ai] == 75 ? AMMUNITION_KWK42_75MM : AMMUNITION_S60_57MM;
                fmi2Component c = fmi2Instantiate("paper_hashes", fmi2CoSimulation, guid, NULL, &cb, 0, 0);
                if (!c) {
                    fprintf(stderr, "paper_hashes: fmi2Instantiate returned NULL\n");
                    return 3;
                }
                CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
                CHECK(fmi2EnterInitializationMode(c));
                CHECK(fmi2SetReal(c, &vr_speed, 1, &speed_m_s));
                CHECK(fmi2SetInteger(c, &vr_ammo, 1, &ammo));
                CHECK(fmi2SetReal(c, &vr_bearing, 1, &bearing_rad));
                CHECK(fmi2ExitInitializationMode(c));
                uint64_t h = UINT64_C(0xcbf29ce484222325);
                for (int k = 0; k < STEPS; k++) {
                    const fmi2Boolean fire = k == FIRE_STEP;
                    CHECK(fmi2SetBoolean(c, &vr_fire, 1, &fire));
                    CHECK(fmi2DoStep(c, (double)k * STEP_S, STEP_S, 1));
                    for (size_t o = 0; o < N_OUTPUTS; o++) {
                        const fmi2ValueReference vr = REFERENCE_OUTPUTS[o].vr;
                        if (REFERENCE_OUTPUTS[o].type == 'R') {
                            fmi2Real x;
                            CHECK(fmi2GetReal(c, &vr, 1, &x));
                            h = fnv_put(h, bits_of(x));
                            record(trajectory, x);
                        } else if (REFERENCE_OUTPUTS[o].type == 'B') {
                            fmi2Boolean x;
                            CHECK(fmi2GetBoolean(c, &vr, 1, &x));
                            h = fnv_put(h, (uint64_t)(int64_t)x);
                            record(trajectory, (double)x);
                        } else {
                            fmi2Integer x;
                            CHECK(fmi2GetInteger(c, &vr, 1, &x));
                            h = fnv_put(h, (uint64_t)(int64_t)x);
                            record(trajectory, (double)x);
                        }
                    }
                }
                const fmi2ValueReference last_vr[3] = {VR_YAW_RATE, VR_YAW_ANGLE, VR_LATERAL_DISPLACEMENT};
                fmi2Real last[3];
                CHECK(fmi2GetReal(c, last_vr, 3, last));
                CHECK(fmi2Terminate(c));
                fmi2FreeInstance(c);
                printf("fmi %.0fkm/h %dmm %.0fdeg hash=%016" PRIx64 " yaw_rate=%016" PRIx64
                       " yaw_angle=%016" PRIx64 " lateral_displacement=%016" PRIx64 "\n",
                       speeds_km_h[si], calibres_mm[ai], bearings_deg[bi], h, bits_of(last[0]),
                       bits_of(last[1]), bits_of(last[2]));
                fflush(stdout);
            }
    if (trajectory && fclose(trajectory) != 0) {
        fprintf(stderr, "paper_hashes: cannot write the trajectory file\n");
        return 2;
    }
    return 0;
}
