"""The ISO 3888-2 obstacle-avoidance (double lane change) track: its cone
layout from the vehicle's width, the centre path a driver follows through
it, and cone contact of the vehicle's outline.

ISO 3888-2:2011, Table 1 (b = vehicle width, m; x along the track from the
entry, y to the left, y = 0 the entry lane's centre line):

    section 1  entry lane      length 12    width 1.1 b + 0.25
    section 2  lane change     length 13.5
    section 3  side lane       length 11    width b + 1, its right edge 1 m left of
                                                         the entry lane's left edge
    section 4  lane change     length 12.5
    section 5  exit lane       length 12    width 1.3 b + 0.25 (at least 3 m), its
                                                         right edge in line with the entry's

(total 61 m). The track limits are tangent to the cones' bases; a run
passes when no cone is touched. Here a cone is its base circle (radius
CONE_RADIUS_M) and the vehicle its plan-view rectangle, so contact is
'a base circle overlaps the rectangle' at some sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SECTION_LENGTHS_M = (12.0, 13.5, 11.0, 12.5, 12.0)
SIDE_LANE_OFFSET_M = 1.0
EXIT_MIN_WIDTH_M = 3.0
CONE_RADIUS_M = 0.15       # base of a 500 mm road cone (about 0.3 m across); ISO asks 500 mm height
CONES_PER_GATE_SIDE = 4    # cones along each side of each gate section (its two ends and between)
MAX_LINE_HEADING_RAD = 0.35  # the driver line's constraints hold for headings up to this (20 deg)


@dataclass
class LaneChangeTrack:
    vehicle_width_m: float
    start_x_m: float = 0.0     # where section 1 begins along X

    @property
    def widths_m(self):
        b = self.vehicle_width_m
        return 1.1 * b + 0.25, b + 1.0, max(1.3 * b + 0.25, EXIT_MIN_WIDTH_M)

    @property
    def gates(self):
        """[(x_start, x_end, y_right, y_left)] of sections 1, 3 and 5 (m)."""
        w1, w3, w5 = self.widths_m
        x = self.start_x_m + np.concatenate([[0.0], np.cumsum(SECTION_LENGTHS_M)])
        right3 = w1 / 2 + SIDE_LANE_OFFSET_M
        return [(x[0], x[1], -w1 / 2, w1 / 2),
                (x[2], x[3], right3, right3 + w3),
                (x[4], x[5], -w1 / 2, -w1 / 2 + w5)]

    @property
    def end_x_m(self):
        return self.start_x_m + sum(SECTION_LENGTHS_M)

    def cones(self) -> np.ndarray:
        """(n, 2) cone centres: each gate side's limit is tangent to the
        cones, so the centres sit one base radius outside it."""
        out = []
        for x0, x1, yr, yl in self.gates:
            for x in np.linspace(x0, x1, CONES_PER_GATE_SIDE):
                out.append((x, yr - CONE_RADIUS_M))
                out.append((x, yl + CONE_RADIUS_M))
        return np.array(out)

    def centre_path(self, lead_in_m=50.0, lead_out_m=80.0, step_m=0.25):
        """(x, y) of the path a driver aims along: each gate's centre line,
        joined across sections 2 and 4 by a cosine blend (zero slope at
        both ends), with straight lead-in and lead-out lines."""
        (a0, a1, r1, l1), (b0, b1, r3, l3), (c0, c1, r5, l5) = self.gates
        y1, y3, y5 = (r1 + l1) / 2, (r3 + l3) / 2, (r5 + l5) / 2
        x = np.arange(self.start_x_m - lead_in_m, self.end_x_m + lead_out_m + step_m / 2, step_m)
        y = np.full_like(x, y1)
        up = (x > a1) & (x < b0)
        y[up] = y1 + (y3 - y1) * 0.5 * (1 - np.cos(math.pi * (x[up] - a1) / (b0 - a1)))
        y[(x >= b0) & (x <= b1)] = y3
        down = (x > b1) & (x < c0)
        y[down] = y3 + (y5 - y3) * 0.5 * (1 - np.cos(math.pi * (x[down] - b1) / (c0 - b1)))
        y[x >= c0] = y5
        return x, y


def rectangle_circle_contact(cx, cy, psi, length_front_m, length_rear_m, half_width_m, px, py, radius_m):
    """True where the rectangle (centre (cx, cy), heading psi, reaching
    LENGTH_FRONT ahead of and LENGTH_REAR behind the centre, HALF_WIDTH to
    each side) overlaps the circle at (px, py) of RADIUS: the distance from
    the circle's centre to the rectangle is at most the radius."""
    dx, dy = px - cx, py - cy
    c, s = np.cos(psi), np.sin(psi)
    u = c * dx + s * dy          # along the vehicle
    v = -s * dx + c * dy         # across it
    du = np.maximum(0.0, np.maximum(u - length_front_m, -length_rear_m - u))
    dv = np.maximum(0.0, np.abs(v) - half_width_m)
    return du * du + dv * dv <= radius_m * radius_m


