"""Frames and rotations: quaternions, Euler angles, world <-> body.

Frames (see docs/conventions in the README):
- world: x down the runway, y to the left, z up; runway surface at z = 0.
- body: x forward, y to the left, z up, origin at the aircraft CG.

MuJoCo stores the fuselage orientation as the unit quaternion q = (w, x, y, z) that rotates
body-frame vectors into the world frame: v_world = R(q) v_body.

Euler angles are reported in the usual aerospace sense, whatever the z-up frames:
roll phi > 0 right wing down, pitch theta > 0 nose up, yaw psi > 0 nose right (heading
measured clockwise seen from above, from the runway direction). In terms of rotations of the
z-up frames: R = Rz(-psi) Ry(-theta) Rx(phi).

Body angular rates from MuJoCo (qvel[3:6]) are about the body x, y, z axes: p about x (> 0
right wing down, as in aerospace), but the y-left/z-up rates have the opposite sign of the
aerospace q (nose up) and r (nose right): ``aero_rates`` converts.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import njit, py_func

__all__ = ["quat_to_matrix", "rotation_entries", "euler_from_rotation", "euler_angles",
           "euler_from_quat", "quat_from_euler", "world_to_body", "body_to_world", "aero_rates"]


def quat_to_matrix(q) -> np.ndarray:
    """Rotation matrix R (body -> world) of a unit quaternion (w, x, y, z) [-]."""
    w, x, y, z = (float(v) for v in q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@njit(cache=True)
def rotation_entries(q, i):
    """The nine entries (row-major) of R (body -> world) of the unit quaternion q[i:i+4].

    Scalar code for the compiled per-step kernels (no allocation); same formula as
    :func:`quat_to_matrix`.
    """
    w = q[i]
    x = q[i + 1]
    y = q[i + 2]
    z = q[i + 3]
    return (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
            2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
            2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y))


@njit(cache=True)
def euler_from_rotation(r00, r10, r20, r21, r22):
    """Aerospace (roll, pitch, yaw) [rad] from the entries of R (body -> world) of the z-up
    frames, R = Rz(-yaw) Ry(-pitch) Rx(roll): the one Euler-angle formula of mjroll."""
    pitch = math.asin(max(-1.0, min(1.0, r20)))
    roll = math.atan2(r21, r22)
    yaw = -math.atan2(r10, r00)
    return roll, pitch, yaw


@njit(cache=True)
def euler_angles(q, i):
    """Aerospace (roll, pitch, yaw) [rad] of the unit quaternion q[i:i+4] (w, x, y, z;
    scalar code for the compiled kernels)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(q, i)
    return euler_from_rotation(r00, r10, r20, r21, r22)


def euler_from_quat(q) -> tuple[float, float, float]:
    """Aerospace (roll, pitch, yaw) [rad] of a body->world quaternion (w, x, y, z)."""
    q = np.asarray(q, dtype=float)
    return tuple(float(a) for a in py_func(euler_angles)(q, 0))


def quat_from_euler(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Body->world quaternion (w, x, y, z) from aerospace (roll, pitch, yaw) [rad]."""
    # R = Rz(-yaw) Ry(-pitch) Rx(roll): compose the three elementary quaternions.
    cz, sz = math.cos(-yaw / 2), math.sin(-yaw / 2)
    cy, sy = math.cos(-pitch / 2), math.sin(-pitch / 2)
    cx, sx = math.cos(roll / 2), math.sin(roll / 2)
    w = cz * cy * cx + sz * sy * sx
    x = cz * cy * sx - sz * sy * cx
    y = cz * sy * cx + sz * cy * sx
    z = sz * cy * cx - cz * sy * sx
    return np.array([w, x, y, z])


def world_to_body(vector_world, q) -> np.ndarray:
    """Express a world-frame vector in the body frame: R(q)^T v."""
    return quat_to_matrix(q).T @ np.asarray(vector_world, dtype=float)


def body_to_world(vector_body, q) -> np.ndarray:
    """Express a body-frame vector in the world frame: R(q) v."""
    return quat_to_matrix(q) @ np.asarray(vector_body, dtype=float)


def aero_rates(rates_body) -> tuple[float, float, float]:
    """Aerospace (p, q, r) [rad/s] (roll right, pitch up, yaw right) from z-up body rates."""
    wx, wy, wz = (float(v) for v in rates_body)
    return wx, -wy, -wz
