"""Road profiles of the ISO 8608 roughness classes, from a seed.

ISO 8608:2016 (Mechanical vibration - Road surface profiles - Reporting of
measured data) classifies a road by its one-sided displacement power
spectral density in spatial frequency n (cycles/m),

    G_d(n) = G_d(n0) (n / n0)^(-w),      n0 = 0.1 cycles/m,  waviness w = 2,

with the class's geometric-mean G_d(n0) (1e-6 m^3): A 16, B 64, C 256,
D 1 024, E 4 096, F 16 384, G 65 536, H 262 144 (each class a factor 4,
i.e. twice the roughness amplitude, over the one before).

A profile is the sum of cosines at the frequencies n_k = k / L of a record
of length L, amplitude sqrt(2 G_d(n_k) / L) (so the one-sided PSD of the
record is G_d at each n_k exactly) and independent uniform random phases
from the seed: a Gaussian stationary profile with the class's spectrum
(the harmonic-superposition method; e.g. Cebon, Handbook of Vehicle-Road
Interaction, 1999). Frequencies outside [n_min, n_max] are left out; the
default band 0.011-2.83 cycles/m is the one ISO 8608 reports.

What feeds the FMU (:class:`WheelRoad`): each wheel's road height and its
exact rate at the distance it has travelled. The profile being a sum of
cosines, h(x) = sum a_k cos(2 pi n_k x + phi_k), its slope is the exact
derivative -sum 2 pi n_k a_k sin(2 pi n_k x + phi_k), and the rate a wheel
sees at forward speed v is v dh/dx. The front wheels run at the centre of
gravity's distance plus l_f, the rear ones l_r behind it: each rear wheel
meets its front wheel's track one wheelbase later. The left and right
tracks are independent profiles of the class (one seed draws both): ISO
8608 gives one track's spectrum and no coherence between parallel tracks,
and independent tracks are the upper bound of the roll input (real tracks
are coherent at wavelengths long against the track width, e.g. the
isotropic-surface model of Dodds and Robson, J. Sound Vib. 31 (1973)
175-183, which lowers the long-wave roll input); a firing study asks for
the roll, so the bound is the conservative choice. ``tracks="same"`` gives
both sides the same profile (heave and pitch input only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

N0_CYCLES_M = 0.1
WAVINESS = 2.0
#: geometric-mean G_d(n0) of each class, m^3 (= m^2 / (cycles/m))
CLASS_GD_N0_M3 = {c: 16e-6 * 4.0 ** i for i, c in enumerate("ABCDEFGH")}
N_MIN_CYCLES_M = 0.011
N_MAX_CYCLES_M = 2.83


def displacement_psd(road_class: str, n_cycles_m, waviness: float = WAVINESS):
    """ISO 8608 G_d(n), m^3, of ROAD_CLASS ('A'-'H') at N (cycles/m)."""
    gd0 = class_gd_n0(road_class)
    return gd0 * (np.asarray(n_cycles_m, float) / N0_CYCLES_M) ** (-waviness)


def class_gd_n0(road_class: str) -> float:
    key = str(road_class).strip().upper()
    if key not in CLASS_GD_N0_M3:
        raise ValueError(f"ISO 8608 road class: expected one of A-H, got {road_class!r}")
    return CLASS_GD_N0_M3[key]


@dataclass
class RoadProfile:
    road_class: str
    seed: int | None
    x_m: np.ndarray          # distance along the road, m (0 .. length, step dx)
    height_m: np.ndarray     # road height, m
    n_cycles_m: np.ndarray   # frequencies summed
    amplitude_m: np.ndarray  # their amplitudes
    phase_rad: np.ndarray | None = None  # their phases (the cosines' at x = 0)

    def height_at(self, x_m):
        """Height (m) at distance X (linear between samples; 0 beyond the record)."""
        return np.interp(x_m, self.x_m, self.height_m, left=0.0, right=0.0)

    def exact_height_and_slope(self, x_m):
        """(height m, slope dh/dx) at distance X from the sum of cosines
        itself: exact between the samples, periodic with the record's length."""
        if self.phase_rad is None:
            raise ValueError("road profile: no phases recorded (make it with iso8608_profile)")
        x = np.asarray(x_m, float)
        arg = 2 * math.pi * np.multiply.outer(x, self.n_cycles_m) + self.phase_rad
        height = np.cos(arg) @ self.amplitude_m
        slope = -(np.sin(arg) @ (2 * math.pi * self.n_cycles_m * self.amplitude_m))
        return height, slope