def cone_contacts(track: LaneChangeTrack, x, y, psi, length_front_m, length_rear_m, half_width_m=None):
    """Indices of the cones touched by the vehicle's outline over the
    samples (x, y, psi) (half width: the track's vehicle width / 2 unless given)."""
    cones = track.cones()
    hit = []
    half = track.vehicle_width_m / 2 if half_width_m is None else half_width_m
    x, y, psi = (np.asarray(a, float) for a in (x, y, psi))
    near = (x > track.start_x_m - 10) & (x < track.end_x_m + 10)
    for j, (px, py) in enumerate(cones):
        if rectangle_circle_contact(x[near], y[near], psi[near], length_front_m, length_rear_m,
                                    half, px, py, CONE_RADIUS_M).any():
            hit.append(j)
    return hit


def missed_gates(track: LaneChangeTrack, x, y):
    """Gates (0, 1, 2 for sections 1, 3, 5) the centre of gravity left while
    within the gate's length: a run that passes beside a lane instead of
    through it touches no cone but does not do the manoeuvre."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    out = []
    for j, (x0, x1, yr, yl) in enumerate(track.gates):
        inside = (x >= x0) & (x <= x1)
        if inside.any() and ((y[inside] < yr) | (y[inside] > yl)).any():
            out.append(j)
        elif not inside.any():
            out.append(j)
    return out


def smoothest_line(track: LaneChangeTrack, length_front_m: float, length_rear_m: float, margin_m: float = 0.1,
                   lead_in_m: float = 50.0, lead_out_m: float = 80.0, step_m: float = 0.5,
                   curvature_rate_weight_m: float = 5.0):
    """(x, y) of the line a test driver takes through TRACK: the centre of
    gravity's path y(x) of least peak curvature (so least peak lateral
    acceleration at a given speed) plus CURVATURE_RATE_WEIGHT times its
    least peak change per metre (a steering rate a driver can give), with
    every point of the vehicle's rectangle (LENGTH_FRONT ahead of the
    centre, LENGTH_REAR behind, half the vehicle width to each side) at
    least MARGIN inside the lane limits while it is within a gate's length,
    on the entry lane's centre line before the track and on the exit lane's
    after it.

    Small angles: a point of a side l ahead of the centre sits at (x + l,
    y + l y' +- b/2) (the sides sampled at the grid step), so every
    constraint is linear in y; minimising max|y''| +
    w max|y'''| is a linear programme (HiGHS, on a STEP grid). The margin
    holds the sideslip's and the driver's tracking error's share."""
    from scipy.optimize import linprog
    from scipy.sparse import csr_matrix, diags, hstack, identity, vstack

    x0 = track.start_x_m - 10.0
    x1 = track.end_x_m + 10.0
    x = np.arange(x0, x1 + step_m / 2, step_m)
    n = x.size
    hw = track.vehicle_width_m / 2
    h = step_m
    d1 = (diags([-np.ones(n - 1), np.ones(n - 1)], [0, 1], shape=(n - 1, n)) / h).tocsr()
    d2 = diags([np.ones(n - 2), -2 * np.ones(n - 2), np.ones(n - 2)], [0, 1, 2], shape=(n - 2, n)) / h ** 2
    d3 = diags([-np.ones(n - 3), 3 * np.ones(n - 3), -3 * np.ones(n - 3), np.ones(n - 3)], [0, 1, 2, 3],
               shape=(n - 3, n)) / h ** 3
    eye = identity(n, format="csr")
    slope = vstack([d1, d1[-1]]).tocsr()          # slope at each point (forward difference)
    rows, ub = [], []
    for gx0, gx1, yr, yl in track.gates:
        # points along the sides (corners included): a side may cross a gate's end cone
        for lever in np.linspace(-length_rear_m, length_front_m, 2 + int((length_front_m + length_rear_m) / step_m)):
            # a side's point sits +- (b/2) sin(psi) along the track from x + l: the gate's range is
            # widened by that at headings up to MAX_LINE_HEADING_RAD, and by the cones' radius
            reach = CONE_RADIUS_M + hw * math.sin(MAX_LINE_HEADING_RAD)
            inside = np.nonzero((x + lever >= gx0 - reach) & (x + lever <= gx1 + reach))[0]
            corner = (eye + lever * slope)[inside]
            rows += [-corner, corner]     # y + l y' >= yr + b/2 + margin, and <= yl - b/2 - margin
            ub += [np.full(inside.size, -(yr + hw + margin_m)), np.full(inside.size, yl - hw - margin_m)]
    (_, _, r1, l1), _, (_, _, r5, l5) = track.gates
    y1, y5 = (r1 + l1) / 2, (r5 + l5) / 2
    fixed_in = np.nonzero(x <= track.start_x_m)[0]
    fixed_out = np.arange(n - 3, n)
    # variables: y (n), t (the peak curvature), q (the peak curvature change per metre)
    a_y = vstack(rows).tocsr()

    def zeros(r, c):
        return csr_matrix((r, c))

    ones2 = csr_matrix(np.ones((n - 2, 1)))
    ones3 = csr_matrix(np.ones((n - 3, 1)))
    a_ub = vstack([
        hstack([a_y, zeros(a_y.shape[0], 2)]),
        hstack([d2, -ones2, zeros(n - 2, 1)]),        # y'' <= t
        hstack([-d2, -ones2, zeros(n - 2, 1)]),       # -y'' <= t
        hstack([d3, zeros(n - 3, 1), -ones3]),        # |y'''| <= q
        hstack([-d3, zeros(n - 3, 1), -ones3]),
    ]).tocsr()
    b_ub = np.concatenate(ub + [np.zeros(2 * (n - 2) + 2 * (n - 3))])
    sel = np.concatenate([fixed_in, fixed_out])
    a_eq = hstack([eye[sel], zeros(sel.size, 2)]).tocsr()
    b_eq = np.concatenate([np.full(fixed_in.size, y1), np.full(fixed_out.size, y5)])
    c = np.concatenate([np.zeros(n), [1.0, curvature_rate_weight_m]])
    bounds = [(None, None)] * n + [(0, None)] * 2
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=bounds, method="highs")
    if res.status != 0:
        raise ValueError(f"no line through the ISO 3888-2 track with a {margin_m:g} m margin: {res.message}")
    y = res.x[:n]
    before = np.arange(x0 - lead_in_m, x0 - step_m / 2, step_m)
    after = np.arange(x1 + step_m, x1 + lead_out_m, step_m)
    return (np.concatenate([before, x, after]),
            np.concatenate([np.full(before.size, y1), y, np.full(after.size, y5)]))
