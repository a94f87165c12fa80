"""Scenario files: one TOML file per simulated case.

The format (documented in study/README.md; the eight files in
study/scenarios/ are examples to copy):

    name = "40kmh-75mm-45deg"      # optional; default: the file name's stem
    title = "40 km/h, 75 mm, 45 deg"  # optional; default: built from the values
    speed_kmh = 40.0               # required; initial speed, held by the governor
    ammunition = "75mm"            # required; "57mm", "75mm" or "custom"
    bearing_deg = 45.0             # required; turret bearing, + to the left
    fire_times_s = [1.5]           # required; trigger held for one step at each
    steering_wheel_angle_deg = 0.0 # optional; a number, or [[t_s, deg], ...]
    road_friction = 1.0            # optional; tyre peak-force scale
    road_class = "C"               # optional; an ISO 8608 road (A-H) under the wheels
    road_seed = 1                  # optional (with road_class); the same seed, the same road
    duration_s = 5.0               # optional
    step_s = 0.001                 # optional; communication (and sample) step

    [custom_ammunition]            # required when ammunition = "custom"
    projectile_mass_kg = 6.8
    charge_mass_kg = 2.41
    muzzle_velocity_m_s = 925.0
    cycle_time_s = 0.25

    [paper]                        # optional; the paper's published figures
    peak_abs_yaw_rate_rad_s = 0.085
    peak_abs_yaw_angle_rad = 0.026
    peak_abs_lateral_displacement_m = 1.10

Every error is a ScenarioError whose message names the file, the line (where
one can be found) and the key, and says what was expected. The structure is
checked by :func:`load` without the FMU; the values against the ranges the
FMU declares in its modelDescription.xml by :meth:`Scenario.start_values`.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

#: The scenario's words for the rounds (the FMU's Ammunition enumeration
#: items S60_57mm, KwK42_75mm, Custom; their values come from the FMU).
AMMUNITION_LABELS = {"57mm": "57 mm", "75mm": "75 mm", "custom": "custom"}
#: Functional cycle time of the built-in rounds (Table 2), s: only to reject
#: firing times closer than one cycle, which would not fire.
BUILTIN_CYCLE_TIME_S = {"57mm": 0.25, "75mm": 0.25}
#: [custom_ammunition] key -> FMU parameter
CUSTOM_KEYS = {
    "projectile_mass_kg": "custom_projectile_mass",
    "charge_mass_kg": "custom_charge_mass",
    "muzzle_velocity_m_s": "custom_muzzle_velocity",
    "cycle_time_s": "custom_cycle_time",
}
PAPER_KEYS = ("peak_abs_yaw_rate_rad_s", "peak_abs_yaw_angle_rad", "peak_abs_lateral_displacement_m")

TOP_KEYS = {
    "name", "title", "speed_kmh", "ammunition", "bearing_deg", "fire_times_s",
    "steering_wheel_angle_deg", "road_friction", "duration_s", "step_s",
    "custom_ammunition", "paper", "road_class", "road_seed",
}
REQUIRED = ("speed_kmh", "ammunition", "bearing_deg", "fire_times_s")


class ScenarioError(Exception):
    """A scenario file that cannot be used; the message says where and why."""


@dataclass
class Scenario:
    name: str
    title: str
    path: Path
    speed_kmh: float
    ammunition: str
    bearing_deg: float
    fire_times_s: list[float]
    steering_wheel_angle_deg: list[tuple[float, float]]  # (time s, angle deg); one row = constant
    road_friction: float = 1.0
    #: ISO 8608 class of the road under the wheels (None: flat) and its seed
    road_class: str | None = None
    road_seed: int = 1
    duration_s: float = 5.0
    step_s: float = 1e-3
    custom: dict[str, float] = field(default_factory=dict)
    paper: dict[str, float] = field(default_factory=dict)
    text: str = ""

    @property
    def n_steps(self) -> int:
        return int(round(self.duration_s / self.step_s))

    @property
    def fire_steps(self) -> list[int]:
        """The communication steps over which the trigger is held."""
        return [int(round(t / self.step_s)) for t in self.fire_times_s]

    @property
    def ammunition_label(self) -> str:
        return AMMUNITION_LABELS[self.ammunition]

    def steering_wheel_angle_rad(self, t: float) -> float:
        """Steering-wheel angle at time t: linear interpolation in the table,
        held constant before its first and after its last row."""
        ts = [r[0] for r in self.steering_wheel_angle_deg]
        vs = [r[1] for r in self.steering_wheel_angle_deg]
        if t <= ts[0]:
            v = vs[0]
        elif t >= ts[-1]:
            v = vs[-1]
        else:
            i = next(i for i in range(1, len(ts)) if t < ts[i])
            v = vs[i - 1] + (vs[i] - vs[i - 1]) * (t - ts[i - 1]) / (ts[i] - ts[i - 1])
        return math.radians(v)

    @property
    def steering_is_constant(self) -> bool:
        return len({v for _, v in self.steering_wheel_angle_deg}) == 1

    def scenario_values(self) -> dict:
        """The case in the scenario vocabulary (avfmu.variables), one value per key."""
        sv = {"speed_kmh": self.speed_kmh, "ammunition": self.ammunition,
              "bearing_deg": self.bearing_deg, "road_friction": self.road_friction}
        if self.step_s < 1e-3:
            sv["internal_step"] = self.step_s
        for k, v in self.custom.items():
            sv[CUSTOM_KEYS[k]] = v
        return sv

    def start_values(self, variables) -> dict:
        """FMU start values for this scenario, each checked against the range
        the FMU declares (a ScenarioError names the file, line and key)."""
        from avfmu.variables import RangeError
        back = {v: k for k, v in CUSTOM_KEYS.items()}
        c = _Checker(self.path, self.text)
        out = {}
        for key, value in self.scenario_values().items():
            try:
                out.update(variables.start_values({key: value}))
            except RangeError as e:
                if key in back:
                    c.fail(back[key], f"{e}", "custom_ammunition")
                c.fail(key if key != "internal_step" else "step_s", f"{e}")
        sw = variables["steering_wheel_angle"]
        for _, deg in self.steering_wheel_angle_deg:
            try:
                sw.check(math.radians(deg))
            except RangeError as e:
                c.fail("steering_wheel_angle_deg", f"{deg:g} deg: {e}")
        return out


def _line_of(text: str, key: str, table: str | None = None) -> int | None:
    """1-based line where `key = ...` is written (inside [table] if given)."""
    current = None
    pat = re.compile(r'^\s*(?:"%s"|%s)\s*=' % (re.escape(key), re.escape(key)))
    for i, line in enumerate(text.splitlines(), 1):
        m = re.match(r"^\s*\[\s*([^\]]+?)\s*\]", line)
        if m:
            current = m.group(1)
            if table is None and current == key:
                return i
            continue
        if current == table and pat.match(line):
            return i
    return None


class _Checker:
    def __init__(self, path: Path, text: str):
        self.path, self.text = path, text

    def fail(self, key: str, msg: str, table: str | None = None):
        line = _line_of(self.text, key, table)
        where = f"{self.path}"
        if line is not None:
            where += f": line {line}"
        full = f"{table}.{key}" if table else key
        raise ScenarioError(f"{where}: key '{full}': {msg}")

    def number(self, d, key, table=None, lo=None, hi=None, lo_open=False):
        v = d[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.fail(key, f"expected a number, got {_describe(v)}", table)
        v = float(v)
        if not math.isfinite(v):
            self.fail(key, f"expected a finite number, got {v}", table)
        if lo is not None and (v <= lo if lo_open else v < lo):
            self.fail(key, f"expected a value {'>' if lo_open else '>='} {lo:g}, got {v:g}", table)
        if hi is not None and v > hi:
            self.fail(key, f"expected a value <= {hi:g}, got {v:g}", table)
        return v

    def string(self, d, key, table=None):
        v = d[key]
        if not isinstance(v, str):
            self.fail(key, f"expected a string, got {_describe(v)}", table)
        return v

    def unknown(self, d, allowed, table=None):
        for k in d:
            if k not in allowed:
                self.fail(k, f"unknown key; expected one of: {', '.join(sorted(allowed))}", table)


def _describe(v) -> str:
    kind = {bool: "a boolean", str: "a string", list: "an array", dict: "a table",
            int: "an integer", float: "a number"}.get(type(v), type(v).__name__)
    return f"{kind} ({v!r})" if not isinstance(v, (dict, list)) or len(repr(v)) < 40 else kind


def load(path: str | Path) -> Scenario:
    """Reads and checks one scenario file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such scenario file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ScenarioError(f"{path}: cannot read the scenario file: {e}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
        if m:
            msg = msg[: m.start()].strip()
            raise ScenarioError(f"{path}: line {m.group(1)}, column {m.group(2)}: "
                                f"invalid TOML: {msg}") from None
        raise ScenarioError(f"{path}: invalid TOML: {msg}") from None
    return from_dict(data, path, text)


def from_dict(data: dict, path: Path, text: str = "") -> Scenario:
    c = _Checker(path, text)
    c.unknown(data, TOP_KEYS)
    for k in REQUIRED:
        if k not in data:
            raise ScenarioError(f"{path}: missing required key '{k}' "
                                f"(required: {', '.join(REQUIRED)})")

    name = c.string(data, "name") if "name" in data else path.stem
    if not re.fullmatch(r"[A-Za-z0-9._-]+", name):
        c.fail("name", f"expected letters, digits, '.', '_' or '-' only (it names output files), got {name!r}")
    speed = c.number(data, "speed_kmh")
    ammo = c.string(data, "ammunition")
    if ammo not in AMMUNITION_LABELS:
        c.fail("ammunition", f"expected one of \"57mm\", \"75mm\", \"custom\", got {ammo!r}")
    bearing = c.number(data, "bearing_deg", lo=-360.0, hi=360.0)
    friction = c.number(data, "road_friction") \
        if "road_friction" in data else 1.0
    duration = c.number(data, "duration_s", lo=0.0, hi=3600.0, lo_open=True) if "duration_s" in data else 5.0
    step = c.number(data, "step_s", lo=1e-6, hi=duration) if "step_s" in data else 1e-3
    n = duration / step
    if abs(n - round(n)) > 1e-9 * max(1.0, n):
        c.fail("step_s" if "step_s" in data else "duration_s",
               f"expected duration_s ({duration:g}) to be a whole number of steps of {step:g} s")
    if step > 1e-3:
        m = step / 1e-3
        if abs(m - round(m)) > 1e-9 * m:
            c.fail("step_s", f"expected a step <= 0.001 s or a whole multiple of the FMU's 1 ms "
                             f"internal step, got {step:g}")

    custom: dict[str, float] = {}
    if ammo == "custom":
        if "custom_ammunition" not in data:
            raise ScenarioError(f"{path}: ammunition = \"custom\" needs a [custom_ammunition] table "
                                f"with {', '.join(CUSTOM_KEYS)}")
    if "custom_ammunition" in data:
        ca = data["custom_ammunition"]
        if not isinstance(ca, dict):
            c.fail("custom_ammunition", f"expected a table, got {_describe(ca)}")
        if ammo != "custom":
            c.fail("custom_ammunition", f"only allowed with ammunition = \"custom\" (ammunition is {ammo!r})")
        c.unknown(ca, set(CUSTOM_KEYS), "custom_ammunition")
        for k in CUSTOM_KEYS:
            if k not in ca:
                raise ScenarioError(f"{path}: [custom_ammunition]: missing required key '{k}' "
                                    f"(required: {', '.join(CUSTOM_KEYS)})")
            custom[k] = c.number(ca, k, "custom_ammunition")
    cycle = custom["cycle_time_s"] if ammo == "custom" else BUILTIN_CYCLE_TIME_S[ammo]

    ft = data["fire_times_s"]
    if not isinstance(ft, list):
        c.fail("fire_times_s", f"expected an array of times in s (e.g. [1.5]), got {_describe(ft)}")
    fire: list[float] = []
    for v in ft:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            c.fail("fire_times_s", f"expected an array of numbers, found {_describe(v)}")
        if not 0.0 <= v < duration:
            c.fail("fire_times_s", f"expected times in [0, duration_s = {duration:g}), got {v:g}")
        k = v / step
        if abs(k - round(k)) > 1e-6:
            c.fail("fire_times_s", f"expected times on the step grid (multiples of step_s = {step:g}), got {v:g}")
        fire.append(float(v))
    fire.sort()
    for a, b in zip(fire, fire[1:]):
        if b - a < cycle - 1e-9:
            c.fail("fire_times_s", f"expected firing times at least one functional cycle "
                                   f"({cycle:g} s) apart, got {a:g} and {b:g}: the gun would still "
                                   f"be cycling and the second shot would not fire")

    steering: list[tuple[float, float]] = [(0.0, 0.0)]
    if "steering_wheel_angle_deg" in data:
        s = data["steering_wheel_angle_deg"]
        expect = "expected a number (constant angle, deg) or an array of [time_s, angle_deg] pairs with increasing times"
        if isinstance(s, list):
            if not s:
                c.fail("steering_wheel_angle_deg", expect + ", got an empty array")
            rows = []
            for r in s:
                if (not isinstance(r, list) or len(r) != 2
                        or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in r)):
                    c.fail("steering_wheel_angle_deg", expect + f", found {_describe(r)}")
                rows.append((float(r[0]), float(r[1])))
            if any(b[0] <= a[0] for a, b in zip(rows, rows[1:])):
                c.fail("steering_wheel_angle_deg", expect + " (times are not increasing)")
            steering = rows
        else:
            steering = [(0.0, c.number(data, "steering_wheel_angle_deg"))]

    paper: dict[str, float] = {}
    if "paper" in data:
        p = data["paper"]
        if not isinstance(p, dict):
            c.fail("paper", f"expected a table, got {_describe(p)}")
        c.unknown(p, set(PAPER_KEYS), "paper")
        for k in p:
            paper[k] = c.number(p, k, "paper", lo=0.0)

    road_class = None
    if "road_class" in data:
        road_class = c.string(data, "road_class").strip().upper()
        if road_class not in tuple("ABCDEFGH"):
            c.fail("road_class", f"expected an ISO 8608 class \"A\" to \"H\", got {data['road_class']!r}")
    road_seed = 1
    if "road_seed" in data:
        if road_class is None:
            c.fail("road_seed", "only allowed with road_class")
        v = data["road_seed"]
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            c.fail("road_seed", f"expected a non-negative integer, got {_describe(v)}")
        road_seed = v

    title = c.string(data, "title") if "title" in data else (
        f"{speed:g} km/h, {AMMUNITION_LABELS[ammo]}, {bearing:g} deg"
        + (f", class {road_class} road" if road_class else ""))
    return Scenario(name=name, title=title, path=path, speed_kmh=speed, ammunition=ammo,
                    bearing_deg=bearing, fire_times_s=fire, steering_wheel_angle_deg=steering,
                    road_friction=friction, road_class=road_class, road_seed=road_seed,
                    duration_s=duration, step_s=step, custom=custom, paper=paper, text=text)