def iso8608_profile(road_class: str, length_m: float, dx_m: float = 0.05, seed: int | None = None,
                    n_min: float = N_MIN_CYCLES_M, n_max: float = N_MAX_CYCLES_M,
                    waviness: float = WAVINESS) -> RoadProfile:
    """A profile of ROAD_CLASS, LENGTH m long sampled every DX m, from SEED
    (the same seed gives the same road). n_max must lie below the sampling's
    Nyquist frequency 1 / (2 dx)."""
    if not (length_m > 0 and dx_m > 0 and math.isfinite(length_m) and math.isfinite(dx_m)):
        raise ValueError(f"road profile: length and step must be positive, got {length_m} m, {dx_m} m")
    if not 0 < n_min < n_max:
        raise ValueError(f"road profile: expected 0 < n_min < n_max, got {n_min}, {n_max}")
    if n_max > 0.5 / dx_m:
        raise ValueError(f"road profile: n_max {n_max} cycles/m is above the Nyquist frequency "
                         f"{0.5 / dx_m:g} cycles/m of a {dx_m} m step")
    n_samples = int(round(length_m / dx_m))
    record = n_samples * dx_m
    k = np.arange(1, n_samples // 2)
    n = k / record
    keep = (n >= n_min) & (n <= n_max)
    if not keep.any():
        raise ValueError(f"road profile: a {length_m} m record has no frequency in [{n_min}, {n_max}] cycles/m")
    n, k = n[keep], k[keep]
    amp = np.sqrt(2.0 * displacement_psd(road_class, n, waviness) / record)
    phase = np.random.default_rng(seed).uniform(0.0, 2 * math.pi, n.size)
    # the sum of cosines on the sample grid, by one inverse real FFT
    spectrum = np.zeros(n_samples // 2 + 1, complex)
    spectrum[k] = 0.5 * n_samples * amp * np.exp(1j * phase)
    height = np.fft.irfft(spectrum, n_samples)
    x = np.arange(n_samples) * dx_m
    return RoadProfile(str(road_class).upper(), seed, x, height, n, amp, phase)


#: FMU input names of the per-wheel road, in the model's wheel order
WHEELS = ("fl", "fr", "rl", "rr")
HEIGHT_INPUTS = tuple(f"road_height_{w}" for w in WHEELS)
RATE_INPUTS = tuple(f"road_height_rate_{w}" for w in WHEELS)


@dataclass
class WheelRoad:
    """The road under the four wheels of a vehicle with its centre of gravity
    CG_TO_FRONT_AXLE_M behind the front axle and CG_TO_REAR_AXLE_M ahead of
    the rear one, on the LEFT and RIGHT tracks (see the module's doc)."""

    left: RoadProfile
    right: RoadProfile
    cg_to_front_axle_m: float
    cg_to_rear_axle_m: float

    def __post_init__(self):
        # each wheel's height where it stood at the start: the inputs are
        # taken relative to it, so that the vehicle starts at rest on the road
        self._start = [self._exact(i, 0.0)[0] for i in range(4)]

    def _exact(self, wheel: int, distance_m: float):
        """(height, slope) under WHEEL (0-3, FL FR RL RR) with the centre of
        gravity DISTANCE_M along; the profile is read from l_r on, so that
        the rear wheels, behind the start, are on the record too."""
        axle_x = self.cg_to_front_axle_m if wheel < 2 else -self.cg_to_rear_axle_m
        track = self.left if wheel % 2 == 0 else self.right
        return track.exact_height_and_slope(self.cg_to_rear_axle_m + axle_x + distance_m)

    def wheel_inputs(self, distance_m: float, speed_m_s: float):
        """([h_fl, h_fr, h_rl, h_rr] m, [rates] m/s) with the centre of gravity
        DISTANCE_M along the road from where it stood at the start, moving at
        SPEED_M_S. Heights are relative to each wheel's at the start (the
        vehicle starts at rest on the road); the rates are exact, v dh/dx."""
        heights, rates = [], []
        for i in range(4):
            h, slope = self._exact(i, distance_m)
            heights.append(float(h - self._start[i]))
            rates.append(float(speed_m_s * slope))
        return heights, rates


def wheel_road(road_class: str, seed: int | None, length_m: float, cg_to_front_axle_m: float,
               cg_to_rear_axle_m: float, tracks: str = "independent", dx_m: float = 0.05) -> WheelRoad:
    """A :class:`WheelRoad` of ROAD_CLASS, LENGTH_M long, from SEED: the left
    track from the seed, the right one from the same generator's next draw
    (``tracks="independent"``) or the left one again (``"same"``)."""
    if tracks not in ("independent", "same"):
        raise ValueError(f"road tracks: expected 'independent' or 'same', got {tracks!r}")
    seeds = np.random.SeedSequence(seed).spawn(2)
    left = iso8608_profile(road_class, length_m, dx_m, seed=seeds[0])
    right = left if tracks == "same" else iso8608_profile(road_class, length_m, dx_m, seed=seeds[1])
    left.seed = right.seed = seed
    return WheelRoad(left, right, cg_to_front_axle_m, cg_to_rear_axle_m)


def one_sided_psd(height_m, dx_m):
    """(n, G_d) periodogram of a record: one-sided PSD, m^3, at n = k / L."""
    h = np.asarray(height_m, float)
    N = h.size
    c = np.fft.rfft(h)
    g = 2.0 * np.abs(c) ** 2 * dx_m / N
    n = np.arange(c.size) / (N * dx_m)
    return n[1:-1], g[1:-1]
