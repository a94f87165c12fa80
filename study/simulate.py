"""A scenario through the FMU under one steering boundary condition, with
the shared stepping loop of :mod:`avfmu.simulate` (timing and metric
definitions there).

Conditions:

- ``held``: the steering wheel follows the scenario's
  ``steering_wheel_angle_deg`` (0 for the paper's cases: "without initial
  steering input from the driver", section 4), whatever the vehicle does;
- ``driver``: the single-point preview driver of :mod:`avfmu.driver`
  steers the wheel each step to bring the vehicle back onto its initial
  path (the scenario's steering table is not used).

A scenario with a ``road_class`` runs on that ISO 8608 road
(:func:`avfmu.road.wheel_road`, from its ``road_seed``): each step sets the
four wheels' road heights and rates from the distance and speed at the
step's start.
"""

from __future__ import annotations

from dataclasses import dataclass

from avfmu.driver import preview_driver_for
from avfmu.road import WheelRoad, wheel_road
from avfmu.simulate import Case, Result, run

from .scenario import Scenario

CONDITIONS = {
    "held": "steering wheel held",
    "driver": "preview driver",
}


@dataclass
class CaseResult:
    scenario: Scenario
    condition: str
    result: Result
    #: the named vehicle the run used, where the study runs several (the overview's panels)
    vehicle: str | None = None

    @property
    def metrics(self) -> dict:
        return self.result.metrics

    @property
    def series(self) -> dict:
        return self.result.series

    @property
    def outcome(self):
        return self.result.outcome

    @property
    def key(self) -> str:
        return f"{self.scenario.name}_{self.condition}"


class Runner:
    """Runs scenarios on one instance (the driver is identified once per vehicle set-up)."""

    def __init__(self, fmu, instance_name: str = "study", driver_params: dict | None = None):
        self.fmu = fmu
        self.inst = fmu.instance(instance_name)
        #: PreviewDriver fields (preview_time_s, reaction_delay_s, ...) other than its defaults
        self.driver_params = dict(driver_params or {})

    def close(self):
        self.inst.close()

    def road_for(self, sc: Scenario, start_values: dict) -> WheelRoad:
        """The scenario's ISO 8608 road under this vehicle's wheels, long
        enough for the run at up to twice its initial speed."""
        def value(name):
            return float(start_values.get(name, self.inst.vars[name].start))
        length = 2.0 * sc.speed_kmh / 3.6 * sc.duration_s + 50.0
        return wheel_road(sc.road_class, sc.road_seed, length,
                          value("cg_to_front_axle"), value("cg_to_rear_axle"))

    def run(self, sc: Scenario, condition: str, start_values: dict) -> CaseResult:
        case = Case(start_values=dict(start_values), name=f"{sc.name} ({CONDITIONS[condition]})",
                    duration_s=sc.duration_s, step_s=sc.step_s, fire_times_s=tuple(sc.fire_times_s))
        if sc.road_class is not None:
            case.road = self.road_for(sc, start_values)
        if condition == "driver":
            case.start_values.pop("steering_wheel_angle", None)
            case.driver = preview_driver_for(self.inst, start_values, **self.driver_params)
        elif not sc.steering_is_constant:
            case.steering_wheel_angle_rad = sc.steering_wheel_angle_rad
        else:
            case.start_values["steering_wheel_angle"] = sc.steering_wheel_angle_rad(0.0)
        return CaseResult(sc, condition, run(self.inst, case))
